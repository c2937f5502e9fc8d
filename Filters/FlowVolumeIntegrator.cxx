// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeIntegrator.h"
#include "FlowVolumeGeometry.h"

#include <algorithm>
#include <cmath>

namespace flowvolumes
{
namespace
{

inline bool Finite3(const double x[3])
{
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

/// Outcome of one trial sub-step.
struct StepResult
{
  SampleStatus Status = SampleStatus::Ok;
  double X[3];
  double V[3];        // velocity at X (for the next step)
  double D[3];        // DOPRI5: h times the dense-output combination of the stages
  double Error = 0.0; // DOPRI5 scaled error norm
};

class Stepper
{
public:
  Stepper(const Field& f, FieldCache& c, const IntegratorOptions& o, IntegratorCounters& n)
    : F(f)
    , Cache(c)
    , Opt(o)
    , Count(n)
  {
  }

  SampleStatus Eval(const double x[3], double t, double v[3])
  {
    ++this->Count.Evaluations;
    if (!Finite3(x))
    {
      return SampleStatus::Invalid;
    }
    return this->F.Sample(x, t, v, this->Cache);
  }

  // Classical RK4 from (x0, t0), v0 = v(x0, t0), to t1 = t0 + h (given, so
  // a landing step ends at exactly its end time). The end point is sampled
  // too, so a successful step always ends inside the domain at a finite
  // velocity.
  void RK4(const double x0[3], const double v0[3], double t0, double h, double t1, StepResult& r)
  {
    double k2[3], k3[3], k4[3], y[3];
    const double tHalf = t0 + 0.5 * h;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + 0.5 * h * v0[i];
    if ((r.Status = this->Eval(y, tHalf, k2)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + 0.5 * h * k2[i];
    if ((r.Status = this->Eval(y, tHalf, k3)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + h * k3[i];
    if ((r.Status = this->Eval(y, t1, k4)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      r.X[i] = x0[i] + h / 6.0 * (v0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    r.Status = this->Eval(r.X, t1, r.V);
  }

  // Dormand-Prince 5(4) (Hairer, Norsett, Wanner, Solving ODEs I, II.5),
  // first-same-as-last: r.V = k7 = v(r.X, t1); the stages at t0 + c_i h.
  void DOPRI5(const double x0[3], const double k1[3], double t0, double h, double t1, StepResult& r)
  {
    static constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
    static constexpr double a21 = 1.0 / 5.0;
    static constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    static constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    static constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                            a54 = -212.0 / 729.0;
    static constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                            a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
    static constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                            b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
    static constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                            e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
    double k2[3], k3[3], k4[3], k5[3], k6[3], y[3];
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + h * a21 * k1[i];
    if ((r.Status = this->Eval(y, t0 + c2 * h, k2)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + h * (a31 * k1[i] + a32 * k2[i]);
    if ((r.Status = this->Eval(y, t0 + c3 * h, k3)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    if ((r.Status = this->Eval(y, t0 + c4 * h, k4)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    if ((r.Status = this->Eval(y, t0 + c5 * h, k5)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      y[i] = x0[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    if ((r.Status = this->Eval(y, t1, k6)) != SampleStatus::Ok)
      return;
    for (int i = 0; i < 3; ++i)
      r.X[i] = x0[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    if ((r.Status = this->Eval(r.X, t1, r.V)) != SampleStatus::Ok)
      return;
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      const double err =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * r.V[i]);
      const double sc = this->Opt.AbsoluteTolerance +
        this->Opt.RelativeTolerance *
          std::max(std::abs(x0[i] - this->Opt.Center[i]), std::abs(r.X[i] - this->Opt.Center[i]));
      const double q = err / sc;
      sum += q * q;
    }
    r.Error = std::sqrt(sum / 3.0);
    if (!std::isfinite(r.Error))
    {
      r.Status = SampleStatus::Invalid;
      return;
    }
    // The continuous extension's fifth coefficient (DOPRI5's rcont5).
    static constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                            d4 = -10690763975.0 / 1880347072.0,
                            d5 = 701980252875.0 / 199316789632.0, d6 = -1453857185.0 / 822651844.0,
                            d7 = 69997945.0 / 29380423.0;
    for (int i = 0; i < 3; ++i)
    {
      r.D[i] = h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] + d5 * k5[i] + d6 * k6[i] + d7 * r.V[i]);
    }
  }

  const Field& F;
  FieldCache& Cache;
  const IntegratorOptions& Opt;
  IntegratorCounters& Count;
};

/// Whether a boundary crossing is located: the shortest failing step failAt
/// is below round-off in time (tiny) and, with a length scale, moves the
/// particle less than 1e-9 of it (or less than round-off in position); or
/// time itself cannot resolve a shorter step.
inline bool CrossingFound(const IntegratorOptions& opt, const double x[3], const double v[3],
  double t, double failAt, double tiny)
{
  if (!(failAt > 2.2e-16 * std::abs(t)) || !(failAt > 1e-300))
  {
    return true;
  }
  if (failAt > tiny)
  {
    return false;
  }
  if (!(opt.LengthScale > 0.0))
  {
    return true;
  }
  const double move = failAt * ScaledNorm(v);
  const double xmax = std::max({ std::abs(x[0]), std::abs(x[1]), std::abs(x[2]) });
  return !(move > 1e-9 * opt.LengthScale) || !(move > 4.4e-16 * xmax);
}

/// The next trial step of an advance to tEnd from t (x, v there).
struct Trial
{
  double H = 0.0;       ///< its size
  double Limit = 0.0;   ///< where it ends when Landing
  bool Landing = false; ///< it ends exactly on Limit
  bool Probe = false;   ///< dense output: a step just past a located failure
};

/// Chooses the next trial step (see Trial): DOPRI5 steps up to the horizon,
/// once a step has failed (a boundary crossing ahead) only up to tEnd, and
/// then half-way to the failure. Where the failure is located to within
/// round-off, dense output probes one step just past it, to tell a crossing
/// of the path from a long step's stage that left the field while the path
/// stays inside (a path grazing the boundary). False: the crossing is found,
/// the particle stops at t.
bool NextTrial(const IntegratorOptions& opt, const AdvanceState& st, bool dense, const double* x,
  const double* v, double t, double tEnd, Trial& trial)
{
  const double failAt = st.FailAt;
  trial.Limit = dense && failAt == HUGE_VAL && st.Horizon > tEnd ? st.Horizon : tEnd;
  const double remaining = trial.Limit - t;
  trial.H = std::min(st.HNominal, remaining);
  // Land exactly on the limit rather than leave a sliver of round-off behind.
  trial.Landing = remaining - trial.H <= 1e-9 * trial.H;
  if (trial.Landing)
  {
    trial.H = remaining;
  }
  trial.Probe = false;
  if (!(failAt < HUGE_VAL))
  {
    return true;
  }
  if (CrossingFound(opt, x, v, t, failAt, st.Tiny))
  {
    trial.Probe = dense && t + 2.0 * failAt > t + failAt;
    trial.H = std::min(2.0 * failAt, remaining);
    trial.Landing = trial.H == remaining;
    return trial.Probe;
  }
  if (trial.H >= failAt)
  {
    // Half-way to the known failure (the last try, landing included).
    trial.H = 0.5 * failAt;
    trial.Landing = false;
  }
  return true;
}

/// What StartAdvance leaves to do.
enum class StartResult
{
  Go,      ///< the state is set up: step
  Pending, ///< the first sample is pending: AdvanceResumable returns false
  Done     ///< nothing to do (stopped, or already at tEnd): it returns true
};

/// The first call of an advance: the velocity at the start (when not known)
/// and the loop state (step sizes, sub-step cap, round-off scale).
StartResult StartAdvance(Stepper& stepper, FieldCache& cache, const IntegratorOptions& opt,
  Particle& p, double tEnd, AdvanceState& st)
{
  if (!p.HasV)
  {
    cache.BeginStep();
    const SampleStatus s = stepper.Eval(p.X, p.T, p.V);
    if (s == SampleStatus::Pending)
    {
      return StartResult::Pending;
    }
    if (s != SampleStatus::Ok)
    {
      p.State = StoppedState(s);
      return StartResult::Done;
    }
    p.HasV = true;
  }
  const double span = tEnd - p.T;
  if (!(span > 0.0))
  {
    return StartResult::Done;
  }
  const double dt = opt.TimeStep > 0.0 ? opt.TimeStep : span;
  const double layers = std::max(1.0, std::ceil(span / dt - 1e-9));
  st.MaxSubSteps = std::max(1.0, static_cast<double>(opt.MaximumSubStepsPerLayer)) * layers;
  // Time below which a retry toward a known failure is pointless.
  st.Tiny = 1e-12 * std::max(std::abs(tEnd), dt);
  // RK4: fixed; DOPRI5: proposal of the error control
  if (opt.Method == IntegratorOptions::RK4)
  {
    st.HNominal = dt / std::max(1, opt.SubSteps);
    st.HBase = st.HNominal;
  }
  else
  {
    // Each advance landing on tEnd (the horizon there): at most dt, as
    // before dense output; else across layers.
    if (!opt.DenseOutput || !(st.Horizon > tEnd))
    {
      st.Horizon = tEnd;
    }
    const bool lands = st.Horizon == tEnd;
    st.HMin = opt.MinimumStep > 0.0 ? opt.MinimumStep : 1e-10 * dt;
    st.HMax = opt.MaximumStep > 0.0 ? opt.MaximumStep : (lands ? dt : 1000.0 * dt);
    st.HNominal = p.H > 0.0 ? std::min(p.H, st.HMax) : std::min(st.HMax, 0.1 * dt);
    if (!lands && !p.Step)
    {
      // The integration starts at the particle (a new one, or one that
      // landed): a step of length 0 there.
      DenseStep& d = p.Step.Make();
      d.T0 = d.T1 = p.T;
      d.H = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        d.X0[i] = d.X1[i] = p.X[i];
        d.K1[i] = d.K7[i] = p.V[i];
        d.D[i] = 0.0;
      }
    }
  }
  st.FailAt = HUGE_VAL; // offset from the integration's time of the shortest step known to fail
  st.FailStatus = SampleStatus::Ok;
  st.SubSteps = 0.0;
  st.Started = true;
  return StartResult::Go;
}

/// Stability: the secant Lipschitz estimate along the step, |dv| / |dx|,
/// bounds the step an explicit method can take (h rho below about 2.78
/// for RK4, 3.3 for DOPRI5 on the real axis). Beyond it the step is
/// rejected and the step size limited; and a failure met with a step of
/// h rho > 1 (where no explicit step is accurate) says nothing about the
/// trajectory -- a stiff sink overshooting out of the field -- and is
/// forgotten instead of bisected as a boundary crossing. Returns true when
/// the step h (its result r, from x where the velocity is v) is rejected as unstable (the step size
/// limited in st).
bool LimitForStability(const IntegratorOptions& opt, const double x[3], const double v[3],
  const StepResult& r, double h, AdvanceState& st, IntegratorCounters& counters)
{
  double dx2 = 0.0, dv2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    dx2 += (r.X[i] - x[i]) * (r.X[i] - x[i]);
    dv2 += (r.V[i] - v[i]) * (r.V[i] - v[i]);
  }
  const double rho = dx2 > 0.0 ? std::sqrt(dv2 / dx2) : 0.0;
  const double limit = opt.Method == IntegratorOptions::RK4 ? 2.5 : 3.0;
  if (rho > 0.0 && std::isfinite(rho))
  {
    const double hStable = limit / rho;
    if (st.FailAt < HUGE_VAL && st.FailAt * rho > 1.0)
    {
      st.FailAt = HUGE_VAL;
      st.FailStatus = SampleStatus::Ok;
    }
    if (h > hStable && opt.Method == IntegratorOptions::RK4)
    {
      // A shorter step that is no more stable than the last limited one
      // (h rho not halved): the field jumps here, it is not stiff.
      const bool jump = st.LimitedProduct > 0.0 && h * rho >= 0.5 * st.LimitedProduct;
      if (!jump)
      {
        ++counters.StabilityLimited;
        st.LimitedProduct = h * rho;
        st.HNominal = 0.9 * hStable;
        return true;
      }
    }
  }
  if (opt.Method == IntegratorOptions::RK4 && st.HNominal < st.HBase)
  {
    // Back to the nominal step as far as the field allows.
    st.HNominal = rho > 0.0 && std::isfinite(rho)
      ? std::min(st.HBase, std::max(st.HNominal, 0.9 * limit / rho))
      : st.HBase;
  }
  st.LimitedProduct = 0.0;
  return false;
}

/// DOPRI5's error control: returns true when the step h (landing on tEnd
/// or not) is rejected; proposes the next step size in st either way.
bool ControlError(
  const StepResult& r, double h, bool landing, AdvanceState& st, IntegratorCounters& counters)
{
  const double err = r.Error;
  const double fac = err > 0.0 ? 0.9 * std::pow(err, -0.2) : 10.0;
  if (err > 1.0 && h > st.HMin)
  {
    ++counters.Rejected;
    st.HNominal = std::max(st.HMin, h * std::max(0.2, std::min(1.0, fac)));
    return true;
  }
  if (err > 1.0)
  {
    ++counters.ForcedMinimum;
  }
  // Proposal for the next step; a landing step keeps the earlier proposal
  // when it was cut short, so the next layer starts at a sensible size.
  const double hNext = std::min(st.HMax, h * std::max(0.2, std::min(10.0, fac)));
  st.HNominal = (landing && h < st.HNominal) ? std::max(st.HNominal, hNext) : hNext;
  st.HNominal = std::min(st.HNominal, st.HMax);
  return false;
}

/// Stop p as s where its integration stands (DOPRI5 ahead of p.T: at the
/// end of its last accepted step, which is dropped).
void Stop(Particle& p, ParticleState s)
{
  p.State = s;
  if (const DenseStep* d = p.Step.get())
  {
    std::copy(d->X1, d->X1 + 3, p.X);
    std::copy(d->K7, d->K7 + 3, p.V);
    p.T = d->T1;
    p.Step.reset();
  }
}

} // namespace

void Advance(const Field& f, FieldCache& cache, const IntegratorOptions& opt, Particle& p,
  double tEnd, IntegratorCounters& counters)
{
  AdvanceState state;
  AdvanceResumable(f, cache, opt, p, tEnd, counters, state);
}

bool AdvanceResumable(const Field& f, FieldCache& cache, const IntegratorOptions& opt, Particle& p,
  double tEnd, IntegratorCounters& counters, AdvanceState& st)
{
  if (p.State != ParticleState::Active)
  {
    return true;
  }
  Stepper stepper(f, cache, opt, counters);
  cache.Hint = p.CellHint;
  struct KeepHint
  {
    FieldCache& C;
    Particle& P;
    ~KeepHint() { this->P.CellHint = this->C.Hint; }
  } keepHint{ cache, p };
  if (!st.Started)
  {
    const StartResult start = StartAdvance(stepper, cache, opt, p, tEnd, st);
    if (start != StartResult::Go)
    {
      return start == StartResult::Done;
    }
  }
  // Where the integration stands: at the particle (RK4, and DOPRI5 landing
  // on tEnd); with DOPRI5's dense output at the end of its last accepted
  // step (p.Step), at or ahead of p.T.
  DenseStep* const d = opt.Method == IntegratorOptions::DOPRI5 ? p.Step.get() : nullptr;
  const bool dense = d != nullptr;
  double* x = dense ? d->X1 : p.X;
  double* v = dense ? d->K7 : p.V;
  double& t = dense ? d->T1 : p.T;
  const double maxSubSteps = st.MaxSubSteps;
  double& hNominal = st.HNominal;
  double& failAt = st.FailAt;
  SampleStatus& failStatus = st.FailStatus;
  double& subSteps = st.SubSteps;
  StepResult r;
  int taken = 0;
  st.Yielded = false;
  while (t < tEnd)
  {
    if (st.Budget > 0 && ++taken > st.Budget)
    {
      st.Yielded = true; // at a step boundary: the next call goes on from here
      return false;
    }
    if (++subSteps > maxSubSteps)
    {
      Stop(p, ParticleState::Stalled);
      return true;
    }
    Trial trial;
    if (!NextTrial(opt, st, dense, x, v, t, tEnd, trial))
    {
      // The crossing is found to within round-off: stop here.
      Stop(p, StoppedState(failStatus));
      return true;
    }
    const double h = trial.H;
    const bool landing = trial.Landing, probe = trial.Probe;

    cache.BeginStep();
    const double tNext = landing ? trial.Limit : t + h;
    if (opt.Method == IntegratorOptions::RK4)
    {
      stepper.RK4(x, v, t, h, tNext, r);
    }
    else
    {
      stepper.DOPRI5(x, v, t, h, tNext, r);
    }

    if (r.Status == SampleStatus::Pending)
    {
      --subSteps; // the step is tried again when resumed
      return false;
    }
    if (r.Status != SampleStatus::Ok)
    {
      ++counters.BoundaryRetries;
      if (probe)
      {
        // Past the failure the path is outside too: the crossing is there.
        Stop(p, StoppedState(failStatus));
        return true;
      }
      failAt = h;
      failStatus = r.Status;
      continue;
    }
    const bool rejected = LimitForStability(opt, x, v, r, h, st, counters) ||
      (opt.Method == IntegratorOptions::DOPRI5 && ControlError(r, h, landing, st, counters));
    if (rejected && probe)
    {
      Stop(p, StoppedState(failStatus)); // no shorter probe is meaningful
      return true;
    }
    if (rejected)
    {
      continue;
    }
    if (probe)
    {
      failAt = HUGE_VAL; // the path went on: the failure was a stage's
      failStatus = SampleStatus::Ok;
    }
    st.Stuck = tNext > t ? 0 : st.Stuck + 1;
    if (st.Stuck >= 100)
    {
      // Steps below the resolution of time (see TimeResolutionError): it
      // cannot advance.
      Stop(p, ParticleState::Stalled);
      return true;
    }
    ++counters.Steps;
    if (dense)
    {
      // The step ending here becomes the one the dense output uses.
      std::copy(d->X1, d->X1 + 3, d->X0);
      std::copy(d->K7, d->K7 + 3, d->K1);
      std::copy(r.D, r.D + 3, d->D);
      d->T0 = d->T1;
      d->H = h;
    }
    std::copy(r.X, r.X + 3, x);
    std::copy(r.V, r.V + 3, v);
    failAt -= failAt < HUGE_VAL ? h : 0.0;
    t = tNext;
  }
  if (dense)
  {
    // The particle at tEnd: the dense output of the step that covers it
    // (landed on tEnd, the step is dropped: the particle is its end).
    DenseOutput(*d, tEnd, p.X, p.V);
    p.T = tEnd;
    p.HasV = true;
    if (d->T1 == tEnd)
    {
      p.Step.reset();
    }
  }
  if (opt.Method == IntegratorOptions::DOPRI5)
  {
    p.H = hNominal;
  }
  return true;
}

//------------------------------------------------------------------------------
void DenseOutput(const DenseStep& s, double t, double x[3], double v[3])
{
  if (t == s.T1 || !(s.H > 0.0))
  {
    std::copy(s.X1, s.X1 + 3, x);
    std::copy(s.K7, s.K7 + 3, v);
    return;
  }
  if (t == s.T0)
  {
    std::copy(s.X0, s.X0 + 3, x);
    std::copy(s.K1, s.K1 + 3, v);
    return;
  }
  // y(T0 + th h) = r1 + th (r2 + th1 (r3 + th (r4 + th1 r5))), th1 = 1 - th
  // (CONTD5), and its derivative in t.
  const double h = s.H;
  const double th = (t - s.T0) / h, th1 = 1.0 - th;
  for (int i = 0; i < 3; ++i)
  {
    const double r2 = s.X1[i] - s.X0[i];
    const double r3 = h * s.K1[i] - r2;
    const double r4 = r2 - h * s.K7[i] - r3;
    const double r5 = s.D[i];
    const double g = r4 + th1 * r5; // dg/dth = -r5
    const double m = r3 + th * g;   // dm/dth = g - th r5
    const double n = r2 + th1 * m;  // dn/dth = -m + th1 (g - th r5)
    x[i] = s.X0[i] + th * n;
    v[i] = (n + th * (-m + th1 * (g - th * r5))) / h;
  }
}

} // namespace flowvolumes
