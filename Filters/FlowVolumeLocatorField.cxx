// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeLocatorField.h"

#include "FlowVolumeCellSolver.h"

#include <vtkCell.h>
#include <vtkCellTypes.h>
#include <vtkDataSet.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/// The per-thread state of a LocatorField.
struct LocatorCache : public FieldCache
{
  vtkNew<vtkGenericCell> Cell;
  vtkIdType CellId = -1; // the cell loaded in Cell
  // Per-cell buffers, sized by the field from the largest cell of its
  // dataset (NewCache) and grown before a cell larger than them is used.
  std::vector<double> Weights;
  // Non-linear cells: Newton's state (the inverse Jacobian last computed),
  // and the parametric coordinates of the last sample located in CellId
  // (Newton's start for the next one).
  CellSolver::Scratch Newton;
  double Coords[3];
  bool HaveCoords = false;
  // The canonical search near faces.
  vtkNew<vtkIdList> Candidates;
  vtkNew<vtkGenericCell> Candidate;
  std::vector<double> CandidateWeights;
  // Convex point sets triangulate themselves in every GetCell: the
  // candidates of this thread, kept (at most MaxConvexCells).
  std::unordered_map<vtkIdType, vtkSmartPointer<vtkGenericCell>> ConvexCells;
};

constexpr std::size_t MaxConvexCells = 256;

/// The distinct cell types of ds (vtkUnstructuredGrid's own list: its
/// GetCellTypes is deprecated and warns).
std::vector<int> DistinctCellTypes(vtkDataSet* ds)
{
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
  return typeList;
}

/// A fixed function of a cell's points (the same for a cell and its copy
/// in another piece): orders the cells that share a face.
double Key(vtkCell* cell)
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

/// Serialises the samples of the fields that hold a polyhedron or a
/// higher-order wedge (all such fields: the state they race on is global).
std::mutex& PolyhedronMutex()
{
  static std::mutex m;
  return m;
}

/**
 * The field of a dataset with explicit cells. A sample tries, in order:
 *  1. the cell the particle (or this thread) was last in, when x lies
 *     clearly inside it;
 *  2. (linear cells only) the locator's cell, when x lies clearly inside it;
 *  3. the canonical cell among every cell whose box holds x (NearFaces).
 * Then it interpolates the point vectors with the cell's weights, or takes
 * the cell's vector.
 */
template <typename T>
class LocatorField : public Leaf
{
public:
  LocatorField(vtkDataSet* ds, VectorArray<T>&& vectors, bool cell)
    : DataSet(ds)
    , Vectors(std::move(vectors))
    , CellVectors(cell)
  {
    this->Locator->SetDataSet(ds);
    this->Locator->BuildLocator();
    ds->GetBounds(this->Bounds);
    // Every per-cell buffer is sized from the largest cell (Lagrange cells,
    // polyhedra and polygons have far more than 8 points).
    this->MaxCellSize = std::max(8, ds->GetMaxCellSize());
    const std::vector<int> typeList = DistinctCellTypes(ds);
    for (const int type : typeList)
    {
      this->AnyNonLinear |= FamilyOf(type) != Family::Other;
      (vtkCellTypes::GetDimension(type) == 3 ? this->AnySolid : this->AnyLower) = true;
      // Also the higher-order wedges: VTK's Lagrange and Bezier wedge shape
      // functions evaluate through one function-static triangle shared by
      // all threads (a crash when two threads sample wedges at once).
      this->AnyPolyhedron |=
        type == VTK_POLYHEDRON || type == VTK_BEZIER_WEDGE || type == VTK_LAGRANGE_WEDGE;
    }
    // Length scale for the locator tolerance.
    const double dx = this->Bounds[1] - this->Bounds[0], dy = this->Bounds[3] - this->Bounds[2],
                 dz = this->Bounds[5] - this->Bounds[4];
    const double diag2 = dx * dx + dy * dy + dz * dz;
    this->Solver.SetSquaredTolerance(1e-20 * diag2);
    this->Diagonal = std::sqrt(diag2);
    // Thread-safe GetCell(id, vtkGenericCell*) needs one serial call first.
    vtkNew<vtkGenericCell> warm;
    if (ds->GetNumberOfCells() > 0)
    {
      ds->GetCell(0, warm);
    }
    if (std::find(typeList.begin(), typeList.end(), VTK_BEZIER_TETRAHEDRON) != typeList.end())
    {
      this->Solver.AddBezierTables(ds, warm);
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
    c->Newton.Trial.resize(4 * static_cast<std::size_t>(this->MaxCellSize));
    return c;
  }

  SampleStatus Sample(const double x[3], double /*t*/, double v[3], FieldCache& base) const override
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
    double pc[3];
    double xx[3] = { x[0], x[1], x[2] };
    bool found = this->InLastCell(c, xx, pc);
    base.Claim = -HUGE_VAL;
    if (!found && !this->AnyNonLinear)
    {
      found = this->InLocatorCell(c, xx, pc);
    }
    if (!found && !this->NearFaces(c, x, xx, pc))
    {
      return SampleStatus::Outside;
    }
    c.Hint = c.CellId;
    c.HaveCoords = true;
    std::copy(pc, pc + 3, c.Coords);
    return this->Vector(c, v);
  }

