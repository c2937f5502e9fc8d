// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeBuilder.h"
#include "FlowVolumeCollectiveField.h"
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeDataSetField.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkFlowVolumeFilter);

namespace
{
namespace fv = flowvolumes;

static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "FlowVolumes needs 64-bit vtkIdType");

template <typename ArrayT, typename T>
vtkSmartPointer<ArrayT> Adopt(fv::Buffer<T>& buf, const char* name, int components)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  const vtkIdType n = static_cast<vtkIdType>(buf.size());
  T* p = buf.release();
  if (p)
  {
    a->SetArray(reinterpret_cast<typename ArrayT::ValueType*>(p), n, 0,
      ArrayT::VTK_DATA_ARRAY_FREE);
  }
  return a;
}

void AddCount(vtkFieldData* fd, const char* name, std::int64_t value)
{
  vtkNew<vtkTypeInt64Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

/// Triangles of the polygons and strips of a vtkPolyData.
void Triangulate(vtkPolyData* pd, fv::SeedSurface& seed, std::int64_t& skipped)
{
  vtkPoints* pts = pd->GetPoints();
  const vtkIdType np = pts ? pts->GetNumberOfPoints() : 0;
  seed.Points.resize(static_cast<std::size_t>(3 * np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    pts->GetPoint(i, &seed.Points[3 * i]);
  }
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> tris;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n < 3)
    {
      ++skipped;
      continue;
    }
    if (n == 3)
    {
      seed.Triangles.insert(seed.Triangles.end(), ids, ids + 3);
      continue;
    }
    polygon->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), pts);
    tris->Reset();
    if (polygon->Triangulate(tris) && tris->GetNumberOfIds() == 3 * (n - 2))
    {
      for (vtkIdType k = 0; k < tris->GetNumberOfIds(); ++k)
      {
        seed.Triangles.push_back(ids[tris->GetId(k)]);
      }
    }
    else
    {
      // Not a simple planar polygon: a fan keeps every point.
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[0], ids[k], ids[k + 1] });
      }
    }
  }
  auto st = vtk::TakeSmartPointer(pd->GetStrips()->NewIterator());
  for (st->GoToFirstCell(); !st->IsDoneWithTraversal(); st->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    st->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      if (k % 2 == 0)
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[k], ids[k + 1], ids[k + 2] });
      }
      else
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[k + 1], ids[k], ids[k + 2] });
      }
    }
  }
}

/**
 * The built-in seed: a regular polygon of ns sides (its vertices on the circle
 * of radius r), triangulated in concentric rings so that the triangles are
 * close to equilateral (a fan of thin triangles shears into inverted
 * prisms much sooner). Ring k of R has about ns k / R points; the outer ring
 * is the polygon. About ns (R + 1) / 2 + 1 points in all.
 */
void Disk(const double c[3], const double n[3], const double u[3], const double w[3], double r,
  int ns, int rings, fv::SeedSurface& seed)
{
  (void)n;
  const double twoPi = 2.0 * 3.14159265358979323846;
  std::vector<int> first, count;
  seed.Points.assign(c, c + 3);
  first.push_back(0);
  count.push_back(1);
  for (int k = 1; k <= rings; ++k)
  {
    const int m = k == rings ? ns : std::max(3, static_cast<int>(std::lround(double(ns) * k / rings)));
    first.push_back(static_cast<int>(seed.Points.size() / 3));
    count.push_back(m);
    // Inner rings sit on the polygon's inscribed shape: the radius of the
    // polygon in direction a, scaled by k / rings.
    for (int j = 0; j < m; ++j)
    {
      const double a = twoPi * j / m;
      double rr = r;
      if (k < rings)
      {
        const double sector = twoPi / ns;
        const double local = std::fmod(a, sector) - 0.5 * sector;
        rr = r * std::cos(0.5 * sector) / std::cos(local) * k / rings;
      }
      const double ca = std::cos(a), sa = std::sin(a);
      for (int d = 0; d < 3; ++d)
      {
        seed.Points.push_back(c[d] + rr * (ca * u[d] + sa * w[d]));
      }
    }
  }
  for (int k = 1; k <= rings; ++k)
  {
    const int fi = first[k - 1], mi = count[k - 1], fo = first[k], mo = count[k];
    if (mi == 1)
    {
      for (int j = 0; j < mo; ++j)
      {
        seed.Triangles.insert(seed.Triangles.end(), { fi, fo + j, fo + (j + 1) % mo });
      }
      continue;
    }
    // Zip the two rings by angle.
    int i = 0, j = 0;
    while (i < mi || j < mo)
    {
      const double nextOut = double(j + 1) / mo, nextIn = double(i + 1) / mi;
      if (j < mo && (i == mi || nextOut <= nextIn))
      {
        seed.Triangles.insert(seed.Triangles.end(), { fi + i % mi, fo + j % mo, fo + (j + 1) % mo });
        ++j;
      }
      else
      {
        seed.Triangles.insert(seed.Triangles.end(), { fi + i % mi, fo + j % mo, fi + (i + 1) % mi });
        ++i;
      }
    }
  }
}

