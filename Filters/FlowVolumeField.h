// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeField.h
 * @brief The velocity-field interface of the FlowVolumes core.
 *
 * The core (integrator and front builder) sees a vector field only through
 * flowvolumes::Field: sample v(x, t), with a per-thread cache object the
 * field creates (for example the last cell found). A steady field ignores t
 * (IsSteady). No VTK type appears here, so the core can be driven by an
 * analytic function in unit tests and by a vtkDataSet in the filter.
 */
#ifndef FlowVolumeField_h
#define FlowVolumeField_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>

namespace flowvolumes
{

/// Result of one velocity sample.
enum class SampleStatus : unsigned char
{
  Ok = 0,      ///< v is valid and finite
  Outside = 1, ///< x is outside the field's domain
  Invalid = 2, ///< x is inside but the velocity there is not finite (NaN/Inf)
  Pending = 3  ///< not known yet: a collective sample to be fetched from the ranks (see
               ///< AdvanceResumable); never leaves the integrator
};

/// Per-thread scratch space of a field (cached cell, weights, ...).
struct FieldCache
{
  virtual ~FieldCache() = default;
  /// The cell the current particle was last found in (-1: unknown). The
  /// integrator loads it from the particle before sampling and stores it
  /// back, so point-set fields start their search where the particle was.
  long long Hint = -1;
  /// Set by Sample: where the answering cell stands in the field's canonical
  /// order of the cells that contain x (lower first). A collective field
  /// takes the answer of the piece with the lowest claim, so the cell chosen
  /// across pieces is the one the whole field would choose. -inf (the
  /// default, left by fields whose cell is never ambiguous): the cell
  /// clearly holds x, the answer is final.
  double Claim = -HUGE_VAL;

  /// Called by the integrator before each trial step (and before the first
  /// sample of a particle). Collective sampling uses it to replay a step
  /// whose samples were pending; a plain field ignores it.
  virtual void BeginStep() {}
};

/// A vector field v(x, t); a steady one (IsSteady) does not depend on t.
class Field
{
public:
  virtual ~Field() = default;

  /// A fresh cache for one thread.
  virtual std::unique_ptr<FieldCache> NewCache() const { return std::make_unique<FieldCache>(); }

  /// Sample v at x and time t. Must be thread-safe when each thread uses its
  /// own cache. A steady field ignores t.
  virtual SampleStatus Sample(
    const double x[3], double t, double v[3], FieldCache& cache) const = 0;

  /// True when v does not depend on t (the default). Every field made from
  /// one time of a dataset is steady; a field interpolated between time
  /// steps, or an unsteady analytic flow, is not.
  virtual bool IsSteady() const { return true; }

  /// Sample n points x[3 n] at the times t[n] into v[3 n] and status[n]
  /// (t: nullptr samples every point at time 0). hints (optional):
  /// the FieldCache::Hint of each point, in and out (a particle's last
  /// cell). pieces (optional): per point, the piece (rank) that answered it
  /// last, in and out (-1: none); fields of one piece ignore it. The default
  /// samples the points one by one; a collective field fetches them all in
  /// one exchange.
  virtual void SampleMany(std::size_t n, const double* x, const double* t, double* v,
    SampleStatus* status, FieldCache& cache, long long* hints = nullptr,
    int* pieces = nullptr) const
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (hints)
      {
        cache.Hint = hints[i];
      }
      status[i] = this->Sample(x + 3 * i, t ? t[i] : 0.0, v + 3 * i, cache);
      if (hints)
      {
        hints[i] = cache.Hint;
      }
    }
  }

  /// True when Sample and SampleMany are collective over the ranks of a
  /// parallel run: every rank must then make the same calls in the same
  /// order, from one thread (the builder, replicated on every rank, does).
  virtual bool IsCollective() const { return false; }

  /// Axis-aligned bounds of the domain (xmin, xmax, ymin, ymax, zmin, zmax).
  virtual void GetBounds(double bounds[6]) const = 0;
};

/// A field given by a function, defined inside an axis-aligned box: steady
/// v(x) or unsteady v(x, t).
class FunctionField : public Field
{
public:
  using Function = std::function<void(const double x[3], double v[3])>;
  using UnsteadyFunction = std::function<void(const double x[3], double t, double v[3])>;

  FunctionField(Function f, const double bounds[6])
    : F(std::move(f))
  {
    std::copy(bounds, bounds + 6, this->Bounds);
  }

  FunctionField(UnsteadyFunction f, const double bounds[6])
    : G(std::move(f))
  {
    std::copy(bounds, bounds + 6, this->Bounds);
  }

  bool IsSteady() const override { return !this->G; }

  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache&) const override
  {
    for (int i = 0; i < 3; ++i)
    {
      if (!(x[i] >= this->Bounds[2 * i] && x[i] <= this->Bounds[2 * i + 1]))
      {
        return SampleStatus::Outside;
      }
    }
    if (this->G)
    {
      this->G(x, t, v);
    }
    else
    {
      this->F(x, v);
    }
    for (int i = 0; i < 3; ++i)
    {
      if (!(v[i] - v[i] == 0.0))
      {
        return SampleStatus::Invalid;
      }
    }
    return SampleStatus::Ok;
  }

  void GetBounds(double bounds[6]) const override
  {
    for (int i = 0; i < 6; ++i)
    {
      bounds[i] = this->Bounds[i];
    }
  }

private:
  Function F;
  UnsteadyFunction G;
  double Bounds[6];
};

} // namespace flowvolumes

#endif
