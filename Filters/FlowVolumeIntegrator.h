// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeIntegrator.h
 * @brief Time integration of particles dx/dt = v(x) to exact end times.
 *
 * Two methods: classical RK4 with a fixed number of sub-steps per layer, and
 * Dormand-Prince 5(4) with absolute + relative error control, step rejection,
 * minimum and maximum sub-steps and a cap on sub-steps per layer. Either way a
 * particle that is advanced to t_end sits at exactly t_end, unless it stopped
 * on the way. RK4 shortens its last sub-step to land there. DOPRI5 is not
 * bound to the layers: it takes the steps its tolerance allows, across layer
 * times, and gives the particle's position at t_end by the method's dense
 * output (its fourth-order continuous extension) inside the accepted step
 * that covers t_end, keeping that step with the particle (Particle::Step,
 * DenseStep) for the next layer. A step never passes AdvanceState::Horizon
 * (the last time the field answers: a windowed time series' step time, the
 * end of the run), landing on it exactly; with the horizon at t_end DOPRI5
 * lands on t_end as RK4 does (the method before dense output). Stops:
 *
 *  - a step with any stage (or the end point) outside the domain or at a
 *    non-finite velocity is retried with half the distance to the failing
 *    step (DOPRI5: and no further than t_end from then on, so a failure
 *    met past t_end only makes it land on t_end; the dense output is only
 *    ever used inside an accepted step), again and again (bisection), so
 *    the particle creeps to the
 *    boundary crossing and stops there, flagged LeftDomain or
 *    InvalidVelocity, its time T telling when;
 *  - more sub-steps than the cap in one layer stop it as Stalled;
 *  - a step beyond the method's stability limit (h |dv|/|dx| above 2.5 for
 *    RK4) is rejected and the step size limited (counted), so fixed-step RK4
 *    on a stiff field sub-steps instead of blowing up; a failure met by an
 *    unstable step is not taken for a boundary crossing. When shortening the
 *    step does not lower h |dv|/|dx| the field jumps there (cell vectors, a
 *    discontinuity): that is not stiffness, the step is taken. After a
 *    limited step RK4 returns to its nominal step as soon as the field
 *    allows, so one jump does not slow a particle for the rest of the layer;
 *  - a crossing is found when the failing step is below round-off in time
 *    and, given a LengthScale, also below 1e-9 of it in space (a huge time
 *    step is bisected until it is short in space, not taken for an exit).
 */
#ifndef FlowVolumeIntegrator_h
#define FlowVolumeIntegrator_h

#include "FlowVolumeField.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <cmath>
#include <cstdint>
#include <memory>