double LongestEdge(const fv::SeedSurface& seed)
{
  double l2 = 0.0;
  const std::int64_t np = static_cast<std::int64_t>(seed.Points.size() / 3);
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = seed.Triangles[t + k], b = seed.Triangles[t + (k + 1) % 3];
      if (a < 0 || b < 0 || a >= np || b >= np)
      {
        continue;
      }
      const double* p = &seed.Points[3 * a];
      const double* q = &seed.Points[3 * b];
      const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2]);
      if (std::isfinite(d2))
      {
        l2 = std::max(l2, d2);
      }
    }
  }
  return std::sqrt(l2);
}
} // namespace

//------------------------------------------------------------------------------
struct vtkFlowVolumeFilter::FieldCache
{
  std::unique_ptr<fv::Field> Field;
  fv::DataSetFieldInfo Info;
  vtkDataObject* Input = nullptr;
  vtkMTimeType InputTime = 0;
  vtkMTimeType FilterTime = 0; // the array selection lives in the filter's MTime
  bool Analytic = false;
  int WarnedTimes = 0;
  vtkDataObject* WarnedInput = nullptr;
};

namespace
{
/// Whether input (a dataset or composite) has any point.
bool HasPoints(vtkDataObject* input)
{
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (ds && ds->GetNumberOfPoints() > 0)
      {
        return true;
      }
    }
    return false;
  }
  auto* ds = vtkDataSet::SafeDownCast(input);
  return ds && ds->GetNumberOfPoints() > 0;
}

/// Cells flagged HIDDENCELL in the ghost arrays of input's datasets.
vtkIdType CountHiddenCells(vtkDataObject* input)
{
  auto count = [](vtkDataSet* ds) {
    vtkIdType n = 0;
    vtkUnsignedCharArray* ghost = ds ? ds->GetCellGhostArray() : nullptr;
    for (vtkIdType i = 0; ghost && i < ghost->GetNumberOfTuples(); ++i)
    {
      n += (ghost->GetValue(i) & vtkDataSetAttributes::HIDDENCELL) != 0;
    }
    return n;
  };
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkIdType n = 0;
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      n += count(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
    return n;
  }
  return count(vtkDataSet::SafeDownCast(input));
}

/// The closed form carried by vtkAnalyticFlowSource's output (field-data
/// arrays "AnalyticFlow" and "AnalyticFlowGeometry"), defined inside the
/// image's bounds; nullptr (and why) when the input does not carry one or
/// was moved since it was sampled.
std::unique_ptr<fv::Field> MakeAnalyticField(
  vtkDataObject* input, fv::DataSetFieldInfo& info, std::string& error)
{
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  std::array<double, fv::flows::NumberOfParameters> params;
  if (!fv::ReadAnalyticMarker(image, params.data(), error))
  {
    return nullptr;
  }
  info = fv::DataSetFieldInfo();
  info.Blocks = 1;
  info.Vectors = 1;
  info.ArrayName = "AnalyticFlow";
  return std::make_unique<fv::FunctionField>(
    [params](const double x[3], double v[3]) { fv::flows::Evaluate(params.data(), x, v); },
    image->GetBounds());
}

/// fv::Communicator on a vtkMultiProcessController.
class ControllerCommunicator : public fv::Communicator
{
public:
  explicit ControllerCommunicator(vtkMultiProcessController* c)
    : C(c)
  {
  }
  int GetRank() const override { return this->C->GetLocalProcessId(); }
  int GetSize() const override { return this->C->GetNumberOfProcesses(); }
  void AllReduceMin(int* values, std::size_t n) override
  {
    if (n > 0)
    {
      std::vector<int> in(values, values + n);
      this->C->AllReduce(in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP);
    }
  }
  void AllReduceMin(double* values, std::size_t n) override
  {
    if (n > 0)
    {
      std::vector<double> in(values, values + n);
      this->C->AllReduce(in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP);
    }
  }
  void AllReduceSum(double* values, std::size_t n) override
  {
    if (n > 0)
    {
      std::vector<double> in(values, values + n);
      this->C->AllReduce(in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::SUM_OP);
    }
  }

private:
  vtkMultiProcessController* C;
};

