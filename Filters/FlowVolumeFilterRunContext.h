// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFilterRunContext.h
 * @brief vtkFlowVolumeFilter::RunContext: what one execution of the filter
 * carries from step to step (vtkFlowVolumeFilter.cxx), and, for a path
 * volume walked over the input's time steps, from pass to pass
 * (FlowVolumeFilterTime.cxx). Private to the filter's sources. Not wrapped.
 */
#ifndef FlowVolumeFilterRunContext_h
#define FlowVolumeFilterRunContext_h

#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeAutomatic.h"
#include "FlowVolumeBuilder.h"
#include "FlowVolumeCollectiveField.h"
#include "FlowVolumeParallel.h"
#include "FlowVolumePreparedField.h"
#include "FlowVolumeTemporalField.h"

#include <memory>
#include <string>
#include <vector>

class vtkMultiProcessController;

namespace flowvolumes
{
struct TimeStepField;
}

/// What one execution carries from step to step.
struct vtkFlowVolumeFilter::RunContext
{
  explicit RunContext(vtkMultiProcessController* controller)
    : Parallel(controller)
  {
  }
  /// The ranks, and the collective questions asked of them all (it
  /// outlives CollectiveField, which exchanges through it).
  flowvolumes::ParallelContext Parallel;
  bool Collective = false; ///< several ranks hold pieces: sampled collectively
  bool Idle = false;       ///< another rank holds the whole field and works alone
  int Rank = 0;            ///< this rank's share of the tets: its rank in a collective run; 0 else
  int Ranks = 1;           ///< the shares: the ranks in a collective run; 1 else
  bool Speak = true;       ///< warnings about the whole run: once (rank 0)
  std::string Phase;       ///< what is being done (for an out-of-memory error)
  flowvolumes::SeedSurface Seed;       ///< the seed as read or made (the builder checks it)
  std::int64_t SkippedCells = 0;       ///< seed-source cells with fewer than 3 points
  double NormalUsed[3] = { 0, 0, 0 };  ///< the disk's normal (field data "SeedNormal")
  flowvolumes::Field* Field = nullptr; ///< the field the builder samples (local or collective)
  std::unique_ptr<flowvolumes::CollectiveField> CollectiveField; ///< in a collective run
  flowvolumes::DataSetFieldInfo
    Info; ///< what the field adapter found (whole field when collective)
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; ///< the field's bounds (whole field)
  double Diagonal = 0.0;                   ///< their diagonal, the length scale of the checks
  flowvolumes::AutomaticScales Scales;     ///< the time step and steps used

  // Time (FlowVolumeFilterTime.cxx).
  /// The preparation of the field sampled (the filter's InputField, or the
  /// first time step's of a path volume walked over time steps).
  flowvolumes::PreparedField* Prepared = nullptr;
  flowvolumes::SlabInfo Slab; ///< what SlabThickness did (of Prepared)
  /// An unsteady field (an analytic one) taken at the input's time for a
  /// flow volume.
  std::unique_ptr<flowvolumes::FrozenField> Frozen;
  double StartTime = 0.0;  ///< t0 of the build (0 for a flow volume of a steady field)
  bool PathVolume = false; ///< VolumeType PATH_VOLUME in an unsteady field
  bool Windowed = false;   ///< walked over time steps (BuilderOptions::Windowed)
  /// The walk: the time steps' fields interpolated, the build that goes on
  /// with each, its options and output, whether this rank holds a piece.
  std::unique_ptr<flowvolumes::TemporalField> Temporal;
  std::shared_ptr<flowvolumes::TimeStepField> FirstStep;
  /// The step read last, held (HoldTimeStep) once every rank agreed on it.
  std::shared_ptr<flowvolumes::TimeStepField> Pending;
  double PendingTime = 0.0;
  bool PendingPiece = false;
  /// Collective walk: each step's pieces sampled across the ranks (kept for
  /// their traffic; each step's field is released with the step) and the
  /// sum of their traffic with the first step's (field data).
  std::vector<std::unique_ptr<flowvolumes::CollectiveField>> StepFields;
  flowvolumes::CollectiveCounters Traffic;
  std::unique_ptr<flowvolumes::BuildSession> Session;
  std::unique_ptr<flowvolumes::BuilderOptions> Options;
  flowvolumes::BuilderOutput Out;
  bool HasPiece = false;
  bool Aborted = false;     ///< the walk's build was aborted (no output, no error)
  bool SeriesEnded = false; ///< the last time step came before the last layer
  bool Started = false;     ///< the session has made S0 (with the second step)
  int LayersDone = 0;       ///< layers of the finished walk

  // Streak volumes (FlowVolumeFilterStreak.cxx).
  bool StreakVolume = false; ///< VolumeType STREAK_VOLUME
  /// A walked frame that advances the kept streak volume: the seed, the
  /// scales and the options are those it was built with (not made again).
  bool ReuseStreak = false;
  double ViewTime = 0.0; ///< the time the frame shows (after the clamps)
  /// The walk's TemporalField seen with its ends rounded (the field sampled).
  std::unique_ptr<flowvolumes::Field> Rounded;

  /// In a collective run, the first rank's error on every rank (the ranks
  /// must not part before a collective step); else error as it is.
  std::string Agree(const std::string& error) const
  {
    return this->Collective ? this->Parallel.AgreeOnError(error) : error;
  }
};

#endif
