// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeDataSetField.h"

#include "FlowVolumeAnalyticFlows.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkHigherOrderTetra.h>
#include <vtkConvexPointSet.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkStructuredGrid.h>
#include <vtkUniformGridAMRDataIterator.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <unordered_map>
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

/// A leaf dataset's field. CellOf names the cell that answered the last
/// Sample of x with cache (so that a composite can skip the cells flagged
/// as refined or hidden); Flags holds those flags per cell (empty: none).
class Leaf : public Field
{
public:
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

  std::vector<unsigned char> Flags;
};

template <typename T>
class ImageField : public Leaf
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
    bool finite = true;
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = origin[r];
      this->ExtMin[r] = ext[2 * r];
      for (int c = 0; c < 3; ++c)
      {
        this->Minv[3 * r + c] = m->GetElement(r, c);
        finite = finite && std::isfinite(this->Minv[3 * r + c]);
      }
    }
    if (!finite || !(std::abs(vtkMatrix3x3::Determinant(m->GetData())) > 1e-300))
    {
      // The determinant of D diag(spacing) over- or underflowed (spacing
      // near 1e±100): M^-1 = diag(1 / spacing) D^-1, D being well scaled.
      m->DeepCopy(img->GetDirectionMatrix());
      m->Invert();
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          this->Minv[3 * r + c] = m->GetElement(r, c) / spacing[r];
        }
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

  long long CellOf(const double x[3], const FieldCache&) const override
  {
    const double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
    long long id = 0, stride = 1;
    for (int r = 0; r < 3; ++r)
    {
      const double xi = this->Minv[3 * r] * d[0] + this->Minv[3 * r + 1] * d[1] +
        this->Minv[3 * r + 2] * d[2] - this->ExtMin[r];
      int i0;
      double f;
      if (!Axis(xi, this->Dims[r], i0, f))
      {
        return -1;
      }
      id += stride * i0;
      stride *= std::max(1, this->Dims[r] - 1);
    }
    return id;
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
class RectilinearField : public Leaf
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

  long long CellOf(const double x[3], const FieldCache&) const override
  {
    long long id = 0, stride = 1;
    for (int r = 0; r < 3; ++r)
    {
      const std::vector<double>& c = this->C[r];
      const int n = this->Dims[r];
      const int k = static_cast<int>(std::upper_bound(c.begin(), c.end(), x[r]) - c.begin()) - 1;
      id += stride * std::min(std::max(k, 0), std::max(0, n - 2));
      stride *= std::max(1, n - 1);
    }
    return id;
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
  // Per-cell buffers, sized by the field from the largest cell of its
  // dataset (NewCache) and grown before a cell larger than them is used.
  std::vector<double> Weights;
  std::vector<double> Derivs;
  // Non-linear cells: the inverse Jacobian of x(pc) last computed (for the
  // cell JacobianCell, at some pc of it), and the parametric coordinates of
  // the last sample located in CellId (Newton's start for the next one).
  vtkIdType JacobianCell = -1;
  double Jinv[3][3];
  double PC[3];
  bool HavePC = false;
  // The canonical search near faces.
  vtkNew<vtkIdList> Candidates;
  vtkNew<vtkGenericCell> Candidate;
  std::vector<double> CandidateWeights;
  // Convex point sets triangulate themselves in every GetCell: the
  // candidates of this thread, kept (at most MaxConvexCells).
  std::unordered_map<vtkIdType, vtkSmartPointer<vtkGenericCell>> ConvexCells;
};

constexpr std::size_t MaxConvexCells = 256;

/// Make w hold at least n values.
inline double* Room(std::vector<double>& w, vtkIdType n)
{
  if (static_cast<vtkIdType>(w.size()) < n)
  {
    w.resize(static_cast<std::size_t>(n));
  }
  return w.data();
}

/// The reference-cell family of a non-linear cell type, for Inside().
enum class Family
{
  Other,
  Tetra,
  Hexahedron,
  Wedge
};

inline Family FamilyOf(int type)
{
  switch (type)
  {
    case VTK_QUADRATIC_TETRA:
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return Family::Tetra;
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_TRIQUADRATIC_HEXAHEDRON:
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return Family::Hexahedron;
    case VTK_QUADRATIC_WEDGE:
    case VTK_QUADRATIC_LINEAR_WEDGE:
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      return Family::Wedge;
    default:
      return Family::Other;
  }
}

template <typename T>
class LocatorField : public Leaf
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
    // Every per-cell buffer is sized from the largest cell (Lagrange cells,
    // polyhedra and polygons have far more than 8 points).
    this->MaxCellSize = std::max(8, ds->GetMaxCellSize());
    // The distinct cell types (vtkUnstructuredGrid's own list: its
    // GetCellTypes is deprecated and warns).
    std::vector<int> typeList;
    if (auto* ug = vtkUnstructuredGrid::SafeDownCast(ds))
    {
      vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
      for (vtkIdType k = 0; distinct && k < distinct->GetNumberOfTuples(); ++k)
      {
        typeList.push_back(distinct->GetValue(k));
      }
    }
    else
    {
      vtkNew<vtkCellTypes> types;
      ds->GetCellTypes(types);
      for (vtkIdType k = 0; k < types->GetNumberOfTypes(); ++k)
      {
        typeList.push_back(types->GetCellType(k));
      }
    }
    for (const int cellType : typeList)
    {
      this->AnyNonLinear |= FamilyOf(cellType) != Family::Other;
      // Also the higher-order wedges: VTK's Lagrange and Bezier wedge shape
      // functions evaluate through one function-static triangle shared by
      // all threads (a crash when two threads sample wedges at once).
      const int type = cellType;
      this->AnyPolyhedron |= type == VTK_POLYHEDRON || type == VTK_BEZIER_WEDGE ||
        type == VTK_LAGRANGE_WEDGE;
    }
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
    if (std::find(typeList.begin(), typeList.end(), VTK_BEZIER_TETRAHEDRON) != typeList.end())
    {
      for (vtkIdType id = 0; id < ds->GetNumberOfCells(); ++id)
      {
        if (ds->GetCellType(id) == VTK_BEZIER_TETRAHEDRON && !this->Tables.count(ds->GetCellSize(id)))
        {
          ds->GetCell(id, warm);
          this->BuildBernstein(warm);
        }
      }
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
    c->CandidateWeights.resize(this->MaxCellSize);
    c->Derivs.resize(4 * static_cast<std::size_t>(this->MaxCellSize));
    return c;
  }

  SampleStatus Sample(const double x[3], double v[3], FieldCache& base) const override
  {
    if (!(x[0] >= this->Bounds[0] && x[0] <= this->Bounds[1] && x[1] >= this->Bounds[2] &&
          x[1] <= this->Bounds[3] && x[2] >= this->Bounds[4] && x[2] <= this->Bounds[5]))
    {
      return SampleStatus::Outside;
    }
    // vtkPolyhedron::IsInside (from EvaluatePosition, also in FindCell)
    // casts rays in directions drawn from vtkMath::Random, one global
    // sequence that is not thread-safe, and the higher-order wedges share
    // a function-static triangle: such fields sample one thread at a time.
    std::unique_lock<std::mutex> lock;
    if (this->AnyPolyhedron)
    {
      lock = std::unique_lock<std::mutex>(PolyhedronMutex());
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
      c.HavePC = false;
    }
    if (c.CellId >= 0)
    {
      double* w = Room(c.Weights, c.Cell->GetNumberOfPoints());
      if (c.HavePC && NonLinear(c.Cell) != Family::Other)
      {
        // Newton from the last sample's coordinates in this cell (no
        // search by VTK): x clearly inside where it converges there.
        std::copy(c.PC, c.PC + 3, pc);
        found = this->Solve(c, c.Cell, c.CellId, xx, pc, w) &&
          Distance(NonLinear(c.Cell), pc) >= Band;
      }
      else
      {
        double mw;
        found = this->Locate(c, c.Cell, c.CellId, xx, pc, w, mw) && mw >= Band;
      }
    }
    base.Claim = -HUGE_VAL;
    if (!found && !this->AnyNonLinear)
    {
      // 2. The locator's cell: when x lies clearly inside it, done (not
      // with non-linear cells: VTK's search costs hundreds of evaluations
      // of their functions per cell).
      const vtkIdType id =
        this->Locator->FindCell(xx, this->Tol2, c.Cell, subId, pc, c.Weights.data());
      c.CellId = id;
      c.HavePC = false;
      found = id >= 0 && this->Inside(c, c.Cell, id, xx, pc, c.Weights.data()) >= Band;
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
      double bestPC[3] = { 0, 0, 0 };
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
        vtkCell* cand = this->Fetch(c, id);
        double* cw = Room(c.CandidateWeights, cand->GetNumberOfPoints());
        double mw;
        if (!this->Locate(c, cand, id, xx, pc, cw, mw))
        {
          continue;
        }
        const int cls = mw >= Band ? 0 : (mw >= -Band ? 1 : 2);
        const double key = cls == 0 ? 0.0 : (cls == 1 ? Key(cand) : -mw);
        if (cls < bestClass || (cls == bestClass && key < bestKey))
        {
          best = id;
          std::copy(pc, pc + 3, bestPC);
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
      if (best != c.CellId)
      {
        this->DS->GetCell(best, c.Cell);
      }
      c.CellId = best;
      c.HavePC = false;
      double* w = Room(c.Weights, c.Cell->GetNumberOfPoints());
      if (NonLinear(c.Cell) != Family::Other)
      {
        std::copy(bestPC, bestPC + 3, pc); // Newton's answer in the search
        this->Solve(c, c.Cell, best, xx, pc, w);
      }
      else
      {
        c.Cell->EvaluatePosition(xx, closest, subId, pc, dist2, w);
      }
      base.Claim = bestClass == 0 ? -HUGE_VAL : (bestClass == 1 ? bestKey : HUGE_VAL);
    }
    c.Hint = c.CellId;
    c.HavePC = true;
    std::copy(pc, pc + 3, c.PC);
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

  long long CellOf(const double*, const FieldCache& cache) const override
  {
    return static_cast<const LocatorCache&>(cache).CellId;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  /// Cell id for the search near faces: c.Candidate, or for a convex
  /// point set (triangulated by GetCell) this thread's kept copy of it.
  vtkCell* Fetch(LocatorCache& c, vtkIdType id) const
  {
    if (this->DS->GetCellType(id) != VTK_CONVEX_POINT_SET)
    {
      this->DS->GetCell(id, c.Candidate);
      return c.Candidate;
    }
    auto it = c.ConvexCells.find(id);
    if (it != c.ConvexCells.end())
    {
      return it->second;
    }
    if (c.ConvexCells.size() >= MaxConvexCells)
    {
      c.ConvexCells.clear();
    }
    auto cell = vtkSmartPointer<vtkGenericCell>::New();
    this->DS->GetCell(id, cell);
    c.ConvexCells.emplace(id, cell);
    return cell;
  }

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

  /// A convex point set's weights are the barycentric coordinates of one
  /// tetrahedron of its triangulation, 0 for its other points (so the least
  /// weight is 0 everywhere): the least of the 4 that are not 0, or 0 where
  /// fewer are (x on a face of that tetrahedron: maybe on the cell's face).
  static double ConvexWeight(const double* w, vtkIdType n)
  {
    double m = HUGE_VAL;
    int nonzero = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (w[i] != 0.0)
      {
        ++nonzero;
        m = std::min(m, w[i]);
      }
    }
    return n <= 4 ? MinWeight(w, n) : (nonzero >= 4 ? m : 0.0);
  }

  /// The reference-cell family of a cell that Inside() polishes; Other
  /// for linear cells and the types it does not know.
  static Family NonLinear(vtkCell* cell)
  {
    return cell->IsLinear() ? Family::Other : FamilyOf(cell->GetCellType());
  }

  /// The distance of pc to the faces of the reference cell of its family
  /// (negative outside).
  static double Distance(Family family, const double pc[3])
  {
    const double r = pc[0], s = pc[1], t = pc[2];
    switch (family)
    {
      case Family::Tetra:
        return std::min(std::min(r, s), std::min(t, 1.0 - r - s - t));
      case Family::Hexahedron:
        return std::min(std::min(std::min(r, 1.0 - r), std::min(s, 1.0 - s)), std::min(t, 1.0 - t));
      default: // wedge
        return std::min(std::min(std::min(r, s), 1.0 - r - s), std::min(t, 1.0 - t));
    }
  }

  /// How far inside the cell x is (its parametric coordinates pc and
  /// interpolation weights w from EvaluatePosition): > Band clearly inside,
  /// within +-Band on a face. Linear cells: the least weight (barycentric
  /// coordinates). Non-linear cells, whose weights are negative inside the
  /// cell: pc is first polished by Newton's method (Solve, w recomputed),
  /// then the distance of pc to the faces of the reference cell of its
  /// family. id: the cell's id (for the cached Jacobian).
  /// Locate x in cell: its parametric coordinates pc, weights w and how far
  /// inside it is (mw, as Inside()). Non-linear cells: Newton's method from
  /// the reference cell's centre (Solve); where it converges, x is in the
  /// cell iff mw >= -Band (a point further out is outside, not sampled by
  /// extrapolation); VTK's EvaluatePosition only where it does not
  /// converge (it costs hundreds of evaluations of a higher-order cell's
  /// functions). Linear cells: EvaluatePosition. False: x is not in it.
  bool Locate(LocatorCache& c, vtkCell* cell, vtkIdType id, const double x[3], double pc[3],
    double* w, double& mw) const
  {
    const Family family = NonLinear(cell);
    if (family != Family::Other)
    {
      const double third = 1.0 / 3.0;
      pc[0] = pc[1] = pc[2] = family == Family::Tetra ? 0.25 : 0.5;
      if (family == Family::Wedge)
      {
        pc[0] = pc[1] = third;
      }
      if (this->Solve(c, cell, id, x, pc, w))
      {
        mw = Distance(family, pc);
        return mw >= -Band;
      }
    }
    double closest[3], dist2;
    int subId;
    if (cell->EvaluatePosition(x, closest, subId, pc, dist2, w) != 1 || !(dist2 <= this->Tol2))
    {
      return false;
    }
    mw = this->Inside(c, cell, id, x, pc, w);
    return true;
  }

  double Inside(LocatorCache& c, vtkCell* cell, vtkIdType id, const double x[3], double pc[3],
    double* w) const
  {
    const Family family = NonLinear(cell);
    if (family == Family::Other)
    {
      return cell->GetCellType() == VTK_CONVEX_POINT_SET
        ? ConvexWeight(w, cell->GetNumberOfPoints())
        : MinWeight(w, cell->GetNumberOfPoints());
    }
    this->Solve(c, cell, id, x, pc, w);
    return Distance(family, pc);
  }

  /// Bernstein basis of a Bezier tetrahedron of one order: per point its
  /// exponents of the barycentric coordinates (Lambda order) and its
  /// multinomial coefficient.
  struct Bernstein
  {
    int Order = 0;
    int Lambda[4] = { 0, 1, 2, 3 }; // slot j of an index: barycentric Lambda[j]
    std::vector<std::array<int, 4>> Exponents;
    std::vector<double> Coefficients;
  };

  /// The interpolation functions of cell at q. VTK 9.2's
  /// vtkBezierTetra::InterpolateFunctions recurses de Casteljau's algorithm
  /// over every path (4^order calls: about 1 ms at order 3, over 100 ms at
  /// order 6); a Bezier tetrahedron with a table (BuildBernstein) is
  /// evaluated here in closed form instead.
  void Functions(vtkCell* cell, const double q[3], double* w) const
  {
    if (cell->GetCellType() == VTK_BEZIER_TETRAHEDRON)
    {
      auto it = this->Tables.find(cell->GetNumberOfPoints());
      if (it != this->Tables.end())
      {
        EvalBernstein(it->second, q, w);
        return;
      }
    }
    cell->InterpolateFunctions(q, w);
  }

  static void EvalBernstein(const Bernstein& b, const double q[3], double* w)
  {
    const double bary[4] = { q[0], q[1], q[2], 1.0 - q[0] - q[1] - q[2] };
    double pw[4][32];
    for (int j = 0; j < 4; ++j)
    {
      const double l = bary[b.Lambda[j]];
      pw[j][0] = 1.0;
      for (int e = 1; e <= b.Order; ++e)
      {
        pw[j][e] = pw[j][e - 1] * l;
      }
    }
    for (std::size_t k = 0; k < b.Exponents.size(); ++k)
    {
      const auto& e = b.Exponents[k];
      w[k] = b.Coefficients[k] * pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]] * pw[3][e[3]];
    }
  }

  /// A table for the Bezier tetrahedra of cell's order, kept only where it
  /// gives VTK's functions (to 1e-10) at test points, whichever barycentric
  /// coordinate each slot of VTK's index is; none for rational cells, the
  /// 15-point tetrahedron and orders above 30.
  void BuildBernstein(vtkCell* cell)
  {
    const vtkIdType n = cell->GetNumberOfPoints();
    if (this->Tables.count(n) || n == 15 || this->DS->GetPointData()->GetRationalWeights())
    {
      return;
    }
    int p = 1;
    while ((p + 1) * (p + 2) * (p + 3) / 6 < n)
    {
      ++p;
    }
    if ((p + 1) * (p + 2) * (p + 3) / 6 != n || p > 30)
    {
      return;
    }
    Bernstein b;
    b.Order = p;
    std::vector<double> fact(p + 1, 1.0);
    for (int i = 1; i <= p; ++i)
    {
      fact[i] = fact[i - 1] * i;
    }
    for (vtkIdType k = 0; k < n; ++k)
    {
      vtkIdType bi[4];
      vtkHigherOrderTetra::BarycentricIndex(k, bi, p);
      b.Exponents.push_back({ static_cast<int>(bi[0]), static_cast<int>(bi[1]),
        static_cast<int>(bi[2]), static_cast<int>(bi[3]) });
      b.Coefficients.push_back(fact[p] / (fact[bi[0]] * fact[bi[1]] * fact[bi[2]] * fact[bi[3]]));
    }
    const double tests[2][3] = { { 0.13, 0.21, 0.29 }, { 0.41, 0.07, 0.17 } };
    std::vector<double> ref(2 * n), mine(n);
    cell->InterpolateFunctions(tests[0], ref.data());
    cell->InterpolateFunctions(tests[1], ref.data() + n);
    int perm[4] = { 0, 1, 2, 3 };
    do
    {
      std::copy(perm, perm + 4, b.Lambda);
      bool same = true;
      for (int t = 0; t < 2 && same; ++t)
      {
        EvalBernstein(b, tests[t], mine.data());
        for (vtkIdType k = 0; k < n && same; ++k)
        {
          same = std::abs(mine[k] - ref[t * n + k]) <= 1e-10;
        }
      }
      if (same)
      {
        this->Tables.emplace(n, std::move(b));
        return;
      }
    } while (std::next_permutation(perm, perm + 4));
  }

  /// x(q) = sum of the cell's points weighted by its functions at q.
  void Map(vtkCell* cell, const double q[3], double* w, double out[3]) const
  {
    this->Functions(cell, q, w);
    vtkPoints* pts = cell->GetPoints();
    out[0] = out[1] = out[2] = 0.0;
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      double p[3];
      pts->GetPoint(k, p);
      out[0] += w[k] * p[0];
      out[1] += w[k] * p[1];
      out[2] += w[k] * p[2];
    }
  }

  /// The inverse of the Jacobian of x(pc) at q by forward differences of the
  /// interpolation functions (VTK's InterpolateDerivs has no common layout
  /// across the higher-order types, and is wrong for some of them); xq =
  /// x(q), tmp: the cell's point count of doubles. False where singular.
  bool Jacobian(vtkCell* cell, const double q[3], const double xq[3], double* tmp,
    double inv[3][3]) const
  {
    const double h = 1e-7;
    double col[3][3];
    for (int j = 0; j < 3; ++j)
    {
      double qj[3] = { q[0], q[1], q[2] };
      qj[j] += h;
      this->Map(cell, qj, tmp, col[j]);
      for (int i = 0; i < 3; ++i)
      {
        col[j][i] = (col[j][i] - xq[i]) / h;
      }
    }
    // col[j] is column j of the Jacobian; invert its transpose's transpose.
    double m[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        m[i][j] = col[j][i];
      }
    }
    const double det = vtkMath::Determinant3x3(m);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det))
    {
      return false;
    }
    vtkMath::Invert3x3(m, inv);
    return true;
  }

  /// Newton's method on x(pc) = x from pc (EvaluatePosition of non-linear
  /// cells stops at about 1e-5 in pc; a previous sample's pc is closer
  /// still): the Jacobian is reused while the residual keeps falling by 4x
  /// per step (it is cached per cell, so a particle inside one cell often
  /// needs no new one), and recomputed otherwise; a step is kept only where
  /// it reduces the residual; it stops once the correction is below
  /// round-off or the residual cannot fall, and after MaxMaps evaluations of
  /// the cell's functions at most. pc and w: the best coordinates and their
  /// weights. True where x(pc) is within the locator's tolerance of x.
  bool Solve(LocatorCache& c, vtkCell* cell, vtkIdType id, const double x[3], double pc[3],
    double* w) const
  {
    constexpr int MaxMaps = 12;
    const vtkIdType n = cell->GetNumberOfPoints();
    double* trial = Room(c.Derivs, n);
    double xc[3];
    this->Map(cell, pc, w, xc);
    int maps = 1;
    double res[3] = { x[0] - xc[0], x[1] - xc[1], x[2] - xc[2] };
    double last = vtkMath::Norm(res);
    bool fresh = false; // the Jacobian was computed at pc
    while (last > 0.0 && maps < MaxMaps)
    {
      if (c.JacobianCell != id || id < 0)
      {
        if (maps + 4 > MaxMaps || !this->Jacobian(cell, pc, xc, trial, c.Jinv))
        {
          c.JacobianCell = -1;
          break;
        }
        maps += 3;
        c.JacobianCell = id;
        fresh = true;
      }
      double d[3];
      vtkMath::Multiply3x3(c.Jinv, res, d);
      if (!(std::max(std::max(std::abs(d[0]), std::abs(d[1])), std::abs(d[2])) > 1e-14))
      {
        break; // below round-off (or not finite)
      }
      const double next[3] = { pc[0] + d[0], pc[1] + d[1], pc[2] + d[2] };
      double xn[3];
      this->Map(cell, next, trial, xn);
      ++maps;
      const double rn[3] = { x[0] - xn[0], x[1] - xn[1], x[2] - xn[2] };
      const double r = vtkMath::Norm(rn);
      if (!(r < last))
      {
        if (fresh)
        {
          break; // no better with the Jacobian at pc: round-off reached
        }
        c.JacobianCell = -1; // an old Jacobian: compute one at pc
        continue;
      }
      if (!(r <= 0.25 * last))
      {
        c.JacobianCell = -1; // slow: a new Jacobian for the next step
      }
      fresh = false;
      std::copy(next, next + 3, pc);
      std::copy(xn, xn + 3, xc);
      std::copy(rn, rn + 3, res);
      std::copy(trial, trial + n, w);
      last = r;
    }
    return last * last <= this->Tol2;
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
  bool AnyNonLinear = false; // a cell that Locate() finds by Newton's method
  bool AnyPolyhedron = false; // a polyhedron or higher-order wedge: sampled under PolyhedronMutex()
  std::map<vtkIdType, Bernstein> Tables; // Bezier tetrahedra by point count

  static std::mutex& PolyhedronMutex()
  {
    static std::mutex m;
    return m;
  }
};