/// Element-wise minimum and maximum of values[n] over the ranks (one
/// all-reduce).
void AllMinMax(vtkMultiProcessController* ctrl, const double* values, int n, double* lo, double* hi)
{
  std::vector<double> mine(2 * n), all(2 * n);
  for (int i = 0; i < n; ++i)
  {
    mine[i] = values[i];
    mine[n + i] = -values[i];
  }
  ctrl->AllReduce(mine.data(), all.data(), 2 * n, vtkCommunicator::MIN_OP);
  for (int i = 0; i < n; ++i)
  {
    lo[i] = all[i];
    hi[i] = -all[n + i];
  }
}

/// Keep the tets [first, last) of out, and the points they use (in their
/// order): this rank's share of a flow volume built on every rank.
void KeepTets(fv::BuilderOutput& out, std::int64_t first, std::int64_t last, bool use32)
{
  const std::int64_t np = out.GetNumberOfPoints();
  const std::int64_t nt = out.GetNumberOfTets();
  first = std::max<std::int64_t>(0, std::min(first, nt));
  last = std::max(first, std::min(last, nt));
  auto conn = [&](std::int64_t i) -> std::int64_t {
    return use32 ? out.Connectivity32[i] : out.Connectivity[i];
  };
  std::vector<std::int64_t> map(np, -1);
  for (std::int64_t i = 4 * first; i < 4 * last; ++i)
  {
    map[conn(i)] = 0;
  }
  std::int64_t kept = 0;
  for (std::int64_t p = 0; p < np; ++p)
  {
    if (map[p] == 0)
    {
      map[p] = kept;
      for (int k = 0; k < 3; ++k)
      {
        out.Points[3 * kept + k] = out.Points[3 * p + k];
      }
      out.PointTime[kept] = out.PointTime[p];
      out.PointStep[kept] = out.PointStep[p];
      out.PointState[kept] = out.PointState[p];
      if (out.SeedPoints.size() > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          out.SeedPoints[3 * kept + k] = out.SeedPoints[3 * p + k];
        }
      }
      ++kept;
    }
  }
  out.Points.truncate(3 * kept);
  out.PointTime.truncate(kept);
  out.PointStep.truncate(kept);
  out.PointState.truncate(kept);
  out.SeedPoints.truncate(out.SeedPoints.size() > 0 ? 3 * kept : 0);
  for (std::int64_t t = first; t < last; ++t)
  {
    const std::int64_t d = t - first;
    for (int k = 0; k < 4; ++k)
    {
      if (use32)
      {
        out.Connectivity32[4 * d + k] = static_cast<std::int32_t>(map[out.Connectivity32[4 * t + k]]);
      }
      else
      {
        out.Connectivity[4 * d + k] = map[out.Connectivity[4 * t + k]];
      }
    }
    out.CellStep[d] = out.CellStep[t];
    if (out.Volume.size() > 0)
    {
      out.Volume[d] = out.Volume[t];
    }
    if (out.Density.size() > 0)
    {
      out.Density[d] = out.Density[t];
    }
  }
  const std::size_t n = static_cast<std::size_t>(last - first);
  out.Connectivity32.truncate(use32 ? 4 * n : 0);
  out.Connectivity.truncate(use32 ? 0 : 4 * n);
  out.CellStep.truncate(n);
  out.Volume.truncate(out.Volume.size() > 0 ? n : 0);
  out.Density.truncate(out.Density.size() > 0 ? n : 0);
}
}

//------------------------------------------------------------------------------
vtkFlowVolumeFilter::~vtkFlowVolumeFilter() = default;

