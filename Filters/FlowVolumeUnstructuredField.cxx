// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeUnstructuredField.h"

#include "FlowVolumeCellSolver.h"
#include "FlowVolumeFaceTable.h"
#include "FlowVolumeHexahedron.h"
#include "FlowVolumeLocatorField.h"

#include <vtkCell.h>
#include <vtkCellType.h>
#include <vtkGenericCell.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/// The per-thread state of an UnstructuredField.
struct UnstructuredCache : public FieldCache
{
  std::unique_ptr<FieldCache> Inner; ///< the locator field's
  long long CellId = -1;             ///< the cell of the last answer (-1: none)
  int Size = 0;                      ///< its points (walk answers only)
  long long Ids[8];
  double Weights[8];
  vtkNew<vtkGenericCell> Cell; ///< wedges, pyramids and voxels: VTK's own cell
  /// The tetrahedron last visited (-1: none): its points, and VTK's point
  /// 0, its edges from it and their determinant (TetraGeometry).
  long long TetId = -1;
  long long TetIds[4];
  double Tet[13];
  /// The hexahedron last visited (-1: none): its points and first Newton
  /// iteration (CentreColumns).
  long long HexId = -1;
  long long HexIds[8];
  double Hex[24];
  HexahedronCentre HexCentre;
  long long WalkAnswers = 0;   ///< samples the walk answered (UnstructuredWalkAnswers)
  std::vector<int> Candidates; ///< NearFaces' cells
  /// The point vectors of the cell the walk last answered (-1: none), as
  /// doubles: read again only when the answer moves to another cell.
  long long VectorCell = -1;
  double CellVectors[24];
};

/// What one cell of the walk says about x.
enum class Visit
{
  Inside, ///< x clearly inside (every weight at least CellSolver::Band)
  Beyond, ///< x beyond a face (clearly outside): go on through it
  Near,   ///< a hexahedron, x on a face (every weight above -CellSolver::Band)
  Stop    ///< near a face, or the cell cannot say: the locator field decides
};

/// The face of a tetrahedron x leaves through: the one opposite its point
/// of least weight.
int LeastWeight(const double* w, int n)
{
  int k = 0;
  for (int i = 1; i < n; ++i)
  {
    if (w[i] < w[k])
    {
      k = i;
    }
  }
  return k;
}

/// The face (the walk's order, FlowVolumeFaceTable.cxx) x lies furthest
/// beyond, from its parametric coordinates in a cell of type.
int FaceBeyond(int type, const double pc[3])
{
  const double r = pc[0], s = pc[1], t = pc[2];
  double out[6];
  int n = 0;
  switch (type)
  {
    case VTK_WEDGE:
      out[0] = -r;
      out[1] = -s;
      out[2] = r + s - 1.0;
      out[3] = -t;
      out[4] = t - 1.0;
      n = 5;
      break;
    case VTK_PYRAMID:
      out[0] = -r;
      out[1] = r - 1.0;
      out[2] = -s;
      out[3] = s - 1.0;
      out[4] = -t;
      n = 5;
      break;
    default: // hexahedron, voxel
      for (int a = 0; a < 3; ++a)
      {
        out[2 * a] = -pc[a];
        out[2 * a + 1] = pc[a] - 1.0;
      }
      n = 6;
  }
  return static_cast<int>(std::max_element(out, out + n) - out);
}

/**
 * The field of an unstructured grid of linear 3D cells (see the file's
 * header). A sample walks from the particle's last cell (FieldCache::Hint,
 * else this thread's last cell) through the face x lies furthest beyond,
 * at most MaxSteps cells, and answers the first cell x lies clearly inside;
 * anything else is the locator field's sample, started from the same cell.
 */
template <typename T>
class UnstructuredField : public Leaf
{
public:
  static constexpr int MaxSteps = 32;

