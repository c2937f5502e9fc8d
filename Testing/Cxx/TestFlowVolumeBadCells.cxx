// SPDX-License-Identifier: BSD-3-Clause
// Malformed cells in the field: one validation pass refuses them, naming the
// block, the cell, its type and the cause (they used to crash the locator):
// ids out of range, counts that do not fit the type, Lagrange/Bezier counts
// and degrees, polyhedron face streams, polydata, structured grids, types
// that cannot be sampled; and the valid cells beside them accepted.
// TestFlowVolumeBadCells --time-cells [n]: the cost of the cell check on
// n^3 hexahedra against building the locator (not run by CTest).
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeDataSetField.h"
#include "FlowVolumeFieldInputUtilities.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace
{
using namespace fvfield;

struct BadCase
{
  const char* Name;
  std::function<vtkSmartPointer<vtkDataObject>()> Make;
  const char* Says; // "" : accepted
};

/// The cells of a Grid: a type and its ids each.
using Cells = std::vector<std::pair<int, std::vector<vtkIdType>>>;

/// A case's input: a Grid of n points with the given cells.
std::function<vtkSmartPointer<vtkDataObject>()> GridCase(int n, Cells cells)
{
  return [n, cells]() -> vtkSmartPointer<vtkDataObject> { return Grid(n, cells); };
}

/// A case's input: one cell of type over n points, with a HigherOrderDegrees
/// array holding (d0, d1, d2) when tuples > 0, else no tuple.
std::function<vtkSmartPointer<vtkDataObject>()> DegreesCase(
  int n, int type, double d0, double d1, double d2, int tuples)
{
  return [=]() -> vtkSmartPointer<vtkDataObject>
  {
    auto g = Grid(n, { { type, Iota(n) } });
    vtkNew<vtkDoubleArray> deg;
    deg->SetName("HigherOrderDegrees");
    deg->SetNumberOfComponents(3);
    if (tuples > 0)
    {
      deg->InsertNextTuple3(d0, d1, d2);
    }
    g->GetCellData()->SetHigherOrderDegrees(deg);
    return g;
  };
}

/// A case's input: the CubePolyhedron spoilt by spoil.
std::function<vtkSmartPointer<vtkDataObject>()> PolyhedronCase(
  std::function<void(vtkUnstructuredGrid*)> spoil)
{
  return [spoil]() -> vtkSmartPointer<vtkDataObject>
  {
    auto g = CubePolyhedron();
    spoil(g);
    return g;
  };
}

/// Point ids out of range and point counts that do not fit a linear type.
std::vector<BadCase> ConnectivityCases()
{
  return {
    { "tetra with id 1000000", GridCase(4, { { VTK_TETRA, { 0, 1, 2, 1000000 } } }),
      "the field's cell 0 (type 10, VTK_TETRA) has point id 1000000, out of range [0, 4)" },
    { "second tetra with id -1",
      GridCase(5, { { VTK_TETRA, { 0, 1, 2, 4 } }, { VTK_TETRA, { 0, 1, -1, 4 } } }),
      "the field's cell 1 (type 10, VTK_TETRA) has point id -1, out of range [0, 5)" },
    { "tetra of 3 ids", GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_TETRA, { 0, 1, 2 } } }),
      "cell 1 (type 10, VTK_TETRA) has 3 points; its type needs 4" },
    { "hexahedron of 9 ids", GridCase(9, { { VTK_HEXAHEDRON, Iota(9) } }),
      "cell 0 (type 12, VTK_HEXAHEDRON) has 9 points; its type needs 8" },
    { "quadratic tetra of 11 ids", GridCase(11, { { VTK_QUADRATIC_TETRA, Iota(11) } }),
      "(type 24, VTK_QUADRATIC_TETRA) has 11 points; its type needs 10" },
  };
}

