// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeDataSetField.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace flowvolumes
{
namespace
{

/// Read access to 3-component vectors: float or double arrays are read in
/// place, anything else (integers, SOA layouts) is copied to doubles once.
template <typename T>
struct Vectors
{
  const T* Data = nullptr;
  vtkSmartPointer<vtkDataArray> Keep;
  std::vector<T> Copy;

  void Get(long long i, double v[3]) const
  {
    const T* p = this->Data + 3 * i;
    v[0] = static_cast<double>(p[0]);
    v[1] = static_cast<double>(p[1]);
    v[2] = static_cast<double>(p[2]);
  }
};

template <typename T>
bool InitVectors(vtkDataArray* a, Vectors<T>& out)
{
  out.Keep = a;
  if (auto* aos = vtkAOSDataArrayTemplate<T>::FastDownCast(a))
  {
    out.Data = aos->GetPointer(0);
    return true;
  }
  const vtkIdType n = a->GetNumberOfTuples();
  out.Copy.resize(static_cast<std::size_t>(3 * n));
  double t[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    a->GetTuple(i, t);
    for (int k = 0; k < 3; ++k)
    {
      out.Copy[3 * i + k] = static_cast<T>(t[k]);
    }
  }
  out.Data = out.Copy.data();
  return true;
}

inline bool Finite3(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

inline SampleStatus Check(const double v[3])
{
  return Finite3(v) ? SampleStatus::Ok : SampleStatus::Invalid;
}

/// Locate coordinate c on one structured axis of n nodes (coordinates given
/// by index for images). Returns false when outside.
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

/// Trilinear interpolation of point vectors, or the cell vector.
template <typename T>
inline void Interpolate(const Vectors<T>& vec, bool cell, const int dims[3], const int i[3],
  const double f[3], double v[3])
{
  if (cell)
  {
    const int cd0 = std::max(1, dims[0] - 1), cd1 = std::max(1, dims[1] - 1);
    vec.Get(i[0] + static_cast<long long>(cd0) * (i[1] + static_cast<long long>(cd1) * i[2]), v);
    return;
  }
  const long long sx = dims[0] > 1 ? 1 : 0;
  const long long sy = dims[1] > 1 ? dims[0] : 0;
  const long long sz = dims[2] > 1 ? static_cast<long long>(dims[0]) * dims[1] : 0;
  const long long base = i[0] + static_cast<long long>(dims[0]) * (i[1] + static_cast<long long>(dims[1]) * i[2]);
  const T* p = vec.Data + 3 * base;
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

template <typename T>
class ImageField : public Field
{
public:
  ImageField(vtkImageData* img, Vectors<T>&& vec, bool cell)
    : Vec(std::move(vec))
    , Cell(cell)
  {
    img->GetDimensions(this->Dims);
    const int* ext = img->GetExtent();
    const double* origin = img->GetOrigin();
    const double* spacing = img->GetSpacing();
    // index (relative to the extent) = M^-1 (x - origin) - ext_min, M = D diag(spacing)
    vtkNew<vtkMatrix3x3> m;
    m->DeepCopy(img->GetDirectionMatrix());
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m->SetElement(r, c, m->GetElement(r, c) * spacing[c]);
      }
    }
    m->Invert();
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = origin[r];
      this->ExtMin[r] = ext[2 * r];
      for (int c = 0; c < 3; ++c)
      {
        this->Minv[3 * r + c] = m->GetElement(r, c);
      }
    }
    img->GetBounds(this->Bounds);
    this->AxisAligned = this->Minv[1] == 0.0 && this->Minv[2] == 0.0 && this->Minv[3] == 0.0 &&
      this->Minv[5] == 0.0 && this->Minv[6] == 0.0 && this->Minv[7] == 0.0;
    this->Fast = this->AxisAligned && !this->Cell && this->Dims[0] > 1 && this->Dims[1] > 1 &&
      this->Dims[2] > 1;
  }

  /// Axis-aligned 3D grid with point vectors: the common case, unrolled.
  SampleStatus SampleFast(const double x[3], double v[3], FieldCache& cache) const
  {
    const int nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
    const double fx = (x[0] - this->Origin[0]) * this->Minv[0] - this->ExtMin[0];
    const double fy = (x[1] - this->Origin[1]) * this->Minv[4] - this->ExtMin[1];
    const double fz = (x[2] - this->Origin[2]) * this->Minv[8] - this->ExtMin[2];
    if (!(fx >= 0.0 && fx <= nx - 1 && fy >= 0.0 && fy <= ny - 1 && fz >= 0.0 && fz <= nz - 1))
    {
      return SampleStatus::Outside;
    }
    const int i = std::min(static_cast<int>(fx), nx - 2);
    const int j = std::min(static_cast<int>(fy), ny - 2);
    const int k = std::min(static_cast<int>(fz), nz - 2);
    // On the upper face of the image the cell below answers (u = 1); the
    // whole field (and so a neighbouring piece) takes the cell above.
    cache.Claim = (fx >= nx - 1 || fy >= ny - 1 || fz >= nz - 1) ? 1.0 : -HUGE_VAL;
    const double u = fx - i, w = fy - j, t = fz - k;
    const long long sy = 3LL * nx, sz = 3LL * nx * ny;
    const T* p = this->Vec.Data + 3 * (i + static_cast<long long>(nx) * (j + static_cast<long long>(ny) * k));
    for (int c = 0; c < 3; ++c)
    {
      const double c00 = p[c] + u * (p[c + 3] - p[c]);
      const double c10 = p[c + sy] + u * (p[c + sy + 3] - p[c + sy]);
      const double c01 = p[c + sz] + u * (p[c + sz + 3] - p[c + sz]);
      const double c11 = p[c + sy + sz] + u * (p[c + sy + sz + 3] - p[c + sy + sz]);
      const double c0 = c00 + w * (c10 - c00);
      const double c1 = c01 + w * (c11 - c01);
      v[c] = c0 + t * (c1 - c0);
    }
    return Check(v);
  }

  SampleStatus Sample(const double x[3], double v[3], FieldCache& cache) const override
  {
    if (this->Fast)
    {
      return this->SampleFast(x, v, cache);
    }
    cache.Claim = -HUGE_VAL;
    const double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
    int i[3];
    double f[3];
    for (int r = 0; r < 3; ++r)
    {
      const double xi = (this->AxisAligned ? this->Minv[4 * r] * d[r]
                                           : this->Minv[3 * r] * d[0] +
                             this->Minv[3 * r + 1] * d[1] + this->Minv[3 * r + 2] * d[2]) -
        this->ExtMin[r];
      if (!Axis(xi, this->Dims[r], i[r], f[r]))
      {
        return SampleStatus::Outside;
      }
      if (xi >= this->Dims[r] - 1)
      {
        cache.Claim = 1.0; // on the upper face: the next piece's cell first
      }
    }
    Interpolate(this->Vec, this->Cell, this->Dims, i, f, v);
    return Check(v);
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  Vectors<T> Vec;
  bool Cell;
  int Dims[3];
  double Origin[3];
  double ExtMin[3];
  double Minv[9];
  double Bounds[6];
  bool AxisAligned = false;
  bool Fast = false;
};

template <typename T>
class RectilinearField : public Field
{
public:
  RectilinearField(vtkRectilinearGrid* grid, Vectors<T>&& vec, bool cell)
    : Vec(std::move(vec))
    , Cell(cell)
  {
    grid->GetDimensions(this->Dims);
    vtkDataArray* c[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
      grid->GetZCoordinates() };
    for (int r = 0; r < 3; ++r)
    {
      this->C[r].resize(this->Dims[r]);
      for (int k = 0; k < this->Dims[r]; ++k)
      {
        this->C[r][k] = c[r]->GetComponent(k, 0);
      }
    }
    grid->GetBounds(this->Bounds);
  }

  SampleStatus Sample(const double x[3], double v[3], FieldCache&) const override
  {
    int i[3];
    double f[3];
    for (int r = 0; r < 3; ++r)
    {
      const std::vector<double>& c = this->C[r];
      const int n = this->Dims[r];
      if (n == 1)
      {
        if (!(std::abs(x[r] - c[0]) <= 1e-9 * (1.0 + std::abs(c[0]))))
        {
          return SampleStatus::Outside;
        }
        i[r] = 0;
        f[r] = 0.0;
        continue;
      }
      if (!(x[r] >= c.front() && x[r] <= c.back()))
      {
        return SampleStatus::Outside;
      }
      const int k = static_cast<int>(std::upper_bound(c.begin(), c.end(), x[r]) - c.begin()) - 1;
      i[r] = std::min(std::max(k, 0), n - 2);
      const double h = c[i[r] + 1] - c[i[r]];
      f[r] = h > 0.0 ? (x[r] - c[i[r]]) / h : 0.0;
    }
    Interpolate(this->Vec, this->Cell, this->Dims, i, f, v);
    return Check(v);
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  Vectors<T> Vec;
  bool Cell;
  int Dims[3];
  std::vector<double> C[3];
  double Bounds[6];
};

struct LocatorCache : public FieldCache
{
  vtkNew<vtkGenericCell> Cell;
  vtkIdType CellId = -1; // the cell loaded in Cell
  std::vector<double> Weights = std::vector<double>(64);
  // The canonical search near faces.
  vtkNew<vtkIdList> Candidates;
  vtkNew<vtkGenericCell> Candidate;
  std::vector<double> CandidateWeights = std::vector<double>(64);
};

template <typename T>
class LocatorField : public Field
{
public:
  LocatorField(vtkDataSet* ds, Vectors<T>&& vec, bool cell)
    : DS(ds)
    , Vec(std::move(vec))
    , Cell(cell)
  {
    this->Locator->SetDataSet(ds);
    this->Locator->BuildLocator();
    ds->GetBounds(this->Bounds);
    this->MaxCellSize = std::max(8, ds->GetMaxCellSize());
    // Length scale for the locator tolerance.
    const double dx = this->Bounds[1] - this->Bounds[0], dy = this->Bounds[3] - this->Bounds[2],
                 dz = this->Bounds[5] - this->Bounds[4];
    const double diag2 = dx * dx + dy * dy + dz * dz;
    this->Tol2 = 1e-20 * diag2;
    this->Diag = std::sqrt(diag2);
    // Thread-safe GetCell(id, vtkGenericCell*) needs one serial call first.
    vtkNew<vtkGenericCell> warm;
    if (ds->GetNumberOfCells() > 0)
    {
      ds->GetCell(0, warm);
    }
    if (auto* pd = vtkPolyData::SafeDownCast(ds))
    {
      pd->BuildCells();
    }
  }

  std::unique_ptr<FieldCache> NewCache() const override
  {
    auto c = std::make_unique<LocatorCache>();
    c->Weights.resize(this->MaxCellSize);
    return c;
  }

  SampleStatus Sample(const double x[3], double v[3], FieldCache& base) const override
  {
    if (!(x[0] >= this->Bounds[0] && x[0] <= this->Bounds[1] && x[1] >= this->Bounds[2] &&
          x[1] <= this->Bounds[3] && x[2] >= this->Bounds[4] && x[2] <= this->Bounds[5]))
    {
      return SampleStatus::Outside;
    }
    LocatorCache& c = static_cast<LocatorCache&>(base);
    double pc[3], closest[3], dist2;
    int subId;
    double xx[3] = { x[0], x[1], x[2] };
    // 1. The cell the particle (or this thread) was last in, when x lies
    // clearly inside it: no other cell contains x then.
    bool found = false;
    if (c.Hint >= 0 && c.Hint != c.CellId && c.Hint < this->DS->GetNumberOfCells())
    {
      this->DS->GetCell(c.Hint, c.Cell);
      c.CellId = c.Hint;
    }
    if (c.CellId >= 0)
    {
      found = c.Cell->EvaluatePosition(xx, closest, subId, pc, dist2, c.Weights.data()) == 1 &&
        dist2 <= this->Tol2 && MinWeight(c.Weights.data(), c.Cell->GetNumberOfPoints()) >= Band;
    }
    base.Claim = -HUGE_VAL;
    if (!found)
    {
      // 2. The locator's cell: when x lies clearly inside it, done.
      const vtkIdType id =
        this->Locator->FindCell(xx, this->Tol2, c.Cell, subId, pc, c.Weights.data());
      c.CellId = id;
      found = id >= 0 && MinWeight(c.Weights.data(), c.Cell->GetNumberOfPoints()) >= Band;
    }
    if (!found)
    {
      // 3. Near a face (or outside): every cell whose box holds x,
      // and the canonical one of those that contain it, so the answer does
      // not depend on the search order, the hint or the piece of a parallel
      // run. Clearly inside beats near a face; near a face, the smallest key
      // (a fixed function of the cell's points); last, a point just outside
      // the mesh (within the cell's own tolerance) goes to the nearest cell.
      const double e = 1e-9 * this->Diag;
      double box[6] = { x[0] - e, x[0] + e, x[1] - e, x[1] + e, x[2] - e, x[2] + e };
      this->Locator->FindCellsWithinBounds(box, c.Candidates);
      vtkIdType best = -1;
      int bestClass = 3;
      double bestKey = HUGE_VAL;
      for (vtkIdType k = 0; k < c.Candidates->GetNumberOfIds(); ++k)
      {
        const vtkIdType id = c.Candidates->GetId(k);
        double cb[6];
        this->DS->GetCellBounds(id, cb);
        if (!(x[0] >= cb[0] - e && x[0] <= cb[1] + e && x[1] >= cb[2] - e && x[1] <= cb[3] + e &&
              x[2] >= cb[4] - e && x[2] <= cb[5] + e))
        {
          continue;
        }
        this->DS->GetCell(id, c.Candidate);
        if (c.Candidate->EvaluatePosition(
              xx, closest, subId, pc, dist2, c.CandidateWeights.data()) != 1 ||
          dist2 > this->Tol2)
        {
          continue;
        }
        const double mw = MinWeight(c.CandidateWeights.data(), c.Candidate->GetNumberOfPoints());
        const int cls = mw >= Band ? 0 : (mw >= -Band ? 1 : 2);
        const double key = cls == 0 ? 0.0 : (cls == 1 ? Key(c.Candidate) : -mw);
        if (cls < bestClass || (cls == bestClass && key < bestKey))
        {
          best = id;
          bestClass = cls;
          bestKey = key;
          if (cls == 0)
          {
            break;
          }
        }
      }
      if (best < 0)
      {
        c.CellId = -1;
        return SampleStatus::Outside;
      }
      this->DS->GetCell(best, c.Cell);
      c.CellId = best;
      c.Cell->EvaluatePosition(xx, closest, subId, pc, dist2, c.Weights.data());
      base.Claim = bestClass == 0 ? -HUGE_VAL : (bestClass == 1 ? bestKey : HUGE_VAL);
    }
    c.Hint = c.CellId;
    if (this->Cell)
    {
      this->Vec.Get(c.CellId, v);
      return Check(v);
    }
    vtkIdList* ids = c.Cell->GetPointIds();
    const vtkIdType n = ids->GetNumberOfIds();
    v[0] = v[1] = v[2] = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double q[3];
      this->Vec.Get(ids->GetId(k), q);
      const double w = c.Weights[k];
      v[0] += w * q[0];
      v[1] += w * q[1];
      v[2] += w * q[2];
    }
    return Check(v);
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  /// Interpolation weights above Band: clearly inside (Newton's parametric
  /// coordinates are good to about 1e-6); within +-Band: on a face.
  static constexpr double Band = 1e-4;

  static double MinWeight(const double* w, vtkIdType n)
  {
    double m = HUGE_VAL;
    for (vtkIdType i = 0; i < n; ++i)
    {
      m = std::min(m, w[i]);
    }
    return m;
  }

  /// A fixed function of a cell's points (the same for a cell and its copy
  /// in another piece): orders the cells that share a face.
  static double Key(vtkCell* cell)
  {
    vtkPoints* pts = cell->GetPoints();
    const vtkIdType n = pts->GetNumberOfPoints();
    double s[3] = { 0, 0, 0 };
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      pts->GetPoint(i, p);
      s[0] += p[0];
      s[1] += p[1];
      s[2] += p[2];
    }
    return (s[0] + 1.4142135623730951 * s[1] + 1.7320508075688772 * s[2]) / static_cast<double>(n);
  }

  vtkSmartPointer<vtkDataSet> DS;
  Vectors<T> Vec;
  bool Cell;
  vtkNew<vtkStaticCellLocator> Locator;
  double Diag = 1.0;
  double Tol2 = 0.0; // squared distance from a cell (a 2D cell's plane) still inside
  double Bounds[6];
  int MaxCellSize;
};

struct CompositeCache : public FieldCache
{
  std::vector<std::unique_ptr<FieldCache>> Caches;
  int Last = 0;
};

class CompositeField : public Field
{
public:
  explicit CompositeField(std::vector<std::unique_ptr<Field>>&& blocks)
    : Blocks(std::move(blocks))
  {
    this->BlockBounds.resize(this->Blocks.size());
    for (std::size_t i = 0; i < this->Blocks.size(); ++i)
    {
      this->Blocks[i]->GetBounds(this->BlockBounds[i].data());
      for (int k = 0; k < 3; ++k)
      {
        this->Bounds[2 * k] = i ? std::min(this->Bounds[2 * k], this->BlockBounds[i][2 * k])
                                : this->BlockBounds[i][2 * k];
        this->Bounds[2 * k + 1] = i
          ? std::max(this->Bounds[2 * k + 1], this->BlockBounds[i][2 * k + 1])
          : this->BlockBounds[i][2 * k + 1];
      }
    }
  }

  std::unique_ptr<FieldCache> NewCache() const override
  {
    auto c = std::make_unique<CompositeCache>();
    for (const auto& b : this->Blocks)
    {
      c->Caches.push_back(b->NewCache());
    }
    return c;
  }

  SampleStatus Sample(const double x[3], double v[3], FieldCache& base) const override
  {
    CompositeCache& c = static_cast<CompositeCache&>(base);
    const int n = static_cast<int>(this->Blocks.size());
    SampleStatus result = SampleStatus::Outside;
    // The hint is (cell in block) * n + block: the particle's own last cell.
    int start = c.Last;
    if (base.Hint >= 0)
    {
      start = static_cast<int>(base.Hint % n);
      c.Caches[start]->Hint = base.Hint / n;
    }
    for (int k = 0; k < n; ++k)
    {
      const int b = (start + k) % n;
      const auto& bb = this->BlockBounds[b];
      if (!(x[0] >= bb[0] && x[0] <= bb[1] && x[1] >= bb[2] && x[1] <= bb[3] && x[2] >= bb[4] &&
            x[2] <= bb[5]))
      {
        continue;
      }
      const SampleStatus s = this->Blocks[b]->Sample(x, v, *c.Caches[b]);
      base.Claim = c.Caches[b]->Claim;
      if (s == SampleStatus::Ok)
      {
        c.Last = b;
        base.Hint = c.Caches[b]->Hint >= 0 ? c.Caches[b]->Hint * n + b : -1;
        return s;
      }
      if (s == SampleStatus::Invalid)
      {
        result = s;
      }
    }
    return result;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  std::vector<std::unique_ptr<Field>> Blocks;
  std::vector<std::array<double, 6>> BlockBounds;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
};

template <typename T>
std::unique_ptr<Field> MakeLeafT(vtkDataSet* ds, vtkDataArray* a, bool cell)
{
  Vectors<T> vec;
  InitVectors<T>(a, vec);
  if (auto* img = vtkImageData::SafeDownCast(ds))
  {
    return std::make_unique<ImageField<T>>(img, std::move(vec), cell);
  }
  if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
  {
    return std::make_unique<RectilinearField<T>>(rg, std::move(vec), cell);
  }
  return std::make_unique<LocatorField<T>>(ds, std::move(vec), cell);
}

std::unique_ptr<Field> MakeLeaf(vtkDataSet* ds, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error)
{
  if (ds->GetNumberOfPoints() == 0 || ds->GetNumberOfCells() == 0)
  {
    return nullptr; // nothing to sample: skipped
  }
  int association = -1;
  vtkDataArray* a = select ? select(ds, association) : nullptr;
  if (!a)
  {
    error = "no vector array to process";
    return nullptr;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    error = "the vector array '" + std::string(a->GetName() ? a->GetName() : "") +
      "' must be point or cell data";
    return nullptr;
  }
  const bool cell = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (a->GetNumberOfComponents() != 3)
  {
    error = "the vector array '" + std::string(a->GetName() ? a->GetName() : "") + "' has " +
      std::to_string(a->GetNumberOfComponents()) + " components; 3 are needed";
    return nullptr;
  }
  const vtkIdType expected = cell ? ds->GetNumberOfCells() : ds->GetNumberOfPoints();
  if (a->GetNumberOfTuples() < expected)
  {
    error = "the vector array has fewer tuples than the dataset has " +
      std::string(cell ? "cells" : "points");
    return nullptr;
  }
  info.CellVectors = cell;
  info.ArrayName = a->GetName() ? a->GetName() : "";
  ++info.Blocks;
  info.Vectors += expected;
  for (vtkIdType i = 0; i < expected; ++i)
  {
    double t[3];
    a->GetTuple(i, t);
    if (!Finite3(t))
    {
      ++info.NonFiniteVectors;
    }
  }
  if (a->GetDataType() == VTK_FLOAT)
  {
    return MakeLeafT<float>(ds, a, cell);
  }
  return MakeLeafT<double>(ds, a, cell);
}

} // namespace

std::unique_ptr<Field> MakeDataSetField(vtkDataObject* input, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error)
{
  info = DataSetFieldInfo();
  error.clear();
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    auto f = MakeLeaf(ds, select, info, error);
    if (!f && error.empty())
    {
      error = "the field is empty (no points or no cells)";
    }
    return f;
  }
  auto* cd = vtkCompositeDataSet::SafeDownCast(input);
  if (!cd)
  {
    error = "the field must be a vtkDataSet or a composite dataset";
    return nullptr;
  }
  std::vector<std::unique_ptr<Field>> blocks;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ds)
    {
      continue;
    }
    auto f = MakeLeaf(ds, select, info, error);
    if (!error.empty())
    {
      return nullptr;
    }
    if (f)
    {
      blocks.push_back(std::move(f));
    }
  }
  if (blocks.empty())
  {
    error = "the field is empty: no block has points and cells";
    return nullptr;
  }
  if (blocks.size() == 1)
  {
    return std::move(blocks.front());
  }
  return std::make_unique<CompositeField>(std::move(blocks));
}

} // namespace flowvolumes