  UnstructuredField(vtkUnstructuredGrid* ug, vtkDataArray* a, bool cell,
    std::unique_ptr<Leaf>&& locator, MeshView&& mesh, FaceTable&& table)
    : Grid(ug)
    , Locator(std::move(locator))
    , CellVectors(cell)
    , Mesh(std::move(mesh))
    , Table(std::move(table))
  {
    this->Vectors.Read(a);
    this->Locator->GetBounds(this->Bounds);
    const double dx = this->Bounds[1] - this->Bounds[0], dy = this->Bounds[3] - this->Bounds[2],
                 dz = this->Bounds[5] - this->Bounds[4];
    // The locator field's tolerance of being inside (CellSolver), and its
    // scale of the search near faces.
    this->SquaredTolerance = 1e-20 * (dx * dx + dy * dy + dz * dz);
    this->Diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
    // Each hexahedron's determinant tolerance, once (a pow per sample
    // otherwise).
    const long long n = this->Mesh.Cells();
    vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
    bool hexes = false;
    for (vtkIdType k = 0; distinct && k < distinct->GetNumberOfTuples(); ++k)
    {
      hexes |= distinct->GetValue(k) == VTK_HEXAHEDRON;
    }
    if (hexes)
    {
      this->Tolerances.assign(static_cast<std::size_t>(n), 0.0);
      std::atomic<bool> collapsed(false);
      vtkSMPTools::For(0, n,
        [this, &collapsed](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType id = begin; id < end; ++id)
          {
            if (this->Mesh.Type(id) == VTK_HEXAHEDRON)
            {
              long long ids[8];
              double p[24];
              this->Corners(id, 8, ids, p);
              this->Tolerances[id] = DeterminantTolerance(p);
              for (int a = 0; a < 8; ++a)
              {
                for (int b = 0; b < a; ++b)
                {
                  if (p[3 * a] == p[3 * b] && p[3 * a + 1] == p[3 * b + 1] &&
                    p[3 * a + 2] == p[3 * b + 2])
                  {
                    collapsed = true;
                  }
                }
              }
            }
          }
        });
      // Collapsed cells (a pole) may let cells beyond the star of a cell
      // hold points near its faces: the locator field decides there.
      this->NearHexes = !collapsed;
    }
  }

  std::unique_ptr<FieldCache> NewCache() const override
  {
    auto c = std::make_unique<UnstructuredCache>();
    c->Inner = this->Locator->NewCache();
    return c;
  }

  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache& base) const override
  {
    if (!(x[0] >= this->Bounds[0] && x[0] <= this->Bounds[1] && x[1] >= this->Bounds[2] &&
          x[1] <= this->Bounds[3] && x[2] >= this->Bounds[4] && x[2] <= this->Bounds[5]))
    {
      return SampleStatus::Outside;
    }
    auto& c = static_cast<UnstructuredCache&>(base);
    // The locator field's first cell: the hint where it names a cell, else
    // the last cell.
    const long long start = (c.Hint >= 0 && c.Hint < this->Mesh.Cells()) ? c.Hint : c.CellId;
    c.Claim = -HUGE_VAL;
    if (start >= 0 && this->Walk(start, x, c))
    {
      ++c.WalkAnswers;
      c.Hint = c.CellId;
      return this->Vector(c, v);
    }
    return LocatorAnswer(*this->Locator, start, x, t, v, c);
  }

  long long CellOf(const double*, const FieldCache& cache) const override
  {
    return static_cast<const UnstructuredCache&>(cache).CellId;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  /// The first n points of cell id into ids, their coordinates into p.
  void Corners(long long id, int n, long long ids[8], double p[24]) const
  {
    for (int q = 0; q < n; ++q)
    {
      ids[q] = this->Mesh.PointId(id, q);
      this->Mesh.Point(ids[q], p + 3 * q);
    }
  }

  /// From cell start through the faces x lies beyond: true with the cell x
  /// lies clearly inside (c.CellId, c.Size, c.Ids, c.Weights); false where
  /// the walk cannot decide (see the class comment).
  bool Walk(long long start, const double x[3], UnstructuredCache& c) const
  {
    long long id = start;
    for (int step = 0; step < MaxSteps; ++step)
    {
      int face = -1;
      const Visit visit = this->Try(id, x, c, face);
      if (visit == Visit::Inside)
      {
        if (this->Table.OtherPartHolds(id, x))
        {
          return false; // another part may hold x too: the locator decides
        }
        c.CellId = id;
        return true;
      }
      if (visit == Visit::Near)
      {
        return this->NearFaces(id, x, c);
      }
      if (visit == Visit::Stop)
      {
        return false;
      }
      const int next = this->Table.Neighbour(id, face);
      if (next < 0)
      {
        return false; // a boundary: maybe outside, maybe another part's
      }
      id = next;
    }
    return false;
  }

  /// What cell id says about x; Inside: its points and weights in c;
  /// Beyond: face, the face to go through.
  Visit Try(long long id, const double x[3], UnstructuredCache& c, int& face) const
  {
    const int type = this->Mesh.Type(id);
    long long ids[8];
    double w[8], pc[3];
    int n = 0, ret = 0;
    if (type == VTK_TETRA)
    {
      if (c.TetId != id)
      {
        double p[12];
        this->Corners(id, 4, c.TetIds, p);
        TetraGeometry(p, c.Tet);
        c.TetId = id;
      }
      std::copy(c.TetIds, c.TetIds + 4, ids);
      n = 4;
      ret = EvaluateTetra(c.Tet, x, pc, w);
      face = LeastWeight(w, 4);
    }
    else if (type == VTK_HEXAHEDRON)
    {
      if (c.HexId != id)
      {
        this->Corners(id, 8, c.HexIds, c.Hex);
        CentreColumns(c.Hex, c.HexCentre);
        c.HexId = id;
      }
      std::copy(c.HexIds, c.HexIds + 8, ids);
      n = 8;
      ret = EvaluateHexahedron(c.Hex, this->Tolerances[id], x, pc, w, &c.HexCentre);
      face = FaceBeyond(type, pc);
    }
    else
    {
      // Wedges, pyramids, voxels: VTK's own cell, as the locator loads it.
      this->Grid->GetCell(id, c.Cell);
      n = static_cast<int>(c.Cell->GetNumberOfPoints());
      double closest[3], dist2;
      int subId;
      ret = c.Cell->EvaluatePosition(x, closest, subId, pc, dist2, w);
      if (ret == 1 && !(dist2 <= this->SquaredTolerance))
      {
        return Visit::Stop;
      }
      for (int q = 0; q < n; ++q)
      {
        ids[q] = this->Mesh.PointId(id, q);
      }
      face = FaceBeyond(type, pc);
    }
    if (ret < 0)
    {
      return Visit::Stop; // degenerate, or Newton failed
    }
    if (ret == 1)
    {
      const double mw = *std::min_element(w, w + n);
      if (mw >= CellSolver::Band)
      {
        c.Size = n;
        std::copy(ids, ids + n, c.Ids);
        std::copy(w, w + n, c.Weights);
        return Visit::Inside;
      }
      if (mw >= -CellSolver::Band)
      {
        // On a face: the canonical choice decides.
        return type == VTK_HEXAHEDRON ? Visit::Near : Visit::Stop;
      }
      if (type == VTK_TETRA)
      {
        face = LeastWeight(w, 4);
      }
    }
    return Visit::Beyond;
  }

  /// x on a face of hexahedron id (every weight above -CellSolver::Band,
  /// not all above it): the locator field's canonical choice (its Choose)
  /// among the cells that share a point with id, whose box holds x (within
  /// the locator field's margin) and which hold x (EvaluateHexahedron 1):
  /// clearly inside beats on a face beats just outside; on a face, the
  /// least key (the locator field's Key); just outside, the least distance.
  /// True with the answer in c (cell, weights, claim). False (the locator
  /// field decides) where those cells may not be all that hold x: a face
  /// of id without a neighbour, a cell not a hexahedron, collapsed cells in
  /// the grid, x in another part's box; where no cell holds x; and where
  /// two cells tie (the locator's answer would depend on its order).
  bool NearFaces(long long id, const double x[3], UnstructuredCache& c) const
  {
    if (!this->NearHexes || this->Table.OtherPartHolds(id, x))
    {
      return false;
    }
    c.Candidates.clear();
    for (int f = 0; f < 6; ++f)
    {
      if (this->Table.Neighbour(id, f) < 0)
      {
        return false;
      }
    }
    for (int q = 0; q < 8; ++q)
    {
      const int *begin, *end;
      this->Table.CellsOf(this->Mesh.PointId(id, q), begin, end);
      c.Candidates.insert(c.Candidates.end(), begin, end);
    }
    std::sort(c.Candidates.begin(), c.Candidates.end());
    c.Candidates.erase(std::unique(c.Candidates.begin(), c.Candidates.end()), c.Candidates.end());
    const double e = 1e-9 * this->Diagonal;
    int bestClass = 3;
    double bestKey = HUGE_VAL;
    bool tie = false;
    for (const int d : c.Candidates)
    {
      if (this->Mesh.Type(d) != VTK_HEXAHEDRON)
      {
        return false;
      }
      long long ids[8];
      double p[24], q[3], w[8];
      this->Corners(d, 8, ids, p);
      double cb[6] = { p[0], p[0], p[1], p[1], p[2], p[2] };
      for (int v = 1; v < 8; ++v)
      {
        for (int a = 0; a < 3; ++a)
        {
          cb[2 * a] = std::min(cb[2 * a], p[3 * v + a]);
          cb[2 * a + 1] = std::max(cb[2 * a + 1], p[3 * v + a]);
        }
      }
      if (!(x[0] >= cb[0] - e && x[0] <= cb[1] + e && x[1] >= cb[2] - e && x[1] <= cb[3] + e &&
            x[2] >= cb[4] - e && x[2] <= cb[5] + e) ||
        EvaluateHexahedron(p, this->Tolerances[d], x, q, w) != 1)
      {
        continue;
      }
      const double mw = *std::min_element(w, w + 8);
      const double band = CellSolver::Band;
      const int cls = mw >= band ? 0 : (mw >= -band ? 1 : 2);
      const double key = cls == 0 ? 0.0 : (cls == 1 ? HexahedronKey(p) : -mw);
      if (cls < bestClass || (cls == bestClass && key < bestKey))
      {
        bestClass = cls;
        bestKey = key;
        tie = false;
        c.CellId = d;
        c.Size = 8;
        std::copy(ids, ids + 8, c.Ids);
        std::copy(w, w + 8, c.Weights);
      }
      else if (cls == bestClass && key == bestKey)
      {
        tie = true;
      }
    }
    if (bestClass == 3 || tie)
    {
      return false;
    }
    c.Claim = bestClass == 0 ? -HUGE_VAL : (bestClass == 1 ? bestKey : HUGE_VAL);
    return true;
  }

  /// The part of VTK's vtkTetra::EvaluatePosition (VTK 9.2) that depends
  /// on the tetrahedron's points p alone, operation for operation: its
  /// point 0 (g[0..2]), the edges from it to points 1, 2, 3 (g[3..11]) and
  /// their determinant (g[12]).
  static void TetraGeometry(const double p[12], double g[13])
  {
    const double* pt4 = p;
    const double* pt1 = p + 3;
    const double* pt2 = p + 6;
    const double* pt3 = p + 9;
    double* c1 = g + 3;
    double* c2 = g + 6;
    double* c3 = g + 9;
    for (int i = 0; i < 3; i++)
    {
      g[i] = pt4[i];
      c1[i] = pt1[i] - pt4[i];
      c2[i] = pt2[i] - pt4[i];
      c3[i] = pt3[i] - pt4[i];
    }
    g[12] = vtkMath::Determinant3x3(c1, c2, c3);
  }

  /// The rest of VTK's vtkTetra::EvaluatePosition (VTK 9.2), operation for
  /// operation, on the tetrahedron's TetraGeometry g: 1 with x inside (every
  /// barycentric coordinate in [-0.001, 1.001]), 0 outside, -1 for a
  /// degenerate tetrahedron; pc and w as VTK leaves them.
  static int EvaluateTetra(const double g[13], const double x[3], double pc[3], double w[4])
  {
    const double* c1 = g + 3;
    const double* c2 = g + 6;
    const double* c3 = g + 9;
    const double det = g[12];
    pc[0] = pc[1] = pc[2] = 0.0;
    if (det == 0.0)
    {
      return -1;
    }
    const double rhs[3] = { x[0] - g[0], x[1] - g[1], x[2] - g[2] };
    pc[0] = vtkMath::Determinant3x3(rhs, c2, c3) / det;
    pc[1] = vtkMath::Determinant3x3(c1, rhs, c3) / det;
    pc[2] = vtkMath::Determinant3x3(c1, c2, rhs) / det;
    const double p4 = 1.0 - pc[0] - pc[1] - pc[2];
    w[0] = p4;
    w[1] = pc[0];
    w[2] = pc[1];
    w[3] = pc[2];
    return (pc[0] >= -0.001 && pc[0] <= 1.001 && pc[1] >= -0.001 && pc[1] <= 1.001 &&
             pc[2] >= -0.001 && pc[2] <= 1.001 && p4 >= -0.001 && p4 <= 1.001)
      ? 1
      : 0;
  }

  /// The vector at the walk's answer, summed in the locator field's order.
  SampleStatus Vector(UnstructuredCache& c, double v[3]) const
  {
    if (this->CellVectors)
    {
      this->Vectors.Get(c.CellId, v);
      return Check(v);
    }
    if (c.VectorCell != c.CellId)
    {
      for (int k = 0; k < c.Size; ++k)
      {
        this->Vectors.Get(c.Ids[k], c.CellVectors + 3 * k);
      }
      c.VectorCell = c.CellId;
    }
    v[0] = v[1] = v[2] = 0.0;
    for (int k = 0; k < c.Size; ++k)
    {
      const double* q = c.CellVectors + 3 * k;
      const double w = c.Weights[k];
      v[0] += w * q[0];
      v[1] += w * q[1];
      v[2] += w * q[2];
    }
    return Check(v);
  }

  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  std::unique_ptr<Leaf> Locator; ///< the answer wherever the walk does not decide
  VectorArray<T> Vectors;
  bool CellVectors;
  MeshView Mesh;
  FaceTable Table;
  double Bounds[6];
  double SquaredTolerance = 0.0;  ///< the locator field's, of being inside a cell
  double Diagonal = 1.0;          ///< of the bounds: the locator field's scale near faces
  bool NearHexes = false;         ///< NearFaces may decide (hexahedra, none collapsed)
  std::vector<double> Tolerances; ///< DeterminantTolerance per hexahedron
};

} // namespace

