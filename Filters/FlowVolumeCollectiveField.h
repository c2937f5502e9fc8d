// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCollectiveField.h
 * @brief A field distributed over the ranks of a parallel run, sampled collectively.
 *
 * Each rank holds a piece of the field (its local Field). Every rank runs the
 * same builder on the same replicated front, so every rank asks for the same
 * samples in the same order; CollectiveField::SampleMany samples on each rank
 * the points inside its piece and exchanges the answers (two all-reduces), so
 * every rank gets every sample. A point inside several pieces (on a shared
 * face) is answered by the lowest such rank; a point inside none is Outside.
 * The answer is the one the whole field gives, bit for bit away from shared
 * faces, so the flow volume is the serial one.
 *
 * No VTK type appears here: the exchange goes through Communicator, which the
 * filter implements with vtkMultiProcessController.
 */
#ifndef FlowVolumeCollectiveField_h
#define FlowVolumeCollectiveField_h

#include "FlowVolumeField.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flowvolumes
{

/// The collective operations CollectiveField needs (all ranks call them
/// together, with the same n).
class Communicator
{
public:
  virtual ~Communicator() = default;
  virtual int GetRank() const = 0;
  virtual int GetSize() const = 0;
  /// Element-wise minimum over the ranks, in place.
  virtual void AllReduceMin(int* values, std::size_t n) = 0;
  virtual void AllReduceMin(double* values, std::size_t n) = 0;
  /// Element-wise sum over the ranks, in place.
  virtual void AllReduceSum(double* values, std::size_t n) = 0;
};

/// Traffic of a CollectiveField, on this rank.
struct CollectiveCounters
{
  std::int64_t Exchanges = 0;    ///< SampleMany calls
  std::int64_t Reductions = 0;   ///< all-reduces (1 to 4 per exchange)
  std::int64_t Points = 0;       ///< points asked for, summed over the exchanges
  std::int64_t FirstTry = 0;     ///< of which answered by the rank that answered them last
  std::int64_t LocalSamples = 0; ///< samples this rank found inside its piece
  std::int64_t Bytes = 0;        ///< all-reduce payload sent by this rank
};

class FLOWVOLUMESFILTERS_EXPORT CollectiveField : public Field
{
public:
  /// local: this rank's piece (nullptr: none); bounds: of the whole field.
  CollectiveField(const Field* local, Communicator& comm, const double bounds[6]);

  std::unique_ptr<FieldCache> NewCache() const override;
  /// Collective: SampleMany of one point.
  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache& cache) const override;
  /// Collective: every rank calls it with the same points.
  void SampleMany(std::size_t n, const double* x, const double* t, double* v, SampleStatus* status,
    FieldCache& cache, long long* hints = nullptr, int* pieces = nullptr) const override;
  bool IsCollective() const override { return true; }
  void GetBounds(double bounds[6]) const override;

  const CollectiveCounters& GetCounters() const { return this->Counters; }

private:
  /// Sample x[ids] at t[ids] in the local piece (threaded); claims per point.
  void SampleLocal(const std::vector<std::size_t>& ids, const double* x, const double* t,
    std::vector<double>& v, std::vector<SampleStatus>& status, std::vector<double>& claim,
    FieldCache& cache, long long* hints) const;

  const Field* Local;
  Communicator& Comm;
  double Bounds[6];
  mutable CollectiveCounters Counters;
};

} // namespace flowvolumes

#endif