namespace flowvolumes
{

/// The default time step dt between surfaces (time units), the same for the
/// builder, the integrator and the filter.
constexpr double DefaultTimeStep = 0.05;

/// Why a particle stopped moving (Active: it did not).
enum class ParticleState : unsigned char
{
  Active = 0,
  LeftDomain = 1,
  InvalidVelocity = 2,
  Stalled = 3
};

/// The state of a particle stopped by a failed sample: LeftDomain where the
/// field answered Outside, InvalidVelocity otherwise (a non-finite velocity).
inline ParticleState StoppedState(SampleStatus s)
{
  return s == SampleStatus::Outside ? ParticleState::LeftDomain : ParticleState::InvalidVelocity;
}

/**
 * DOPRI5's last accepted step, kept with the particle while the integration
 * runs ahead of it (dense output): the step from T0 to T1 = T0 + H, its ends
 * X0, X1 with the velocities K1 = v(X0, T0), K7 = v(X1, T1) (first same as
 * last) and D, h times the combination of the stages that makes the
 * continuous extension (Hairer, Norsett, Wanner, Solving ODEs I, II.6;
 * DOPRI5's CONTD5). Any time in [T0, T1] is interpolated to fourth order
 * (see DenseOutput); the next step starts at X1, T1.
 */
struct DenseStep
{
  double T0 = 0.0, T1 = 0.0, H = 0.0;
  double X0[3] = { 0, 0, 0 };
  double K1[3] = { 0, 0, 0 };
  double X1[3] = { 0, 0, 0 };
  double K7[3] = { 0, 0, 0 };
  double D[3] = { 0, 0, 0 };
};

/**
 * The DenseStep of a particle whose integration runs ahead of it, on the
 * heap: a particle that never does (RK4, DOPRI5 landing on each layer)
 * carries one pointer. Copies copy the step (reusing the allocation).
 */
class DenseStepHolder
{
public:
  DenseStepHolder() = default;
  DenseStepHolder(const DenseStepHolder& o)
    : P(o.P ? std::make_unique<DenseStep>(*o.P) : nullptr)
  {
  }
  DenseStepHolder(DenseStepHolder&&) noexcept = default;
  DenseStepHolder& operator=(const DenseStepHolder& o)
  {
    if (!o.P)
    {
      this->P.reset();
    }
    else if (this->P)
    {
      *this->P = *o.P;
    }
    else
    {
      this->P = std::make_unique<DenseStep>(*o.P);
    }
    return *this;
  }
  DenseStepHolder& operator=(DenseStepHolder&&) noexcept = default;
  DenseStep* get() const { return this->P.get(); }
  DenseStep* operator->() const { return this->P.get(); }
  explicit operator bool() const { return this->P != nullptr; }
  /// The step, made (zeroed) when there is none.
  DenseStep& Make()
  {
    if (!this->P)
    {
      this->P = std::make_unique<DenseStep>();
    }
    return *this->P;
  }
  void reset() { this->P.reset(); }

private:
  std::unique_ptr<DenseStep> P;
};

/// A particle: position X at time T, the velocity V there (when HasV), the
/// step size H the error control proposes next (DOPRI5). With DOPRI5's
/// dense output the integration may stand ahead of T (Step set): at
/// Step->X1, Step->T1 >= T, the end of the last accepted step, X being that
/// step's dense output at T and V its derivative there. A new particle
/// (Particle()) starts fresh.
struct Particle
{
  double X[3] = { 0, 0, 0 };
  double V[3] = { 0, 0, 0 };
  double T = 0.0;
  double H = 0.0;
  long long CellHint = -1; ///< last cell of a point-set field (see FieldCache::Hint)
  int Piece = -1;          ///< collective fields: the rank that answered its last sample
  ParticleState State = ParticleState::Active;
  bool HasV = false;
  DenseStepHolder Step; ///< DOPRI5: the last accepted step, while ahead of T (see DenseStep)
};

/// The time the integration of p has reached: Step->T1 when it runs ahead
/// of p.T, else p.T.
inline double IntegratedTime(const Particle& p)
{
  return p.Step ? p.Step->T1 : p.T;
}

/// The dense output of step s at time t (T0 <= t <= T1): the position x and
/// the velocity v (the derivative of the interpolant; at T0 and T1 exactly
/// X0, K1 and X1, K7).
FLOWVOLUMESFILTERS_EXPORT void DenseOutput(const DenseStep& s, double t, double x[3], double v[3]);

/// Integrator settings. Tolerances are in length units (already scaled).
struct IntegratorOptions
{
  enum MethodType
  {
    RK4 = 0,
    DOPRI5 = 1
  };
  MethodType Method = DOPRI5;
  int SubSteps = 4;                ///< RK4: steps per layer of length dt
  double AbsoluteTolerance = 1e-6; ///< DOPRI5, length units
  double RelativeTolerance = 1e-6; ///< DOPRI5, times |x - Center|
  double Center[3] = { 0, 0, 0 };  ///< reference point of the relative tolerance
  double MinimumStep = 0.0;        ///< DOPRI5, time units; <= 0: 1e-10 dt
  /// DOPRI5, time units; <= 0: with dense output 1000 dt (no limit in
  /// practice: steps go as far as the tolerance allows, across layers; the
  /// cap only keeps the proposal finite where the error estimate vanishes,
  /// a uniform field), else dt
  double MaximumStep = 0.0;
  int MaximumSubStepsPerLayer = 100000; ///< cap on sub-steps per layer of length dt
  /// DOPRI5: steps across layer times, each advance's end by dense output
  /// (up to AdvanceState::Horizon). false: each advance lands on its end
  /// time, steps at most dt unless MaximumStep says otherwise (the method
  /// before dense output; the filter's choice for sampled fields, whose
  /// trilinear interpolation has kinks at every cell face that the error
  /// estimate misses on steps across many cells).
  bool DenseOutput = true;
  /// dt of one layer (the builder sets it to BuilderOptions::TimeStep); the
  /// sub-step options above count per layer of this length. <= 0: one layer
  /// is the whole advance.
  double TimeStep = DefaultTimeStep;
  /// The release time t0 of S0 (the builder sets it to
  /// BuilderOptions::StartTime): particles start there, and the images of
  /// the density scale are taken at t0 + TimeStep.
  double StartTime = 0.0;
  /// Size of the field (its diagonal), length units; > 0: a boundary crossing
  /// counts as found only once the failing step is also short in space
  /// (below 1e-9 of it), not only in time. 0: in time only.
  double LengthScale = 0.0;
};

/// Event counts, summed over particles (thread-local, then reduced).
struct IntegratorCounters
{
  std::int64_t Evaluations = 0;   ///< velocity samples
  std::int64_t Steps = 0;         ///< accepted sub-steps
  std::int64_t Rejected = 0;      ///< sub-steps rejected by the error control
  std::int64_t ForcedMinimum = 0; ///< sub-steps accepted at the minimum step with error > tolerance
  std::int64_t BoundaryRetries = 0; ///< sub-steps retried because a stage left the domain / met NaN
  std::int64_t StabilityLimited = 0; ///< RK4 sub-steps rejected as unstable (h |dv|/|dx| > 2.5)

