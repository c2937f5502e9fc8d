// SPDX-License-Identifier: BSD-3-Clause
// Higher-order and costly cells in the field, every answer compared with a
// closed form or an independent computation:
//  - quadratic tetrahedra: exact for a linear field, and timed against
//    linear tetrahedra (they used to take the slow search on every sample);
//  - cells with more than 64 points (Lagrange hexahedra of order 4);
//  - cells VTK 9.2 aborts on, cannot sample in threads or samples slowly
//    (wedges of order 1, polyhedra, Bezier tetrahedra, convex point sets).
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeDataSetField.h"
#include "FlowVolumeFieldInputUtilities.h"

#include <vtkBezierTetra.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkGenericCell.h>
#include <vtkHigherOrderHexahedron.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace
{
using namespace fvfield;

/// The linear tetrahedra of Box() promoted to quadratic tetrahedra (edge
/// midpoints shared between cells).
vtkSmartPointer<vtkUnstructuredGrid> QuadraticTets(vtkUnstructuredGrid* tets)
{
  vtkNew<vtkPoints> pts;
  pts->DeepCopy(tets->GetPoints());
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> mid;
  auto midpoint = [&](vtkIdType a, vtkIdType b)
  {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = mid.find(key);
    if (it != mid.end())
    {
      return it->second;
    }
    double p[3], q[3];
    pts->GetPoint(a, p);
    pts->GetPoint(b, q);
    const vtkIdType id =
      pts->InsertNextPoint(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]));
    mid[key] = id;
    return id;
  };
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(pts);
  out->Allocate(tets->GetNumberOfCells());
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    tets->GetCellPoints(c, ids);
    vtkIdType q[10];
    for (int k = 0; k < 4; ++k)
    {
      q[k] = ids->GetId(k);
    }
    for (int e = 0; e < 6; ++e)
    {
      q[4 + e] = midpoint(ids->GetId(edges[e][0]), ids->GetId(edges[e][1]));
    }
    out->InsertNextCell(VTK_QUADRATIC_TETRA, 10, q);
  }
  AddLinear(out);
  return out;
}

using Flow = std::function<void(const double x[3], double v[3])>;

/// Largest difference between the field of ds and flow at n random points
/// of [-1.9, 1.9]^3 (HUGE_VAL if a point is not inside).
double ProbeError(vtkDataObject* ds, const Flow& flow = LinearAt, int n = 2000)
{
  flowvolumes::DataSetFieldInfo info;
  std::string error;
  auto f = flowvolumes::MakeDataSetField(
    ds,
    [](vtkDataSet* d, int& a)
    {
      a = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      return d->GetPointData()->GetArray("Velocity");
    },
    info, error);
  if (!f)
  {
    std::printf("probe: %s\n", error.c_str());
    return HUGE_VAL;
  }
  auto cache = f->NewCache();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  double worst = 0;
  for (int i = 0; i < n; ++i)
  {
    double x[3] = { u(rng), u(rng), u(rng) }, v[3], e[3];
    if (f->Sample(x, 0.0, v, *cache) != flowvolumes::SampleStatus::Ok)
    {
      return HUGE_VAL;
    }
    flow(x, e);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(v, e)));
  }
  return worst;
}

int TestQuadraticTets(vtkUnstructuredGrid* reference)
{
  vtkNew<vtkDataSetTriangleFilter> tri;
  tri->SetInputData(Box());
  tri->Update();
  auto quad = QuadraticTets(tri->GetOutput());
  const double probe = ProbeError(quad);
  std::printf("quadratic tets: sampling error %.3g\n", probe);
  FV_CHECK(probe < 1e-12, "quadratic tets: sampling error %g", probe);
  Result linear = Run(tri->GetOutput());
  Result quadratic = Run(quad);
  const double d = fvtest::MaxDistance(quadratic.Out, reference);
  std::printf("quadratic tets: %lld tets, max distance to the image result %.3g; %.3f s "
              "(linear tets %.3f s, ratio %.2f)\n",
    static_cast<long long>(quadratic.Out->GetNumberOfCells()), d, quadratic.Seconds, linear.Seconds,
    quadratic.Seconds / linear.Seconds);
  FV_CHECK(quadratic.Errors == 0 && d < 1e-8, "quadratic tets: distance %g, %s", d,
    quadratic.Text.c_str());
  return EXIT_SUCCESS;
}