struct CompositeCache : public FieldCache
{
  std::vector<std::unique_ptr<FieldCache>> Caches;
  int Last = 0;
};

/// One leaf of a composite field.
struct Block
{
  std::unique_ptr<Leaf> F;
  std::array<double, 6> Bounds;
  int Level = 0;            ///< AMR level (0 outside AMR): finer levels answer first
  int Index = 0;            ///< position in the composite's traversal
  std::vector<int> Rivals;  ///< overlapping blocks that answer before this one
};

inline bool InBox(const std::array<double, 6>& b, const double x[3])
{
  return x[0] >= b[0] && x[0] <= b[1] && x[1] >= b[2] && x[1] <= b[3] && x[2] >= b[4] &&
    x[2] <= b[5];
}

/**
 * A field of several leaves. Where leaves overlap, the answer is canonical
 * (independent of the hint, the last block used and the thread schedule):
 * among the blocks that hold x, a cell not flagged REFINEDCELL or HIDDENCELL
 * first, then the finest AMR level, a valid vector, the lowest claim (see
 * FieldCache::Claim) and the first block in traversal order.
 */
class CompositeField : public Field
{
public:
  explicit CompositeField(std::vector<Block>&& blocks)
    : Blocks(std::move(blocks))
  {
    const std::size_t n = this->Blocks.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const auto& bb = this->Blocks[i].Bounds;
        this->Bounds[2 * k] = i ? std::min(this->Bounds[2 * k], bb[2 * k]) : bb[2 * k];
        this->Bounds[2 * k + 1] = i ? std::max(this->Bounds[2 * k + 1], bb[2 * k + 1]) : bb[2 * k + 1];
      }
      this->Order.push_back(static_cast<int>(i));
    }
    // Canonical order: finest level first, then traversal order.
    std::stable_sort(this->Order.begin(), this->Order.end(),
      [this](int a, int b) { return this->Blocks[a].Level > this->Blocks[b].Level; });
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = 0; j < n; ++j)
      {
        if (i != j && Before(this->Blocks[j], this->Blocks[i]) &&
          Overlap(this->Blocks[i].Bounds, this->Blocks[j].Bounds, false))
        {
          this->Blocks[i].Rivals.push_back(static_cast<int>(j));
        }
      }
    }
  }

  std::unique_ptr<FieldCache> NewCache() const override
  {
    auto c = std::make_unique<CompositeCache>();
    for (const auto& b : this->Blocks)
    {
      c->Caches.push_back(b.F->NewCache());
    }
    return c;
  }

  SampleStatus Sample(const double x[3], double v[3], FieldCache& base) const override
  {
    CompositeCache& c = static_cast<CompositeCache&>(base);
    const int n = static_cast<int>(this->Blocks.size());
    // The hint is (cell in block) * n + block: the particle's own last cell.
    int start = c.Last;
    if (base.Hint >= 0)
    {
      start = static_cast<int>(base.Hint % n);
      c.Caches[start]->Hint = base.Hint / n;
    }
    Answer first;
    if (InBox(this->Blocks[start].Bounds, x))
    {
      first = this->Ask(start, x, c);
      // Clearly inside an unflagged cell and no block that answers first
      // holds x: the canonical answer.
      if (first.Status == SampleStatus::Ok && !first.Flagged && first.Claim == -HUGE_VAL &&
        !this->RivalHolds(start, x))
      {
        return this->Take(first, v, c);
      }
    }
    // Every block that holds x, in canonical order.
    Answer best;
    for (int b : this->Order)
    {
      if (!InBox(this->Blocks[b].Bounds, x))
      {
        continue;
      }
      const Answer a = b == first.Block ? first : this->Ask(b, x, c);
      if (a.Block >= 0 && (best.Block < 0 || this->Better(a, best)))
      {
        best = a;
      }
      if (best.Block >= 0 && best.Status == SampleStatus::Ok && !best.Flagged &&
        best.Claim == -HUGE_VAL)
      {
        break; // no later block can answer before it
      }
    }
    if (best.Block < 0)
    {
      base.Claim = -HUGE_VAL;
      return SampleStatus::Outside;
    }
    return this->Take(best, v, c);
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

  /// Pairs of blocks of one level whose domains overlap (with a volume), and
  /// of those the pairs whose vectors differ at a few points of the overlap.
  void CheckOverlaps(long long& pairs, long long& disagreeing) const
  {
    pairs = disagreeing = 0;
    const std::size_t n = this->Blocks.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = i + 1; j < n; ++j)
      {
        const Block& a = this->Blocks[i];
        const Block& b = this->Blocks[j];
        if (a.Level != b.Level || !Overlap(a.Bounds, b.Bounds, true))
        {
          continue;
        }
        bool shared = false;
        if (this->Disagree(a, b, shared))
        {
          ++disagreeing;
        }
        pairs += shared ? 1 : 0;
      }
    }
  }