bool UseUnstructuredField(vtkUnstructuredGrid* ug)
{
  vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
  if (!ug->GetPoints() || !ug->GetCells() || ug->GetNumberOfCells() == 0 || !distinct ||
    distinct->GetNumberOfTuples() == 0)
  {
    return false;
  }
  for (vtkIdType k = 0; k < distinct->GetNumberOfTuples(); ++k)
  {
    if (!WalkType(distinct->GetValue(k)))
    {
      return false;
    }
  }
  return true;
}

long long UnstructuredWalkAnswers(const FieldCache& cache)
{
  const auto* c = dynamic_cast<const UnstructuredCache*>(&cache);
  return c ? c->WalkAnswers : 0;
}

template <typename T>
std::unique_ptr<Leaf> NewUnstructuredField(
  vtkUnstructuredGrid* ug, vtkDataArray* a, bool cell, UnstructuredFieldInfo* info)
{
  VectorArray<T> forLocator;
  forLocator.Read(a);
  auto locator = NewLocatorField<T>(ug, std::move(forLocator), cell);
  const auto started = std::chrono::steady_clock::now();
  MeshView mesh;
  mesh.Read(ug);
  FaceTable table;
  std::string why;
  bool hexes = false; // NearFaces reads the cells of each point
  vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
  for (vtkIdType k = 0; distinct && k < distinct->GetNumberOfTuples(); ++k)
  {
    hexes |= distinct->GetValue(k) == VTK_HEXAHEDRON;
  }
  const bool walks = table.Build(mesh, why, hexes);
  if (info)
  {
    info->Walks = walks;
    info->Why = why;
    info->TableBytes = walks ? table.Bytes() : 0;
    info->TableSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  if (!walks)
  {
    return locator;
  }
  return std::make_unique<UnstructuredField<T>>(
    ug, a, cell, std::move(locator), std::move(mesh), std::move(table));
}

template std::unique_ptr<Leaf> NewUnstructuredField<float>(
  vtkUnstructuredGrid*, vtkDataArray*, bool, UnstructuredFieldInfo*);
template std::unique_ptr<Leaf> NewUnstructuredField<double>(
  vtkUnstructuredGrid*, vtkDataArray*, bool, UnstructuredFieldInfo*);

} // namespace datasetfield
} // namespace flowvolumes
