// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeParallel.h
 * @brief The filter's MPI glue: the communicator the core samples through,
 * and the agreements every rank takes part in before any of them returns.
 *
 * A parallel run (pvbatch or pvserver on several ranks) must leave no rank
 * behind in a collective operation: every decision that may differ between
 * ranks (an error found in one rank's piece, a seed that only some ranks
 * hold) is agreed on first, with the same calls on every rank in the same
 * order, and the result is the same on every rank:
 *
 *  - AgreeOnError: the message of the lowest rank that failed, on every
 *    rank (an all-reduce and a broadcast);
 *  - MakeSeedWhole: a seed source whose pieces differ between the ranks (a
 *    seed distributed by a parallel filter upstream, or held by one rank
 *    only) is gathered into the whole seed on every rank; identical copies
 *    are left as they are (one all-reduce when they agree).
 *
 * With no controller, or one process, every function returns the local
 * answer without communicating.
 */
#ifndef FlowVolumeParallel_h
#define FlowVolumeParallel_h

#include "FlowVolumeBuilder.h" // for SeedSurface
#include "FlowVolumeCollectiveField.h" // for Communicator

#include <string>

class vtkMultiProcessController;

namespace flowvolumes
{

/// Communicator on a vtkMultiProcessController.
class ControllerCommunicator : public Communicator
{
public:
  explicit ControllerCommunicator(vtkMultiProcessController* c)
    : C(c)
  {
  }
  int GetRank() const override;
  int GetSize() const override;
  void AllReduceMin(int* values, std::size_t n) override;
  void AllReduceMin(double* values, std::size_t n) override;
  void AllReduceSum(double* values, std::size_t n) override;

private:
  vtkMultiProcessController* C;
};

/// Whether ctrl runs more than one process.
bool IsParallel(vtkMultiProcessController* ctrl);

/// The error of the lowest rank whose `mine` is not empty, on every rank;
/// prefixed with "rank k: " when not every rank failed; "" when none did.
/// Collective.
std::string AgreeOnError(vtkMultiProcessController* ctrl, const std::string& mine);

/// The number of ranks for which `mine` is true. Collective.
int CountRanks(vtkMultiProcessController* ctrl, bool mine);

/// Element-wise minimum and maximum of values[n] over the ranks. Collective.
void AllMinMax(vtkMultiProcessController* ctrl, const double* values, int n, double* lo, double* hi);

/**
 * Make seed the whole seed on every rank. When every rank holds the same
 * seed (compared by a hash of its points and triangles) nothing changes;
 * otherwise the pieces are gathered in rank order, points with identical
 * coordinates merged and repeated triangles dropped, so a seed split over
 * the ranks, held by some ranks only, or replicated on some and missing on
 * others becomes the same whole seed everywhere. Returns whether the pieces
 * differed. Collective.
 */
bool MakeSeedWhole(vtkMultiProcessController* ctrl, SeedSurface& seed);

} // namespace flowvolumes

#endif