private:
  struct Answer
  {
    int Block = -1; // -1: x is outside every block asked
    SampleStatus Status = SampleStatus::Outside;
    bool Flagged = false;
    double Claim = -HUGE_VAL;
    double V[3] = { 0, 0, 0 };
  };

  /// a answers before b where both hold x with equal flags, status and claim.
  static bool Before(const Block& a, const Block& b)
  {
    return a.Level > b.Level || (a.Level == b.Level && a.Index < b.Index);
  }

  /// Boxes a and b overlap (strict: with a volume).
  static bool Overlap(const std::array<double, 6>& a, const std::array<double, 6>& b, bool strict)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double lo = std::max(a[2 * k], b[2 * k]), hi = std::min(a[2 * k + 1], b[2 * k + 1]);
      if (strict ? !(lo < hi) : !(lo <= hi))
      {
        return false;
      }
    }
    return true;
  }

  Answer Ask(int b, const double x[3], CompositeCache& c) const
  {
    Answer a;
    FieldCache& sub = *c.Caches[b];
    a.Status = this->Blocks[b].F->Sample(x, a.V, sub);
    if (a.Status == SampleStatus::Outside)
    {
      return a;
    }
    a.Block = b;
    a.Claim = sub.Claim;
    a.Flagged = this->Blocks[b].F->Flagged(x, sub);
    return a;
  }

  bool Better(const Answer& a, const Answer& b) const
  {
    if (a.Flagged != b.Flagged)
    {
      return !a.Flagged;
    }
    const Block& ba = this->Blocks[a.Block];
    const Block& bb = this->Blocks[b.Block];
    if (ba.Level != bb.Level)
    {
      return ba.Level > bb.Level;
    }
    if (a.Status != b.Status)
    {
      return a.Status == SampleStatus::Ok;
    }
    if (a.Claim != b.Claim)
    {
      return a.Claim < b.Claim;
    }
    return ba.Index < bb.Index;
  }

  bool RivalHolds(int b, const double x[3]) const
  {
    for (int r : this->Blocks[b].Rivals)
    {
      if (InBox(this->Blocks[r].Bounds, x))
      {
        return true;
      }
    }
    return false;
  }

  SampleStatus Take(const Answer& a, double v[3], CompositeCache& c) const
  {
    const int n = static_cast<int>(this->Blocks.size());
    v[0] = a.V[0];
    v[1] = a.V[1];
    v[2] = a.V[2];
    c.Last = a.Block;
    c.Claim = a.Claim;
    const long long h = c.Caches[a.Block]->Hint;
    c.Hint = h >= 0 ? h * n + a.Block : -1;
    return a.Status;
  }

  /// Sample a 3 x 3 x 3 lattice of the boxes' intersection in both blocks:
  /// true when a point both hold (unflagged, valid) has different vectors.
  /// shared: some point is held by both.
  static bool Disagree(const Block& a, const Block& b, bool& shared)
  {
    auto ca = a.F->NewCache();
    auto cb = b.F->NewCache();
    bool differ = false;
    for (int p = 0; p < 27; ++p)
    {
      const int ijk[3] = { p % 3, (p / 3) % 3, p / 9 };
      double x[3];
      for (int k = 0; k < 3; ++k)
      {
        const double lo = std::max(a.Bounds[2 * k], b.Bounds[2 * k]);
        const double hi = std::min(a.Bounds[2 * k + 1], b.Bounds[2 * k + 1]);
        x[k] = lo + (hi - lo) * (ijk[k] + 0.5) / 3.0;
      }
      double va[3], vb[3];
      if (a.F->Sample(x, va, *ca) != SampleStatus::Ok || b.F->Sample(x, vb, *cb) != SampleStatus::Ok ||
        a.F->Flagged(x, *ca) || b.F->Flagged(x, *cb))
      {
        continue;
      }
      shared = true;
      const double scale = std::max(vtkMath::Norm(va), vtkMath::Norm(vb));
      if (std::sqrt(vtkMath::Distance2BetweenPoints(va, vb)) > 1e-5 * scale)
      {
        differ = true;
      }
    }
    return differ;
  }

  std::vector<Block> Blocks;
  std::vector<int> Order; // canonical: finest level first, then traversal order
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
};

