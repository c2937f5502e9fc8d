// SPDX-License-Identifier: BSD-3-Clause
// A seeded random loop over the core: random smooth fields (some with NaN
// patches, some stiff), random seed surfaces (degenerate ones included) and
// random options. Every run must finish without crashing or hanging, succeed
// or fail cleanly, and leave only finite values and valid ids in the output.
// Usage: TestFlowVolumeFuzz [data dir] [cases] (default 150 cases).
#include "FlowVolumeBuilder.h"
#include "FlowVolumeTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

namespace
{
namespace fv = flowvolumes;

struct RandomField
{
  double A[9], B[3], K[3], Amp;
  double NanBelow = -HUGE_VAL; // x < this: NaN patch
  void operator()(const double* x, double* v) const
  {
    for (int i = 0; i < 3; ++i)
    {
      v[i] = B[i] + A[3 * i] * x[0] + A[3 * i + 1] * x[1] + A[3 * i + 2] * x[2] +
        Amp * std::sin(K[i] * x[(i + 1) % 3]);
    }
    if (x[0] < NanBelow)
    {
      v[1] = std::nan("");
    }
  }
};
}

int TestFlowVolumeFuzz(int argc, char* argv[])
{
  const int cases = argc > 2 ? std::atoi(argv[2]) : 150;
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int successes = 0, failures = 0;
  for (int c = 0; c < cases; ++c)
  {
    RandomField rf;
    const double stiff = (rng() % 8 == 0) ? std::pow(10.0, 1 + (rng() % 4)) : 1.0;
    for (double& a : rf.A)
    {
      a = u(rng) * stiff;
    }
    for (int i = 0; i < 3; ++i)
    {
      rf.B[i] = u(rng);
      rf.K[i] = 4.0 * u(rng);
    }
    rf.Amp = u(rng);
    if (rng() % 5 == 0)
    {
      rf.NanBelow = u(rng);
    }
    const double box[6] = { -2, 2, -2, 2, -2, 2 };
    fv::FunctionField field(rf, box);

    fv::SeedSurface seed;
    const int np = 3 + static_cast<int>(rng() % 12);
    for (int i = 0; i < np; ++i)
    {
      const double scale = (rng() % 6 == 0) ? 0.0 : 0.5; // sometimes all points coincide
      for (int k = 0; k < 3; ++k)
      {
        seed.Points.push_back(scale * u(rng) + (rng() % 10 == 0 ? 3.0 : 0.0));
      }
    }
    const int nt = static_cast<int>(rng() % 10);
    for (int t = 0; t < nt; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        // sometimes out of range, sometimes repeated
        seed.Triangles.push_back(
          static_cast<std::int64_t>(rng() % (np + (rng() % 20 == 0 ? 3 : 0))));
      }
    }
    fv::BuilderOptions opt;
    opt.TimeStep =
      std::pow(10.0, -3.0 + 3.0 * (u(rng) + 1.0) / 2.0) * (rng() % 15 == 0 ? -1.0 : 1.0);
    opt.NumberOfSteps = static_cast<int>(rng() % 12);
    opt.Integrator.Method = rng() % 2 ? fv::IntegratorOptions::RK4 : fv::IntegratorOptions::DOPRI5;
    opt.Integrator.SubSteps = 1 + static_cast<int>(rng() % 4);
    opt.Integrator.AbsoluteTolerance = std::pow(10.0, -2.0 - (rng() % 10));
    opt.Integrator.RelativeTolerance = std::pow(10.0, -2.0 - (rng() % 10));
    opt.Integrator.MaximumSubStepsPerLayer = 1 + static_cast<int>(rng() % 2000);
    opt.Refinement.Enabled = rng() % 3 != 0;
    opt.Refinement.MaximumEdgeLength = (rng() % 2) ? 0.05 + 0.5 * (u(rng) + 1.0) : 0.0;
    opt.Refinement.MaximumAngle = 30.0 * (u(rng) + 1.0);
    opt.Refinement.Midpoints =
      rng() % 2 ? fv::RefinementOptions::Readvect : fv::RefinementOptions::Estimate;
    opt.Refinement.MaximumNumberOfVertices = 20 + static_cast<int>(rng() % 3000);
    opt.ComputeDensityScale = rng() % 2;
    opt.ComputeSeedPoints = rng() % 2;
    opt.Use32BitIds = rng() % 2;

    fv::BuilderOutput out;
    std::string msg;
    const fv::Builder::Result r = fv::Builder::Run(field, seed, opt, out, msg);
    if (r != fv::Builder::Success)
    {
      ++failures;
      FV_CHECK(out.GetNumberOfPoints() == 0 && out.GetNumberOfTets() == 0 && !msg.empty(),
        "case %d: a failure left output or no message", c);
      continue;
    }
    ++successes;
    const std::int64_t npts = out.GetNumberOfPoints();
    for (std::size_t i = 0; i < out.Points.size(); ++i)
    {
      FV_CHECK(std::isfinite(out.Points[i]), "case %d: non-finite point", c);
    }
    for (std::size_t i = 0; i < out.PointTime.size(); ++i)
    {
      FV_CHECK(std::isfinite(out.PointTime[i]), "case %d: non-finite time", c);
    }
    const std::size_t nconn = opt.Use32BitIds ? out.Connectivity32.size() : out.Connectivity.size();
    FV_CHECK(nconn == 4 * static_cast<std::size_t>(out.GetNumberOfTets()),
      "case %d: connectivity size", c);
    for (std::size_t i = 0; i < nconn; ++i)
    {
      const std::int64_t id = opt.Use32BitIds ? out.Connectivity32[i] : out.Connectivity[i];
      FV_CHECK(id >= 0 && id < npts, "case %d: id %lld of %lld points", c,
        static_cast<long long>(id), static_cast<long long>(npts));
    }
    for (std::size_t i = 0; i < out.DensityScale.size(); ++i)
    {
      FV_CHECK(
        std::isfinite(out.DensityScale[i]) && out.DensityScale[i] >= 0.0, "case %d: density", c);
    }
    for (std::size_t i = 0; i < out.Volume.size(); ++i)
    {
      FV_CHECK(std::isfinite(out.Volume[i]) && out.Volume[i] > 0.0, "case %d: volume", c);
    }
  }
  std::printf("fuzz: %d cases, %d built, %d refused cleanly\n", cases, successes, failures);
  FV_CHECK(successes > cases / 10, "too few cases built (%d)", successes);
  return EXIT_SUCCESS;
}
