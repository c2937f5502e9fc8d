// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeDataSetFieldInternals.h
 * @brief What the pieces of the VTK field adapter share (private to the
 * module): read access to a vector array, trilinear interpolation on a
 * structured lattice, and the Leaf base class of the field of one dataset.
 *
 * The pieces (see FlowVolumeDataSetField.h for the whole):
 *  - FlowVolumeStructuredFields: images and rectilinear grids (closed-form
 *    location, trilinear interpolation);
 *  - FlowVolumeLocatorField: any other dataset (a cell locator), with
 *    FlowVolumeCellSolver locating a point inside one cell;
 *  - FlowVolumeCompositeField: the leaves of a composite dataset;
 *  - FlowVolumeCellTypeRules, FlowVolumeCellChecks, FlowVolumeGeometryChecks:
 *    the validation of a leaf before anything samples it;
 *  - FlowVolumeDataSetField.cxx: the factory (MakeDataSetField).
 */
#ifndef FlowVolumeDataSetFieldInternals_h
#define FlowVolumeDataSetFieldInternals_h

#include "FlowVolumeField.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkDataArray.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace flowvolumes
{
/// The internals of the VTK field adapter (MakeDataSetField).
namespace datasetfield
{

/**
 * Read access to the 3-component vectors of a vtkDataArray: float or double
 * arrays are read in place, anything else (integers, SOA layouts) is copied
 * to T once.
 */
template <typename T>
class VectorArray
{
public:
  /// Read a (3 components, at least as many tuples as it is asked for).
  void Read(vtkDataArray* a)
  {
    this->Array = a;
    if (auto* aos = vtkAOSDataArrayTemplate<T>::FastDownCast(a))
    {
      this->Data = aos->GetPointer(0);
      return;
    }
    const vtkIdType n = a->GetNumberOfTuples();
    this->Copy.resize(static_cast<std::size_t>(3 * n));
    double t[3];
    for (vtkIdType i = 0; i < n; ++i)
    {
      a->GetTuple(i, t);
      for (int k = 0; k < 3; ++k)
      {
        this->Copy[3 * i + k] = static_cast<T>(t[k]);
      }
    }
    this->Data = this->Copy.data();
  }

  /// Vector i, as doubles.
  void Get(long long i, double v[3]) const
  {
    const T* p = this->Data + 3 * i;
    v[0] = static_cast<double>(p[0]);
    v[1] = static_cast<double>(p[1]);
    v[2] = static_cast<double>(p[2]);
  }

  /// The first component of vector 0 (3 values per vector).
  const T* GetData() const { return this->Data; }

private:
  const T* Data = nullptr;
  vtkSmartPointer<vtkDataArray> Array; ///< kept alive while Data points into it
  std::vector<T> Copy;                 ///< the converted vectors, where not read in place
};

inline bool Finite3(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// Ok for a finite vector, else Invalid.
inline SampleStatus Check(const double v[3])
{
  return Finite3(v) ? SampleStatus::Ok : SampleStatus::Invalid;
}

/// Locate the coordinate local (in node units from the first node) on one
/// structured axis of n nodes: the node i0 below it and the fraction f
/// towards the next. Returns false when outside.
inline bool Axis(double local, int n, int& i0, double& f)
{
  if (n == 1)
  {
    i0 = 0;
    f = 0.0;
    return std::abs(local) <= 1e-9;
  }
  if (!(local >= 0.0 && local <= n - 1))
  {
    return false;
  }
  i0 = std::min(static_cast<int>(local), n - 2);
  f = local - i0;
  return true;
}

/// Trilinear interpolation of point vectors in the lattice cell i with
/// fractions f, or the vector of cell i (cell true).
template <typename T>
inline void Interpolate(const VectorArray<T>& vectors, bool cell, const int dims[3], const int i[3],
  const double f[3], double v[3])
{
  if (cell)
  {
    const int cd0 = std::max(1, dims[0] - 1), cd1 = std::max(1, dims[1] - 1);
    vectors.Get(
      i[0] + static_cast<long long>(cd0) * (i[1] + static_cast<long long>(cd1) * i[2]), v);
    return;
  }
  const long long sx = dims[0] > 1 ? 1 : 0;
  const long long sy = dims[1] > 1 ? dims[0] : 0;
  const long long sz = dims[2] > 1 ? static_cast<long long>(dims[0]) * dims[1] : 0;
  const long long base =
    i[0] + static_cast<long long>(dims[0]) * (i[1] + static_cast<long long>(dims[1]) * i[2]);
  const T* p = vectors.GetData() + 3 * base;
  const double gx = 1.0 - f[0], gy = 1.0 - f[1], gz = 1.0 - f[2];
  const double w[8] = { gx * gy * gz, f[0] * gy * gz, gx * f[1] * gz, f[0] * f[1] * gz,
    gx * gy * f[2], f[0] * gy * f[2], gx * f[1] * f[2], f[0] * f[1] * f[2] };
  const long long o[8] = { 0, sx, sy, sx + sy, sz, sx + sz, sy + sz, sx + sy + sz };
  double r0 = 0.0, r1 = 0.0, r2 = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const T* q = p + 3 * o[c];
    r0 += w[c] * q[0];
    r1 += w[c] * q[1];
    r2 += w[c] * q[2];
  }
  v[0] = r0;
  v[1] = r1;
  v[2] = r2;
}

/**
 * The field of one leaf dataset. CellOf names the cell that answered the
 * last Sample of x with cache, so that a composite can skip the cells
 * flagged REFINEDCELL or HIDDENCELL (vtkGhostType); the leaf holds those
 * flags per cell (none: no cell is flagged).
 */
class Leaf : public Field
{
public:
  /// The cell that answered the last Sample of x with cache (-1: none).
  virtual long long CellOf(const double x[3], const FieldCache& cache) const = 0;

  /// True when the cell that answered x is flagged REFINEDCELL or HIDDENCELL.
  bool Flagged(const double x[3], const FieldCache& cache) const
  {
    if (this->Flags.empty())
    {
      return false;
    }
    const long long id = this->CellOf(x, cache);
    return id >= 0 && id < static_cast<long long>(this->Flags.size()) && this->Flags[id] != 0;
  }

  /// One value per cell, non-zero for a flagged cell; empty (the default):
  /// none is.
  void SetFlags(std::vector<unsigned char>&& flags) { this->Flags = std::move(flags); }

private:
  std::vector<unsigned char> Flags;
};

/**
 * A walking field's answer where its walk does not decide: the locator
 * field's sample at x started from the walk's first cell start, with the
 * claim, the cell and the hint it leaves, put in the walking field's cache
 * c (its Inner: the locator field's cache; CellId: the answer's cell), so
 * that the answer and the cache state are the locator field's alone.
 */
template <typename WalkCache>
SampleStatus LocatorAnswer(
  const Leaf& locator, long long start, const double x[3], double t, double v[3], WalkCache& c)
{
  c.Inner->Hint = start;
  const SampleStatus s = locator.Sample(x, t, v, *c.Inner);
  c.Claim = c.Inner->Claim;
  c.CellId = locator.CellOf(x, *c.Inner);
  if (s != SampleStatus::Outside)
  {
    c.Hint = c.CellId;
  }
  return s;
}

} // namespace datasetfield
} // namespace flowvolumes

#endif
