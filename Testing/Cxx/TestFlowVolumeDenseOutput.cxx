// SPDX-License-Identifier: BSD-3-Clause
// DOPRI5 across layer times (dense output) against exact solutions: the
// positions at many layer times within the tolerance's reach, work per unit
// time independent of the layer spacing, the horizon never passed, a
// boundary crossing found inside a layer and none made up past one, and the
// resumable advance (answers Pending, budgets) bit for bit the plain one.
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeGeometry.h"
#include "FlowVolumeIntegrator.h"
#include "FlowVolumeTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace
{
namespace fv = flowvolumes;
constexpr double Pi = 3.14159265358979323846;

/// A particle at x0, time 0.
fv::Particle At(double x, double y, double z)
{
  fv::Particle p;
  p.X[0] = x;
  p.X[1] = y;
  p.X[2] = z;
  return p;
}

/// Advance p through layers of dt up to tEnd; the largest distance from the
/// exact position at any layer time, or HUGE_VAL if it did not land on one.
template <typename Exact>
double LayerError(const fv::Field& field, const fv::IntegratorOptions& opt, fv::Particle p,
  double tEnd, Exact exact, fv::IntegratorCounters& n)
{
  auto cache = field.NewCache();
  const double x0[3] = { p.X[0], p.X[1], p.X[2] };
  const int layers = static_cast<int>(std::lround(tEnd / opt.TimeStep));
  double worst = 0.0;
  for (int k = 1; k <= layers; ++k)
  {
    const double t = k * opt.TimeStep;
    fv::Advance(field, *cache, opt, p, t, n);
    if (p.T != t || p.State != fv::ParticleState::Active)
    {
      return HUGE_VAL;
    }
    double x[3];
    exact(x0, t, x);
    worst = std::max(worst, std::sqrt(fv::Dist2(p.X, x)));
  }
  return worst;
}

/// The rotation v = (-y, x, 0): x(t) = R(t) x0.
void RotationExact(const double* x0, double t, double* x)
{
  x[0] = std::cos(t) * x0[0] - std::sin(t) * x0[1];
  x[1] = std::sin(t) * x0[0] + std::cos(t) * x0[1];
  x[2] = x0[2];
}

/// v = A x, A = [[0.2, 1, 0], [0, 0.2, 0], [0, 0, -0.4]] (non-normal):
/// exp(A t) = e^(0.2 t) [[1, t, 0], [0, 1, 0]], e^(-0.4 t) in z.
void ShearVelocity(const double* x, double* v)
{
  v[0] = 0.2 * x[0] + x[1];
  v[1] = 0.2 * x[1];
  v[2] = -0.4 * x[2];
}
void ShearExact(const double* x0, double t, double* x)
{
  const double g = std::exp(0.2 * t);
  x[0] = g * (x0[0] + t * x0[1]);
  x[1] = g * x0[1];
  x[2] = std::exp(-0.4 * t) * x0[2];
}

fv::IntegratorOptions Dopri(double tol, double dt)
{
  fv::IntegratorOptions opt;
  opt.Method = fv::IntegratorOptions::DOPRI5;
  opt.AbsoluteTolerance = opt.RelativeTolerance = tol;
  opt.TimeStep = dt;
  return opt;
}

/// A field that answers Pending on a sample once every Period answers (the
/// next call answers it), and records the latest time asked for.
class PendingField : public fv::Field
{
public:
  PendingField(const fv::Field& f, int period)
    : Source(f)
    , Period(period)
  {
  }
  fv::SampleStatus Sample(
    const double x[3], double t, double v[3], fv::FieldCache& c) const override
  {
    this->Latest = std::max(this->Latest, t);
    if (this->Period > 0 && ++this->Count % this->Period == 0)
    {
      ++this->Pendings;
      return fv::SampleStatus::Pending;
    }
    return this->Source.Sample(x, t, v, c);
  }
  void GetBounds(double b[6]) const override { this->Source.GetBounds(b); }

  const fv::Field& Source;
  const int Period;
  mutable long long Count = 0, Pendings = 0;
  mutable double Latest = -HUGE_VAL;
};

bool SameParticle(const fv::Particle& a, const fv::Particle& b)
{
  return std::memcmp(a.X, b.X, sizeof(a.X)) == 0 && std::memcmp(a.V, b.V, sizeof(a.V)) == 0 &&
    a.T == b.T && a.H == b.H && a.State == b.State && !a.Step == !b.Step &&
    (!a.Step || std::memcmp(a.Step.get(), b.Step.get(), sizeof(fv::DenseStep)) == 0);
}

// Rotation and exp(A t) at every one of 400 layer times over two turns /
// a time of 12: the dense output is as close to the exact positions as
// the steps themselves (global error a small multiple of the tolerance),
// with many layers per step.
int TestLayerTimes(const fv::Field& rotation, const fv::Field& shear)
{
  for (double tol : { 1e-6, 1e-9 })
  {
    fv::IntegratorCounters n, m;
    const double er = LayerError(
      rotation, Dopri(tol, 4.0 * Pi / 400), At(1.0, 0.0, 0.5), 4.0 * Pi, RotationExact, n);
    const double es = LayerError(shear, Dopri(tol, 0.03), At(0.3, 0.5, 1.0), 12.0, ShearExact, m);
    std::printf("tol %.0e: rotation max error %.3g at 400 layers, %lld steps, %lld evaluations; "
                "exp(At) %.3g, %lld steps\n",
      tol, er, static_cast<long long>(n.Steps), static_cast<long long>(n.Evaluations), es,
      static_cast<long long>(m.Steps));
    FV_CHECK(er < 50.0 * tol && es < 50.0 * tol * std::exp(0.2 * 12.0) * 7.0,
      "tol %g: rotation %g, exp(At) %g", tol, er, es);
    FV_CHECK(n.Steps < 400 / 2 && m.Steps < 400 / 2, "tol %g: %lld / %lld steps for 400 layers",
      tol, static_cast<long long>(n.Steps), static_cast<long long>(m.Steps));
  }
  return EXIT_SUCCESS;
}

// Work per unit time does not depend on the layers: one turn in 10 or in
// 1000 layers costs about the same; landing on every layer costs at least
// one step (6 evaluations) per layer.
int TestWorkPerTime(const fv::Field& rotation, const fv::Field& /*shear*/)
{
  {
    fv::IntegratorCounters few, many, landing;
    const double e10 = LayerError(
      rotation, Dopri(1e-7, 2.0 * Pi / 10), At(1.0, 0.0, 0.0), 2.0 * Pi, RotationExact, few);
    const double e1000 = LayerError(
      rotation, Dopri(1e-7, 2.0 * Pi / 1000), At(1.0, 0.0, 0.0), 2.0 * Pi, RotationExact, many);
    fv::IntegratorOptions lands = Dopri(1e-7, 2.0 * Pi / 1000);
    lands.DenseOutput = false;
    const double eLand =
      LayerError(rotation, lands, At(1.0, 0.0, 0.0), 2.0 * Pi, RotationExact, landing);
    const double ratio =
      static_cast<double>(many.Evaluations) / static_cast<double>(few.Evaluations);
    std::printf("one turn at tol 1e-7: 10 layers %lld evaluations (error %.3g), 1000 layers %lld "
                "(error %.3g), ratio %.3f; landing on each of 1000 layers %lld (error %.3g)\n",
      static_cast<long long>(few.Evaluations), e10, static_cast<long long>(many.Evaluations), e1000,
      ratio, static_cast<long long>(landing.Evaluations), eLand);
    FV_CHECK(ratio > 0.8 && ratio < 1.25, "10 vs 1000 layers: evaluations ratio %g", ratio);
    FV_CHECK(landing.Evaluations >= 6 * 1000 && landing.Evaluations > 10 * many.Evaluations,
      "landing: %lld evaluations", static_cast<long long>(landing.Evaluations));
    FV_CHECK(e10 < 1e-5 && e1000 < 1e-5, "errors %g %g", e10, e1000);
  }
  return EXIT_SUCCESS;
}

// The horizon: no sample past it, the particle lands on it exactly, and
// the advance after it goes on from there.
int TestHorizon(const fv::Field& rotation, const fv::Field& /*shear*/)
{
  {
    PendingField watch(rotation, 0);
    auto cache = watch.NewCache();
    fv::IntegratorOptions opt = Dopri(1e-6, 0.05);
    fv::Particle p = At(1.0, 0.0, 0.0);
    fv::IntegratorCounters n;
    for (int k = 1; k <= 11; ++k)
    {
      fv::AdvanceState st;
      st.Horizon = 0.53;
      FV_CHECK(fv::AdvanceResumable(watch, *cache, opt, p, std::min(0.53, 0.05 * k), n, st),
        "layer %d", k);
    }
    FV_CHECK(watch.Latest <= 0.53 && p.T == 0.53 && !p.Step,
      "latest sample at %.17g, particle at %.17g", watch.Latest, p.T);
    double x[3];
    const double x0[3] = { 1.0, 0.0, 0.0 };
    RotationExact(x0, 0.53, x);
    FV_CHECK(std::sqrt(fv::Dist2(p.X, x)) < 1e-5, "at the horizon: error %g",
      std::sqrt(fv::Dist2(p.X, x)));
  }
  return EXIT_SUCCESS;
}

// Leaving the box x < 1 at 1 / 0.8 = 1.25: Active at every layer before
// (a step that fails past a layer only makes it land there), stopped on
// the boundary at the crossing time.
int TestExit(const fv::Field& /*rotation*/, const fv::Field& /*shear*/)
{
  {
    const double unit[6] = { 0, 1, 0, 1, 0, 1 };
    fv::FunctionField drift(
      [](const double*, double* v)
      {
        v[0] = 0.8;
        v[1] = v[2] = 0.0;
      },
      unit);
    auto cache = drift.NewCache();
    fv::IntegratorOptions opt = Dopri(1e-6, 0.1);
    fv::Particle p = At(0.0, 0.5, 0.5);
    fv::IntegratorCounters n;
    for (int k = 1; k <= 20 && p.State == fv::ParticleState::Active; ++k)
    {
      fv::Advance(drift, *cache, opt, p, 0.1 * k, n);
      if (p.State == fv::ParticleState::Active)
      {
        FV_CHECK(
          p.T == 0.1 * k && std::abs(p.X[0] - 0.08 * k) < 1e-12, "layer %d: x %.17g", k, p.X[0]);
      }
    }
    std::printf("exit: x %.15g at T %.15g, %lld retries\n", p.X[0], p.T,
      static_cast<long long>(n.BoundaryRetries));
    FV_CHECK(p.State == fv::ParticleState::LeftDomain && std::abs(p.X[0] - 1.0) < 1e-9 &&
        std::abs(p.T - 1.25) < 1e-9 && !p.Step,
      "state %d x %g T %g", static_cast<int>(p.State), p.X[0], p.T);
  }
  return EXIT_SUCCESS;
}

// The sub-step cap still counts per layer: a tolerance that needs more
// steps per layer than the cap stops the particle as Stalled, where its
// integration stands (on the trajectory, before the layer's end).
int TestSubStepCap(const fv::Field& rotation, const fv::Field& /*shear*/)
{
  {
    fv::IntegratorOptions opt = Dopri(1e-12, 1.0);
    opt.MaximumSubStepsPerLayer = 3;
    fv::Particle p = At(1.0, 0.0, 0.0);
    fv::IntegratorCounters n;
    auto cache = rotation.NewCache();
    fv::Advance(rotation, *cache, opt, p, 1.0, n);
    double x[3];
    const double x0[3] = { 1.0, 0.0, 0.0 };
    RotationExact(x0, p.T, x);
    FV_CHECK(p.State == fv::ParticleState::Stalled && p.T < 1.0 && !p.Step &&
        std::sqrt(fv::Dist2(p.X, x)) < 1e-10 && n.Steps <= 3,
      "state %d at T %g after %lld steps", static_cast<int>(p.State), p.T,
      static_cast<long long>(n.Steps));
  }
  return EXIT_SUCCESS;
}

// Resumable: a field answering Pending every 8th sample, and a budget of
// one sub-step per call, give the plain advance's particle bit for bit
// (the same accepted and rejected steps; replays are counted on top).
int TestResumable(const fv::Field& /*rotation*/, const fv::Field& shear)
{
  {
    fv::IntegratorOptions opt = Dopri(1e-11, 0.02);
    fv::Particle plain = At(1.0, 0.0, 0.3), resumed = plain;
    fv::IntegratorCounters a, b;
    auto cache = shear.NewCache();
    PendingField pending(shear, 8);
    auto pendingCache = pending.NewCache();
    int calls = 0;
    for (int k = 1; k <= 150; ++k)
    {
      const double t = 0.02 * k;
      fv::Advance(shear, *cache, opt, plain, t, a);
      fv::AdvanceState st;
      st.Budget = 1;
      while (!fv::AdvanceResumable(pending, *pendingCache, opt, resumed, t, b, st))
      {
        FV_CHECK(++calls < 1000000, "no progress at layer %d", k);
      }
      FV_CHECK(SameParticle(plain, resumed), "layer %d: resumed %.17g vs plain %.17g", k,
        resumed.X[0], plain.X[0]);
    }
    std::printf("resumable: %d calls, %lld pending answers; %lld steps\n", calls,
      static_cast<long long>(pending.Pendings), static_cast<long long>(a.Steps));
    FV_CHECK(pending.Pendings > 10 && a.Steps == b.Steps && a.Rejected == b.Rejected &&
        b.Evaluations > a.Evaluations,
      "steps %lld vs %lld", static_cast<long long>(a.Steps), static_cast<long long>(b.Steps));
  }
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeDenseOutput(int, char*[])
{
  const double box[6] = { -1000, 1000, -1000, 1000, -1000, 1000 };
  fv::FunctionField rotation(
    [](const double* x, double* v) { fv::flows::Rotation(x, v, 1.0); }, box);
  fv::FunctionField shear(ShearVelocity, box);
  for (auto test :
    { TestLayerTimes, TestWorkPerTime, TestHorizon, TestExit, TestSubStepCap, TestResumable })
  {
    if (test(rotation, shear) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
