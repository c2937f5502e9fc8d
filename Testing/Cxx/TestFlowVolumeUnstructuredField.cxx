// SPDX-License-Identifier: BSD-3-Clause
// The unstructured field (the walk through face neighbours) gives the
// locator field's answers bit for bit: on warped grids of tetrahedra,
// hexahedra and of mixed cells (hexahedra, wedges, pyramids, tetrahedra,
// with one interface where faces do not match), voxels with pyramids, a
// grid with a tunnel through it (a non-convex boundary), a pole of collapsed
// hexahedra, two overlapping parts, with float and double points and
// vectors, point and cell vectors; seen through particles that move by
// small steps and by steps of many cells (the hint carried as the
// integrator carries it) and out of the domain, jumps across the grid, and
// points on shared faces, edges and nodes. The status, the vector, the
// claim, the cell and the hint left behind are all compared exactly, and
// the walk must answer most samples inside. Grids the walk must not answer
// (a fold, a face shared by three cells) are refused and still identical.
#include "FlowVolumeFieldComparison.h"
#include "FlowVolumeLocatorField.h"
#include "FlowVolumeUnstructuredField.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <vector>

namespace
{
using namespace flowvolumes;
using namespace flowvolumes::datasetfield;
using flowvolumes::testing::Compare;
using flowvolumes::testing::Counts;

/// What fills a lattice cell (i, j, k): -1 nothing, else a VTK cell type
/// (VTK_TETRA: 6 tetrahedra round the main diagonal; VTK_WEDGE: 2 wedges;
/// VTK_PYRAMID: 6 pyramids round the cell's centre).
using Filler = std::function<int(int i, int j, int k)>;

/// An n0 x n1 x n2 lattice of [0,1]^3 warped by amplitude a (the plane
/// w = 1/2 kept flat: a hexahedron meets tetrahedra there), its cells
/// filled by fill; float or double points; a smooth point and cell vector
/// field.
vtkSmartPointer<vtkUnstructuredGrid> Lattice(
  int n0, int n1, int n2, double a, bool dbl, const Filler& fill, double shift = 0.0)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataType(dbl ? VTK_DOUBLE : VTK_FLOAT);
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < n2; ++k)
  {
    for (int j = 0; j < n1; ++j)
    {
      for (int i = 0; i < n0; ++i)
      {
        const double u = i / (n0 - 1.0), v = j / (n1 - 1.0), w = k / (n2 - 1.0);
        pts->InsertNextPoint(u + shift + a * std::sin(pi * v) * std::sin(2 * pi * w),
          v + a * std::sin(pi * w) * std::sin(2 * pi * u),
          w + a * std::sin(pi * u) * std::sin(2 * pi * v) * std::sin(2 * pi * w));
      }
    }
  }
  ug->SetPoints(pts);
  ug->AllocateEstimate(6 * n0 * n1 * n2, 8);
  auto node = [&](int i, int j, int k)
  { return static_cast<vtkIdType>(i + n0 * (j + static_cast<vtkIdType>(n1) * k)); };
  for (int k = 0; k + 1 < n2; ++k)
  {
    for (int j = 0; j + 1 < n1; ++j)
    {
      for (int i = 0; i + 1 < n0; ++i)
      {
        const vtkIdType c[8] = { node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
          node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
          node(i, j + 1, k + 1) };
        const int type = fill(i, j, k);
        if (type == VTK_HEXAHEDRON)
        {
          ug->InsertNextCell(VTK_HEXAHEDRON, 8, c);
        }
        else if (type == VTK_VOXEL)
        {
          const vtkIdType v[8] = { c[0], c[1], c[3], c[2], c[4], c[5], c[7], c[6] };
          ug->InsertNextCell(VTK_VOXEL, 8, v);
        }
        else if (type == VTK_WEDGE)
        {
          const vtkIdType w0[6] = { c[0], c[3], c[7], c[1], c[2], c[6] };
          const vtkIdType w1[6] = { c[0], c[7], c[4], c[1], c[6], c[5] };
          ug->InsertNextCell(VTK_WEDGE, 6, w0);
          ug->InsertNextCell(VTK_WEDGE, 6, w1);
        }
        else if (type == VTK_TETRA)
        {
          // Kuhn: the paths 0 -> 6 along the edges (every face split by the
          // diagonal through its corner nearest point 0, as the wedges are).
          const int paths[6][2] = { { 1, 2 }, { 1, 5 }, { 3, 2 }, { 3, 7 }, { 4, 5 }, { 4, 7 } };
          for (const auto& q : paths)
          {
            const vtkIdType t[4] = { c[0], c[q[0]], c[q[1]], c[6] };
            ug->InsertNextCell(VTK_TETRA, 4, t);
          }
        }
        else if (type == VTK_PYRAMID)
        {
          double centre[3] = { 0, 0, 0 };
          for (const vtkIdType id : c)
          {
            double p[3];
            pts->GetPoint(id, p);
            for (int d = 0; d < 3; ++d)
            {
              centre[d] += p[d] / 8.0;
            }
          }
          const vtkIdType apex = pts->InsertNextPoint(centre);
          const int faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 },
            { 0, 4, 7, 3 }, { 1, 2, 6, 5 } };
          for (const auto& f : faces)
          {
            const vtkIdType p[5] = { c[f[0]], c[f[1]], c[f[2]], c[f[3]], apex };
            ug->InsertNextCell(VTK_PYRAMID, 5, p);
          }
        }
      }
    }
  }
  vtkSmartPointer<vtkDataArray> pv, cv;
  pv.TakeReference(dbl ? static_cast<vtkDataArray*>(vtkDoubleArray::New()) : vtkFloatArray::New());
  cv.TakeReference(dbl ? static_cast<vtkDataArray*>(vtkDoubleArray::New()) : vtkFloatArray::New());
  pv->SetName("v");
  pv->SetNumberOfComponents(3);
  cv->SetName("c");
  cv->SetNumberOfComponents(3);
  for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
  {
    double x[3];
    pts->GetPoint(p, x);
    pv->InsertNextTuple3(-(x[1] - 0.5) + 0.1 * x[2], x[0] - 0.5, 0.3 * std::sin(3 * x[0]));
  }
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    cv->InsertNextTuple3(std::cos(0.01 * c), std::sin(0.013 * c), 0.5);
  }
  ug->GetPointData()->SetVectors(pv);
  ug->GetCellData()->SetVectors(cv);
  return ug;
}