//------------------------------------------------------------------------------
// Connectivity checks. VTK trusts a dataset's cells: a point id out of range,
// a point count that does not fit the cell's type or a malformed polyhedron
// would be read out of bounds by the locator and the cells. One pass, when
// the field is built, refuses them (the first bad cell, named).

/// The VTKCellType name of type (vtkCellTypes::GetClassNameFromTypeId of
/// VTK 9.2 is off by one from VTK_LAGRANGE_QUADRILATERAL on).
const char* TypeName(int type)
{
  static const std::pair<int, const char*> names[] = { { VTK_EMPTY_CELL, "VTK_EMPTY_CELL" },
    { VTK_VERTEX, "VTK_VERTEX" }, { VTK_POLY_VERTEX, "VTK_POLY_VERTEX" }, { VTK_LINE, "VTK_LINE" },
    { VTK_POLY_LINE, "VTK_POLY_LINE" }, { VTK_TRIANGLE, "VTK_TRIANGLE" },
    { VTK_TRIANGLE_STRIP, "VTK_TRIANGLE_STRIP" }, { VTK_POLYGON, "VTK_POLYGON" },
    { VTK_PIXEL, "VTK_PIXEL" }, { VTK_QUAD, "VTK_QUAD" }, { VTK_TETRA, "VTK_TETRA" },
    { VTK_VOXEL, "VTK_VOXEL" }, { VTK_HEXAHEDRON, "VTK_HEXAHEDRON" }, { VTK_WEDGE, "VTK_WEDGE" },
    { VTK_PYRAMID, "VTK_PYRAMID" }, { VTK_PENTAGONAL_PRISM, "VTK_PENTAGONAL_PRISM" },
    { VTK_HEXAGONAL_PRISM, "VTK_HEXAGONAL_PRISM" }, { VTK_QUADRATIC_EDGE, "VTK_QUADRATIC_EDGE" },
    { VTK_QUADRATIC_TRIANGLE, "VTK_QUADRATIC_TRIANGLE" }, { VTK_QUADRATIC_QUAD, "VTK_QUADRATIC_QUAD" },
    { VTK_QUADRATIC_POLYGON, "VTK_QUADRATIC_POLYGON" }, { VTK_QUADRATIC_TETRA, "VTK_QUADRATIC_TETRA" },
    { VTK_QUADRATIC_HEXAHEDRON, "VTK_QUADRATIC_HEXAHEDRON" },
    { VTK_QUADRATIC_WEDGE, "VTK_QUADRATIC_WEDGE" }, { VTK_QUADRATIC_PYRAMID, "VTK_QUADRATIC_PYRAMID" },
    { VTK_BIQUADRATIC_QUAD, "VTK_BIQUADRATIC_QUAD" },
    { VTK_TRIQUADRATIC_HEXAHEDRON, "VTK_TRIQUADRATIC_HEXAHEDRON" },
    { VTK_TRIQUADRATIC_PYRAMID, "VTK_TRIQUADRATIC_PYRAMID" },
    { VTK_QUADRATIC_LINEAR_QUAD, "VTK_QUADRATIC_LINEAR_QUAD" },
    { VTK_QUADRATIC_LINEAR_WEDGE, "VTK_QUADRATIC_LINEAR_WEDGE" },
    { VTK_BIQUADRATIC_QUADRATIC_WEDGE, "VTK_BIQUADRATIC_QUADRATIC_WEDGE" },
    { VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON, "VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON" },
    { VTK_BIQUADRATIC_TRIANGLE, "VTK_BIQUADRATIC_TRIANGLE" }, { VTK_CUBIC_LINE, "VTK_CUBIC_LINE" },
    { VTK_CONVEX_POINT_SET, "VTK_CONVEX_POINT_SET" }, { VTK_POLYHEDRON, "VTK_POLYHEDRON" },
    { VTK_LAGRANGE_CURVE, "VTK_LAGRANGE_CURVE" }, { VTK_LAGRANGE_TRIANGLE, "VTK_LAGRANGE_TRIANGLE" },
    { VTK_LAGRANGE_QUADRILATERAL, "VTK_LAGRANGE_QUADRILATERAL" },
    { VTK_LAGRANGE_TETRAHEDRON, "VTK_LAGRANGE_TETRAHEDRON" },
    { VTK_LAGRANGE_HEXAHEDRON, "VTK_LAGRANGE_HEXAHEDRON" }, { VTK_LAGRANGE_WEDGE, "VTK_LAGRANGE_WEDGE" },
    { VTK_LAGRANGE_PYRAMID, "VTK_LAGRANGE_PYRAMID" }, { VTK_BEZIER_CURVE, "VTK_BEZIER_CURVE" },
    { VTK_BEZIER_TRIANGLE, "VTK_BEZIER_TRIANGLE" },
    { VTK_BEZIER_QUADRILATERAL, "VTK_BEZIER_QUADRILATERAL" },
    { VTK_BEZIER_TETRAHEDRON, "VTK_BEZIER_TETRAHEDRON" },
    { VTK_BEZIER_HEXAHEDRON, "VTK_BEZIER_HEXAHEDRON" }, { VTK_BEZIER_WEDGE, "VTK_BEZIER_WEDGE" },
    { VTK_BEZIER_PYRAMID, "VTK_BEZIER_PYRAMID" } };
  for (const auto& n : names)
  {
    if (n.first == type)
    {
      return n.second;
    }
  }
  if (type >= VTK_PARAMETRIC_CURVE && type <= VTK_PARAMETRIC_HEX_REGION)
  {
    return "a parametric cell";
  }
  if (type >= VTK_HIGHER_ORDER_EDGE && type <= VTK_HIGHER_ORDER_HEXAHEDRON)
  {
    return "a generic higher-order cell";
  }
  return "unknown";
}