/// Lagrange and Bezier cells: counts no order has, bad degrees and weights.
std::vector<BadCase> HigherOrderCases()
{
  return {
    { "Lagrange quadrilateral of 5 points (not a square)",
      GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_LAGRANGE_QUADRILATERAL, Iota(5) } }),
      "cell 1 (type 70, VTK_LAGRANGE_QUADRILATERAL) has 5 points, a count no order of its type "
      "has" },
    { "Lagrange hexahedron of 26 points", GridCase(26, { { VTK_LAGRANGE_HEXAHEDRON, Iota(26) } }),
      "(type 72, VTK_LAGRANGE_HEXAHEDRON) has 26 points, a count no order of its type has" },
    { "Lagrange tetrahedron of 11 points", GridCase(11, { { VTK_LAGRANGE_TETRAHEDRON, Iota(11) } }),
      "(type 71, VTK_LAGRANGE_TETRAHEDRON) has 11 points, a count no order of its type has" },
    { "Lagrange wedge of 19 points", GridCase(19, { { VTK_LAGRANGE_WEDGE, Iota(19) } }),
      "(type 73, VTK_LAGRANGE_WEDGE) has 19 points, a count no order of its type has" },
    { "Bezier triangle of 8 points",
      GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_BEZIER_TRIANGLE, Iota(8) } }),
      "(type 76, VTK_BEZIER_TRIANGLE) has 8 points, a count no order of its type has" },
    { "Lagrange curve of 1 point",
      GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_LAGRANGE_CURVE, { 0 } } }),
      "(type 68, VTK_LAGRANGE_CURVE) has 1 points; its type needs at least 2" },
    { "Lagrange hexahedron of 12 points, degrees (2, 2, 2)",
      DegreesCase(12, VTK_LAGRANGE_HEXAHEDRON, 2, 2, 2, 3),
      "has 12 points, a count no order of its type has with its HigherOrderDegrees" },
    { "Lagrange hexahedron, HigherOrderDegrees without tuples",
      DegreesCase(12, VTK_LAGRANGE_HEXAHEDRON, 1, 2, 1, 0),
      "the cell data's HigherOrderDegrees array has 3 components and 0 tuples for 1 cells" },
    { "Lagrange hexahedron, degree 0", DegreesCase(12, VTK_LAGRANGE_HEXAHEDRON, 0, 5, 1, 3),
      "the degrees must be whole numbers from 1" },
    { "Bezier hexahedron, short RationalWeights",
      []
      {
        auto g = Grid(8, { { VTK_BEZIER_HEXAHEDRON, Iota(8) } });
        vtkNew<vtkDoubleArray> w;
        w->SetNumberOfTuples(3);
        w->FillValue(1.0);
        g->GetPointData()->SetRationalWeights(w);
        return vtkSmartPointer<vtkDataObject>(g);
      },
      "is a Bezier cell and the point data's RationalWeights array has 1 components and 3 "
      "tuples for 8 points" },
  };
}

/// Other types (quadratic polygon, convex point set, empty, parametric,
/// unknown) and offsets past the connectivity.
std::vector<BadCase> TypeAndOffsetCases()
{
  return {
    { "quadratic polygon of 7 ids",
      GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_QUADRATIC_POLYGON, Iota(7) } }),
      "has 7 points; a quadratic polygon needs an even count" },
    { "convex point set of 3 ids",
      GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_CONVEX_POINT_SET, { 0, 1, 2 } } }),
      "(type 41, VTK_CONVEX_POINT_SET) has 3 points; its type needs at least 4" },
    // An empty cell (a blanked cell of an explicit structured grid) holds no
    // point: accepted beside the hexahedron.
    { "empty cell", GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_EMPTY_CELL, {} } }), "" },
    { "parametric cell type",
      GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_PARAMETRIC_HEX_REGION, Iota(8) } }),
      "(type 56, a parametric cell) has a type the field cannot sample" },
    { "unknown cell type 200", GridCase(8, { { VTK_HEXAHEDRON, Iota(8) }, { 200, Iota(8) } }),
      "cell 1 (type 200, unknown) has a type the field cannot sample" },
    { "offsets past the connectivity",
      []
      {
        auto g = Grid(8, { { VTK_HEXAHEDRON, Iota(8) } });
        vtkNew<vtkIdTypeArray> off, conn;
        off->InsertNextValue(0);
        off->InsertNextValue(4);
        off->InsertNextValue(9);
        for (vtkIdType i = 0; i < 8; ++i)
        {
          conn->InsertNextValue(i);
        }
        vtkNew<vtkCellArray> ca;
        ca->SetData(off, conn);
        vtkNew<vtkUnsignedCharArray> types;
        types->InsertNextValue(VTK_TETRA);
        types->InsertNextValue(VTK_TETRA);
        g->SetCells(types, ca);
        return vtkSmartPointer<vtkDataObject>(g);
      },
      "cell 1 (type 10, VTK_TETRA) has offsets [4, 9) outside the connectivity of 8 ids" },
  };
}

