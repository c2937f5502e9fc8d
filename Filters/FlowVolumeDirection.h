// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeDirection.h
 * @brief Upstream flow volumes: integration backward in time, and the two
 * directions joined.
 *
 * A flow volume upstream of the seed is the region the smoke came from:
 * the seed advected in negative time, dx/dt = v(x, t) for t from t0 down to
 * t0 - T. It is built as the flow volume of the reversed field
 * -v(x, 2 t0 - s) forward in s from t0 (the same integrator, refinement and
 * tetrahedra), and its point times and step indices are then given negative
 * signs: a point of S_n upstream has time -n dt and step index -n. Both
 * directions join the two volumes at S0 (the seed's points appear in each).
 */
#ifndef FlowVolumeDirection_h
#define FlowVolumeDirection_h

#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeField.h"

namespace flowvolumes
{

/**
 * @class ReversedField
 * @brief The field -v(x, 2 t0 - s) of a field v(x, t): integrating it
 * forward in s from t0 is integrating v backward in t from t0 (the mirror
 * time). Every call goes to the forward field (its caches, its collective
 * sampling, its bounds); the velocities change sign and the times are
 * mirrored at t0.
 */
class ReversedField : public Field
{
public:
  /// forward must outlive this field; mirror: t0, where both times meet.
  explicit ReversedField(const Field& forward, double mirror = 0.0)
    : Forward(forward)
    , Mirror(mirror)
  {
  }
  std::unique_ptr<FieldCache> NewCache() const override { return this->Forward.NewCache(); }
  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache& cache) const override;
  void SampleMany(std::size_t n, const double* x, const double* t, double* v, SampleStatus* status,
    FieldCache& cache, long long* hints = nullptr, int* pieces = nullptr) const override;
  bool IsCollective() const override { return this->Forward.IsCollective(); }
  bool IsSteady() const override { return this->Forward.IsSteady(); }
  void GetBounds(double bounds[6]) const override { this->Forward.GetBounds(bounds); }

private:
  /// The forward field's time of the reversed field's time s.
  double ForwardTime(double s) const { return 2.0 * this->Mirror - s; }

  const Field& Forward;
  double Mirror;
};

/// The output of a build in the reversed field as the upstream flow volume:
/// point times -t, point and cell step indices -n.
void MakeUpstream(BuilderOutput& out);

/// Appends the tetrahedra, points and arrays of `more` to `out` (its point
/// ids shifted) and adds its counters; out's seed stays. False, with nothing
/// appended, when 32-bit connectivity would overflow.
bool AppendOutput(BuilderOutput& out, const BuilderOutput& more);

} // namespace flowvolumes

#endif
