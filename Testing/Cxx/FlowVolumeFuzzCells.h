// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzCells.h
 * @brief Random cell-based fuzz fields: unstructured grids (tetrahedralised
 * images, valid cells of every linear, quadratic, Lagrange, Bezier and
 * polyhedral type, garbage cells) and polydata.
 */
#ifndef FlowVolumeFuzzCells_h
#define FlowVolumeFuzzCells_h

#include "FlowVolumeFuzzGrids.h"
#include "FlowVolumeFuzzRandom.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkGenericCell.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace fvfuzz
{

/// Point count of a Lagrange / Bezier cell of the given order.
inline int HigherOrderPoints(int type, int o)
{
  switch (type)
  {
    case VTK_LAGRANGE_CURVE:
    case VTK_BEZIER_CURVE:
      return o + 1;
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      return (o + 1) * (o + 2) / 2;
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      return (o + 1) * (o + 1);
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return (o + 1) * (o + 2) * (o + 3) / 6;
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return (o + 1) * (o + 1) * (o + 1);
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
    default:
      return (o + 1) * (o + 1) * (o + 2) / 2;
  }
}

/// Name of a cell type (short).
inline std::string TypeName(int type)
{
  const char* n = vtkCellTypes::GetClassNameFromTypeId(type);
  std::string s = n ? n : ("type" + std::to_string(type));
  return s.rfind("vtk", 0) == 0 ? s.substr(3) : s;
}

/// One valid cell of `type` (its canonical parametric points mapped by a
/// random affine map into the slot at `origin` of size `size`), appended
/// to `ug` (points appended to `pts`).
inline void AddValidCell(Rng& r, vtkUnstructuredGrid* ug, vtkPoints* pts, int type, int order,
  const double origin[3], double size)
{
  int n = 0;
  switch (type)
  {
    case VTK_POLYGON:
      n = r.P(0.3) ? 200 : r.Range(3, 12);
      break;
    case VTK_POLY_LINE:
      n = r.P(0.3) ? 101 : r.Range(2, 12);
      break;
    case VTK_POLY_VERTEX:
      n = r.Range(1, 8);
      break;
    case VTK_TRIANGLE_STRIP:
      n = r.Range(3, 12);
      break;
    case VTK_POLYHEDRON:
    case VTK_CONVEX_POINT_SET:
      n = 8;
      break;
    default:
      if (type >= VTK_LAGRANGE_CURVE && type <= VTK_BEZIER_PYRAMID)
      {
        n = HigherOrderPoints(type, order);
      }
      else
      {
        vtkNew<vtkGenericCell> c;
        c->SetCellType(type);
        n = static_cast<int>(c->GetNumberOfPoints());
      }
  }
  // Canonical parametric coordinates.
  std::vector<double> pc(3 * n, 0.0);
  bool havePc = false;
  if (type == VTK_POLYGON || type == VTK_POLY_LINE || type == VTK_TRIANGLE_STRIP ||
    type == VTK_POLY_VERTEX)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * M_PI * i / n;
      pc[3 * i] = 0.5 + 0.5 * std::cos(a);
      pc[3 * i + 1] = 0.5 + 0.5 * std::sin(a);
      pc[3 * i + 2] = type == VTK_POLY_LINE ? static_cast<double>(i) / n : 0.0;
      if (type == VTK_TRIANGLE_STRIP)
      {
        pc[3 * i] = 0.5 * (i / 2);
        pc[3 * i + 1] = i % 2;
      }
    }
    havePc = true;
  }
  else if (type == VTK_POLYHEDRON || type == VTK_CONVEX_POINT_SET)
  {
    for (int i = 0; i < 8; ++i)
    {
      pc[3 * i] = i & 1;
      pc[3 * i + 1] = (i >> 1) & 1;
      pc[3 * i + 2] = (i >> 2) & 1;
    }
    havePc = true;
  }
  else
  {
    vtkNew<vtkUnstructuredGrid> tmp;
    vtkNew<vtkPoints> tp;
    tp->SetNumberOfPoints(n);
    for (int i = 0; i < n; ++i)
    {
      tp->SetPoint(i, 0, 0, 0);
    }
    tmp->SetPoints(tp);
    std::vector<vtkIdType> ids(n);
    for (int i = 0; i < n; ++i)
    {
      ids[i] = i;
    }
    tmp->InsertNextCell(type, n, ids.data());
    vtkNew<vtkGenericCell> c;
    tmp->GetCell(0, c);
    if (const double* p = c->GetParametricCoords())
    {
      std::copy(p, p + 3 * n, pc.begin());
      havePc = true;
    }
  }
  if (!havePc)
  {
    for (double& x : pc)
    {
      x = r.U();
    }
  }
  double m[9];
  for (int i = 0; i < 9; ++i)
  {
    m[i] = (i % 4 == 0 ? 1.0 : 0.0) + r.U(-0.2, 0.2);
  }
  const vtkIdType first = pts->GetNumberOfPoints();
  for (int i = 0; i < n; ++i)
  {
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = origin[k] +
        size * (m[3 * k] * pc[3 * i] + m[3 * k + 1] * pc[3 * i + 1] + m[3 * k + 2] * pc[3 * i + 2]);
    }
    pts->InsertNextPoint(x);
  }
  std::vector<vtkIdType> ids(n);
  for (int i = 0; i < n; ++i)
  {
    ids[i] = first + i;
  }
  if (type == VTK_POLYHEDRON)
  {
    // A hexahedron as six quads, outward.
    const vtkIdType f[] = { 4, 0, 2, 3, 1, 4, 4, 5, 7, 6, 4, 0, 1, 5, 4, 4, 2, 6, 7, 3, 4, 0, 4, 6,
      2, 4, 1, 3, 7, 5 };
    std::vector<vtkIdType> faces(std::begin(f), std::end(f));
    for (std::size_t i = 0; i < faces.size(); i += 5)
    {
      for (int k = 1; k <= 4; ++k)
      {
        faces[i + k] += first;
      }
    }
    ug->InsertNextCell(VTK_POLYHEDRON, n, ids.data(), 6, faces.data());
  }
  else
  {
    ug->InsertNextCell(type, n, ids.data());
  }
}