/// Polyhedron face streams.
std::vector<BadCase> PolyhedronCases()
{
  return {
    { "polyhedron without a face stream",
      PolyhedronCase([](vtkUnstructuredGrid* g) { g->GetFaceLocations()->SetValue(0, -1); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has no face stream" },
    { "polyhedron of 3 faces",
      PolyhedronCase([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(0, 3); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has 3 faces; a polyhedron needs at least 4" },
    { "polyhedron face of 2 ids",
      PolyhedronCase([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(1, 2); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has face 0 of 2 ids (3 are needed)" },
    { "polyhedron face past the end",
      PolyhedronCase([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(26, 100); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has face 5 of 100 ids past the end of the faces array" },
    { "polyhedron face naming another point",
      PolyhedronCase([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(3, 1000000); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has face 0 with point id 1000000, not one of the cell's "
      "points" },
  };
}

/// Polydata cells and structured grids.
std::vector<BadCase> PolyDataAndStructuredCases()
{
  return {
    { "polydata polygon with id 99 (block 1 of a multiblock)",
      []
      {
        vtkNew<vtkPolyData> pd;
        pd->SetPoints(CubePoints(8));
        vtkNew<vtkCellArray> polys;
        const vtkIdType good[3] = { 0, 1, 2 }, bad[3] = { 0, 1, 99 };
        polys->InsertNextCell(3, good);
        polys->InsertNextCell(3, bad);
        pd->SetPolys(polys);
        vtkNew<vtkCellArray> verts;
        const vtkIdType v0 = 0;
        verts->InsertNextCell(1, &v0);
        pd->SetVerts(verts);
        AddLinear(pd);
        auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
        mb->SetBlock(0, Box());
        mb->SetBlock(1, pd);
        mb->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "surface");
        return vtkSmartPointer<vtkDataObject>(mb);
      },
      "field block 1 'surface': cell 2 (a polygon) has point id 99, out of range [0, 8)" },
    { "polydata line of 1 id",
      []
      {
        vtkNew<vtkPolyData> pd;
        pd->SetPoints(CubePoints(8));
        vtkNew<vtkCellArray> lines;
        const vtkIdType one = 3;
        lines->InsertNextCell(1, &one);
        pd->SetLines(lines);
        AddLinear(pd);
        return vtkSmartPointer<vtkDataObject>(pd);
      },
      "the field's cell 0 (a line) has 1 points; it needs at least 2" },
    { "structured grid 3 x 3 x 3 of 20 points",
      []
      {
        vtkNew<vtkStructuredGrid> sg;
        sg->SetDimensions(3, 3, 3);
        sg->SetPoints(CubePoints(20));
        AddLinear(sg);
        return vtkSmartPointer<vtkDataObject>(sg);
      },
      "the field's structured grid of dimensions 3 x 3 x 3 has 20 points for 27 nodes" },
    { "structured grid without points",
      []
      {
        vtkNew<vtkStructuredGrid> sg;
        sg->SetDimensions(3, 3, 3);
        return vtkSmartPointer<vtkDataObject>(sg);
      },
      "the field's structured grid of dimensions 3 x 3 x 3 has no points array for 27 nodes" },
  };
}

/// Valid cells: every count VTK gives an order, and degrees that fit.
std::vector<BadCase> AcceptedCases()
{
  return {
    { "Lagrange hexahedron of 27 points", GridCase(27, { { VTK_LAGRANGE_HEXAHEDRON, Iota(27) } }),
      "" },
    { "Lagrange tetrahedra of 15 and 20 points",
      GridCase(
        20, { { VTK_LAGRANGE_TETRAHEDRON, Iota(15) }, { VTK_LAGRANGE_TETRAHEDRON, Iota(20) } }),
      "" },
    { "Lagrange wedges of 18 and 21 points",
      GridCase(21, { { VTK_LAGRANGE_WEDGE, Iota(18) }, { VTK_LAGRANGE_WEDGE, Iota(21) } }), "" },
    { "Lagrange triangles of 7 and 10 points, quadrilateral of 9",
      GridCase(10,
        { { VTK_HEXAHEDRON, Iota(8) }, { VTK_LAGRANGE_TRIANGLE, Iota(7) },
          { VTK_LAGRANGE_TRIANGLE, Iota(10) }, { VTK_LAGRANGE_QUADRILATERAL, Iota(9) } }),
      "" },
    { "Lagrange hexahedron of 12 points, degrees (1, 2, 1)",
      DegreesCase(12, VTK_LAGRANGE_HEXAHEDRON, 1, 2, 1, 3), "" },
    { "polyhedron (a cube)", PolyhedronCase([](vtkUnstructuredGrid*) {}), "" },
  };
}

/// Every case of the tables above: refused with its text, or accepted.
int TestBadCells()
{
  std::vector<BadCase> cases;
  for (auto table : { ConnectivityCases, HigherOrderCases, TypeAndOffsetCases, PolyhedronCases,
         PolyDataAndStructuredCases, AcceptedCases })
  {
    const std::vector<BadCase> part = table();
    cases.insert(cases.end(), part.begin(), part.end());
  }
  int failures = 0;
  for (const BadCase& c : cases)
  {
    vtkSmartPointer<vtkDataObject> input = c.Make();
    const std::string error = FieldError(input);
    const bool ok = *c.Says ? error.find(c.Says) != std::string::npos : error.empty();
    std::printf("bad cells, %s: %s%s\n", c.Name,
      ok ? "" : "UNEXPECTED: ", error.empty() ? "accepted" : error.c_str());
    failures += ok ? 0 : 1;
  }
  FV_CHECK(failures == 0, "%d bad-cell cases answered otherwise", failures);
  return EXIT_SUCCESS;
}

/// Through the filter: an error event naming the cell, an empty output.
int TestBadCellThroughFilter()
{
  Result r = Run(Grid(4, { { VTK_TETRA, { 0, 1, 2, 1000000 } } }));
  std::printf("filter, tetra with id 1000000: %d errors, %lld tets: %s", r.Errors,
    static_cast<long long>(r.Out->GetNumberOfCells()), r.Text.c_str());
  FV_CHECK(r.Errors > 0 && r.Out->GetNumberOfCells() == 0 &&
      r.Text.find("cell 0 (type 10, VTK_TETRA) has point id 1000000") != std::string::npos,
    "filter: %s", r.Text.c_str());
  return EXIT_SUCCESS;
}

/// The cost of the validation pass against building the locator, on n^3
/// hexahedra (5 repeats each; --time-cells, not run by CTest).
int TimeCellCheck(int n)
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  const int m = n + 1;
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m) * m * m);
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        pts->SetPoint(i + m * (j + static_cast<vtkIdType>(m) * k), i, j, k);
      }
    }
  }
  g->SetPoints(pts);
  g->AllocateExact(static_cast<vtkIdType>(n) * n * n, 8LL * n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType o = i + m * (j + static_cast<vtkIdType>(m) * k);
        const vtkIdType dy = m, dz = static_cast<vtkIdType>(m) * m;
        const vtkIdType ids[8] = { o, o + 1, o + 1 + dy, o + dy, o + dz, o + 1 + dz,
          o + 1 + dy + dz, o + dy + dz };
        g->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
      }
    }
  }
  std::vector<double> check, locate;
  for (int rep = 0; rep < 5; ++rep)
  {
    std::string why;
    auto t0 = std::chrono::steady_clock::now();
    const bool ok = flowvolumes::CheckFieldCells(g, why);
    auto t1 = std::chrono::steady_clock::now();
    vtkNew<vtkStaticCellLocator> loc;
    loc->SetDataSet(g);
    loc->BuildLocator();
    auto t2 = std::chrono::steady_clock::now();
    FV_CHECK(ok, "the hexahedra were refused: %s", why.c_str());
    check.push_back(std::chrono::duration<double>(t1 - t0).count());
    locate.push_back(std::chrono::duration<double>(t2 - t1).count());
  }
  std::sort(check.begin(), check.end());
  std::sort(locate.begin(), locate.end());
  std::printf("%lld hexahedra: cell check min/median/max %.4f/%.4f/%.4f s; locator build "
              "%.4f/%.4f/%.4f s\n",
    static_cast<long long>(g->GetNumberOfCells()), check[0], check[2], check[4], locate[0],
    locate[2], locate[4]);
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeBadCells(int argc, char* argv[])
{
  if (argc > 1 && std::string(argv[1]) == "--time-cells")
  {
    return TimeCellCheck(argc > 2 ? std::atoi(argv[2]) : 100);
  }
  int rc = EXIT_SUCCESS;
  for (auto test : { TestBadCells, TestBadCellThroughFilter })
  {
    if (test() != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  return rc;
}
