// SPDX-License-Identifier: BSD-3-Clause
// Seeds straddling a stagnation line (issue 14, item 7). The core is driven
// by potential flows past a body, unsampled: a cylinder (2D, extruded in z)
// and a sphere (3D, axisymmetric), the body's inside outside the field. The
// part of the surface near the dividing streamline wraps the body and lies
// almost along the flow there, and straight prisms fold over at any time
// step (docs/stability.md, "Folds"). With DropFoldedPrisms off (what the
// builder did before) more than 1% of the mesh volume is inverted; with it
// on (the default) none is, the folded prisms are counted, the volume left
// out is exactly theirs, and the mesh stays conforming. Seeds that fold
// nothing (the same seed off the axis, a plane stagnation flow against a
// wall) give the same output either way. Last, the filter: the counts in
// the field data and the option's default.
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeBuilder.h"
#include "FlowVolumeCoreGrid.h"
#include "FlowVolumeTestUtilities.h"
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include <vtkNew.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

namespace
{
namespace fv = flowvolumes;

/// Potential flow past a body (a cylinder of radius 1 about the z axis, U =
/// 1 along +x; or the unit sphere, U = 1 along -z): outside the box or
/// inside the body is outside the field.
class BodyField : public fv::Field
{
public:
  explicit BodyField(bool sphere)
    : Sphere(sphere)
  {
    const double cyl[6] = { -6, 8, -4, 4, -1.5, 1.5 };
    const double sph[6] = { -3, 3, -3, 3, -4, 4 };
    std::copy(sphere ? sph : cyl, (sphere ? sph : cyl) + 6, this->Bounds);
  }
  fv::SampleStatus Sample(
    const double x[3], double /*t*/, double v[3], fv::FieldCache&) const override
  {
    for (int i = 0; i < 3; ++i)
    {
      if (!(x[i] >= this->Bounds[2 * i] && x[i] <= this->Bounds[2 * i + 1]))
      {
        return fv::SampleStatus::Outside;
      }
    }
    const double r2 = x[0] * x[0] + x[1] * x[1] + (this->Sphere ? x[2] * x[2] : 0.0);
    if (r2 < 1.0)
    {
      return fv::SampleStatus::Outside;
    }
    if (this->Sphere)
    {
      fv::flows::Hill(x, v); // outside the vortex: potential flow past the sphere
      return fv::SampleStatus::Ok;
    }
    const double r4 = r2 * r2;
    v[0] = 1.0 - (x[0] * x[0] - x[1] * x[1]) / r4;
    v[1] = -2.0 * x[0] * x[1] / r4;
    v[2] = 0.0;
    return fv::SampleStatus::Ok;
  }
  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  bool Sphere;
  double Bounds[6];
};

/// Plane stagnation-point flow against the wall x = 0 (the field is x <= 0)
/// with a boundary layer of thickness delta: with d = -x, u = G(d), v =
/// G'(d) y, G(d) = d - delta (1 - exp(-d / delta)); divergence-free, zero
/// at the wall.
class WallField : public fv::Field
{
public:
  fv::SampleStatus Sample(
    const double x[3], double /*t*/, double v[3], fv::FieldCache&) const override
  {
    const double b[6] = { -2, 0, -3, 3, -1.5, 1.5 };
    for (int i = 0; i < 3; ++i)
    {
      if (!(x[i] >= b[2 * i] && x[i] <= b[2 * i + 1]))
      {
        return fv::SampleStatus::Outside;
      }
    }
    const double delta = 0.1, d = -x[0], e = std::exp(-d / delta);
    v[0] = d - delta * (1.0 - e);
    v[1] = (1.0 - e) * x[1];
    v[2] = 0.0;
    return fv::SampleStatus::Ok;
  }
  void GetBounds(double b[6]) const override
  {
    const double box[6] = { -2, 0, -3, 3, -1.5, 1.5 };
    std::copy(box, box + 6, b);
  }
};

/// A flow volume of a disk (radius 0.5, 24 sides in 4 rings, as the filter
/// makes it) about c across the unit vectors u, w, with the filter's
/// defaults (DOPRI5 at 1e-6 of the diagonal, the seed's edge as the length
/// limit, 10 degrees).
struct Case
{
  const char* Name;
  const fv::Field* F;
  double C[3], U[3], W[3];
  double TimeStep;
  int Steps;
};

bool Build(const Case& k, bool drop, fv::BuilderOutput& out, std::string& msg)
{
  fv::SeedSurface seed;
  fv::Disk(k.C, k.U, k.W, 0.5, 24, 4, seed);
  double b[6];
  k.F->GetBounds(b);
  const double diag = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  fv::BuilderOptions opt;
  opt.TimeStep = k.TimeStep;
  opt.NumberOfSteps = k.Steps;
  opt.ComputeSeedPoints = true;
  opt.Integrator.AbsoluteTolerance = 1e-6 * diag;
  opt.Integrator.RelativeTolerance = 1e-6;
  opt.Integrator.LengthScale = diag;
  for (int i = 0; i < 3; ++i)
  {
    opt.Integrator.Center[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
  }
  opt.Refinement.MaximumEdgeLength = fv::LongestEdge(seed);
  opt.Refinement.MaximumNumberOfVertices = 20000;
  opt.DropFoldedPrisms = drop;
  return fv::Builder::Run(*k.F, seed, opt, out, msg) == fv::Builder::Success;
}

/// Sum of |V| of the tets of ug, and of the inverted ones.
void Volumes(vtkUnstructuredGrid* ug, double& total, double& inverted, double& net)
{
  total = inverted = net = 0.0;
  const vtkIdType* ids;
  vtkIdType n;
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    ug->GetCells()->GetCellAtId(c, n, ids);
    const double v = fvtest::SignedVolume(ug->GetPoints(), ids);
    total += std::abs(v);
    net += v;
    inverted += v < 0.0 ? -v : 0.0;
  }
}

/// Every value of the output's volume and density arrays is finite and
/// positive, every point finite.
bool FiniteArrays(const fv::BuilderOutput& o)
{
  for (std::size_t i = 0; i < o.Points.size(); ++i)
  {
    if (!std::isfinite(o.Points[i]))
    {
      return false;
    }
  }
  for (std::size_t i = 0; i < o.Volume.size(); ++i)
  {
    if (!std::isfinite(o.Volume[i]) || !(o.Volume[i] > 0.0) || !std::isfinite(o.DensityScale[i]))
    {
      return false;
    }
  }
  return true;
}

/// A folding case: more than 1% of the volume inverted with the folded
/// prisms kept; none with them dropped, counted exactly, conforming.
int CheckFolding(const Case& k)
{
  fv::BuilderOutput keepOut, dropOut;
  std::string keepMsg, dropMsg;
  FV_CHECK(Build(k, false, keepOut, keepMsg), "%s: %s", k.Name, keepMsg.c_str());
  FV_CHECK(Build(k, true, dropOut, dropMsg), "%s: %s", k.Name, dropMsg.c_str());
  auto keep = fvtest::ToGrid(keepOut);
  auto drop = fvtest::ToGrid(dropOut);
  double kt, ki, kn, dt, di, dn;
  Volumes(keep, kt, ki, kn);
  Volumes(drop, dt, di, dn);
  const fv::BuilderCounters& c = dropOut.Counters;
  std::printf("%s, dt %g x %d: folded prisms kept: %lld tets, %lld inverted, inverted volume "
              "%.2f%% of %.4g; dropped: %lld tets, %lld inverted (%.2f%%), %lld prisms (%lld "
              "tets) left out, |volume| %.4g = %.2f%% of the |volume| with them, net volume "
              "%.2f%% of it\n  %s",
    k.Name, k.TimeStep, k.Steps, static_cast<long long>(keepOut.GetNumberOfTets()),
    static_cast<long long>(keepOut.Counters.InvertedTets), 100.0 * ki / kt, kt,
    static_cast<long long>(dropOut.GetNumberOfTets()), static_cast<long long>(c.InvertedTets),
    100.0 * di / dt, static_cast<long long>(c.FoldedPrisms), static_cast<long long>(c.FoldedTets),
    c.FoldedVolume, 100.0 * c.FoldedVolume / kt, 100.0 * (kn - dn) / kn, dropMsg.c_str());
  // Today's mesh (the folded prisms kept) breaks the bound.
  FV_CHECK(ki > 0.01 * kt, "%s: the case does not fold (%g of %g inverted)", k.Name, ki, kt);
  FV_CHECK(keepOut.Counters.FoldedPrisms == 0 && keepOut.Counters.InvertedTets > 0, "%s", k.Name);
  // The bound, the counts, conformity (the mesh with the folds conforming,
  // the one without them a subset with every new boundary face on a hole).
  FV_CHECK(di < 0.01 * dt && c.InvertedTets == 0, "%s: %g of %g inverted (%lld tets)", k.Name, di,
    dt, static_cast<long long>(c.InvertedTets));
  FV_CHECK(c.FoldedPrisms > 0 && c.FoldedTets >= c.FoldedPrisms, "%s", k.Name);
  FV_CHECK(c.FoldedTets == keepOut.GetNumberOfTets() - dropOut.GetNumberOfTets(),
    "%s: %lld tets counted as left out, %lld missing", k.Name, static_cast<long long>(c.FoldedTets),
    static_cast<long long>(keepOut.GetNumberOfTets() - dropOut.GetNumberOfTets()));
  FV_CHECK(std::abs(kt - dt - c.FoldedVolume) <= 1e-9 * kt, "%s: volume left out %g, counted %g",
    k.Name, kt - dt, c.FoldedVolume);
  FV_CHECK(std::abs(c.WrittenVolume - dt) <= 1e-9 * dt, "%s: written volume", k.Name);
  FV_CHECK(std::abs(kn - dn - c.FoldedNetVolume) <= 1e-9 * kt, "%s: net volume left out %g, %g",
    k.Name, kn - dn, c.FoldedNetVolume);
  const std::string conf = fvtest::CheckConformityWithFolds(drop, keep, k.Steps);
  FV_CHECK(conf.empty(), "%s: %s", k.Name, conf.c_str());
  FV_CHECK(FiniteArrays(dropOut), "%s: a non-finite or non-positive value", k.Name);
  // The warning names the folds, how much is left out and what helps.
  for (const char* word : { "folded over and were left out", "% smaller without them",
         "stagnation line", "seed moved off", "DropFoldedPrisms" })
  {
    FV_CHECK(dropMsg.find(word) != std::string::npos, "%s: warning without \"%s\": %s", k.Name,
      word, dropMsg.c_str());
  }
  FV_CHECK(keepMsg.find("are inverted") != std::string::npos &&
      keepMsg.find("stagnation line") != std::string::npos,
    "%s: %s", k.Name, keepMsg.c_str());
  return EXIT_SUCCESS;
}

/// Whether two buffers hold the same values, bit for bit.
template <typename T>
bool Same(const fv::Buffer<T>& a, const fv::Buffer<T>& b)
{
  return a.size() == b.size() &&
    (a.size() == 0 || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// A case that folds nothing: the same output with DropFoldedPrisms on and
/// off, bit for bit; conforming with positive tets.
int CheckNoFolds(const Case& k)
{
  fv::BuilderOutput keepOut, dropOut;
  std::string keepMsg, dropMsg;
  FV_CHECK(Build(k, false, keepOut, keepMsg) && Build(k, true, dropOut, dropMsg), "%s", k.Name);
  std::printf("%s, dt %g x %d: %lld tets, %lld inverted, %lld folded prisms\n", k.Name, k.TimeStep,
    k.Steps, static_cast<long long>(dropOut.GetNumberOfTets()),
    static_cast<long long>(keepOut.Counters.InvertedTets),
    static_cast<long long>(dropOut.Counters.FoldedPrisms));
  FV_CHECK(dropOut.Counters.FoldedPrisms == 0 && keepOut.Counters.InvertedTets == 0, "%s", k.Name);
  FV_CHECK(dropOut.GetNumberOfTets() == keepOut.GetNumberOfTets() &&
      Same(dropOut.Connectivity, keepOut.Connectivity) && Same(dropOut.Points, keepOut.Points) &&
      Same(dropOut.DensityScale, keepOut.DensityScale) && Same(dropOut.Volume, keepOut.Volume),
    "%s: the outputs differ", k.Name);
  FV_CHECK(FiniteArrays(dropOut), "%s", k.Name);
  const std::string conf = fvtest::CheckConformity(fvtest::ToGrid(dropOut), k.Steps, true);
  FV_CHECK(conf.empty(), "%s: %s", k.Name, conf.c_str());
  FV_CHECK(dropMsg.empty(), "%s: %s", k.Name, dropMsg.c_str());
  return EXIT_SUCCESS;
}

/// The filter: the counts in the field data (only where prisms folded), the
/// default, PrintSelf. The main job's tornado has a few folded prisms.
int CheckFilter()
{
  vtkNew<vtkAnalyticFlowSource> src;
  src->SetFlowTypeToTornado();
  src->SetDimensions(64, 64, 64);
  vtkNew<vtkFlowVolumeFilter> f;
  FV_CHECK(f->GetDropFoldedPrisms() == 1, "default");
  std::ostringstream print;
  f->Print(print);
  FV_CHECK(print.str().find("DropFoldedPrisms: On") != std::string::npos, "PrintSelf");
  f->SetInputConnection(src->GetOutputPort());
  f->SetSeedCenter(0.35, 0.45, 0.4);
  f->SetSeedRadius(0.04);
  f->SetTimeStep(0.05);
  f->SetNumberOfSteps(40);
  double tets[2], inverted[2];
  for (int drop : { 0, 1 })
  {
    f->SetDropFoldedPrisms(drop);
    f->Update();
    vtkUnstructuredGrid* out = f->GetOutput();
    tets[drop] = static_cast<double>(out->GetNumberOfCells());
    inverted[drop] = fvtest::Count(out, "InvertedTets");
    const double prisms = fvtest::Count(out, "FoldedPrisms");
    const double folded = fvtest::Count(out, "FoldedTets");
    const double volume = fvtest::Count(out, "FoldedVolume");
    std::printf("tornado, DropFoldedPrisms %d: %g tets, %g inverted, FoldedPrisms %g, FoldedTets "
                "%g, FoldedVolume %g\n",
      drop, tets[drop], inverted[drop], prisms, folded, volume);
    if (drop)
    {
      FV_CHECK(inverted[1] == 0 && prisms > 0 && folded == tets[0] - tets[1] && volume > 0,
        "tornado: counts");
    }
    else
    {
      FV_CHECK(inverted[0] > 0 && prisms == -1 && folded == -1 && volume == -1,
        "tornado: the counts without dropping are written only where prisms were dropped");
    }
  }
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeFolds(int, char*[])
{
  const BodyField cylinder(false), sphere(true);
  const WallField wall;
  const Case folding[] = {
    { "cylinder", &cylinder, { -3, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, 0.2, 20 },
    { "cylinder", &cylinder, { -3, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, 0.7, 8 },
    { "sphere", &sphere, { 0, 0, 2.5 }, { 1, 0, 0 }, { 0, 1, 0 }, 0.2, 20 },
  };
  for (const Case& k : folding)
  {
    if (CheckFolding(k) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  const Case clean[] = {
    { "cylinder, seed off the axis", &cylinder, { -3, 0.8, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, 0.2, 20 },
    { "wall", &wall, { -1.5, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, 0.2, 20 },
  };
  for (const Case& k : clean)
  {
    if (CheckNoFolds(k) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return CheckFilter();
}