inline int RandomCellType(Rng& r, int& order)
{
  static const int linear[] = { VTK_VERTEX, VTK_POLY_VERTEX, VTK_LINE, VTK_POLY_LINE, VTK_TRIANGLE,
    VTK_TRIANGLE_STRIP, VTK_POLYGON, VTK_PIXEL, VTK_QUAD, VTK_TETRA, VTK_VOXEL, VTK_HEXAHEDRON,
    VTK_WEDGE, VTK_PYRAMID, VTK_PENTAGONAL_PRISM, VTK_HEXAGONAL_PRISM, VTK_POLYHEDRON,
    VTK_CONVEX_POINT_SET };
  static const int quadratic[] = { VTK_QUADRATIC_EDGE, VTK_QUADRATIC_TRIANGLE, VTK_QUADRATIC_QUAD,
    VTK_QUADRATIC_POLYGON, VTK_QUADRATIC_TETRA, VTK_QUADRATIC_HEXAHEDRON, VTK_QUADRATIC_WEDGE,
    VTK_QUADRATIC_PYRAMID, VTK_BIQUADRATIC_QUAD, VTK_TRIQUADRATIC_HEXAHEDRON,
    VTK_TRIQUADRATIC_PYRAMID, VTK_QUADRATIC_LINEAR_QUAD, VTK_QUADRATIC_LINEAR_WEDGE,
    VTK_BIQUADRATIC_QUADRATIC_WEDGE, VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON, VTK_BIQUADRATIC_TRIANGLE,
    VTK_CUBIC_LINE };
  static const int higher[] = { VTK_LAGRANGE_CURVE, VTK_LAGRANGE_TRIANGLE,
    VTK_LAGRANGE_QUADRILATERAL, VTK_LAGRANGE_TETRAHEDRON, VTK_LAGRANGE_HEXAHEDRON,
    VTK_LAGRANGE_WEDGE, VTK_BEZIER_CURVE, VTK_BEZIER_TRIANGLE, VTK_BEZIER_QUADRILATERAL,
    VTK_BEZIER_TETRAHEDRON, VTK_BEZIER_HEXAHEDRON, VTK_BEZIER_WEDGE };
  order = 0;
  const int k = r.I(3);
  if (k == 0)
  {
    return linear[r.I(sizeof(linear) / sizeof(int))];
  }
  if (k == 1)
  {
    int t = quadratic[r.I(sizeof(quadratic) / sizeof(int))];
    return t == VTK_QUADRATIC_POLYGON ? VTK_QUADRATIC_TRIANGLE : t; // no canonical points
  }
  const int t = higher[r.I(sizeof(higher) / sizeof(int))];
  order = r.P(0.15) ? r.Range(5, 7) : r.Range(1, 4);
  if ((t == VTK_LAGRANGE_TETRAHEDRON || t == VTK_BEZIER_TETRAHEDRON) && order == 2)
  {
    order = 3; // 10 points is fine, but keep away from the 15-point special case
  }
  return t;
}

