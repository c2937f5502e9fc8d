// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeTemporalField.h
 * @brief A time series of steady snapshot fields as one unsteady field
 * v(x, t), linearly interpolated in time between consecutive snapshots (as
 * vtkParticleTracerBase / vtkTemporalInterpolatedVelocityField do), with at
 * most a few snapshots held at once: a window that moves forward in time.
 *
 * Core: no VTK types. The filter walks the input's time steps in order
 * (FlowVolumeTimeWalk.h), adds each step's field here and advances the build
 * only as far as the window reaches, so the builder never asks outside it.
 * A time outside the held interval is answered with the nearest snapshot
 * (constant extrapolation) and counted (GetOutsideSamples): the filter never
 * asks there, and a test checks the count stays 0.
 *
 * Also here: FrozenField, an unsteady field seen at one time (a flow volume
 * of an unsteady field: the field at that time taken as steady).
 */
#ifndef FlowVolumeTemporalField_h
#define FlowVolumeTemporalField_h

#include "FlowVolumeField.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace flowvolumes
{

/**
 * @class TemporalField
 * @brief v(x, t) = (1 - s) v_a(x) + s v_b(x), s = (t - t_a) / (t_b - t_a),
 * between the held snapshots a, b with t_a <= t <= t_b.
 *
 * A point is Outside (Invalid) when either snapshot of its interval says
 * so. Each snapshot is sampled on its own: the snapshots may be different
 * meshes (a moving or remeshed series), each located independently; a point
 * outside one of them leaves the field. Bounds: those of the first snapshot
 * added. Thread-safe for sampling with one cache per thread; Add and the
 * queries are not (call them between advections).
 *
 * Collective snapshots (a time series split over the ranks, each step's
 * pieces sampled collectively: CollectiveField): either all snapshots are
 * collective or none. Then the field is collective too, and SampleMany
 * samples every snapshot collectively (one exchange per snapshot), so a
 * point answered by one rank's piece at t_a and another's at t_b (the
 * pieces of a moving or remeshed series change between the steps) is
 * interpolated between the answers of the whole field.
 */
class FLOWVOLUMESFILTERS_EXPORT TemporalField : public Field
{
public:
  /// The most snapshots a TemporalField holds at once.
  static constexpr int MaximumCapacity = 3;

  /// capacity: snapshots held (2 or 3, clamped to [2, MaximumCapacity]).
  explicit TemporalField(int capacity = 2);
  ~TemporalField() override;

  /**
   * Add the snapshot of time t, later than every held one; the oldest
   * snapshots beyond the capacity are released. snapshot must be steady,
   * and collective when the first one added was (see above). Returns an
   * error ("" when none): t not finite or not after the last one, a null or
   * unsteady snapshot, a mix of collective and local snapshots.
   */
  std::string Add(double t, std::shared_ptr<const Field> snapshot);

  /// Snapshots held now; the most held at once since construction.
  int GetNumberOfSnapshots() const { return static_cast<int>(this->Snapshots.size()); }
  int GetPeakSnapshots() const { return this->Peak; }
  /// Snapshots added in all.
  std::int64_t GetSnapshotsAdded() const { return this->Added; }
  /// The interval answered exactly: the first and last held times (0 when empty).
  double GetFirstTime() const;
  double GetLastTime() const;
  /// Samples asked outside [GetFirstTime(), GetLastTime()] (answered by the
  /// nearest snapshot).
  std::int64_t GetOutsideSamples() const { return this->Outside.load(); }

  /// Snapshot fields alive in all TemporalFields of the process (a test's
  /// check of the memory bound).
  static int GetLiveSnapshots();

  std::unique_ptr<FieldCache> NewCache() const override;
  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache& cache) const override;
  /// Local snapshots: Sample point by point. Collective ones: every rank
  /// calls it with the same points; each snapshot is sampled once for all.
  void SampleMany(std::size_t n, const double* x, const double* t, double* v, SampleStatus* status,
    FieldCache& cache, long long* hints = nullptr, int* pieces = nullptr) const override;
  bool IsSteady() const override { return false; }
  bool IsCollective() const override { return this->Collective; }
  void GetBounds(double bounds[6]) const override;

private:
  struct Snapshot
  {
    double Time;
    std::shared_ptr<const Field> F;
    std::uint64_t Id; ///< unique over the process: caches follow the snapshots by it
  };
  /// The snapshots interval of a time: first and last index (equal: one
  /// snapshot answers); counts a time outside the held ones.
  void Interval(double t, std::size_t& a, std::size_t& b) const;
  std::vector<Snapshot> Snapshots;
  bool Collective = false; ///< the snapshots are collective
  int Capacity;
  int Peak = 0;
  std::int64_t Added = 0;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  mutable std::atomic<std::int64_t> Outside{ 0 };
};

/**
 * @class FrozenField
 * @brief An unsteady field taken as steady at one time: v(x, T) for every t.
 */
class FrozenField : public Field
{
public:
  /// field must outlive this one.
  FrozenField(const Field& field, double time)
    : Source(field)
    , Time(time)
  {
  }
  std::unique_ptr<FieldCache> NewCache() const override { return this->Source.NewCache(); }
  SampleStatus Sample(const double x[3], double, double v[3], FieldCache& cache) const override
  {
    return this->Source.Sample(x, this->Time, v, cache);
  }
  void SampleMany(std::size_t n, const double* x, const double*, double* v, SampleStatus* status,
    FieldCache& cache, long long* hints = nullptr, int* pieces = nullptr) const override
  {
    const std::vector<double> t(n, this->Time);
    this->Source.SampleMany(n, x, t.data(), v, status, cache, hints, pieces);
  }
  bool IsCollective() const override { return this->Source.IsCollective(); }
  void GetBounds(double bounds[6]) const override { this->Source.GetBounds(bounds); }

private:
  const Field& Source;
  double Time;
};

} // namespace flowvolumes

#endif
