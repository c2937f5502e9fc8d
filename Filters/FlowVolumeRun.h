// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeRun.h
 * @brief One build as the filter runs it: the builder on the configured
 * threads, downstream, upstream or both (FlowVolumeDirection.h), with one
 * progress over the runs.
 */
#ifndef FlowVolumeRun_h
#define FlowVolumeRun_h

#include "FlowVolumeBuilder.h"

#include <string>

namespace flowvolumes
{

/// Which side of the seed: downstream (t >= 0), upstream (t <= 0) or both
/// (the filter's IntegrationDirection).
enum class Direction
{
  Forward = 0,
  Backward = 1,
  Both = 2
};

/**
 * Runs Builder::Run on `threads` threads (0: all cores, 1: one; VTK's
 * Sequential backend does not thread, so with threads != 1 the STDThread
 * backend is used instead unless VTK_SMP_BACKEND_IN_USE names one), in
 * `direction`: upstream runs build in the reversed field and their output
 * is made upstream (MakeUpstream); with both, the upstream volume is
 * appended to the downstream one and its message lines are prefixed
 * "upstream: ". progress gets the fraction of all runs.
 */
Builder::Result RunBuild(const Field& field, const SeedSurface& seed, const BuilderOptions& options,
  Direction direction, int threads, const Builder::ProgressFunction& progress, BuilderOutput& out,
  std::string& message);

} // namespace flowvolumes

#endif
