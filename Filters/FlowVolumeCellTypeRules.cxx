// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCellTypeRules.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkPointData.h>

#include <cmath>
#include <utility>

namespace flowvolumes
{
namespace datasetfield
{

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
    { VTK_QUADRATIC_TRIANGLE, "VTK_QUADRATIC_TRIANGLE" },
    { VTK_QUADRATIC_QUAD, "VTK_QUADRATIC_QUAD" },
    { VTK_QUADRATIC_POLYGON, "VTK_QUADRATIC_POLYGON" },
    { VTK_QUADRATIC_TETRA, "VTK_QUADRATIC_TETRA" },
    { VTK_QUADRATIC_HEXAHEDRON, "VTK_QUADRATIC_HEXAHEDRON" },
    { VTK_QUADRATIC_WEDGE, "VTK_QUADRATIC_WEDGE" },
    { VTK_QUADRATIC_PYRAMID, "VTK_QUADRATIC_PYRAMID" },
    { VTK_BIQUADRATIC_QUAD, "VTK_BIQUADRATIC_QUAD" },
    { VTK_TRIQUADRATIC_HEXAHEDRON, "VTK_TRIQUADRATIC_HEXAHEDRON" },
    { VTK_TRIQUADRATIC_PYRAMID, "VTK_TRIQUADRATIC_PYRAMID" },
    { VTK_QUADRATIC_LINEAR_QUAD, "VTK_QUADRATIC_LINEAR_QUAD" },
    { VTK_QUADRATIC_LINEAR_WEDGE, "VTK_QUADRATIC_LINEAR_WEDGE" },
    { VTK_BIQUADRATIC_QUADRATIC_WEDGE, "VTK_BIQUADRATIC_QUADRATIC_WEDGE" },
    { VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON, "VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON" },
    { VTK_BIQUADRATIC_TRIANGLE, "VTK_BIQUADRATIC_TRIANGLE" }, { VTK_CUBIC_LINE, "VTK_CUBIC_LINE" },
    { VTK_CONVEX_POINT_SET, "VTK_CONVEX_POINT_SET" }, { VTK_POLYHEDRON, "VTK_POLYHEDRON" },
    { VTK_LAGRANGE_CURVE, "VTK_LAGRANGE_CURVE" },
    { VTK_LAGRANGE_TRIANGLE, "VTK_LAGRANGE_TRIANGLE" },
    { VTK_LAGRANGE_QUADRILATERAL, "VTK_LAGRANGE_QUADRILATERAL" },
    { VTK_LAGRANGE_TETRAHEDRON, "VTK_LAGRANGE_TETRAHEDRON" },
    { VTK_LAGRANGE_HEXAHEDRON, "VTK_LAGRANGE_HEXAHEDRON" },
    { VTK_LAGRANGE_WEDGE, "VTK_LAGRANGE_WEDGE" }, { VTK_LAGRANGE_PYRAMID, "VTK_LAGRANGE_PYRAMID" },
    { VTK_BEZIER_CURVE, "VTK_BEZIER_CURVE" }, { VTK_BEZIER_TRIANGLE, "VTK_BEZIER_TRIANGLE" },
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
  return "cell " + std::to_string(c) + " (type " + std::to_string(type) + ", " + TypeName(type) +
    ")";
}

namespace
{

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

} // namespace

TypeRules::TypeRules(vtkDataSet* ds)
{
  const vtkIdType cells = ds->GetNumberOfCells();
  this->NumberOfPoints = ds->GetNumberOfPoints();
  this->Degrees = ds->GetCellData()->GetHigherOrderDegrees();
  if (this->Degrees &&
    (this->Degrees->GetNumberOfComponents() != 3 || this->Degrees->GetNumberOfTuples() < cells))
  {
    this->DegreesProblem = "the cell data's HigherOrderDegrees array has " +
      std::to_string(this->Degrees->GetNumberOfComponents()) + " components and " +
      std::to_string(this->Degrees->GetNumberOfTuples()) + " tuples for " + std::to_string(cells) +
      " cells (3 components, a tuple per cell are needed)";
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

bool TypeRules::Fits(vtkIdType c, int type, vtkIdType n, std::string* why) const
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
    return Say(why,
      "has " + std::to_string(n) + " points; its type needs at least " +
        std::to_string(LeastCount(type)));
  }
  if (type == VTK_QUADRATIC_POLYGON && n % 2 != 0)
  {
    return Say(
      why, "has " + std::to_string(n) + " points; a quadratic polygon needs an even count");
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
        return Say(why,
          "has HigherOrderDegrees (" + std::to_string(deg[0]) + ", " + std::to_string(deg[1]) +
            ", " + std::to_string(deg[2]) + "); the degrees must be whole numbers from 1");
      }
    }
  }
  const bool wedge = type == VTK_LAGRANGE_WEDGE || type == VTK_BEZIER_WEDGE;
  if (wedge && (degrees ? (deg[0] < 2.0 || deg[1] < 2.0) : n == 6))
  {
    // VTK 9.2 asserts (or reads out of bounds) evaluating the triangle
    // faces of such a wedge: vtkHigherOrderTriangle::Index needs order >= 1.
    return Say(why,
      "is a wedge of triangle order 1 (" + std::to_string(n) +
        " points), which VTK cannot evaluate; use VTK_WEDGE");
  }
  return HigherOrderFits(type, n, degrees ? deg : nullptr) ||
    Say(why,
      "has " + std::to_string(n) + " points, a count no order of its type has" +
        (degrees ? " with its HigherOrderDegrees" : ""));
}

bool TypeRules::Say(std::string* why, const std::string& text)
{
  if (why)
  {
    *why = text;
  }
  return false;
}

} // namespace datasetfield
} // namespace flowvolumes