/// Compares the two fields of ug; walks: whether the face table must take
/// the grid. 0 where all is the same (and, where it walks, the walk
/// answered more than the fraction least of the samples inside).
template <typename T>
int CompareOn(vtkUnstructuredGrid* ug, bool cell, bool walks, const char* what, double least = 0.5)
{
  vtkDataArray* a = cell ? ug->GetCellData()->GetVectors() : ug->GetPointData()->GetVectors();
  if (!UseUnstructuredField(ug))
  {
    std::printf("%s: not taken by the unstructured field\n", what);
    return 1;
  }
  UnstructuredFieldInfo info;
  auto fast = NewUnstructuredField<T>(ug, a, cell, &info);
  if (info.Walks != walks)
  {
    std::printf("%s: the face table %s the grid (%s)\n", what, info.Walks ? "took" : "refused",
      info.Why.c_str());
    return 1;
  }
  VectorArray<T> vectors;
  vectors.Read(a);
  auto slow = NewLocatorField<T>(ug, std::move(vectors), cell);
  auto cf = fast->NewCache();
  auto cs = slow->NewCache();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-0.15, 1.15), step(-0.004, 0.004), far(-0.2, 0.2);
  Counts n;
  // Particles: small steps and steps of several cells, the hint carried
  // per particle (as the integrator does), restarted at random; they leave
  // the domain and come back.
  for (int p = 0; p < 200; ++p)
  {
    double x[3] = { u(rng), u(rng), u(rng) };
    cf->Hint = cs->Hint = -1;
    auto& d = p % 4 == 3 ? far : step;
    for (int s = 0; s < 150; ++s)
    {
      Compare(*fast, *slow, *cf, *cs, x, n, what);
      for (double& c : x)
      {
        c += d(rng);
      }
    }
  }
  // Jumps: every sample far from the last, the stale hint kept.
  for (int s = 0; s < 8000; ++s)
  {
    const double x[3] = { u(rng), u(rng), u(rng) };
    Compare(*fast, *slow, *cf, *cs, x, n, what);
  }
  // The points of cells, their edge and face midpoints (shared by several
  // cells), and the centre, with the hint of the next cell.
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); c += 7)
  {
    vtkIdType np;
    const vtkIdType* ids;
    ug->GetCellPoints(c, np, ids);
    std::vector<std::array<double, 3>> p(np);
    for (vtkIdType q = 0; q < np; ++q)
    {
      ug->GetPoint(ids[q], p[q].data());
    }
    for (vtkIdType q = 0; q < np; ++q)
    {
      for (vtkIdType r = q; r < np; ++r)
      {
        const double x[3] = { 0.5 * (p[q][0] + p[r][0]), 0.5 * (p[q][1] + p[r][1]),
          0.5 * (p[q][2] + p[r][2]) };
        cf->Hint = cs->Hint = (c + 1) % ug->GetNumberOfCells();
        Compare(*fast, *slow, *cf, *cs, x, n, what);
      }
    }
  }
  const long long walked = UnstructuredWalkAnswers(*cf);
  std::printf("%s: %lld cells, %lld samples (%lld inside, %lld answered by the walk), %lld "
              "differ; face table %.1f bytes/cell%s%s\n",
    what, static_cast<long long>(ug->GetNumberOfCells()), n.Samples, n.Inside, walked, n.Differ,
    static_cast<double>(info.TableBytes) / ug->GetNumberOfCells(),
    info.Walks ? "" : ", refused: ", info.Why.c_str());
  const bool enough = !walks || walked > least * n.Inside;
  if (!enough)
  {
    std::printf("%s: the walk answered too few samples\n", what);
  }
  return n.Differ == 0 && n.Inside > n.Samples / 5 && enough ? 0 : 1;
}