/// 2 x 2 x 2 Lagrange hexahedra of order 4 (125 points each) over [-2, 2]^3.
vtkSmartPointer<vtkUnstructuredGrid> LagrangeHexes(const Flow& flow)
{
  const int order[3] = { 4, 4, 4 };
  vtkNew<vtkPoints> pts;
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(pts);
  std::vector<vtkIdType> ids(125);
  for (int c = 0; c < 8; ++c)
  {
    const double o[3] = { -2.0 + 2.0 * (c % 2), -2.0 + 2.0 * ((c / 2) % 2), -2.0 + 2.0 * (c / 4) };
    for (int k = 0; k <= 4; ++k)
    {
      for (int j = 0; j <= 4; ++j)
      {
        for (int i = 0; i <= 4; ++i)
        {
          ids[vtkHigherOrderHexahedron::PointIndexFromIJK(i, j, k, order)] =
            pts->InsertNextPoint(o[0] + 0.5 * i, o[1] + 0.5 * j, o[2] + 0.5 * k);
        }
      }
    }
    ug->InsertNextCell(VTK_LAGRANGE_HEXAHEDRON, 125, ids.data());
  }
  AddLinear(ug, flow);
  return ug;
}

int TestLagrange(vtkUnstructuredGrid* reference)
{
  // A cubic field: Lagrange interpolation of order 4 reproduces it.
  const Flow cubic = [](const double x[3], double v[3])
  {
    v[0] = x[1] * x[1] * x[2];
    v[1] = x[0] * x[0] * x[0] - x[2];
    v[2] = x[0] * x[1] + 0.5;
  };
  auto hexes = LagrangeHexes(cubic);
  const double e = ProbeError(hexes, cubic);
  std::printf("Lagrange hexahedra of order 4 (%d points each): sampling error %.3g\n",
    hexes->GetMaxCellSize(), e);
  FV_CHECK(e < 1e-10, "Lagrange: sampling error %g", e);
  // A flow volume through them equals the image data's (linear field).
  auto linear = LagrangeHexes(LinearAt);
  Result r = Run(linear);
  const double d = fvtest::MaxDistance(r.Out, reference);
  std::printf("Lagrange hexahedra: max distance to the image result %.3g\n", d);
  FV_CHECK(r.Errors == 0 && d < 1e-8, "Lagrange: distance %g, %s", d, r.Text.c_str());
  return EXIT_SUCCESS;
}

/// The field of ds with its point vectors "Velocity"/GetVectors().
std::unique_ptr<flowvolumes::Field> PointField(vtkDataObject* ds, std::string& error)
{
  flowvolumes::DataSetFieldInfo info;
  return flowvolumes::MakeDataSetField(
    ds,
    [](vtkDataSet* d, int& a)
    {
      a = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      return d->GetPointData()->GetVectors();
    },
    info, error);
}

/// Largest difference between f and LinearAt at n points x(pc) of random
/// pc in the unit tetrahedron (r, s, t >= 0, r + s + t <= 1; inside
/// true: of the unit cube, x = pc) mapped by x = 2 pc - 0.5; with within,
/// only points within's own EvaluatePosition holds inside (more than n / 2
/// of them, else HUGE_VAL).
double CellProbe(
  const flowvolumes::Field& f, int n, bool cube, unsigned seed, vtkCell* within = nullptr)
{
  int used = 0;
  auto cache = f.NewCache();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  double worst = 0;
  for (int i = 0; i < n; ++i)
  {
    double pc[3] = { u(rng), u(rng), u(rng) };
    if (!cube && pc[0] + pc[1] + pc[2] > 0.97)
    {
      --i;
      continue;
    }
    double x[3], v[3], e[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = cube ? pc[k] : 2.0 * pc[k] - 0.5;
    }
    double cl[3], p[3], d2, w[64];
    int sub;
    if (within && within->EvaluatePosition(x, cl, sub, p, d2, w) != 1)
    {
      continue; // not in within's own idea of the cell
    }
    ++used;
    if (f.Sample(x, 0.0, v, *cache) != flowvolumes::SampleStatus::Ok)
    {
      return HUGE_VAL;
    }
    LinearAt(x, e);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(v, e)));
  }
  return used > n / 2 ? worst : HUGE_VAL;
}

