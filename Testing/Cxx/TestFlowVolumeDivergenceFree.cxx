// SPDX-License-Identifier: BSD-3-Clause
// Divergence-free flows, unsampled (the core driven by analytic functions),
// with refinement on: every layer carries the volume emitted in the first
// step, so the total is N times it. Hill's spherical vortex (axisymmetric,
// stretching toward its pole) and the ABC flow (chaotic).
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeBuilder.h"
#include "FlowVolumeCoreGrid.h"
#include "FlowVolumeTestUtilities.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdlib>

namespace
{
namespace fv = flowvolumes;

/// A fan of sides triangles about c in the plane z = c[2]: the core's disk
/// in one ring.
fv::SeedSurface Disk(const double c[3], double r, int sides)
{
  const double u[3] = { 1, 0, 0 }, w[3] = { 0, 1, 0 };
  fv::SeedSurface s;
  fv::Disk(c, u, w, r, sides, 1, s);
  return s;
}

int Check(const char* name, const fv::Field& field, const fv::SeedSurface& seed,
  fv::BuilderOptions opt, double bound, double minSplits)
{
  opt.ComputeSeedPoints = true;
  fv::BuilderOutput out;
  std::string msg;
  FV_CHECK(fv::Builder::Run(field, seed, opt, out, msg) == fv::Builder::Success, "%s", msg.c_str());
  auto ug = fvtest::ToGrid(out);
  const std::vector<double> v = fvtest::LayerVolumes(ug);
  double total = 0.0, worst = 0.0;
  for (double x : v)
  {
    total += x;
    worst = std::max(worst, std::abs(x / v[0] - 1.0));
  }
  const int n = opt.NumberOfSteps;
  const double err = std::abs(total / (n * v[0]) - 1.0);
  std::printf("%s: %lld tets, %lld splits, total volume / (N x first layer) - 1 = %.3g, "
              "worst layer %.3g, %lld evaluations\n",
    name, static_cast<long long>(out.GetNumberOfTets()),
    static_cast<long long>(out.Counters.Splits), err, worst,
    static_cast<long long>(out.Counters.Integration.Evaluations));
  FV_CHECK(static_cast<int>(v.size()) == n, "layers %d", static_cast<int>(v.size()));
  FV_CHECK(
    out.Counters.Splits >= minSplits, "splits %lld", static_cast<long long>(out.Counters.Splits));
  FV_CHECK(err <= bound, "volume error %g > %g", err, bound);
  FV_CHECK(out.Counters.InvertedTets == 0, "inverted %lld",
    static_cast<long long>(out.Counters.InvertedTets));
  const std::string conf = fvtest::CheckConformity(ug, n, true);
  FV_CHECK(conf.empty(), "%s", conf.c_str());
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeDivergenceFree(int, char*[])
{
  {
    const double box[6] = { -1.5, 1.5, -1.5, 1.5, -1.5, 1.5 };
    fv::FunctionField hill([](const double* x, double* v) { fv::flows::Hill(x, v); }, box);
    const double c[3] = { 0.15, 0.1, -0.3 };
    fv::BuilderOptions opt;
    opt.TimeStep = 0.02;
    opt.NumberOfSteps = 30;
    opt.Integrator.AbsoluteTolerance = 1e-12;
    opt.Integrator.RelativeTolerance = 1e-12;
    opt.Refinement.MaximumEdgeLength = 0.04;
    opt.Refinement.MaximumAngle = 2.0;
    if (Check("Hill", hill, Disk(c, 0.1, 32), opt, 1e-4, 10) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  {
    const double box[6] = { -10, 10, -10, 10, -10, 10 };
    fv::FunctionField abc([](const double* x, double* v) { fv::flows::ABC(x, v); }, box);
    const double c[3] = { 0.5, 0.5, 0.5 };
    fv::BuilderOptions opt;
    opt.TimeStep = 0.01;
    opt.NumberOfSteps = 30;
    opt.Integrator.AbsoluteTolerance = 1e-12;
    opt.Integrator.RelativeTolerance = 1e-12;
    opt.Refinement.MaximumEdgeLength = 0.02;
    opt.Refinement.MaximumAngle = 2.0;
    opt.Refinement.Midpoints = fv::RefinementOptions::Readvect;
    if (Check("ABC", abc, Disk(c, 0.05, 32), opt, 1e-4, 10) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
