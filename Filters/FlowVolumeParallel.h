// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeParallel.h
 * @brief The filter's MPI glue: the communicator the core samples through,
 * and the collective questions of one run (ParallelContext), agreed on by
 * every rank before any of them returns.
 *
 * A parallel run (pvbatch or pvserver on several ranks) must leave no rank
 * behind in a collective operation: every decision that may differ between
 * ranks (an error found in one rank's piece, a seed that only some ranks
 * hold) is agreed on first, with the same calls on every rank in the same
 * order, and the result is the same on every rank:
 *
 *  - ParallelContext::AgreeOnError: the message of the lowest rank that
 *    failed, on every rank (an all-reduce and a broadcast);
 *  - ParallelContext::MakeSeedWhole: a seed source whose pieces differ
 *    between the ranks (a seed distributed by a parallel filter upstream, or
 *    held by one rank only) is gathered into the whole seed on every rank;
 *    identical copies are left as they are (one all-reduce when they agree).
 *
 * With no controller, or one process, every question returns the local
 * answer without communicating.
 */
#ifndef FlowVolumeParallel_h
#define FlowVolumeParallel_h

#include "FlowVolumeCollectiveField.h" // for Communicator
#include "FlowVolumeDataSetField.h"    // for DataSetFieldInfo
#include "FlowVolumeSeed.h"            // for SeedSurface

#include <memory>
#include <string>

class vtkMultiProcessController;

namespace flowvolumes
{

/// Communicator on a vtkMultiProcessController (the exchanges of a
/// CollectiveField).
class ControllerCommunicator : public Communicator
{
public:
  explicit ControllerCommunicator(vtkMultiProcessController* controller)
    : Controller(controller)
  {
  }
  int GetRank() const override;
  int GetSize() const override;
  void AllReduceMin(int* values, std::size_t n) override;
  void AllReduceMin(double* values, std::size_t n) override;
  void AllReduceSum(double* values, std::size_t n) override;

private:
  vtkMultiProcessController* Controller;
};

/**
 * @class ParallelContext
 * @brief The ranks of one execution of the filter and the collective
 * questions it asks them, in the manner of vtkPStreamTracer's controller:
 * the filter asks a question ("does any rank abort?", "how many ranks hold a
 * piece?", "which error, if any?") and never packs a buffer itself.
 *
 * Every question is collective when IsParallel(): every rank must ask it, in
 * the same order, and every rank gets the same answer. With no controller,
 * or one process, each returns the local answer without communicating.
 *
 * A CollectiveField made by SampleCollectively exchanges its samples through
 * the context's communicator: the context must outlive it.
 */
class ParallelContext
{
public:
  /// controller: the global controller of the run (nullptr: serial).
  explicit ParallelContext(vtkMultiProcessController* controller);
  ParallelContext(const ParallelContext&) = delete;
  ParallelContext& operator=(const ParallelContext&) = delete;

  /// Whether the controller runs more than one process.
  bool IsParallel() const;
  /// This process among the controller's (0 without a controller).
  int GetRank() const;
  /// The controller's processes (1 without a controller).
  int GetSize() const;

  /// The error of the lowest rank whose `mine` is not empty, on every rank;
  /// prefixed with "rank k: " when not every rank failed; "" when none did.
  /// One all-reduce, and two broadcasts when some rank failed.
  std::string AgreeOnError(const std::string& mine) const;

  /// The number of ranks for which `mine` is true (one all-reduce).
  int Count(bool mine) const;

  /// Whether `mine` is true on any rank (one all-reduce): for an abort that
  /// every rank takes together.
  bool Any(bool mine) const;

  /**
   * The counts of the whole field distributed over the ranks: piece's
   * Vectors, NonFiniteVectors, FlatBlocks and DisagreeingBlockPairs summed
   * over the ranks (one all-reduce); the rest (array name, reasons) is this
   * rank's.
   */
  DataSetFieldInfo WholeFieldInfo(const DataSetFieldInfo& piece) const;

  /**
   * The field that samples the field distributed over the ranks: piece is
   * this rank's part (nullptr: none, it adds an empty box to the bounds);
   * its bounds are the least minimum and the largest maximum of the pieces'
   * bounds (one all-reduce). Its samples are collective (CollectiveField).
   */
  std::unique_ptr<CollectiveField> SampleCollectively(const Field* piece);

  /**
   * Make seed the whole seed on every rank. When every rank holds the same
   * seed (compared by a hash of its points and triangles) nothing changes;
   * otherwise the pieces are gathered in rank order, points with identical
   * coordinates merged and repeated triangles dropped, so a seed split over
   * the ranks, held by some ranks only, or replicated on some and missing
   * on others becomes the same whole seed everywhere. Returns whether the
   * pieces differed.
   */
  bool MakeSeedWhole(SeedSurface& seed) const;

private:
  /// Element-wise minimum and maximum of values[n] over the ranks.
  void AllMinMax(const double* values, int n, double* lo, double* hi) const;

  vtkMultiProcessController* Controller;
  ControllerCommunicator Communicator;
};

} // namespace flowvolumes

#endif
