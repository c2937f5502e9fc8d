// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFilterStreak.h
 * @brief vtkFlowVolumeFilter::StreakState: the streak volume the filter
 * keeps between executions (FlowVolumeFilterStreak.cxx), what it was built
 * with, and the plan of the frame in progress. Private to the filter's
 * sources. Not wrapped.
 */
#ifndef FlowVolumeFilterStreak_h
#define FlowVolumeFilterStreak_h

#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeAutomatic.h"
#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeSeed.h"
#include "FlowVolumeStreakSession.h"

#include <vtkType.h>

#include <cstdint>
#include <limits>

/// The streak volume kept between frames.
struct vtkFlowVolumeFilter::StreakState
{
  flowvolumes::StreakSession Session;
  /// What the kept streak volume was built with: the filter's and the
  /// input's modification keys, and (for a walked time series, whose later
  /// frames do not read the step at StartTime again) its seed, scales,
  /// options and seed normal.
  bool Valid = false;
  vtkMTimeType FilterTime = 0;
  unsigned long long Key = 0;
  flowvolumes::SeedSurface Seed;
  flowvolumes::AutomaticScales Scales;
  flowvolumes::BuilderOptions Options;
  double NormalUsed[3] = { 0, 0, 0 };

  // The frame in progress (PlanStreakFrame).
  double Target = std::numeric_limits<double>::quiet_NaN(); ///< view time asked (NaN: none)
  bool Advance = false;                                     ///< advances the kept streak volume
  double WalkStart = 0;            ///< the earliest time the field must answer
  bool Rebuilt = false;            ///< the frame rebuilt (some Update of it did)
  std::int64_t FrameStartWork = 0; ///< particle advances before the frame
  std::int64_t Frames = 0;         ///< frames written since construction
};

#endif