  long long CellOf(const double*, const FieldCache& cache) const override
  {
    return static_cast<const LocatorCache&>(cache).CellId;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  /// Where NearFaces stands: the best cell so far and its rank.
  struct Choice
  {
    vtkIdType Id = -1;
    double Coords[3] = { 0, 0, 0 };
    int Class = 3;         ///< 0 clearly inside, 1 on a face, 2 just outside
    double Key = HUGE_VAL; ///< lower first, within a class
  };

  /// Step 1: the cell the particle (or this thread) was last in (c.Hint,
  /// else c.CellId), loaded into c.Cell; true when x lies clearly inside it:
  /// no other cell contains x then. pc, c.Weights: x's coordinates and
  /// weights in it.
  bool InLastCell(LocatorCache& c, double xx[3], double pc[3]) const
  {
    bool found = false;
    if (c.Hint >= 0 && c.Hint != c.CellId && c.Hint < this->DataSet->GetNumberOfCells() &&
      !this->Lower(c.Hint))
    {
      this->DataSet->GetCell(c.Hint, c.Cell);
      c.CellId = c.Hint;
      c.HaveCoords = false;
    }
    if (c.CellId >= 0)
    {
      double* w = Room(c.Weights, c.Cell->GetNumberOfPoints());
      if (c.HaveCoords && CellSolver::NonLinear(c.Cell) != Family::Other)
      {
        // Newton from the last sample's coordinates in this cell (no
        // search by VTK): x clearly inside where it converges there.
        std::copy(c.Coords, c.Coords + 3, pc);
        found = this->Solver.Solve(c.Newton, c.Cell, c.CellId, xx, pc, w) &&
          CellSolver::Distance(CellSolver::NonLinear(c.Cell), pc) >= CellSolver::Band;
      }
      else
      {
        double mw;
        found =
          this->Solver.Locate(c.Newton, c.Cell, c.CellId, xx, pc, w, mw) && mw >= CellSolver::Band;
      }
    }
    return found;
  }

  /// Step 2: the locator's cell, loaded into c.Cell; true when x lies
  /// clearly inside it (not used with non-linear cells: VTK's search costs
  /// hundreds of evaluations of their functions per cell).
  bool InLocatorCell(LocatorCache& c, double xx[3], double pc[3]) const
  {
    int subId;
    const vtkIdType id = this->Locator->FindCell(
      xx, this->Solver.GetSquaredTolerance(), c.Cell, subId, pc, c.Weights.data());
    c.CellId = id;
    c.HaveCoords = false;
    return id >= 0 && !this->Lower(id) &&
      this->Solver.Inside(c.Newton, c.Cell, id, xx, pc, c.Weights.data()) >= CellSolver::Band;
  }

  /// Step 3, near a face (or outside): the canonical cell of those that
  /// contain x (Choose), loaded into c.Cell with x's coordinates pc and
  /// weights c.Weights, and its claim (FieldCache::Claim): clearly inside
  /// -inf, on a face its key, just outside +inf. False (c.CellId -1): no
  /// cell holds x.
  bool NearFaces(LocatorCache& c, const double x[3], double xx[3], double pc[3]) const
  {
    const Choice best = this->Choose(c, x, xx, pc);
    if (best.Id < 0)
    {
      c.CellId = -1;
      return false;
    }
    if (best.Id != c.CellId)
    {
      this->DataSet->GetCell(best.Id, c.Cell);
    }
    c.CellId = best.Id;
    c.HaveCoords = false;
    double* w = Room(c.Weights, c.Cell->GetNumberOfPoints());
    if (CellSolver::NonLinear(c.Cell) != Family::Other)
    {
      std::copy(best.Coords, best.Coords + 3, pc); // Newton's answer in the search
      this->Solver.Solve(c.Newton, c.Cell, best.Id, xx, pc, w);
    }
    else
    {
      double closest[3], dist2;
      int subId;
      c.Cell->EvaluatePosition(xx, closest, subId, pc, dist2, w);
    }
    c.Claim = best.Class == 0 ? -HUGE_VAL : (best.Class == 1 ? best.Key : HUGE_VAL);
    return true;
  }

  /// Every cell whose box holds x, and the canonical one of those that
  /// contain it, so the answer does not depend on the search order, the
  /// hint or the piece of a parallel run. Clearly inside beats near a face;
  /// near a face, the smallest key (a fixed function of the cell's points);
  /// last, a point just outside the mesh (within the cell's own tolerance)
  /// goes to the nearest cell. pc: scratch.
  Choice Choose(LocatorCache& c, const double x[3], double xx[3], double pc[3]) const
  {
    const double e = 1e-9 * this->Diagonal;
    double box[6] = { x[0] - e, x[0] + e, x[1] - e, x[1] + e, x[2] - e, x[2] + e };
    this->Locator->FindCellsWithinBounds(box, c.Candidates);
    Choice best;
    for (vtkIdType k = 0; k < c.Candidates->GetNumberOfIds(); ++k)
    {
      const vtkIdType id = c.Candidates->GetId(k);
      if (this->Lower(id))
      {
        continue;
      }
      double cb[6];
      this->DataSet->GetCellBounds(id, cb);
      if (!(x[0] >= cb[0] - e && x[0] <= cb[1] + e && x[1] >= cb[2] - e && x[1] <= cb[3] + e &&
            x[2] >= cb[4] - e && x[2] <= cb[5] + e))
      {
        continue;
      }
      vtkCell* cand = this->Fetch(c, id);
      double* cw = Room(c.CandidateWeights, cand->GetNumberOfPoints());
      double mw;
      if (!this->Solver.Locate(c.Newton, cand, id, xx, pc, cw, mw))
      {
        continue;
      }
      const double band = CellSolver::Band;
      const int cls = mw >= band ? 0 : (mw >= -band ? 1 : 2);
      const double key = cls == 0 ? 0.0 : (cls == 1 ? Key(cand) : -mw);
      if (cls < best.Class || (cls == best.Class && key < best.Key))
      {
        best.Id = id;
        std::copy(pc, pc + 3, best.Coords);
        best.Class = cls;
        best.Key = key;
        if (cls == 0)
        {
          break;
        }
      }
    }
    return best;
  }

  /// Step 4: the vector at x in c.Cell: the cell's vector, or its point
  /// vectors weighted by c.Weights.
  SampleStatus Vector(const LocatorCache& c, double v[3]) const
  {
    if (this->CellVectors)
    {
      this->Vectors.Get(c.CellId, v);
      return Check(v);
    }
    vtkIdList* ids = c.Cell->GetPointIds();
    const vtkIdType n = ids->GetNumberOfIds();
    v[0] = v[1] = v[2] = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double q[3];
      this->Vectors.Get(ids->GetId(k), q);
      const double w = c.Weights[k];
      v[0] += w * q[0];
      v[1] += w * q[1];
      v[2] += w * q[2];
    }
    return Check(v);
  }