//------------------------------------------------------------------------------
vtkFlowVolumeFilter::vtkFlowVolumeFilter()
  : Cache(new FieldCache)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS,
    vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetSourceConnection(vtkAlgorithmOutput* algOutput)
{
  this->SetInputConnection(1, algOutput);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetSourceData(vtkPolyData* source)
{
  this->SetInputData(1, source);
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The field: the piece asked of the output (the executive's default copy,
  // distributed in parallel).
  // The seed: whole, on every rank (every rank builds the whole front).
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* seedInfo = inputVector[1]->GetInformationObject(0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  vtkPolyData* seedOutput = vtkPolyData::GetData(outputVector, 1);
  if (seedOutput)
  {
    seedOutput->Initialize();
  }
  if (!input)
  {
    vtkErrorMacro("No input field.");
    return 0;
  }
  if (!(this->TimeStep > 0.0) || !std::isfinite(this->TimeStep))
  {
    vtkErrorMacro("TimeStep must be positive and finite (it is " << this->TimeStep << ").");
    return 0;
  }
  if (this->NumberOfSteps < 1)
  {
    vtkErrorMacro("NumberOfSteps must be at least 1 (it is " << this->NumberOfSteps << ").");
    return 0;
  }

  // In a parallel run (pvbatch / pvserver on several ranks): how many ranks
  // hold a piece of the field. One: it works alone, the others output
  // nothing. Several: the field is sampled collectively (every rank builds
  // the same front, each samples inside its own piece) and every rank takes
  // part, with or without a piece.
  vtkMultiProcessController* ctrl = vtkMultiProcessController::GetGlobalController();
  const bool hasPiece = HasPoints(input) != 0;
  bool collective = false;
  if (ctrl && ctrl->GetNumberOfProcesses() > 1)
  {
    int local = hasPiece ? 1 : 0, ranks = 0;
    ctrl->AllReduce(&local, &ranks, 1, vtkCommunicator::SUM_OP);
    if (ranks == 1 && !local)
    {
      return 1; // another rank holds the field
    }
    collective = ranks > 1;
  }
  const int rank = collective ? ctrl->GetLocalProcessId() : 0;
  const int nRanks = collective ? ctrl->GetNumberOfProcesses() : 1;
  const bool speak = rank == 0; // warnings about the whole run: once
  // Every rank agrees on success before going on (a collective run must not
  // leave a rank behind); a rank that failed says why, rank 0 says so else.
  auto allOk = [&](bool ok) {
    if (!collective)
    {
      return ok;
    }
    int mine = ok ? 1 : 0, all = 0;
    ctrl->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
    return all == 1;
  };

  // The field: reused while neither the input nor the array selection changed.
  std::string error;
  FieldCache& cache = *this->Cache;
  vtkMTimeType inputTime = input->GetMTime();
  if (!hasPiece && collective)
  {
    cache.Field.reset(); // no piece here: this rank samples nothing
    cache.Info = fv::DataSetFieldInfo();
    cache.Input = nullptr;
  }
  else if (!cache.Field || cache.Input != input || cache.InputTime != inputTime ||
    cache.FilterTime != this->GetInputArrayInformation(0)->GetMTime() ||
    cache.Analytic != (this->UseAnalyticField != 0))
  {
    cache.Field.reset();
    auto select = [this](vtkDataSet* ds, int& association) {
      return this->GetInputArrayToProcess(0, ds, association);
    };
    cache.Analytic = this->UseAnalyticField != 0;
    cache.Field = cache.Analytic ? MakeAnalyticField(input, cache.Info, error)
                                 : fv::MakeDataSetField(input, select, cache.Info, error);
    cache.Input = input;
    cache.InputTime = inputTime;
    cache.FilterTime = this->GetInputArrayInformation(0)->GetMTime();
  }
  const bool fieldOk = cache.Field || (collective && !hasPiece);
  if (!fieldOk)
  {
    vtkErrorMacro("Cannot use the input as a vector field: " << error << ".");
  }
  if (!allOk(fieldOk))
  {
    if (fieldOk && rank == 0)
    {
      vtkErrorMacro("Cannot use the field: the piece of another rank is not a vector field.");
    }
    return 0;
  }
  fv::DataSetFieldInfo info = cache.Info;
  fv::Field* field = cache.Field.get();
  // Collective: counts and bounds of the whole field, and the field that
  // samples it across the ranks.
  ControllerCommunicator comm(ctrl);
  std::unique_ptr<fv::CollectiveField> collectiveField;
  if (collective)
  {
    double counts[2] = { static_cast<double>(info.Vectors),
      static_cast<double>(info.NonFiniteVectors) };
    double all[2] = { 0, 0 };
    ctrl->AllReduce(counts, all, 2, vtkCommunicator::SUM_OP);
    info.Vectors = static_cast<vtkIdType>(all[0]);
    info.NonFiniteVectors = static_cast<vtkIdType>(all[1]);
    // A rank without a piece adds an empty box.
    double b[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
    if (field)
    {
      field->GetBounds(b);
    }
    double lo[6], hi[6];
    AllMinMax(ctrl, b, 6, lo, hi); // the whole field: the least minimum, the largest maximum
    const double gb[6] = { lo[0], hi[1], lo[2], hi[3], lo[4], hi[5] };
    collectiveField = std::make_unique<fv::CollectiveField>(field, comm, gb);
    field = collectiveField.get();
  }
  if (info.NonFiniteVectors == info.Vectors)
  {
    vtkErrorMacro("Every vector of '" << info.ArrayName << "' is NaN or infinite.");
    return 0;
  }
  if (info.NonFiniteVectors > 0 && speak)
  {
    vtkWarningMacro(<< info.NonFiniteVectors << " of " << info.Vectors << " vectors of '"
                    << info.ArrayName
                    << "' are NaN or infinite; vertices that reach them stop there.");
  }
  // A time-varying input: the field at the requested time is taken as
  // steady (said once per input and number of time steps).
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    const int nTimes = inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
      ? inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
      : 0;
    if (nTimes > 1 && speak && (cache.WarnedTimes != nTimes || cache.WarnedInput != input))
    {
      const double t = input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())
        ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
        : 0.0;
      vtkWarningMacro("The input has " << nTimes << " time steps: the field at time " << t
                                       << " is taken as steady (flow volumes follow a steady "
                                          "field; unsteady advection is not supported).");
      cache.WarnedTimes = nTimes;
      cache.WarnedInput = input;
    }
  }
  // Blanked (hidden) cells: their vectors are used as they are.
  if (const vtkIdType hidden = CountHiddenCells(input))
  {
    vtkWarningMacro(<< hidden << " cells of the input are blanked (vtkGhostType HIDDENCELL); "
                             "the flow volume does not skip them: their vectors are interpolated "
                             "like any other. Remove them first (for example with Extract Ghost "
                             "Cells / Threshold) if their vectors are not valid.");
  }
  double bounds[6];
  field->GetBounds(bounds);
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  // The seed.
  fv::SeedSurface seed;
  std::int64_t skippedCells = 0;
  double normalUsed[3] = { 0, 0, 0 };
  if (this->SeedType == SOURCE)
  {
    vtkPolyData* source = vtkPolyData::GetData(inputVector[1], 0);
    if (!source)
    {
      vtkErrorMacro("SeedType is SOURCE but no seed polydata is connected to input 1.");
      return 0;
    }
    Triangulate(source, seed, skippedCells);
    if (seed.Triangles.empty())
    {
      vtkErrorMacro("The seed source has no polygons.");
      return 0;
    }
    if (collective)
    {
      // Every rank builds the whole front: the seeds must agree.
      const double mine[2] = { static_cast<double>(seed.Points.size()),
        static_cast<double>(seed.Triangles.size()) };
      double lo[2], hi[2];
      AllMinMax(ctrl, mine, 2, lo, hi);
      if (lo[0] != hi[0] || lo[1] != hi[1])
      {
        vtkErrorMacro("The seed source differs between the ranks (a distributed seed?): every "
                      "rank needs the whole seed.");
        return 0;
      }
    }
  }
  else
  {
    const double r = this->SeedRadius;
    if (!(r > 0.0) || !std::isfinite(r))
    {
      vtkErrorMacro("SeedRadius must be positive and finite (it is " << r << ").");
      return 0;
    }
    if (this->NumberOfSides < 3)
    {
      vtkErrorMacro("NumberOfSides must be at least 3 (it is " << this->NumberOfSides << ").");
      return 0;
    }
    if (this->NumberOfSides > this->MaximumNumberOfVertices - 1)
    {
      vtkErrorMacro("NumberOfSides (" << this->NumberOfSides
                                      << ") exceeds MaximumNumberOfVertices - 1 ("
                                      << this->MaximumNumberOfVertices - 1 << ").");
      return 0;
    }
    double c[3] = { this->SeedCenter[0], this->SeedCenter[1], this->SeedCenter[2] };
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
    {
      vtkErrorMacro("SeedCenter is not finite.");
      return 0;
    }
    if (this->ClampSeedToBounds)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] = std::min(std::max(c[k], bounds[2 * k]), bounds[2 * k + 1]);
      }
    }
    double n[3] = { this->SeedNormal[0], this->SeedNormal[1], this->SeedNormal[2] };
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (this->AlignSeedWithFlow)
    {
      auto sampleCache = field->NewCache();
      double v[3];
      const fv::SampleStatus s = field->Sample(c, v, *sampleCache);
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (s == fv::SampleStatus::Ok && speed > 0.0 && std::isfinite(speed))
      {
        std::copy(v, v + 3, n);
        len = speed;
      }
      else if (speak)
      {
        vtkWarningMacro("Cannot align the seed with the flow: the velocity at the seed centre ("
          << c[0] << ", " << c[1] << ", " << c[2] << ") is "
          << (s == fv::SampleStatus::Outside ? "outside the field"
                                              : (s == fv::SampleStatus::Invalid ? "not finite"
                                                                                 : "zero"))
          << "; SeedNormal is used.");
      }
    }
    if (!(len > 0.0) || !std::isfinite(len))
    {
      vtkErrorMacro("SeedNormal must be a finite non-zero vector.");
      return 0;
    }
    for (double& x : n)
    {
      x /= len;
    }
    std::copy(n, n + 3, normalUsed);
    // An orthonormal basis (u, w) of the polygon's plane.
    const int least = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2])
      ? 0
      : (std::abs(n[1]) <= std::abs(n[2]) ? 1 : 2);
    double e[3] = { 0, 0, 0 };
    e[least] = 1.0;
    double u[3] = { n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2],
      n[0] * e[1] - n[1] * e[0] };
    const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& x : u)
    {
      x /= ul;
    }
    const double w[3] = { n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
      n[0] * u[1] - n[1] * u[0] };
    // Rings for near-equilateral triangles (ns / 2 pi), fewer when the seed
    // would exceed the vertex cap (its triangles are then elongated radially).
    const int ns = this->NumberOfSides;
    int rings = std::max(1, static_cast<int>(std::lround(ns / (2.0 * 3.14159265358979323846))));
    const double capRings = 2.0 * static_cast<double>(this->MaximumNumberOfVertices - 1) / ns - 1.0;
    if (rings > capRings)
    {
      const int fewer = std::max(1, static_cast<int>(capRings));
      if (speak)
      {
        vtkWarningMacro("A seed of " << ns << " sides in " << rings << " rings would exceed "
                                   << "MaximumNumberOfVertices (" << this->MaximumNumberOfVertices
                                   << "): triangulated in " << fewer << " rings instead.");
      }
      rings = fewer;
    }
    Disk(c, n, u, w, r, ns, rings, seed);
  }

  // Options.
  fv::BuilderOptions opt;
  opt.TimeStep = this->TimeStep;
  opt.NumberOfSteps = this->NumberOfSteps;
  fv::IntegratorOptions& io = opt.Integrator;
  io.Method = this->Integrator == RUNGE_KUTTA_4 ? fv::IntegratorOptions::RK4
                                                : fv::IntegratorOptions::DOPRI5;
  io.SubSteps = this->NumberOfSubSteps;
  const double scale = diag > 0.0 && std::isfinite(diag) ? diag : 1.0;
  io.AbsoluteTolerance = this->AbsoluteTolerance * scale;
  io.RelativeTolerance = this->RelativeTolerance;
  if (!(io.AbsoluteTolerance > 0.0) && !(io.RelativeTolerance > 0.0))
  {
    io.AbsoluteTolerance = 1e-15 * scale; // both zero: as tight as doubles allow
  }
  for (int k = 0; k < 3; ++k)
  {
    io.Center[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  io.MinimumStep = this->MinimumStepSize;
  io.MaximumStep = this->MaximumStepSize;
  io.MaximumSubStepsPerLayer = this->MaximumNumberOfSubSteps;
  fv::RefinementOptions& ro = opt.Refinement;
  ro.Enabled = this->Refinement != 0;
  ro.MaximumEdgeLength = this->MaximumEdgeLength > 0.0
    ? this->MaximumEdgeLength
    : (this->MaximumEdgeLength == 0.0 ? LongestEdge(seed) : 0.0);
  ro.MaximumAngle = this->MaximumAngle;
  ro.Midpoints = this->MidpointMethod == READVECT ? fv::RefinementOptions::Readvect
                                                  : fv::RefinementOptions::Estimate;
  ro.MaximumNumberOfVertices = this->MaximumNumberOfVertices;
  opt.ComputeDensity = this->ComputeDensityScale != 0;
  opt.ComputeVolume = this->ComputeVolume != 0;
  opt.ComputeSeedPoints = this->ComputeSeedPoints != 0;
  // Points: the seed's, then at most the vertex cap per surface; 32-bit
  // offsets also need 4 x tets below 2^31 (6 tets per point at most, roughly).
  {
    const double nv0 = static_cast<double>(seed.Points.size() / 3);
    const double cap = ro.Enabled ? std::max(nv0, static_cast<double>(ro.MaximumNumberOfVertices)) : nv0;
    const double points = nv0 + 4.0 * nv0 + cap * (opt.NumberOfSteps + 1.0);
    opt.Use32BitIds = 4.0 * 8.0 * points < 2147483647.0;
  }

  // Run, threaded as configured.
  fv::BuilderOutput out;
  std::string message;
  fv::Builder::Result result = fv::Builder::Failure;
  auto progress = [&](double f) {
    this->UpdateProgress(f);
    int abort = this->CheckAbort() ? 1 : 0;
    if (collective)
    {
      int any = 0; // every rank stops together
      ctrl->AllReduce(&abort, &any, 1, vtkCommunicator::MAX_OP);
      abort = any;
    }
    return abort == 0;
  };
  auto run = [&]() { result = fv::Builder::Run(*field, seed, opt, out, message, progress); };
  std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "Sequential";
  if (this->NumberOfThreads == 1)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1, backend, false }, run);
  }
  else
  {
    if (backend == "Sequential" && !std::getenv("VTK_SMP_BACKEND_IN_USE"))
    {
      backend = "STDThread";
    }
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ this->NumberOfThreads, backend, false }, run);
  }

  if (result == fv::Builder::Failure)
  {
    vtkErrorMacro("Cannot build the flow volume: " << message << ".");
    output->Initialize();
    return 0;
  }
  if (result == fv::Builder::Aborted)
  {
    output->Initialize();
    return 1;
  }
  if (skippedCells > 0 && speak)
  {
    vtkWarningMacro(<< skippedCells << " seed cells with fewer than 3 points were skipped.");
  }
  std::istringstream lines(message);
  for (std::string line; speak && std::getline(lines, line);)
  {
    if (!line.empty())
    {
      vtkWarningMacro(<< "Flow volume: " << line << ".");
    }
  }

  // Collective: this rank's contiguous share of the tets (layer order).
  if (collective)
  {
    const std::int64_t nt = out.GetNumberOfTets();
    KeepTets(out, nt * rank / nRanks, nt * (rank + 1) / nRanks, opt.Use32BitIds);
  }

  // The seed used, as polydata (once: on rank 0).
  if (seedOutput && speak)
  {
    vtkNew<vtkPoints> sp;
    sp->SetDataTypeToDouble();
    const vtkIdType nsp = static_cast<vtkIdType>(seed.Points.size() / 3);
    sp->SetNumberOfPoints(nsp);
    for (vtkIdType i = 0; i < nsp; ++i)
    {
      sp->SetPoint(i, &seed.Points[3 * i]);
    }
    vtkNew<vtkCellArray> tris;
    for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
    {
      const vtkIdType tri[3] = { seed.Triangles[t], seed.Triangles[t + 1], seed.Triangles[t + 2] };
      tris->InsertNextCell(3, tri);
    }
    seedOutput->SetPoints(sp);
    seedOutput->SetPolys(tris);
  }

  // Hand the buffers to VTK arrays (no copies).
  const vtkIdType nTets = out.GetNumberOfTets();
  vtkNew<vtkPoints> points;
  points->SetData(Adopt<vtkDoubleArray>(out.Points, "Points", 3));
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(Adopt<vtkDoubleArray>(out.PointTime, "Time", 1));
  pd->AddArray(Adopt<vtkIntArray>(out.PointStep, "StepIndex", 1));
  pd->AddArray(Adopt<vtkUnsignedCharArray>(out.PointState, "VertexState", 1));
  if (opt.ComputeSeedPoints)
  {
    pd->AddArray(Adopt<vtkDoubleArray>(out.SeedPoints, "SeedPoint", 3));
  }
  pd->SetActiveScalars("Time");

  // 32-bit connectivity when the points fit (the usual case): 20 bytes less
  // per tet, and what OpenGL index buffers take.
  vtkNew<vtkCellArray> cells;
  if (opt.Use32BitIds)
  {
    vtkSmartPointer<vtkTypeInt32Array> conn = Adopt<vtkTypeInt32Array>(out.Connectivity32, "", 1);
    vtkNew<vtkTypeInt32Array> offsets;
    offsets->SetNumberOfValues(nTets + 1);
    std::int32_t* o = offsets->GetPointer(0);
    vtkSMPTools::For(0, nTets + 1, [o](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        o[i] = static_cast<std::int32_t>(4 * i);
      }
    });
    cells->SetData(offsets, conn);
  }
  else
  {
    vtkSmartPointer<vtkIdTypeArray> conn = Adopt<vtkIdTypeArray>(out.Connectivity, "", 1);
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfValues(nTets + 1);
    vtkIdType* o = offsets->GetPointer(0);
    vtkSMPTools::For(0, nTets + 1, [o](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        o[i] = 4 * i;
      }
    });
    cells->SetData(offsets, conn);
  }
  output->SetCells(VTK_TETRA, cells);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(Adopt<vtkIntArray>(out.CellStep, "StepIndex", 1));
  if (opt.ComputeVolume)
  {
    cd->AddArray(Adopt<vtkDoubleArray>(out.Volume, "Volume", 1));
  }
  if (opt.ComputeDensity)
  {
    cd->AddArray(Adopt<vtkDoubleArray>(out.Density, "DensityScale", 1));
    cd->SetActiveScalars("DensityScale");
  }

  const fv::BuilderCounters& n = out.Counters;
  vtkFieldData* fd = output->GetFieldData();
  AddCount(fd, "VelocityEvaluations", n.Integration.Evaluations);
  AddCount(fd, "AcceptedSubSteps", n.Integration.Steps);
  AddCount(fd, "RejectedSubSteps", n.Integration.Rejected);
  AddCount(fd, "ForcedMinimumSubSteps", n.Integration.ForcedMinimum);
  AddCount(fd, "BoundaryRetries", n.Integration.BoundaryRetries);
  AddCount(fd, "StabilityLimitedSubSteps", n.Integration.StabilityLimited);
  AddCount(fd, "Splits", n.Splits);
  AddCount(fd, "SplitsRefusedByCap", n.SplitsRefusedByCap);
  AddCount(fd, "FrozenVertices", n.FrozenVertices());
  AddCount(fd, "VerticesLeftDomain", n.VerticesLeftDomain);
  AddCount(fd, "VerticesInvalidVelocity", n.VerticesInvalidVelocity);
  AddCount(fd, "VerticesStalled", n.VerticesStalled);
  AddCount(fd, "DroppedTets", n.DroppedTets);
  AddCount(fd, "InvertedTets", n.InvertedTets);
  AddCount(fd, "DegenerateSeedTriangles", n.DegenerateSeedTriangles + skippedCells);
  AddCount(fd, "SeedVerticesOutside", n.SeedVerticesOutside);
  if (collectiveField)
  {
    const fv::CollectiveCounters& c = collectiveField->GetCounters();
    AddCount(fd, "CollectiveExchanges", c.Exchanges);
    AddCount(fd, "CollectiveReductions", c.Reductions);
    AddCount(fd, "CollectivePoints", c.Points);
    AddCount(fd, "CollectiveFirstTry", c.FirstTry);
    AddCount(fd, "LocalSamples", c.LocalSamples);
    AddCount(fd, "CollectiveBytes", c.Bytes);
  }
  if (this->SeedType == POLYGON)
  {
    vtkNew<vtkDoubleArray> sn;
    sn->SetName("SeedNormal");
    sn->SetNumberOfComponents(3);
    sn->InsertNextTuple(normalUsed);
    fd->AddArray(sn);
  }
  if (output->GetNumberOfCells() == 0)
  {
    // No tetrahedron (the builder warned why): no stray points either; the
    // counts stay, they say what happened.
    vtkNew<vtkFieldData> counts;
    counts->ShallowCopy(fd);
    output->Initialize();
    output->GetFieldData()->ShallowCopy(counts);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeedType: " << (this->SeedType == SOURCE ? "Source" : "Polygon") << "\n";
  os << indent << "SeedCenter: " << this->SeedCenter[0] << " " << this->SeedCenter[1] << " "
     << this->SeedCenter[2] << "\n";
  os << indent << "SeedNormal: " << this->SeedNormal[0] << " " << this->SeedNormal[1] << " "
     << this->SeedNormal[2] << "\n";
  os << indent << "SeedRadius: " << this->SeedRadius << "\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
  os << indent << "AlignSeedWithFlow: " << (this->AlignSeedWithFlow ? "On" : "Off") << "\n";
  os << indent << "ClampSeedToBounds: " << (this->ClampSeedToBounds ? "On" : "Off") << "\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "Integrator: "
     << (this->Integrator == RUNGE_KUTTA_4 ? "RungeKutta4" : "DormandPrince5") << "\n";
  os << indent << "NumberOfSubSteps: " << this->NumberOfSubSteps << "\n";
  os << indent << "AbsoluteTolerance: " << this->AbsoluteTolerance << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "MinimumStepSize: " << this->MinimumStepSize << "\n";
  os << indent << "MaximumStepSize: " << this->MaximumStepSize << "\n";
  os << indent << "MaximumNumberOfSubSteps: " << this->MaximumNumberOfSubSteps << "\n";
  os << indent << "Refinement: " << (this->Refinement ? "On" : "Off") << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "MidpointMethod: " << (this->MidpointMethod == READVECT ? "Readvect" : "Estimate")
     << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
  os << indent << "ComputeDensityScale: " << (this->ComputeDensityScale ? "On" : "Off") << "\n";
  os << indent << "ComputeVolume: " << (this->ComputeVolume ? "On" : "Off") << "\n";
  os << indent << "ComputeSeedPoints: " << (this->ComputeSeedPoints ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "UseAnalyticField: " << (this->UseAnalyticField ? "On" : "Off") << "\n";
}
