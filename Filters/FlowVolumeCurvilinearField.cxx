// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCurvilinearField.h"

#include "FlowVolumeCellSolver.h"
#include "FlowVolumeHexahedron.h"
#include "FlowVolumeLocatorField.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkMath.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredData.h>
#include <vtkStructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/// True when two nodes next to each other along a grid line of sg lie at
/// one place (a collapsed edge, face or cell: a pole, a wedge-shaped block).
bool HasCollapsedEdge(vtkStructuredGrid* sg)
{
  int d[3];
  sg->GetDimensions(d);
  vtkPoints* pts = sg->GetPoints();
  const long long step[3] = { 1, d[0], static_cast<long long>(d[0]) * d[1] };
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        const long long id = i + step[1] * j + step[2] * k;
        const int at[3] = { i, j, k };
        double p[3], q[3];
        pts->GetPoint(id, p);
        for (int a = 0; a < 3; ++a)
        {
          if (at[a] + 1 < d[a])
          {
            pts->GetPoint(id + step[a], q);
            if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2])
            {
              return true;
            }
          }
        }
      }
    }
  }
  return false;
}

/// The per-thread state of a CurvilinearField.
struct CurvilinearCache : public FieldCache
{
  std::unique_ptr<FieldCache> Inner; ///< the locator field's
  long long CellId = -1;             ///< the cell of the last answer (-1: none)
  long long Ids[8];                  ///< its points, in VTK's order (fast path only)
  double Weights[8];
};

/**
 * The field of a 3D structured grid (see the file's header). A sample
 * walks from the particle's last cell (FieldCache::Hint, else this
 * thread's last cell) across the faces x lies beyond, at most MaxSteps
 * cells, and answers the first cell x lies clearly inside; anything else
 * is the locator field's sample, started from the same cell.
 */
template <typename T>
class CurvilinearField : public Leaf
{
public:
  static constexpr int MaxSteps = 16;