std::string CellName(vtkIdType c, int type)
{
  return "cell " + std::to_string(c) + " (type " + std::to_string(type) + ", " + TypeName(type) + ")";
}

/// The point count of a fixed-size cell type; 0: variable; -1: a type the
/// field cannot sample (empty, parametric, generic higher order, unknown).
vtkIdType FixedCount(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return 1;
    case VTK_LINE:
      return 2;
    case VTK_TRIANGLE:
    case VTK_QUADRATIC_EDGE:
      return 3;
    case VTK_PIXEL:
    case VTK_QUAD:
    case VTK_TETRA:
    case VTK_CUBIC_LINE:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
    case VTK_QUADRATIC_TRIANGLE:
    case VTK_QUADRATIC_LINEAR_QUAD:
      return 6;
    case VTK_BIQUADRATIC_TRIANGLE:
      return 7;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
    case VTK_QUADRATIC_QUAD:
      return 8;
    case VTK_BIQUADRATIC_QUAD:
      return 9;
    case VTK_PENTAGONAL_PRISM:
    case VTK_QUADRATIC_TETRA:
      return 10;
    case VTK_HEXAGONAL_PRISM:
    case VTK_QUADRATIC_LINEAR_WEDGE:
      return 12;
    case VTK_QUADRATIC_PYRAMID:
      return 13;
    case VTK_QUADRATIC_WEDGE:
      return 15;
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
      return 18;
    case VTK_TRIQUADRATIC_PYRAMID:
      return 19;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      return 24;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    case VTK_POLY_VERTEX:
    case VTK_POLY_LINE:
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
    case VTK_QUADRATIC_POLYGON:
    case VTK_CONVEX_POINT_SET:
    case VTK_POLYHEDRON:
    case VTK_LAGRANGE_CURVE:
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_CURVE:
    case VTK_BEZIER_TRIANGLE:
    case VTK_BEZIER_QUADRILATERAL:
    case VTK_BEZIER_TETRAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
    case VTK_BEZIER_WEDGE:
      return 0;
    default:
      return -1; // VTK_EMPTY_CELL, parametric, VTK_HIGHER_ORDER_*, pyramids of order n, unknown
  }
}

/// Least point count of a variable-size type.
vtkIdType LeastCount(int type)
{
  switch (type)
  {
    case VTK_POLY_VERTEX:
      return 1;
    case VTK_POLY_LINE:
    case VTK_LAGRANGE_CURVE:
    case VTK_BEZIER_CURVE:
      return 2;
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      return 3;
    case VTK_QUADRATIC_POLYGON:
      return 6;
    default: // convex point set, polyhedron, the quadrilaterals and 3D cells of order n
      return 4;
  }
}

/// Some order p >= 1 with f(p) == n (f increasing).
template <typename F>
bool SomeOrder(vtkIdType n, F f)
{
  for (vtkIdType p = 1;; ++p)
  {
    const vtkIdType m = f(p);
    if (m >= n)
    {
      return m == n;
    }
  }
}

/// The point count of a Lagrange or Bezier cell of type with the degrees
/// deg (nullptr: uniform order, from n as VTK infers it): n fits.
bool HigherOrderFits(int type, vtkIdType n, const double* deg)
{
  switch (type)
  {
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      return n == 7 || SomeOrder(n, [](vtkIdType p) { return (p + 1) * (p + 2) / 2; });
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return n == 15 || SomeOrder(n, [](vtkIdType p) { return (p + 1) * (p + 2) * (p + 3) / 6; });
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      return deg ? (deg[0] + 1) * (deg[1] + 1) == static_cast<double>(n)
                 : SomeOrder(n, [](vtkIdType p) { return (p + 1) * (p + 1); });
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return deg ? (deg[0] + 1) * (deg[1] + 1) * (deg[2] + 1) == static_cast<double>(n)
                 : SomeOrder(n, [](vtkIdType p) { return (p + 1) * (p + 1) * (p + 1); });
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      if (deg)
      {
        return deg[0] == deg[1] &&
          (n == 21 ? deg[0] == 2 && deg[2] == 2
                   : (deg[0] + 1) * (deg[0] + 2) / 2 * (deg[2] + 1) == static_cast<double>(n));
      }
      return n == 21 || SomeOrder(n, [](vtkIdType p) { return (p + 1) * (p + 1) * (p + 2) / 2; });
    default:
      return true; // curves: any n >= 2
  }
}

/// Lagrange and Bezier quadrilaterals, hexahedra and wedges read their
/// orders from the cell data's HigherOrderDegrees when it is set.
bool TakesDegrees(int type)
{
  return type == VTK_LAGRANGE_QUADRILATERAL || type == VTK_LAGRANGE_HEXAHEDRON ||
    type == VTK_LAGRANGE_WEDGE || type == VTK_BEZIER_QUADRILATERAL ||
    type == VTK_BEZIER_HEXAHEDRON || type == VTK_BEZIER_WEDGE;
}

bool IsBezier(int type)
{
  return type >= VTK_BEZIER_CURVE && type <= VTK_BEZIER_WEDGE;
}

/// What a cell's type needs of its point count and of the attribute arrays
/// its cells read: the HigherOrderDegrees (cell data; 3 components, one
/// tuple per cell, whole degrees >= 1) and RationalWeights (point data; 1
/// component, one tuple per point) that VTK reads without a check.
struct TypeRules
{
  vtkDataArray* Degrees = nullptr;
  std::string DegreesProblem; // non-empty: Degrees cannot be read
  vtkIdType NumberOfPoints = 0;
  std::string WeightsProblem; // non-empty: RationalWeights cannot be read

  void Init(vtkDataSet* ds)
  {
    const vtkIdType cells = ds->GetNumberOfCells();
    this->NumberOfPoints = ds->GetNumberOfPoints();
    this->Degrees = ds->GetCellData()->GetHigherOrderDegrees();
    if (this->Degrees &&
      (this->Degrees->GetNumberOfComponents() != 3 || this->Degrees->GetNumberOfTuples() < cells))
    {
      this->DegreesProblem = "the cell data's HigherOrderDegrees array has " +
        std::to_string(this->Degrees->GetNumberOfComponents()) + " components and " +
        std::to_string(this->Degrees->GetNumberOfTuples()) + " tuples for " +
        std::to_string(cells) + " cells (3 components, a tuple per cell are needed)";
    }
    vtkDataArray* w = ds->GetPointData()->GetRationalWeights();
    if (w && (w->GetNumberOfComponents() != 1 || w->GetNumberOfTuples() < this->NumberOfPoints))
    {
      this->WeightsProblem = "the point data's RationalWeights array has " +
        std::to_string(w->GetNumberOfComponents()) + " components and " +
        std::to_string(w->GetNumberOfTuples()) + " tuples for " +
        std::to_string(this->NumberOfPoints) + " points (1 component, a tuple per point are needed)";
    }
  }