template <typename T>
int Both(vtkUnstructuredGrid* ug, bool walks, const char* what, double least = 0.5)
{
  char name[128];
  std::snprintf(name, sizeof name, "%s, point vectors", what);
  int fails = CompareOn<T>(ug, false, walks, name, least);
  std::snprintf(name, sizeof name, "%s, cell vectors", what);
  return fails + CompareOn<T>(ug, true, walks, name, least);
}

} // namespace

int TestFlowVolumeUnstructuredField(int, char*[])
{
  int fails = 0;
  const auto tets = [](int, int, int) { return VTK_TETRA; };
  const auto hexes = [](int, int, int) { return VTK_HEXAHEDRON; };
  // Hexahedra below the flat plane (pyramids in two rows of them), wedges
  // and tetrahedra above (tetrahedra meet hexahedra there: faces that do
  // not match).
  const auto mixed = [](int i, int j, int k)
  { return k < 4 ? (j < 2 ? VTK_PYRAMID : VTK_HEXAHEDRON) : (i < 5 ? VTK_WEDGE : VTK_TETRA); };
  for (const bool dbl : { false, true })
  {
    const char* kind = dbl ? "double" : "float";
    char what[96];
    std::snprintf(what, sizeof what, "tetrahedra, %s", kind);
    auto t = Lattice(11, 10, 9, 0.04, dbl, tets);
    fails += dbl ? Both<double>(t, true, what) : Both<float>(t, true, what);
    std::snprintf(what, sizeof what, "hexahedra, %s", kind);
    auto h = Lattice(11, 10, 9, 0.04, dbl, hexes);
    fails += dbl ? Both<double>(h, true, what) : Both<float>(h, true, what);
    std::snprintf(what, sizeof what, "mixed cells, %s", kind);
    auto m = Lattice(11, 10, 9, 0.04, dbl, mixed);
    fails += dbl ? Both<double>(m, true, what) : Both<float>(m, true, what);
  }
  // Strongly warped hexahedra and tetrahedra (Newton needs many steps).
  fails += CompareOn<double>(Lattice(9, 8, 9, 0.09, true, hexes), false, true, "strong hexahedra");
  fails += CompareOn<double>(Lattice(9, 8, 9, 0.09, true, tets), false, true, "strong tetrahedra");
  // Voxels with pyramids (an unwarped lattice).
  fails += Both<double>(
    Lattice(10, 9, 8, 0.0, true, [](int i, int, int) { return i < 6 ? VTK_VOXEL : VTK_PYRAMID; }),
    true, "voxels and pyramids");
  // A tunnel through the grid: a non-convex boundary the particles cross.
  const auto tunnel = [](int i, int j, int) { return i >= 4 && i < 7 && j >= 3 && j < 6 ? -1 : 0; };
  fails +=
    Both<double>(Lattice(11, 10, 9, 0.03, true,
                   [&](int i, int j, int k) { return tunnel(i, j, k) < 0 ? -1 : VTK_TETRA; }),
      true, "tetrahedra round a tunnel");
  fails +=
    Both<float>(Lattice(11, 10, 9, 0.03, false,
                  [&](int i, int j, int k) { return tunnel(i, j, k) < 0 ? -1 : mixed(i, j, k); }),
      true, "mixed cells round a tunnel");
  // A pole: the nodes i = 0 moved onto one line (collapsed hexahedra).
  {
    auto pole = Lattice(10, 9, 8, 0.0, true, hexes);
    for (int k = 0; k < 8; ++k)
    {
      for (int j = 0; j < 9; ++j)
      {
        double p[3];
        const vtkIdType id = 10 * (j + 9 * k);
        pole->GetPoint(id, p);
        pole->GetPoints()->SetPoint(id, 0.0, 0.5, p[2]);
      }
    }
    fails += CompareOn<double>(pole, false, true, "collapsed hexahedra");
  }
  // Two parts that overlap (no shared face): where both may hold x the
  // locator field decides.
  {
    auto one = Lattice(9, 8, 7, 0.03, true, tets);
    auto two = Lattice(9, 8, 7, 0.03, true, hexes, 0.6);
    auto both = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkDoubleArray> pv, cv;
    pv->SetNumberOfComponents(3);
    cv->SetNumberOfComponents(3);
    both->SetPoints(pts);
    for (vtkUnstructuredGrid* g : { one.Get(), two.Get() })
    {
      const vtkIdType base = pts->GetNumberOfPoints();
      for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
      {
        pts->InsertNextPoint(g->GetPoint(p));
        pv->InsertNextTuple(g->GetPointData()->GetVectors()->GetTuple(p));
      }
      for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
      {
        vtkIdType np;
        const vtkIdType* ids;
        g->GetCellPoints(c, np, ids);
        vtkIdType moved[8];
        for (vtkIdType q = 0; q < np; ++q)
        {
          moved[q] = ids[q] + base;
        }
        both->InsertNextCell(g->GetCellType(c), np, moved);
        cv->InsertNextTuple(g->GetCellData()->GetVectors()->GetTuple(c));
      }
    }
    both->GetPointData()->SetVectors(pv);
    both->GetCellData()->SetVectors(cv);
    fails += Both<double>(both, true, "two overlapping parts", 0.3);
  }
  // Refused: a fold (a point pushed through the opposite face of its
  // tetrahedra) and a face of three cells (a duplicated cell).
  {
    auto fold = Lattice(8, 7, 6, 0.0, true, tets);
    double p[3];
    const vtkIdType id = 3 + 8 * (3 + 7 * 2);
    fold->GetPoint(id, p);
    fold->GetPoints()->SetPoint(id, p[0] + 0.3, p[1] + 0.3, p[2] + 0.3);
    fails += CompareOn<double>(fold, false, false, "folded tetrahedra");
    auto dup = Lattice(8, 7, 6, 0.02, true, hexes);
    vtkIdType np;
    const vtkIdType* ids;
    dup->GetCellPoints(40, np, ids);
    std::vector<vtkIdType> copy(ids, ids + np);
    dup->InsertNextCell(VTK_HEXAHEDRON, np, copy.data());
    dup->GetCellData()->GetVectors()->InsertNextTuple3(0.1, 0.2, 0.3);
    fails += CompareOn<double>(dup, true, false, "duplicated hexahedron");
  }
  return fails == 0 ? 0 : 1;
}
