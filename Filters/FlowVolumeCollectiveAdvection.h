// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCollectiveAdvection.h
 * @brief Advection in a collective field (FlowVolumeCollectiveField.h), in
 * lockstep over the ranks of a parallel run.
 *
 * Every rank holds the same particles and runs the same rounds. In a round
 * every particle runs the integrator (AdvanceResumable) on a replay field
 * that answers from the samples fetched for it so far; the first sample it
 * lacks is answered Pending, which abandons the trial step. The points of
 * all waiting particles are then fetched in one collective SampleMany, and
 * the next round replays each particle's step with one answer more. The
 * answers are the serial samples, so the particles end where the serial run
 * puts them, with the same counts (replayed samples are not counted twice).
 */
#ifndef FlowVolumeCollectiveAdvection_h
#define FlowVolumeCollectiveAdvection_h

#include "FlowVolumeField.h"
#include "FlowVolumeIntegrator.h"

#include <functional>
#include <vector>

namespace flowvolumes
{

/// Advance particles[ids] to tEnd in the collective field, in lockstep (see
/// above), DOPRI5's steps reaching at most horizon (AdvanceState::Horizon);
/// cache: the field's cache of the collective samples. progress is
/// called every 64 rounds (the same rounds on every rank) with the fraction
/// of the particles done; it may throw to abort (every rank together).
void AdvanceCollective(const Field& field, FieldCache& cache, const IntegratorOptions& options,
  std::vector<Particle>& particles, const std::vector<int>& ids, double tEnd, double horizon,
  IntegratorCounters& counters, const std::function<void(double)>& progress);

} // namespace flowvolumes

#endif
