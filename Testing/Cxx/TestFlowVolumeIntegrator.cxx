// SPDX-License-Identifier: BSD-3-Clause
// The time integrator alone, against exact solutions: accuracy, order,
// exact landing, boundary crossings, non-finite patches, the sub-step cap.
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeIntegrator.h"
#include "FlowVolumeTestUtilities.h"

#include <cmath>
#include <cstdlib>

namespace
{
namespace fv = flowvolumes;

double RotationError(fv::IntegratorOptions opt, double tEnd, fv::IntegratorCounters& n)
{
  const double box[6] = { -2, 2, -2, 2, -2, 2 };
  fv::FunctionField field([](const double* x, double* v) { fv::flows::Rotation(x, v, 1.0); }, box);
  auto cache = field.NewCache();
  fv::Particle p;
  p.X[0] = 1.0;
  double t = 0.0;
  const int layers = static_cast<int>(std::lround(tEnd / opt.TimeStep));
  for (int k = 1; k <= layers; ++k)
  {
    t = k * opt.TimeStep;
    fv::Advance(field, *cache, opt, p, t, n);
    if (p.T != t || p.State != fv::ParticleState::Active)
    {
      return HUGE_VAL; // must land exactly on every layer time
    }
  }
  return std::hypot(p.X[0] - std::cos(t), p.X[1] - std::sin(t));
}
}