  /// Whether cell id is a vertex, line or surface cell in a field with
  /// solid cells: it holds no volume, so it never answers (a triangle on a
  /// tet's face would otherwise answer points near that face, and which one
  /// did would depend on the search).
  bool Lower(vtkIdType id) const
  {
    return this->AnyLower && this->AnySolid &&
      vtkCellTypes::GetDimension(this->DataSet->GetCellType(id)) < 3;
  }

  /// Cell id for the search near faces: c.Candidate, or for a convex
  /// point set (triangulated by GetCell) this thread's kept copy of it.
  vtkCell* Fetch(LocatorCache& c, vtkIdType id) const
  {
    if (this->DataSet->GetCellType(id) != VTK_CONVEX_POINT_SET)
    {
      this->DataSet->GetCell(id, c.Candidate);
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
    this->DataSet->GetCell(id, cell);
    c.ConvexCells.emplace(id, cell);
    return cell;
  }

  vtkSmartPointer<vtkDataSet> DataSet;
  VectorArray<T> Vectors;
  bool CellVectors; ///< the vectors are cell data (piecewise constant)
  vtkNew<vtkStaticCellLocator> Locator;
  CellSolver Solver;     ///< locates x in one cell; holds the tolerance of being inside
  double Diagonal = 1.0; ///< of the bounds: the scale of the search box near faces
  double Bounds[6];
  int MaxCellSize;           ///< points of the largest cell (at least 8)
  bool AnyNonLinear = false; ///< a cell that Locate() finds by Newton's method
  bool AnySolid = false;     ///< a 3D cell
  bool AnyLower = false;     ///< a vertex, line or surface cell (see Lower)
  /// A polyhedron or higher-order wedge: sampled under PolyhedronMutex().
  bool AnyPolyhedron = false;
};

} // namespace

template <typename T>
std::unique_ptr<Leaf> NewLocatorField(vtkDataSet* ds, VectorArray<T>&& vectors, bool cell)
{
  return std::make_unique<LocatorField<T>>(ds, std::move(vectors), cell);
}

template std::unique_ptr<Leaf> NewLocatorField<float>(vtkDataSet*, VectorArray<float>&&, bool);
template std::unique_ptr<Leaf> NewLocatorField<double>(vtkDataSet*, VectorArray<double>&&, bool);

} // namespace datasetfield
} // namespace flowvolumes
