// SPDX-License-Identifier: BSD-3-Clause
// Collective sampling (the core of distributed runs) without MPI: 1, 2 and 3
// simulated ranks (threads with a shared-memory all-reduce), each holding one
// piece of the field, must build the serial flow volume bit for bit, with
// the serial counts. Two fields: an image (the tornado) split by extent, and
// a curvilinear grid (the tornado's points warped) split into pieces that
// overlap by a layer of cells, as a parallel structured reader gives them;
// the seed straddles a piece boundary. DOPRI5 across layers by dense output
// (each particle's last step kept from layer to layer), and on 2 ranks
// landing on every layer too.
#include "vtkAnalyticFlowSource.h"

#include "FlowVolumeBuilder.h"
#include "FlowVolumeCollectiveField.h"
#include "FlowVolumeDataSetField.h"
#include "FlowVolumeTestUtilities.h"

#include <vtkDataArray.h>
#include <vtkExtractGrid.h>
#include <vtkExtractVOI.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace
{
namespace fv = flowvolumes;

/// All-reduce between threads: every rank deposits its buffer; the last one
/// to arrive reduces; all copy the result out before the next reduction.
class SharedReduction
{
public:
  explicit SharedReduction(int n)
    : N(n)
    , Buffers(n)
  {
  }

  template <typename T, typename Op>
  void Run(int rank, T* values, std::size_t n, Op op)
  {
    std::unique_lock<std::mutex> lock(this->M);
    const long long gen = this->Generation;
    this->Buffers[rank] = values;
    if (++this->Arrived == this->N)
    {
      std::vector<T> r(values, values + n);
      for (int k = 0; k < this->N; ++k)
      {
        const T* b = static_cast<const T*>(this->Buffers[k]);
        for (std::size_t i = 0; i < n; ++i)
        {
          r[i] = k == 0 ? b[i] : op(r[i], b[i]);
        }
      }
      this->Result.assign(
        reinterpret_cast<const char*>(r.data()), reinterpret_cast<const char*>(r.data() + n));
      this->Arrived = 0;
      this->Copied = 0;
      ++this->Generation;
      this->CV.notify_all();
    }
    else
    {
      this->CV.wait(lock, [&] { return this->Generation != gen; });
    }
    std::memcpy(values, this->Result.data(), n * sizeof(T));
    // Nobody starts the next reduction before everybody has its result.
    if (++this->Copied == this->N)
    {
      ++this->Released;
      this->CV.notify_all();
    }
    else
    {
      const long long rel = this->Released;
      this->CV.wait(lock, [&] { return this->Released != rel; });
    }
  }

private:
  int N;
  std::vector<const void*> Buffers;
  std::vector<char> Result;
  int Arrived = 0, Copied = 0;
  long long Generation = 0, Released = 0;
  std::mutex M;
  std::condition_variable CV;
};

class ThreadComm : public fv::Communicator
{
public:
  ThreadComm(SharedReduction& r, int rank, int size)
    : R(r)
    , Rank(rank)
    , Size(size)
  {
  }
  int GetRank() const override { return this->Rank; }
  int GetSize() const override { return this->Size; }
  void AllReduceMin(int* v, std::size_t n) override
  {
    this->R.Run(this->Rank, v, n, [](int a, int b) { return std::min(a, b); });
  }
  void AllReduceMin(double* v, std::size_t n) override
  {
    this->R.Run(this->Rank, v, n, [](double a, double b) { return std::min(a, b); });
  }
  void AllReduceSum(double* v, std::size_t n) override
  {
    this->R.Run(this->Rank, v, n, [](double a, double b) { return a + b; });
  }

private:
  SharedReduction& R;
  int Rank, Size;
};

std::unique_ptr<fv::Field> FieldOf(vtkDataObject* data)
{
  fv::DataSetFieldInfo info;
  std::string error;
  auto select = [](vtkDataSet* ds, int& association)
  {
    association = 0; // vtkDataObject::FIELD_ASSOCIATION_POINTS
    return ds->GetPointData()->GetArray("Velocity");
  };
  auto f = fv::MakeDataSetField(data, select, info, error);
  if (!f)
  {
    std::printf("no field: %s\n", error.c_str());
  }
  return f;
}

/// A hexagonal fan of 6 triangles in the plane z = c[2]: the core's disk in
/// one ring.
fv::SeedSurface Seed(const double c[3], double r)
{
  const double u[3] = { 1, 0, 0 }, w[3] = { 0, 1, 0 };
  fv::SeedSurface s;
  fv::Disk(c, u, w, r, 6, 1, s);
  return s;
}

bool Same(const fv::BuilderOutput& a, const fv::BuilderOutput& b)
{
  auto eq = [](const auto& x, const auto& y)
  {
    return x.size() == y.size() &&
      (x.size() == 0 || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  const auto& n = a.Counters.Integration;
  const auto& m = b.Counters.Integration;
  return eq(a.Points, b.Points) && eq(a.Connectivity, b.Connectivity) &&
    eq(a.PointState, b.PointState) && eq(a.DensityScale, b.DensityScale) &&
    n.Evaluations == m.Evaluations && n.Steps == m.Steps && n.Rejected == m.Rejected &&
    n.BoundaryRetries == m.BoundaryRetries && a.Counters.Splits == b.Counters.Splits &&
    a.Counters.FrozenVertices() == b.Counters.FrozenVertices();
}

/// Build on `pieces.size()` simulated ranks; every rank's (replicated)
/// output must equal the serial one.
int Compare(const char* name, vtkDataObject* whole, const std::vector<vtkDataObject*>& pieces,
  const fv::SeedSurface& seed, const fv::BuilderOptions& opt)
{
  auto serialField = FieldOf(whole);
  FV_CHECK(serialField != nullptr, "%s: whole field", name);
  fv::BuilderOutput serial;
  std::string msg;
  const auto t0 = std::chrono::steady_clock::now();
  FV_CHECK(fv::Builder::Run(*serialField, seed, opt, serial, msg) == fv::Builder::Success,
    "%s: serial run: %s", name, msg.c_str());
  const auto t1 = std::chrono::steady_clock::now();
  double bounds[6];
  serialField->GetBounds(bounds);
  const int n = static_cast<int>(pieces.size());
  std::vector<std::unique_ptr<fv::Field>> local(n);
  for (int r = 0; r < n; ++r)
  {
    local[r] = pieces[r] ? FieldOf(pieces[r]) : nullptr;
  }
  SharedReduction reduction(n);
  std::vector<fv::BuilderOutput> out(n);
  std::vector<fv::CollectiveCounters> traffic(n);
  std::vector<int> result(n, fv::Builder::Failure);
  std::vector<std::thread> ranks;
  for (int r = 0; r < n; ++r)
  {
    ranks.emplace_back(
      [&, r]
      {
        ThreadComm comm(reduction, r, n);
        fv::CollectiveField field(local[r].get(), comm, bounds);
        std::string m;
        result[r] = fv::Builder::Run(field, seed, opt, out[r], m);
        traffic[r] = field.GetCounters();
      });
  }
  for (auto& t : ranks)
  {
    t.join();
  }
  const auto t2 = std::chrono::steady_clock::now();
  // (Seconds are printed for information: the ranks share the cores.)
  std::printf("%s, %d ranks: serial %.2f s, collective %.2f s\n", name, n,
    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
  std::printf("%s, %d ranks: %lld tets, %lld splits; exchanges %lld, points %lld, first try "
              "%lld; samples per rank",
    name, n, static_cast<long long>(serial.GetNumberOfTets()),
    static_cast<long long>(serial.Counters.Splits), static_cast<long long>(traffic[0].Exchanges),
    static_cast<long long>(traffic[0].Points), static_cast<long long>(traffic[0].FirstTry));
  int sampling = 0;
  for (int r = 0; r < n; ++r)
  {
    std::printf(" %lld", static_cast<long long>(traffic[r].LocalSamples));
    sampling += traffic[r].LocalSamples > 0 ? 1 : 0;
  }
  std::printf("\n");
  for (int r = 0; r < n; ++r)
  {
    FV_CHECK(result[r] == fv::Builder::Success, "%s: rank %d failed", name, r);
    FV_CHECK(Same(out[r], serial), "%s, %d ranks: rank %d differs from serial", name, n, r);
    FV_CHECK(traffic[r].Exchanges == traffic[0].Exchanges, "%s: exchanges differ", name);
  }
  FV_CHECK(serial.GetNumberOfTets() > 1000 && serial.Counters.Splits > 0, "%s: no work", name);
  FV_CHECK(n == 1 || sampling >= 2, "%s, %d ranks: the flow volume did not cross pieces", name, n);
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeCollective(int, char*[])
{
  // The simulated ranks are threads: keep the builder's own loops inline.
  vtkSMPTools::SetBackend("Sequential");

  vtkNew<vtkAnalyticFlowSource> source;
  source->SetDimensions(32, 32, 32);
  source->Update();
  vtkImageData* image = source->GetOutput();
  fv::BuilderOptions opt;
  opt.TimeStep = 0.06;
  opt.NumberOfSteps = 16;
  opt.Integrator.AbsoluteTolerance = 1e-7;
  opt.Integrator.RelativeTolerance = 1e-7;
  opt.Refinement.MaximumEdgeLength = 0.02;
  opt.Refinement.MaximumAngle = 10.0;
  opt.ComputeDensityScale = true;
  const double c[3] = { 0.4, 0.6, 0.45 };
  const fv::SeedSurface seed = Seed(c, 0.04);

  // Image pieces split in z, sharing their boundary planes (as extents do);
  // with 3 ranks the last holds nothing.
  const int zsplit[3][4] = { { 0, 31, -1, -1 }, { 0, 15, 15, 31 }, { 0, 15, 15, 31 } };
  std::vector<vtkSmartPointer<vtkDataObject>> keep;
  for (int n = 1; n <= 3; ++n)
  {
    std::vector<vtkDataObject*> pieces;
    for (int r = 0; r < n; ++r)
    {
      const int* z = zsplit[n - 1];
      if (r >= 2 || z[2 * r] < 0)
      {
        pieces.push_back(nullptr);
        continue;
      }
      vtkNew<vtkExtractVOI> voi;
      voi->SetInputData(image);
      voi->SetVOI(0, 31, 0, 31, z[2 * r], z[2 * r + 1]);
      voi->Update();
      keep.emplace_back(voi->GetOutput());
      pieces.push_back(voi->GetOutput());
    }
    if (Compare("image", image, pieces, seed, opt) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    if (n == 2)
    {
      // DOPRI5 landing on every layer (the filter's choice for sampled
      // fields) as well as across layers by dense output (the default here).
      fv::BuilderOptions landing = opt;
      landing.Integrator.DenseOutput = false;
      if (Compare("image, landing", image, pieces, seed, landing) != EXIT_SUCCESS)
      {
        return EXIT_FAILURE;
      }
    }
  }

  // A curvilinear grid: the same samples on warped points; pieces overlap
  // by two point layers (a ghost layer of cells).
  vtkNew<vtkStructuredGrid> grid;
  grid->SetDimensions(32, 32, 32);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    p[0] += 0.01 * std::sin(6.0 * p[1]) * std::sin(5.0 * p[2]);
    p[1] += 0.01 * std::sin(4.0 * p[0] + p[2]);
    pts->SetPoint(i, p);
  }
  grid->SetPoints(pts);
  grid->GetPointData()->AddArray(image->GetPointData()->GetArray("Velocity"));
  for (int n = 1; n <= 3; ++n)
  {
    std::vector<vtkDataObject*> pieces;
    const int ranges[3][3][2] = { { { 0, 31 } }, { { 0, 16 }, { 15, 31 } },
      { { 0, 15 }, { 14, 17 }, { 16, 31 } } };
    for (int r = 0; r < n; ++r)
    {
      vtkNew<vtkExtractGrid> eg;
      eg->SetInputData(grid);
      eg->SetVOI(0, 31, 0, 31, ranges[n - 1][r][0], ranges[n - 1][r][1]);
      eg->Update();
      keep.emplace_back(eg->GetOutput());
      pieces.push_back(eg->GetOutput());
    }
    if (Compare("curvilinear", grid, pieces, seed, opt) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
