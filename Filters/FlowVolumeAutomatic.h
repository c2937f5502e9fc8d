// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeAutomatic.h
 * @brief Scales taken from the field: the automatic time step and number of
 * steps, and a seed centre moved out of solid or still regions into the
 * flow.
 *
 * A time step of 0.05 is meaningful for a field of size 1 and speed 1 only:
 * real data comes in any units. The filter's defaults (TimeStep 0,
 * NumberOfSteps 0: automatic) take their scales from the field instead:
 *
 *  - the speed U near the seed: the median of |v| at the seed's points and
 *    along short probe paths from the seed's centre, downstream, upstream or
 *    both as the flow volume goes (ProbeSpeed; a robust local speed: the
 *    median of the whole field misleads where most of it is still or fast);
 *  - the time step dt = StepFraction x D / U (D: the field's bounding-box
 *    diagonal), so that the seed moves about StepFraction of the domain per
 *    step;
 *  - the number of steps N = ceil(D / (U dt)), enough to cross the domain
 *    at that speed (1 / StepFraction with an automatic dt).
 *
 * A field survey (a lattice over the bounds) gives the field's speed scale
 * (the 90th percentile of its non-zero speeds) and the candidates for a seed centre in the flow
 * (PlaceInFlow). Everything here samples the field with the same calls on
 * every rank, so collective fields work. Every function samples at one
 * time, its `time` argument (default 0): an unsteady field is surveyed and
 * probed at the start time t0 of the flow volume (BuilderOptions::StartTime);
 * a steady field ignores it (time 0 makes the very calls made before time
 * existed). VTK-free; not wrapped.
 */
#ifndef FlowVolumeAutomatic_h
#define FlowVolumeAutomatic_h

#include "FlowVolumeField.h"
#include "FlowVolumeIntegrator.h" // for IntegratorOptions
#include "FlowVolumeRun.h"        // for Direction
#include "FlowVolumeSeed.h"       // for SeedSurface

#include <string>
#include <vector>

namespace flowvolumes
{

/// Samples of a field on a lattice of its bounds.
struct FieldSurvey
{
  std::vector<double> Points; ///< xyz of the lattice points inside the field, finite v
  std::vector<double> Speeds; ///< |v| there
  double Speed90 = 0.0;       ///< the 90th percentile of the non-zero Speeds; 0 without any
};

/// The field sampled at the n^3 cell centres of a lattice over its bounds
/// at `time` (one SampleMany call).
FieldSurvey SurveyField(const Field& field, int n, double time = 0.0);

/// Whether the field holds x at `time` with a speed of at least
/// minimumSpeed (and the speed found there).
bool InFlow(
  const Field& field, const double x[3], double minimumSpeed, double& speed, double time = 0.0);

/**
 * The centre for a seed asked at `centre`: itself when the field holds it
 * with a speed of at least minimumSpeed, else the nearest survey point that
 * does (ties: the first in lattice order). False when none does.
 */
bool PlaceInFlow(const Field& field, const FieldSurvey& survey, const double centre[3],
  double minimumSpeed, double placed[3], double time = 0.0);

/**
 * The filter's MoveSeedIntoFlow: when `centre` is outside the field or
 * where the speed is under 1% of the field's typical speed (Speed90 of a
 * 24^3 survey), it is moved to the nearest survey point in the flow
 * (PlaceInFlow) and the warning that says so is returned; "" when it stays
 * (in the flow, or nowhere to go: the seed then says why it fails).
 */
std::string MoveIntoFlow(const Field& field, double centre[3], double time = 0.0);

/**
 * The median speed at the seed's points (at most 4096 of them, evenly
 * strided) and along probe paths from x0: steps of length h along the unit
 * velocity (midpoint rule, so the path needs no time step), `steps` at
 * most, downstream for Forward, upstream for Backward, both for Both; a
 * path ends where the field ends or the velocity is zero or not finite.
 * samples: how many speeds the median is of. 0 when there are none.
 */
double ProbeSpeed(const Field& field, const SeedSurface& seed, const double x0[3], double h,
  int steps, Direction direction, int& samples, double time = 0.0);

/// What the automatic scales chose.
struct AutomaticScales
{
  double TimeStep = 0.0;
  int NumberOfSteps = 0;
  double Speed = 0.0; ///< the probe's median speed (0 when not probed)
  int Samples = 0;    ///< the speeds it is the median of
};

/// The upper bound of an automatic number of steps.
constexpr int MaximumAutomaticSteps = 10000;

/**
 * Fills in scales.TimeStep and scales.NumberOfSteps where they are 0 (see
 * the file's documentation; others are kept): U from ProbeSpeed about the
 * seed's centroid (`fallback` when it has none) with h = fraction x
 * diagonal / 4 and 40 steps. Returns why no scale could be chosen (no speed
 * near the seed), "" else.
 */
std::string ChooseScales(const Field& field, const SeedSurface& seed, const double fallback[3],
  double diagonal, double fraction, Direction direction, AutomaticScales& scales,
  double time = 0.0);

/**
 * A path volume of a field known only up to `span` after its release (a
 * time series, or an analytic source's time interval): where the scales
 * were chosen automatically (timeStepChosen: TimeStep was 0; stepsChosen:
 * NumberOfSteps was 0) and NumberOfSteps x TimeStep runs past span, they
 * are shortened to end there: TimeStep = span / NumberOfSteps when the
 * time step was chosen, else NumberOfSteps = the whole steps that fit (at
 * least 1). Scales typed in are kept (the path volume then ends at the
 * last time step, warned). Returns the note for the user ("" when nothing
 * changed).
 */
std::string FitScalesToTime(
  AutomaticScales& scales, bool timeStepChosen, bool stepsChosen, double span);

/**
 * Times that double precision cannot step through: the layers t0 + n dt
 * (n up to scales.NumberOfSteps) need dt to be at least 1e-12 of the
 * largest |t| among them (the integrator's round-off scale of time, which
 * also locates boundary crossings); below it t0 + dt may round to t0 and no
 * particle advances. Returns the error naming the cause and what helps, ""
 * when the time step is resolved.
 */
std::string TimeResolutionError(const AutomaticScales& scales, double startTime);

/**
 * A seed tiny against the field: the DOPRI5 tolerances (scaled by the
 * field's LengthScale) are then over 1% of the seed's longest edge, and its
 * flow volume would be integration noise (inverted tets). The warning that
 * says so and what helps; "" when the seed is large enough or the method is
 * RK4.
 */
std::string TinySeedWarning(const IntegratorOptions& integrator, double seedEdge);

/// The area-weighted centroid of the seed's triangles (their mean point
/// when they have no area); false when there is none.
bool SeedCentroid(const SeedSurface& seed, double centroid[3]);

/// The largest extent of the seed's points along x, y or z (its bounding box's
/// longest side); 0 without points.
double SeedExtent(const SeedSurface& seed);

} // namespace flowvolumes

#endif