  IntegratorCounters& operator+=(const IntegratorCounters& o)
  {
    this->Evaluations += o.Evaluations;
    this->Steps += o.Steps;
    this->Rejected += o.Rejected;
    this->ForcedMinimum += o.ForcedMinimum;
    this->BoundaryRetries += o.BoundaryRetries;
    this->StabilityLimited += o.StabilityLimited;
    return *this;
  }
};

/// Advance p from p.T to exactly tEnd (>= p.T) in field f. A particle that is
/// not Active is left alone.
FLOWVOLUMESFILTERS_EXPORT void Advance(const Field& f, FieldCache& cache,
  const IntegratorOptions& opt, Particle& p, double tEnd, IntegratorCounters& counters);

/// The loop state of an advance in progress (see AdvanceResumable).
struct AdvanceState
{
  bool Started = false;
  double HNominal = 0.0, HMin = 0.0, HMax = 0.0;
  double FailAt = 0.0;
  double SubSteps = 0.0, MaxSubSteps = 0.0;
  double Tiny = 0.0;
  double HBase = 0.0;          ///< RK4: the nominal step dt / SubSteps
  double LimitedProduct = 0.0; ///< RK4: h rho of the last step limited as unstable
  SampleStatus FailStatus = SampleStatus::Ok;
  /// Sub-steps one call may take before it returns false with Yielded set
  /// (at a step boundary: calling again goes on exactly); 0: no limit.
  int Budget = 0;
  bool Yielded = false;
  /// DOPRI5: the latest time a step may reach (set before the first call):
  /// a step that would pass it ends there exactly. Below t_end, or without
  /// IntegratorOptions::DenseOutput: t_end (each advance lands on t_end).
  /// Default: no limit.
  double Horizon = HUGE_VAL;
};

/// Advance, resumable: when f answers a sample SampleStatus::Pending, the
/// trial step is abandoned and false returned, with p and state as they were
/// before that step (p.V excepted while !p.HasV); calling again with the same
/// p and state, once the field can answer, replays the step (the cache's
/// BeginStep marks each trial) and goes on. The arithmetic is Advance's, so
/// the same answers give the same particle, bit for bit. Returns true when
/// done. Counters count every call's work (replays included).
FLOWVOLUMESFILTERS_EXPORT bool AdvanceResumable(const Field& f, FieldCache& cache,
  const IntegratorOptions& opt, Particle& p, double tEnd, IntegratorCounters& counters,
  AdvanceState& state);

} // namespace flowvolumes

#endif