  CurvilinearField(vtkStructuredGrid* sg, vtkDataArray* a, bool cell)
    : Grid(sg)
    , CellVectors(cell)
  {
    VectorArray<T> forLocator;
    forLocator.Read(a);
    this->Locator = NewLocatorField<T>(sg, std::move(forLocator), cell);
    this->Vectors.Read(a);
    sg->GetDimensions(this->Dims);
    this->Locator->GetBounds(this->Bounds);
    this->Cells = sg->GetNumberOfCells();
    vtkDataArray* pts = sg->GetPoints()->GetData();
    if (auto* f = vtkAOSDataArrayTemplate<float>::FastDownCast(pts))
    {
      this->PointsF = f->GetPointer(0);
    }
    else if (auto* d = vtkAOSDataArrayTemplate<double>::FastDownCast(pts))
    {
      this->PointsD = d->GetPointer(0);
    }
    else
    {
      this->Copy.resize(3 * static_cast<std::size_t>(sg->GetNumberOfPoints()));
      for (vtkIdType i = 0; i < sg->GetNumberOfPoints(); ++i)
      {
        sg->GetPoint(i, this->Copy.data() + 3 * i);
      }
      this->PointsD = this->Copy.data();
    }
    const double dx = this->Bounds[1] - this->Bounds[0], dy = this->Bounds[3] - this->Bounds[2],
                 dz = this->Bounds[5] - this->Bounds[4];
    this->Diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
    this->Collapsed = HasCollapsedEdge(sg);
    // Each cell's determinant tolerance, once (a pow per sample otherwise).
    this->Tolerances.resize(static_cast<std::size_t>(this->Cells));
    vtkSMPTools::For(0, this->Cells,
      [this](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType id = begin; id < end; ++id)
        {
          long long ids[8];
          double p[24];
          this->Corners(id, ids, p);
          this->Tolerances[id] = DeterminantTolerance(p);
        }
      });
    if (sg->HasAnyBlankCells())
    {
      this->Visible.resize(static_cast<std::size_t>(this->Cells));
      for (vtkIdType i = 0; i < this->Cells; ++i)
      {
        this->Visible[i] = sg->IsCellVisible(i) ? 1 : 0;
      }
    }
  }

  std::unique_ptr<FieldCache> NewCache() const override
  {
    auto c = std::make_unique<CurvilinearCache>();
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
    auto& c = static_cast<CurvilinearCache&>(base);
    // The locator field's first cell: the hint where it names a cell, else
    // the last cell.
    const long long start = (c.Hint >= 0 && c.Hint < this->Cells) ? c.Hint : c.CellId;
    c.Claim = -HUGE_VAL;
    if (start >= 0 && this->Walk(start, x, c))
    {
      c.Hint = c.CellId;
      return this->Vector(c, v);
    }
    return LocatorAnswer(*this->Locator, start, x, t, v, c);
  }

  long long CellOf(const double*, const FieldCache& cache) const override
  {
    return static_cast<const CurvilinearCache&>(cache).CellId;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  /// The points of cell id (VTK's hexahedron order) into ids, their
  /// coordinates into p.
  void Corners(long long id, long long ids[8], double p[24]) const
  {
    const long long ci = this->Dims[0] - 1, cj = this->Dims[1] - 1;
    const long long i = id % ci, j = (id / ci) % cj, k = id / (ci * cj);
    const long long nx = this->Dims[0], nxy = nx * this->Dims[1];
    const long long b = i + nx * j + nxy * k;
    const long long o[8] = { b, b + 1, b + 1 + nx, b + nx, b + nxy, b + 1 + nxy, b + 1 + nx + nxy,
      b + nx + nxy };
    for (int q = 0; q < 8; ++q)
    {
      ids[q] = o[q];
      for (int a = 0; a < 3; ++a)
      {
        p[3 * q + a] = this->PointsF ? static_cast<double>(this->PointsF[3 * o[q] + a])
                                     : this->PointsD[3 * o[q] + a];
      }
    }
  }

  /// From cell start across the faces x lies beyond: true with the cell x
  /// lies clearly inside (c.CellId, c.Ids, c.Weights); false where the walk
  /// cannot decide (see the class comment).
  bool Walk(long long start, const double x[3], CurvilinearCache& c) const
  {
    const long long ci = this->Dims[0] - 1, cj = this->Dims[1] - 1, ck = this->Dims[2] - 1;
    long long id = start;
    long long ijk[3] = { id % ci, (id / ci) % cj, id / (ci * cj) };
    for (int step = 0; step < MaxSteps; ++step)
    {
      if (!this->Visible.empty() && !this->Visible[id])
      {
        return false;
      }
      long long ids[8];
      double p[24], pc[3], w[8];
      this->Corners(id, ids, p);
      const int ret = EvaluateHexahedron(p, this->Tolerance(id, p), x, pc, w);
      if (ret < 0)
      {
        return false;
      }
      if (ret == 1)
      {
        double mw = HUGE_VAL;
        for (int q = 0; q < 8; ++q)
        {
          mw = std::min(mw, w[q]);
        }
        if (!(mw >= CellSolver::Band))
        {
          return this->NearFaces(ijk, pc, x, c); // the canonical choice decides
        }
        c.CellId = id;
        std::copy(ids, ids + 8, c.Ids);
        std::copy(w, w + 8, c.Weights);
        return true;
      }
      const long long n[3] = { ci, cj, ck };
      for (int a = 0; a < 3; ++a)
      {
        ijk[a] += pc[a] < 0.0 ? -1 : (pc[a] > 1.0 ? 1 : 0);
        if (ijk[a] < 0 || ijk[a] >= n[a])
        {
          return false; // off the grid: maybe outside, maybe another block's
        }
      }
      id = ijk[0] + ci * (ijk[1] + cj * ijk[2]);
    }
    return false;
  }

  /// DeterminantTolerance of cell id with corners p (kept per cell).
  double Tolerance(long long id, const double p[24]) const
  {
    return this->Tolerances.empty() ? DeterminantTolerance(p) : this->Tolerances[id];
  }

  /// x in cell ijk (parametric coordinates pc) near its faces (a weight
  /// below CellSolver::Band): the locator field's canonical choice (its
  /// Choose) among the cells of the 3 x 3 x 3 block around ijk that x is
  /// within Margin of, with its claim. False (the locator field decides)
  /// where that block would leave the grid (a seam, another block, a
  /// collapsed face) or the grid has collapsed edges (cells beyond the
  /// block may then hold x).
  bool NearFaces(
    const long long ijk[3], const double pc[3], const double x[3], CurvilinearCache& c) const
  {
    constexpr double Margin = 0.01;
    if (this->Collapsed)
    {
      return false;
    }
    const long long n[3] = { this->Dims[0] - 1, this->Dims[1] - 1, this->Dims[2] - 1 };
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = pc[a] < Margin ? -1 : 0;
      hi[a] = pc[a] > 1.0 - Margin ? 1 : 0;
      if (ijk[a] + lo[a] < 0 || ijk[a] + hi[a] >= n[a])
      {
        return false;
      }
    }
    const double e = 1e-9 * this->Diagonal;
    int bestClass = 3;
    double bestKey = HUGE_VAL;
    for (int dk = lo[2]; dk <= hi[2]; ++dk)
    {
      for (int dj = lo[1]; dj <= hi[1]; ++dj)
      {
        for (int di = lo[0]; di <= hi[0]; ++di)
        {
          const long long id = (ijk[0] + di) + n[0] * ((ijk[1] + dj) + n[1] * (ijk[2] + dk));
          if (!this->Visible.empty() && !this->Visible[id])
          {
            continue; // an empty cell: never located
          }
          long long ids[8];
          double p[24], q[3], w[8];
          this->Corners(id, ids, p);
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
            EvaluateHexahedron(p, this->Tolerance(id, p), x, q, w) != 1)
          {
            continue;
          }
          double mw = HUGE_VAL;
          for (int v = 0; v < 8; ++v)
          {
            mw = std::min(mw, w[v]);
          }
          const double band = CellSolver::Band;
          const int cls = mw >= band ? 0 : (mw >= -band ? 1 : 2);
          const double key = cls == 0 ? 0.0 : (cls == 1 ? HexahedronKey(p) : -mw);
          if (cls < bestClass || (cls == bestClass && key < bestKey))
          {
            bestClass = cls;
            bestKey = key;
            c.CellId = id;
            std::copy(ids, ids + 8, c.Ids);
            std::copy(w, w + 8, c.Weights);
          }
        }
      }
    }
    if (bestClass == 3)
    {
      return false;
    }
    c.Claim = bestClass == 0 ? -HUGE_VAL : (bestClass == 1 ? bestKey : HUGE_VAL);
    return true;
  }

  /// The vector at the walk's answer, summed in the locator field's order.
  SampleStatus Vector(const CurvilinearCache& c, double v[3]) const
  {
    if (this->CellVectors)
    {
      this->Vectors.Get(c.CellId, v);
      return Check(v);
    }
    v[0] = v[1] = v[2] = 0.0;
    for (int k = 0; k < 8; ++k)
    {
      double q[3];
      this->Vectors.Get(c.Ids[k], q);
      const double w = c.Weights[k];
      v[0] += w * q[0];
      v[1] += w * q[1];
      v[2] += w * q[2];
    }
    return Check(v);
  }

  vtkSmartPointer<vtkStructuredGrid> Grid;
  std::unique_ptr<Leaf> Locator; ///< the answer wherever the walk does not decide
  VectorArray<T> Vectors;
  bool CellVectors;
  int Dims[3];
  double Bounds[6];
  long long Cells = 0;
  double Diagonal = 1.0;  ///< of the bounds: the scale of the locator field's search near faces
  bool Collapsed = false; ///< two neighbouring nodes at one place (NearFaces then defers)
  const float* PointsF = nullptr;
  const double* PointsD = nullptr;
  std::vector<double> Copy;           ///< the points as doubles, where not read in place
  std::vector<unsigned char> Visible; ///< per cell; empty: every cell is
  std::vector<double> Tolerances;     ///< DeterminantTolerance per cell
};

} // namespace

bool UseCurvilinearField(vtkStructuredGrid* sg)
{
  int dims[3];
  sg->GetDimensions(dims);
  return sg->GetPoints() && dims[0] >= 2 && dims[1] >= 2 && dims[2] >= 2 &&
    vtkStructuredData::GetDataDescription(dims) == VTK_XYZ_GRID;
}

template <typename T>
std::unique_ptr<Leaf> NewCurvilinearField(vtkStructuredGrid* sg, vtkDataArray* a, bool cell)
{
  return std::make_unique<CurvilinearField<T>>(sg, a, cell);
}

template std::unique_ptr<Leaf> NewCurvilinearField<float>(vtkStructuredGrid*, vtkDataArray*, bool);
template std::unique_ptr<Leaf> NewCurvilinearField<double>(vtkStructuredGrid*, vtkDataArray*, bool);

} // namespace datasetfield
} // namespace flowvolumes