int TestFlowVolumeIntegrator(int, char*[])
{
  // DOPRI5 at a tight tolerance is exact to ~1e-10 over a full turn.
  {
    fv::IntegratorOptions opt;
    opt.Method = fv::IntegratorOptions::DOPRI5;
    opt.AbsoluteTolerance = 1e-12;
    opt.RelativeTolerance = 1e-12;
    opt.TimeStep = 0.1;
    fv::IntegratorCounters n;
    const double e = RotationError(opt, 2.0 * 3.14159265358979323846, n);
    std::printf("DOPRI5 1e-12: error %.3g, %lld evaluations, %lld rejected\n", e,
      static_cast<long long>(n.Evaluations), static_cast<long long>(n.Rejected));
    FV_CHECK(e < 1e-9, "error %g", e);
    // A looser tolerance is less accurate and cheaper.
    fv::IntegratorOptions loose = opt;
    loose.AbsoluteTolerance = loose.RelativeTolerance = 1e-5;
    fv::IntegratorCounters m;
    const double e2 = RotationError(loose, 2.0 * 3.14159265358979323846, m);
    FV_CHECK(e2 > e && e2 < 1e-3, "loose error %g", e2);
    FV_CHECK(m.Evaluations < n.Evaluations, "loose %lld vs tight %lld evaluations",
      static_cast<long long>(m.Evaluations), static_cast<long long>(n.Evaluations));
  }
  // RK4 is fourth order: halving the step divides the error by ~16.
  {
    fv::IntegratorOptions opt;
    opt.Method = fv::IntegratorOptions::RK4;
    opt.TimeStep = 0.5;
    fv::IntegratorCounters n;
    opt.SubSteps = 2;
    const double e1 = RotationError(opt, 4.0, n);
    opt.SubSteps = 4;
    const double e2 = RotationError(opt, 4.0, n);
    std::printf("RK4: error %.3g (h=0.25) %.3g (h=0.125), ratio %.2f\n", e1, e2, e1 / e2);
    FV_CHECK(e1 / e2 > 13.0 && e1 / e2 < 19.0, "ratio %g", e1 / e2);
  }
  // Leaving the box: the particle stops on the boundary, at the crossing time.
  for (int method = 0; method < 2; ++method)
  {
    const double box[6] = { 0, 1, 0, 1, 0, 1 };
    fv::FunctionField field(
      [](const double*, double* v)
      {
        v[0] = 1.0;
        v[1] = 0.25;
        v[2] = 0.0;
      },
      box);
    auto cache = field.NewCache();
    fv::IntegratorOptions opt;
    opt.Method = method ? fv::IntegratorOptions::DOPRI5 : fv::IntegratorOptions::RK4;
    opt.TimeStep = 0.3;
    fv::Particle p;
    p.X[0] = 0.5;
    p.X[1] = 0.5;
    p.X[2] = 0.5;
    fv::IntegratorCounters n;
    for (int k = 1; k <= 3; ++k)
    {
      fv::Advance(field, *cache, opt, p, 0.3 * k, n);
    }
    std::printf("exit (%s): x %.15g T %.15g after %lld retries\n", method ? "DOPRI5" : "RK4",
      p.X[0], p.T, static_cast<long long>(n.BoundaryRetries));
    FV_CHECK(p.State == fv::ParticleState::LeftDomain, "state %d", static_cast<int>(p.State));
    FV_CHECK(std::abs(p.X[0] - 1.0) < 1e-9 && std::abs(p.T - 0.5) < 1e-9, "x %g T %g", p.X[0], p.T);
    FV_CHECK(std::abs(p.X[1] - 0.625) < 1e-9, "y %g", p.X[1]);
  }
  // A NaN patch (x > 0.7): the particle stops at its edge, flagged.
  {
    const double box[6] = { 0, 1, 0, 1, 0, 1 };
    fv::FunctionField field(
      [](const double* x, double* v)
      {
        v[0] = x[0] > 0.7 ? std::nan("") : 1.0;
        v[1] = v[2] = 0.0;
      },
      box);
    auto cache = field.NewCache();
    fv::IntegratorOptions opt;
    opt.TimeStep = 1.0;
    fv::Particle p;
    p.X[0] = 0.2;
    fv::IntegratorCounters n;
    fv::Advance(field, *cache, opt, p, 1.0, n);
    FV_CHECK(p.State == fv::ParticleState::InvalidVelocity, "state %d", static_cast<int>(p.State));
    FV_CHECK(std::abs(p.X[0] - 0.7) < 1e-9 && std::isfinite(p.V[0]), "x %g", p.X[0]);
  }
  // Regression: a layer that starts one ulp before a NaN plane, with the
  // remaining time a hair above the proposed step (the landing step), must
  // bisect to the plane, not retry the same step until the cap.
  {
    const double box[6] = { 0, 1, 0, 1, 0, 1 };
    fv::FunctionField field(
      [](const double* x, double* v)
      {
        v[0] = 1.0;
        v[1] = x[0] >= 0.5 ? std::nan("") : 0.0;
        v[2] = 0.0;
      },
      box);
    auto cache = field.NewCache();
    fv::IntegratorOptions opt;
    opt.TimeStep = 0.1;
    fv::Particle p;
    p.X[0] = 0.3;
    p.X[1] = p.X[2] = 0.5;
    fv::IntegratorCounters n;
    for (int k = 1; k <= 4; ++k)
    {
      fv::Advance(field, *cache, opt, p, 0.1 * k, n);
    }
    std::printf("NaN plane: state %d, x %.17g after %lld retries\n", static_cast<int>(p.State),
      p.X[0], static_cast<long long>(n.BoundaryRetries));
    FV_CHECK(p.State == fv::ParticleState::InvalidVelocity, "state %d", static_cast<int>(p.State));
    FV_CHECK(n.BoundaryRetries < 200 && std::abs(p.X[0] - 0.5) < 1e-9, "retries %lld",
      static_cast<long long>(n.BoundaryRetries));
  }
  // The sub-step cap stops a particle as Stalled.
  {
    const double box[6] = { -2, 2, -2, 2, -2, 2 };
    fv::FunctionField field([](const double* x, double* v) { fv::flows::Rotation(x, v); }, box);
    auto cache = field.NewCache();
    fv::IntegratorOptions opt;
    opt.Method = fv::IntegratorOptions::RK4;
    opt.SubSteps = 8;
    opt.MaximumSubStepsPerLayer = 3;
    opt.TimeStep = 1.0;
    fv::Particle p;
    p.X[0] = 1.0;
    fv::IntegratorCounters n;
    fv::Advance(field, *cache, opt, p, 1.0, n);
    FV_CHECK(p.State == fv::ParticleState::Stalled, "state %d", static_cast<int>(p.State));
    FV_CHECK(p.T < 1.0 && std::isfinite(p.X[0]), "T %g", p.T);
  }
  return EXIT_SUCCESS;
}