/// Cells on which VTK 9.2 aborts, is not thread-safe or is very slow.
int TestCostlyCells()
{
  // Lagrange and Bezier wedges of triangle order 1 (6 points): refused.
  for (int type : { VTK_LAGRANGE_WEDGE, VTK_BEZIER_WEDGE })
  {
    const std::string e = FieldError(Grid(8, { { type, Iota(6) }, { VTK_TETRA, { 0, 1, 2, 4 } } }));
    std::printf("wedge of order 1: %s\n", e.c_str());
    FV_CHECK(e.find("triangle order 1") != std::string::npos, "wedge of order 1 (%d): '%s'", type,
      e.c_str());
  }
  // A Bezier tetrahedron of order 6 (84 points) with its control points on
  // the lattice of x = 2 pc - 0.5: x(pc) is linear and so is the field.
  // VTK's functions take ~100 ms a call there; sampling must be exact and fast.
  vtkNew<vtkBezierTetra> bt;
  bt->GetPointIds()->SetNumberOfIds(84);
  bt->GetPoints()->SetNumberOfPoints(84);
  bt->Initialize();
  const double* pcs = bt->GetParametricCoords();
  auto tet = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < 84; ++k)
  {
    pts->InsertNextPoint(2 * pcs[3 * k] - 0.5, 2 * pcs[3 * k + 1] - 0.5, 2 * pcs[3 * k + 2] - 0.5);
  }
  tet->SetPoints(pts);
  tet->InsertNextCell(VTK_BEZIER_TETRAHEDRON, 84, Iota(84).data());
  AddLinear(tet);
  std::string error;
  auto bf = PointField(tet, error);
  FV_CHECK(bf, "Bezier tetra: %s", error.c_str());
  auto t0 = std::chrono::steady_clock::now();
  const double be = CellProbe(*bf, 300, false, 3);
  const double bs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("Bezier tetrahedron of order 6: 300 samples, error %.3g, %.3f s\n", be, bs);
  FV_CHECK(be < 1e-9 && bs < 5.0, "Bezier tetra: error %g, %g s", be, bs);
  // A convex point set of 7 points: the corners of the probe's tetrahedron
  // and 3 inside it; exact for a linear field (its weights are those of one
  // tetrahedron of its triangulation, so their least is 0). Probed where
  // VTK's EvaluatePosition holds the point inside: VTK 9.2's triangulation
  // of a convex point set leaves gaps in its hull.
  auto cps = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> cpts;
  const double corners[7][3] = { { -0.5, -0.5, -0.5 }, { 1.5, -0.5, -0.5 }, { -0.5, 1.5, -0.5 },
    { -0.5, -0.5, 1.5 }, { 0.1, 0.0, -0.1 }, { -0.2, 0.3, 0.15 }, { 0.05, -0.25, 0.4 } };
  for (const auto& p : corners)
  {
    cpts->InsertNextPoint(p);
  }
  cps->SetPoints(cpts);
  cps->InsertNextCell(VTK_CONVEX_POINT_SET, 7, Iota(7).data());
  AddLinear(cps);
  auto cf = PointField(cps, error);
  FV_CHECK(cf, "convex point set: %s", error.c_str());
  t0 = std::chrono::steady_clock::now();
  vtkNew<vtkGenericCell> cpsCell;
  cps->GetCell(0, cpsCell);
  const double ce = CellProbe(*cf, 3000, false, 4, cpsCell);
  const double cs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("convex point set: 3000 samples, error %.3g, %.3f s\n", ce, cs);
  FV_CHECK(ce < 1e-9, "convex point set: error %g", ce);
  // A polyhedron sampled by 4 threads at once (vtkPolyhedron draws ray
  // directions from vtkMath's one global random sequence).
  auto pf = PointField(CubePolyhedron(), error);
  FV_CHECK(pf, "polyhedron: %s", error.c_str());
  double worst[4] = { 0, 0, 0, 0 };
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
  {
    threads.emplace_back([&, t] { worst[t] = CellProbe(*pf, 2000, true, 10 + t); });
  }
  for (auto& th : threads)
  {
    th.join();
  }
  const double pe = *std::max_element(worst, worst + 4);
  std::printf("polyhedron, 4 threads: error %.3g\n", pe);
  FV_CHECK(pe < 1e-9, "polyhedron in threads: error %g", pe);
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeHigherOrderCells(int, char*[])
{
  int rc = EXIT_SUCCESS;
  Result reference = Run(Box());
  FV_CHECK(reference.Errors == 0 && reference.Out->GetNumberOfCells() > 0, "reference: %s",
    reference.Text.c_str());
  const std::function<int()> tests[] = { [&] { return TestQuadraticTets(reference.Out); },
    [&] { return TestLagrange(reference.Out); }, TestCostlyCells };
  for (const auto& test : tests)
  {
    if (test() != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  return rc;
}