  /// A cell c of type with n points can be sampled; else why (when asked).
  bool Fits(vtkIdType c, int type, vtkIdType n, std::string* why) const
  {
    if (type == VTK_EMPTY_CELL)
    {
      return true; // holds no point (a blanked cell of an explicit structured grid)
    }
    const vtkIdType fixed = FixedCount(type);
    if (fixed < 0)
    {
      return Say(why, "has a type the field cannot sample");
    }
    if (fixed > 0)
    {
      return n == fixed ||
        Say(why, "has " + std::to_string(n) + " points; its type needs " + std::to_string(fixed));
    }
    if (n < LeastCount(type))
    {
      return Say(why, "has " + std::to_string(n) + " points; its type needs at least " +
          std::to_string(LeastCount(type)));
    }
    if (type == VTK_QUADRATIC_POLYGON && n % 2 != 0)
    {
      return Say(why, "has " + std::to_string(n) + " points; a quadratic polygon needs an even count");
    }
    if (IsBezier(type) && !this->WeightsProblem.empty())
    {
      return Say(why, "is a Bezier cell and " + this->WeightsProblem);
    }
    double deg[3];
    const bool degrees = this->Degrees && TakesDegrees(type);
    if (degrees)
    {
      if (!this->DegreesProblem.empty())
      {
        return Say(why, "reads its orders from HigherOrderDegrees and " + this->DegreesProblem);
      }
      this->Degrees->GetTuple(c, deg);
      for (double d : deg)
      {
        if (!(d >= 1.0 && d <= static_cast<double>(n) && d == std::floor(d)))
        {
          return Say(why, "has HigherOrderDegrees (" + std::to_string(deg[0]) + ", " +
              std::to_string(deg[1]) + ", " + std::to_string(deg[2]) +
              "); the degrees must be whole numbers from 1");
        }
      }
    }
    const bool wedge = type == VTK_LAGRANGE_WEDGE || type == VTK_BEZIER_WEDGE;
    if (wedge && (degrees ? (deg[0] < 2.0 || deg[1] < 2.0) : n == 6))
    {
      // VTK 9.2 asserts (or reads out of bounds) evaluating the triangle
      // faces of such a wedge: vtkHigherOrderTriangle::Index needs order >= 1.
      return Say(why, "is a wedge of triangle order 1 (" + std::to_string(n) +
          " points), which VTK cannot evaluate; use VTK_WEDGE");
    }
    return HigherOrderFits(type, n, degrees ? deg : nullptr) ||
      Say(why, "has " + std::to_string(n) + " points, a count no order of its type has" +
          (degrees ? " with its HigherOrderDegrees" : ""));
  }

  static bool Say(std::string* why, const std::string& text)
  {
    if (why)
    {
      *why = text;
    }
    return false;
  }
};

/// The offsets and connectivity of a vtkCellArray, read in place.
template <typename T>
struct CellSpan
{
  const T* Offsets = nullptr;
  const T* Conn = nullptr;
  vtkIdType Size = 0; // connectivity length
};

/// Cell c of span (numbered first + c in the dataset) is well formed: its
/// offsets within the connectivity, its ids in [0, points), its type's
/// rules (type < 0: any count >= least).
template <typename T>
bool CellOk(const CellSpan<T>& s, vtkIdType c, vtkIdType first, int type, vtkIdType least,
  const TypeRules& rules, std::string* why)
{
  const vtkIdType b = static_cast<vtkIdType>(s.Offsets[c]);
  const vtkIdType e = static_cast<vtkIdType>(s.Offsets[c + 1]);
  if (!(b >= 0 && b <= e && e <= s.Size))
  {
    return TypeRules::Say(why, "has offsets [" + std::to_string(b) + ", " + std::to_string(e) +
        ") outside the connectivity of " + std::to_string(s.Size) + " ids");
  }
  const vtkIdType np = rules.NumberOfPoints;
  for (vtkIdType k = b; k < e; ++k)
  {
    const vtkIdType id = static_cast<vtkIdType>(s.Conn[k]);
    if (id < 0 || id >= np)
    {
      return TypeRules::Say(why, "has point id " + std::to_string(id) + ", out of range [0, " +
          std::to_string(np) + ")");
    }
  }
  if (type < 0)
  {
    return e - b >= least ||
      TypeRules::Say(why, "has " + std::to_string(e - b) + " points; it needs at least " +
          std::to_string(least));
  }
  return rules.Fits(first + c, type, e - b, why);
}

/// The first bad cell of cells (numbered from first), with its types
/// (nullptr: every cell is of type -1 and needs least points), in parallel;
/// -1 when none.
template <typename T>
vtkIdType FirstBadCell(const CellSpan<T>& s, vtkIdType n, vtkIdType first,
  const unsigned char* types, vtkIdType least, const TypeRules& rules)
{
  std::atomic<vtkIdType> bad(n);
  vtkSMPTools::For(0, n, 4096, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end && c < bad.load(std::memory_order_relaxed); ++c)
    {
      const int type = types ? types[first + c] : -1;
      if (!CellOk(s, c, first, type, least, rules, nullptr))
      {
        vtkIdType seen = bad.load();
        while (c < seen && !bad.compare_exchange_weak(seen, c))
        {
        }
        return;
      }
    }
  });
  return bad.load() < n ? bad.load() : -1;
}

/// The cells of ca (numbered from first) are well formed; else why.
bool CheckCellArray(vtkCellArray* ca, vtkIdType first, const unsigned char* types,
  vtkIdType least, const char* what, const TypeRules& rules, std::string& why)
{
  const vtkIdType n = ca ? ca->GetNumberOfCells() : 0;
  if (n == 0)
  {
    return true;
  }
  auto check = [&](auto span) {
    const vtkIdType c = FirstBadCell(span, n, first, types, least, rules);
    if (c < 0)
    {
      return true;
    }
    std::string cause;
    CellOk(span, c, first, types ? types[first + c] : -1, least, rules, &cause);
    why = types ? CellName(first + c, types[first + c]) + " " + cause
                : "cell " + std::to_string(first + c) + " (" + what + ") " + cause;
    return false;
  };
  if (ca->IsStorage64Bit())
  {
    CellSpan<vtkTypeInt64> s{ ca->GetOffsetsArray64()->GetPointer(0),
      ca->GetConnectivityArray64()->GetPointer(0),
      ca->GetConnectivityArray64()->GetNumberOfValues() };
    return check(s);
  }
  CellSpan<vtkTypeInt32> s{ ca->GetOffsetsArray32()->GetPointer(0),
    ca->GetConnectivityArray32()->GetPointer(0),
    ca->GetConnectivityArray32()->GetNumberOfValues() };
  return check(s);
}