/// Unstructured grids: a tetrahedralised image, cells of random types in a
/// lattice, or garbage (random ids, wrong counts, out-of-range ids).
inline vtkSmartPointer<vtkUnstructuredGrid> MakeUnstructured(Rng& r)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  const int mode = r.I(10);
  if (mode < 3)
  {
    auto img = MakeImage(r, true);
    int d[3];
    img->GetDimensions(d);
    vtkNew<vtkDataSetTriangleFilter> tf;
    tf->SetInputData(img);
    tf->Update();
    ug->ShallowCopy(tf->GetOutput());
    r.Say("ug tets-of-image " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
      std::to_string(d[2]) + " " + std::to_string(ug->GetNumberOfCells()) + "cells");
    return ug;
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  ug->SetPoints(pts);
  ug->Allocate(64);
  if (mode < 8)
  {
    // Valid cells in a lattice of slots; a few types, several cells each.
    const int ntypes = r.Range(1, 3);
    std::string d = "ug cells";
    const int side = r.Range(1, 4);
    const double size = 1.0 / side;
    std::vector<int> types, orders;
    for (int t = 0; t < ntypes; ++t)
    {
      int order;
      types.push_back(RandomCellType(r, order));
      orders.push_back(order);
      d += " " + TypeName(types.back()) + (order ? "/o" + std::to_string(order) : "");
    }
    int count = 0;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k)
        {
          if (r.P(0.2))
          {
            continue;
          }
          const int t = r.I(ntypes);
          const double o[3] = { i * size, j * size, k * size };
          AddValidCell(r, ug, pts, types[t], orders[t], o, size);
          ++count;
        }
    r.Say(d + " x" + std::to_string(count));
  }
  else
  {
    // Garbage: random types with random ids and counts.
    const int np = r.Range(1, 60);
    for (int i = 0; i < np; ++i)
    {
      pts->InsertNextPoint(r.U(), r.U(), r.U());
    }
    const bool outOfRange = r.P(0.1);
    const int nc = r.Range(1, 30);
    std::string d = "ug garbage " + std::to_string(nc) + "cells " + std::to_string(np) + "pts";
    for (int c = 0; c < nc; ++c)
    {
      int order;
      int type = RandomCellType(r, order);
      if (type == VTK_POLYHEDRON)
      {
        type = VTK_TETRA;
      }
      const int n = r.Range(1, 30);
      std::vector<vtkIdType> ids(n);
      for (vtkIdType& id : ids)
      {
        id = outOfRange && r.P(0.2) ? (r.P(0.5) ? -1 : np + r.I(1000000)) : r.I(np);
      }
      ug->InsertNextCell(type, n, ids.data());
    }
    if (outOfRange)
    {
      d += " ids-out-of-range";
    }
    r.Say(d);
  }
  if (r.P(0.05) && ug->GetNumberOfPoints() > 0)
  {
    pts->SetPoint(r.I(static_cast<int>(pts->GetNumberOfPoints())), r.Special(), 0.5, 0.5);
    r.Say("special-point");
  }
  return ug;
}

inline vtkSmartPointer<vtkPolyData> MakePolyDataField(Rng& r)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys, lines, strips, verts;
  const int mode = r.I(5);
  std::string d;
  if (mode == 0)
  {
    const int n = r.P(0.5) ? 200 : r.Range(3, 100);
    std::vector<vtkIdType> ids(n);
    for (int i = 0; i < n; ++i)
    {
      const double a = 2 * M_PI * i / n;
      ids[i] = pts->InsertNextPoint(
        0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a), r.P(0.2) ? r.U(0, 0.1) : 0.0);
    }
    polys->InsertNextCell(n, ids.data());
    d = "polydata polygon" + std::to_string(n);
  }
  else if (mode == 1)
  {
    const int nl = r.Range(1, 5);
    for (int l = 0; l < nl; ++l)
    {
      const int n = r.P(0.5) ? 101 : r.Range(2, 50);
      std::vector<vtkIdType> ids(n);
      for (int i = 0; i < n; ++i)
      {
        const double t = static_cast<double>(i) / n;
        ids[i] =
          pts->InsertNextPoint(0.5 + 0.4 * std::cos(6 * t + l), 0.5 + 0.4 * std::sin(6 * t + l), t);
      }
      lines->InsertNextCell(n, ids.data());
    }
    d = "polydata polylines" + std::to_string(nl);
  }
  else if (mode == 2)
  {
    const int n = r.Range(2, 20);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        pts->InsertNextPoint(i / (n - 1.0), j / (n - 1.0), 0.2 * std::sin(3.0 * i / n));
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i)
      {
        const vtkIdType a = j * n + i;
        const vtkIdType q[4] = { a, a + 1, a + n + 1, a + n };
        polys->InsertNextCell(4, q);
      }
    d = "polydata quads" + std::to_string(n);
  }
  else if (mode == 3)
  {
    const int n = r.Range(3, 40);
    std::vector<vtkIdType> ids(n);
    for (int i = 0; i < n; ++i)
    {
      ids[i] = pts->InsertNextPoint(0.5 * (i / 2), i % 2, 0.1 * i);
    }
    strips->InsertNextCell(n, ids.data());
    d = "polydata strip" + std::to_string(n);
  }
  else
  {
    const int n = r.Range(1, 50);
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType id = pts->InsertNextPoint(r.U(), r.U(), r.U());
      verts->InsertNextCell(1, &id);
    }
    d = "polydata verts" + std::to_string(n);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->SetLines(lines);
  pd->SetStrips(strips);
  pd->SetVerts(verts);
  r.Say(d);
  return pd;
}

} // namespace fvfuzz

#endif