/// The face stream of polyhedron c: at least 4 faces of at least 3 ids,
/// within the faces array, every id one of the cell's points.
bool PolyhedronOk(vtkUnstructuredGrid* ug, vtkIdType c, vtkIdList* ids, std::string& why)
{
  vtkIdTypeArray* faces = ug->GetFaces();
  vtkIdTypeArray* locs = ug->GetFaceLocations();
  const vtkIdType size = faces ? faces->GetNumberOfValues() : 0;
  const vtkIdType loc = locs && c < locs->GetNumberOfValues() ? locs->GetValue(c) : -1;
  if (loc < 0 || loc >= size)
  {
    why = "has no face stream (a polyhedron needs its faces)";
    return false;
  }
  const vtkIdType* f = faces->GetPointer(0);
  const vtkIdType nf = f[loc];
  if (nf < 4)
  {
    why = "has " + std::to_string(nf) + " faces; a polyhedron needs at least 4";
    return false;
  }
  ug->GetCellPoints(c, ids);
  std::vector<vtkIdType> own(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
  std::sort(own.begin(), own.end());
  vtkIdType p = loc + 1;
  for (vtkIdType k = 0; k < nf; ++k)
  {
    const vtkIdType m = p < size ? f[p] : -1;
    if (m < 3 || m > size - p - 1)
    {
      why = "has face " + std::to_string(k) + " of " +
        (m < 0 ? std::string("no size") : std::to_string(m) + " ids") +
        (m >= 0 && m < 3 ? " (3 are needed)" : " past the end of the faces array");
      return false;
    }
    for (vtkIdType j = p + 1; j <= p + m; ++j)
    {
      if (!std::binary_search(own.begin(), own.end(), f[j]))
      {
        why = "has face " + std::to_string(k) + " with point id " + std::to_string(f[j]) +
          ", not one of the cell's points";
        return false;
      }
    }
    p += m + 1;
  }
  return true;
}

bool CheckUnstructured(vtkUnstructuredGrid* ug, const TypeRules& rules, std::string& why)
{
  const vtkIdType n = ug->GetNumberOfCells();
  vtkUnsignedCharArray* types = ug->GetCellTypesArray();
  if (!types || types->GetNumberOfValues() < n)
  {
    why = "the unstructured grid has " + std::to_string(types ? types->GetNumberOfValues() : 0) +
      " cell types for " + std::to_string(n) + " cells";
    return false;
  }
  if (!CheckCellArray(ug->GetCells(), 0, types->GetPointer(0), 0, "", rules, why))
  {
    return false;
  }
  vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
  bool polyhedra = false;
  for (vtkIdType k = 0; distinct && k < distinct->GetNumberOfValues(); ++k)
  {
    polyhedra = polyhedra || distinct->GetValue(k) == VTK_POLYHEDRON;
  }
  if (polyhedra)
  {
    vtkNew<vtkIdList> ids;
    const unsigned char* t = types->GetPointer(0);
    for (vtkIdType c = 0; c < n; ++c)
    {
      std::string cause;
      if (t[c] == VTK_POLYHEDRON && !PolyhedronOk(ug, c, ids, cause))
      {
        why = CellName(c, VTK_POLYHEDRON) + " " + cause;
        return false;
      }
    }
  }
  return true;
}

bool CheckPolyData(vtkPolyData* pd, const TypeRules& rules, std::string& why)
{
  struct Part
  {
    vtkCellArray* Cells;
    vtkIdType Least;
    const char* What;
  };
  const Part parts[4] = { { pd->GetVerts(), 1, "a vertex" }, { pd->GetLines(), 2, "a line" },
    { pd->GetPolys(), 3, "a polygon" }, { pd->GetStrips(), 3, "a triangle strip" } };
  vtkIdType first = 0;
  for (const Part& p : parts)
  {
    if (!CheckCellArray(p.Cells, first, nullptr, p.Least, p.What, rules, why))
    {
      return false;
    }
    first += p.Cells ? p.Cells->GetNumberOfCells() : 0;
  }
  return true;
}

/// Any other point set (mapped grids): serially, through the generic API.
bool CheckOtherCells(vtkDataSet* ds, const TypeRules& rules, std::string& why)
{
  vtkNew<vtkIdList> ids;
  const vtkIdType np = ds->GetNumberOfPoints();
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    const int type = ds->GetCellType(c);
    ds->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      if (ids->GetId(k) < 0 || ids->GetId(k) >= np)
      {
        why = CellName(c, type) + " has point id " + std::to_string(ids->GetId(k)) +
          ", out of range [0, " + std::to_string(np) + ")";
        return false;
      }
    }
    std::string cause;
    if (!rules.Fits(c, type, ids->GetNumberOfIds(), &cause))
    {
      why = CellName(c, type) + " " + cause;
      return false;
    }
  }
  return true;
}

/// A structured grid has one point per node of its dimensions.
bool CheckStructuredPoints(vtkStructuredGrid* sg, std::string& why)
{
  int dims[3];
  sg->GetDimensions(dims);
  const long long nodes = static_cast<long long>(std::max(dims[0], 0)) * std::max(dims[1], 0) *
    std::max(dims[2], 0);
  const long long have = sg->GetPoints() ? sg->GetPoints()->GetNumberOfPoints() : -1;
  if (nodes > 0 && have != nodes)
  {
    why = "structured grid of dimensions " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " has " +
      (have < 0 ? std::string("no points array") : std::to_string(have) + " points") +
      " for " + std::to_string(nodes) + " nodes";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Geometry checks: a flow volume needs a 3D field.

const char* AxisName(int r)
{
  static const char* names[3] = { "x", "y", "z" };
  return names[r];
}

/// Image data: 3D, finite, invertible geometry. flat: the problem is a
/// missing thickness (a composite skips such a block).
bool CheckImage(vtkImageData* img, std::string& why, bool& flat)
{
  int dims[3];
  img->GetDimensions(dims);
  const double* origin = img->GetOrigin();
  const double* spacing = img->GetSpacing();
  const double* dir = img->GetDirectionMatrix()->GetData();
  for (int r = 0; r < 3; ++r)
  {
    if (!std::isfinite(origin[r]) || !std::isfinite(spacing[r]))
    {
      why = "the image's origin or spacing is not finite";
      return false;
    }
  }
  for (int k = 0; k < 9; ++k)
  {
    if (!std::isfinite(dir[k]))
    {
      why = "the image's direction matrix is not finite";
      return false;
    }
  }
  flat = true;
  for (int r = 0; r < 3; ++r)
  {
    if (dims[r] < 2)
    {
      why = std::string("it is a 2D image (1 point along axis ") + "ijk"[r] + ")";
      return false;
    }
    if (spacing[r] == 0.0)
    {
      why = std::string("its spacing along axis ") + "ijk"[r] + " is 0";
      return false;
    }
  }
  // Columns of M = D diag(spacing): singular when their volume vanishes.
  // The spacing (non-zero) only scales the columns: the test takes the
  // direction's columns made unit (scaled by their largest component first,
  // so no square overflows), whatever the spacing's magnitude.
  double c[3][3];
  bool zeroColumn = false;
  for (int col = 0; col < 3; ++col)
  {
    double m = 0.0;
    for (int row = 0; row < 3; ++row)
    {
      m = std::max(m, std::abs(dir[3 * row + col]));
    }
    zeroColumn = zeroColumn || !(m > 0.0);
    for (int row = 0; row < 3; ++row)
    {
      c[col][row] = m > 0.0 ? dir[3 * row + col] / m : 0.0;
    }
    const double n = vtkMath::Norm(c[col]);
    for (int row = 0; row < 3 && n > 0.0; ++row)
    {
      c[col][row] /= n;
    }
  }
  const double det = vtkMath::Determinant3x3(c[0], c[1], c[2]);
  if (zeroColumn || !(std::abs(det) > 1e-12))
  {
    why = "its direction matrix is singular (the image is a plane or a line)";
    return false;
  }
  flat = false;
  return true;
}

/// Rectilinear grid: 3D, enough finite, increasing coordinates.
bool CheckRectilinear(vtkRectilinearGrid* grid, std::string& why, bool& flat)
{
  int dims[3];
  grid->GetDimensions(dims);
  vtkDataArray* c[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
    grid->GetZCoordinates() };
  for (int r = 0; r < 3; ++r)
  {
    const vtkIdType have = c[r] ? c[r]->GetNumberOfTuples() : 0;
    if (have < dims[r])
    {
      why = "the rectilinear grid has " + std::to_string(have) + " " + AxisName(r) +
        " coordinates for " + std::to_string(dims[r]) + " points along " + AxisName(r);
      return false;
    }
    for (int k = 0; k < dims[r]; ++k)
    {
      const double x = c[r]->GetComponent(k, 0);
      if (!std::isfinite(x))
      {
        why = std::string("the rectilinear grid's ") + AxisName(r) +
          " coordinates are not finite (index " + std::to_string(k) + ")";
        return false;
      }
      if (k > 0 && !(x > c[r]->GetComponent(k - 1, 0)))
      {
        if (x == c[r]->GetComponent(0, 0) && dims[r] == 2)
        {
          break; // two equal coordinates: flat, said below
        }
        why = std::string("the rectilinear grid's ") + AxisName(r) +
          " coordinates do not increase strictly (index " + std::to_string(k) +
          "); they must";
        return false;
      }
    }
  }
  flat = true;
  for (int r = 0; r < 3; ++r)
  {
    if (dims[r] < 2 || c[r]->GetComponent(0, 0) == c[r]->GetComponent(dims[r] - 1, 0))
    {
      why = std::string("it is a 2D rectilinear grid (no extent along ") + AxisName(r) + ")";
      return false;
    }
  }
  flat = false;
  return true;
}

/// Point sets: some 3D cell, finite points not all in one plane.
bool CheckPointSet(vtkDataSet* ds, std::string& why, bool& flat)
{
  int maxDim = 0;
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(ds))
  {
    vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
    for (vtkIdType k = 0; distinct && k < distinct->GetNumberOfTuples(); ++k)
    {
      maxDim = std::max(maxDim, vtkCellTypes::GetDimension(distinct->GetValue(k)));
    }
  }
  else
  {
    vtkNew<vtkCellTypes> types;
    ds->GetCellTypes(types);
    for (vtkIdType k = 0; k < types->GetNumberOfTypes(); ++k)
    {
      maxDim = std::max(maxDim, vtkCellTypes::GetDimension(types->GetCellType(k)));
    }
  }
  // Finite points, and the spread of the points about their mean: the
  // least principal axis of a flat set is zero.
  double b[6];
  ds->GetBounds(b);
  const vtkIdType n = ds->GetNumberOfPoints();
  double center[3], scale = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    center[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
    scale = std::max(scale, b[2 * k + 1] - b[2 * k]);
  }
  double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    ds->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      why = "point " + std::to_string(i) + " of the field is not finite";
      return false;
    }
    for (int r = 0; r < 3; ++r)
    {
      p[r] = scale > 0.0 ? (p[r] - center[r]) / scale : 0.0;
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int q = 0; q < 3; ++q)
      {
        cov[r][q] += p[r] * p[q];
      }
    }
  }
  flat = true;
  if (maxDim < 3)
  {
    why = maxDim == 2 ? "it has no 3D cells, only polygons (a surface)"
                      : (maxDim == 1 ? "it has no 3D cells, only lines" : "it has no 3D cells, only vertices");
    return false;
  }
  double* rows[3] = { cov[0], cov[1], cov[2] };
  double eig[3], vec0[3], vec1[3], vec2[3];
  double* vecs[3] = { vec0, vec1, vec2 };
  vtkMath::Jacobi(rows, eig, vecs); // eigenvalues in decreasing order
  if (!(scale > 0.0) || !(eig[2] > 1e-18 * eig[0]))
  {
    why = "its points lie in a plane (or on a line)";
    return false;
  }
  flat = false;
  return true;
}

bool CheckGeometry(vtkDataSet* ds, std::string& why, bool& flat)
{
  flat = false;
  if (auto* img = vtkImageData::SafeDownCast(ds))
  {
    return CheckImage(img, why, flat);
  }
  if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
  {
    return CheckRectilinear(rg, why, flat);
  }
  return CheckPointSet(ds, why, flat);
}

std::string NoThickness(const std::string& why)
{
  return "the field has no thickness: " + why + "; a flow volume needs a 3D field";
}

/// The REFINEDCELL and HIDDENCELL flags of a leaf's cells; empty when none.
std::vector<unsigned char> CellFlags(vtkDataSet* ds)
{
  std::vector<unsigned char> flags;
  vtkUnsignedCharArray* g = ds->GetCellData() ? ds->GetCellData()->GetGhostArray() : nullptr;
  if (!g || g->GetNumberOfComponents() != 1)
  {
    return flags;
  }
  const unsigned char mask = vtkDataSetAttributes::REFINEDCELL | vtkDataSetAttributes::HIDDENCELL;
  const vtkIdType n = std::min(g->GetNumberOfTuples(), ds->GetNumberOfCells());
  bool any = false;
  flags.resize(static_cast<std::size_t>(ds->GetNumberOfCells()), 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    flags[i] = (g->GetValue(i) & mask) ? 1 : 0;
    any = any || flags[i];
  }
  if (!any)
  {
    flags.clear();
  }
  return flags;
}

template <typename T>
std::unique_ptr<Leaf> MakeLeafT(vtkDataSet* ds, vtkDataArray* a, bool cell)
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

/// The field of one leaf; nullptr with error empty: skipped (no points or
/// cells; flat, in a composite: counted in info.FlatBlocks). where names
/// the leaf in errors about its cells.
std::unique_ptr<Leaf> MakeLeaf(vtkDataSet* ds, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error, bool inComposite, const std::string& where)
{
  std::string why;
  auto* sg = vtkStructuredGrid::SafeDownCast(ds);
  if (sg && !CheckStructuredPoints(sg, why))
  {
    error = where + why;
    return nullptr;
  }
  if (ds->GetNumberOfPoints() == 0 || ds->GetNumberOfCells() == 0)
  {
    return nullptr; // nothing to sample: skipped
  }
  // Before anything reads the cells (bounds of a polydata, the locator).
  if (!CheckFieldCells(ds, why))
  {
    error = where + why;
    return nullptr;
  }
  bool flat = false;
  if (!CheckGeometry(ds, why, flat))
  {
    if (flat && inComposite)
    {
      if (info.FlatBlocks++ == 0)
      {
        info.FlatReason = why;
      }
      return nullptr;
    }
    error = flat ? NoThickness(why) : why;
    return nullptr;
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
  std::unique_ptr<Leaf> leaf = a->GetDataType() == VTK_FLOAT ? MakeLeafT<float>(ds, a, cell)
                                                             : MakeLeafT<double>(ds, a, cell);
  if (inComposite)
  {
    leaf->Flags = CellFlags(ds);
  }
  return leaf;
}

std::unique_ptr<Field> MakeCompositeField(vtkCompositeDataSet* cd, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error)
{
  std::vector<Block> blocks;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  auto* amr = vtkUniformGridAMRDataIterator::SafeDownCast(it);
  int index = 0;
  int leaf = 0; // datasets in traversal order, for messages
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ds)
    {
      continue;
    }
    std::string where = "field block " + std::to_string(leaf);
    if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
    {
      where += std::string(" '") + it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME()) + "'";
    }
    ++leaf;
    auto f = MakeLeaf(ds, select, info, error, true, where + ": ");
    if (!error.empty())
    {
      return nullptr;
    }
    if (f)
    {
      Block b;
      f->GetBounds(b.Bounds.data());
      b.F = std::move(f);
      b.Level = amr ? static_cast<int>(amr->GetCurrentLevel()) : 0;
      b.Index = index++;
      blocks.push_back(std::move(b));
    }
  }
  if (blocks.empty())
  {
    error = info.FlatBlocks > 0
      ? "every block of the field has no thickness (" + info.FlatReason +
        "); a flow volume needs a 3D field"
      : "the field is empty: no block has points and cells";
    return nullptr;
  }
  if (blocks.size() == 1)
  {
    return std::move(blocks.front().F);
  }
  auto field = std::make_unique<CompositeField>(std::move(blocks));
  field->CheckOverlaps(info.OverlappingBlockPairs, info.DisagreeingBlockPairs);
  return field;
}

} // namespace

bool CheckFieldCells(vtkDataSet* ds, std::string& why)
{
  if (!ds || vtkImageData::SafeDownCast(ds) || vtkRectilinearGrid::SafeDownCast(ds))
  {
    return true; // implicit cells
  }
  if (auto* sg = vtkStructuredGrid::SafeDownCast(ds))
  {
    return CheckStructuredPoints(sg, why);
  }
  TypeRules rules;
  rules.Init(ds);
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(ds))
  {
    return CheckUnstructured(ug, rules, why);
  }
  if (auto* pd = vtkPolyData::SafeDownCast(ds))
  {
    return CheckPolyData(pd, rules, why);
  }
  return CheckOtherCells(ds, rules, why);
}

bool ReadAnalyticMarker(vtkImageData* image, double params[16], std::string& error)
{
  vtkFieldData* fd = image ? image->GetFieldData() : nullptr;
  vtkDataArray* flow = fd ? fd->GetArray("AnalyticFlow") : nullptr;
  if (!flow || flow->GetNumberOfComponents() != 1 ||
    flow->GetNumberOfTuples() != flows::NumberOfParameters)
  {
    error = "UseAnalyticField needs the output of vtkAnalyticFlowSource (image data with the "
            "field-data array 'AnalyticFlow')";
    return false;
  }
  for (int i = 0; i < flows::NumberOfParameters; ++i)
  {
    params[i] = flow->GetComponent(i, 0);
    if (!std::isfinite(params[i]))
    {
      error = "the 'AnalyticFlow' parameters are not finite";
      return false;
    }
  }
  vtkDataArray* geometry = fd->GetArray("AnalyticFlowGeometry");
  if (!geometry || geometry->GetNumberOfComponents() != 1 ||
    geometry->GetNumberOfTuples() != flows::NumberOfGeometryValues)
  {
    error = "UseAnalyticField: the image carries 'AnalyticFlow' without 'AnalyticFlowGeometry' "
            "(the geometry the closed form was sampled on); regenerate it with "
            "vtkAnalyticFlowSource or turn UseAnalyticField off";
    return false;
  }
  double packed[flows::NumberOfGeometryValues];
  for (int i = 0; i < flows::NumberOfGeometryValues; ++i)
  {
    packed[i] = geometry->GetComponent(i, 0);
  }
  if (const char* what = flows::GeometryDiffers(packed, image->GetOrigin(), image->GetSpacing(),
        image->GetDirectionMatrix()->GetData(), image->GetExtent()))
  {
    error = std::string("UseAnalyticField: ") + what +
      " differs from the geometry the 'AnalyticFlow' closed form was sampled on (the image was "
      "moved or resampled after vtkAnalyticFlowSource); turn UseAnalyticField off to "
      "interpolate the samples";
    return false;
  }
  std::string why;
  bool flat = false;
  if (!CheckImage(image, why, flat))
  {
    error = flat ? NoThickness(why) : why;
    return false;
  }
  return true;
}

std::unique_ptr<Field> MakeDataSetField(vtkDataObject* input, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error)
{
  info = DataSetFieldInfo();
  error.clear();
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    auto f = MakeLeaf(ds, select, info, error, false, "the field's ");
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
  return MakeCompositeField(cd, select, info, error);
}

} // namespace flowvolumes
