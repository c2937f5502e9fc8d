// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumePlanarField.h"

#include <vtkCellTypes.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkRectilinearGrid.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace flowvolumes
{
namespace planar
{
std::string Vec(const double v[3])
{
  std::ostringstream s;
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

namespace
{

/// Size scale of ds for the planarity tolerance: its diagonal plus the
/// distance of its centre from the origin (round-off of the coordinates).
double Tolerance(vtkDataSet* ds)
{
  double b[6];
  ds->GetBounds(b);
  double d2 = 0.0, c2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    d2 += (b[2 * k + 1] - b[2 * k]) * (b[2 * k + 1] - b[2 * k]);
    c2 += 0.25 * (b[2 * k + 1] + b[2 * k]) * (b[2 * k + 1] + b[2 * k]);
  }
  return 1e-5 * (std::sqrt(d2) + std::sqrt(c2));
}

/// Images and rectilinear grids: planar when exactly one axis has one
/// point; axisColumns: the world direction of each index axis.
Plane StructuredPlane(vtkDataSet* ds, const int dims[3], const double axisColumns[3][3])
{
  Plane p;
  int flat = -1, flats = 0;
  for (int r = 0; r < 3; ++r)
  {
    if (dims[r] == 1)
    {
      flat = r;
      ++flats;
    }
  }
  if (flats == 0)
  {
    p.ThreeD = true;
    return p;
  }
  if (flats > 1)
  {
    p.Why = "it is a line or a single point, not a plane";
    return p;
  }
  const int a = (flat + 1) % 3, b = (flat + 2) % 3;
  vtkMath::Cross(axisColumns[a], axisColumns[b], p.N);
  if (!(vtkMath::Normalize(p.N) > 0.0))
  {
    p.Why = "its in-plane axes are parallel (a singular direction matrix)";
    return p;
  }
  ds->GetPoint(0, p.C);
  p.Planar = true;
  p.Tolerance = Tolerance(ds);
  return p;
}

/// Point sets: planar when their cells are 2D at most, some 2D, and every
/// point lies on the plane of the 2D cells (their area-weighted normal).
Plane PointSetPlane(vtkDataSet* ds)
{
  Plane p;
  int maxDim = 0;
  vtkNew<vtkCellTypes> types;
  ds->GetCellTypes(types);
  for (vtkIdType k = 0; k < types->GetNumberOfTypes(); ++k)
  {
    maxDim = std::max(maxDim, vtkCellTypes::GetDimension(types->GetCellType(k)));
  }
  if (maxDim == 3)
  {
    p.ThreeD = true;
    return p;
  }
  if (maxDim < 2)
  {
    p.Why = "it has only lines or vertices (no 2D cells)";
    return p;
  }
  vtkNew<vtkIdList> ids;
  double ref[3] = { 0, 0, 0 };
  bool haveRef = false;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    if (vtkCellTypes::GetDimension(static_cast<unsigned char>(ds->GetCellType(c))) != 2)
    {
      continue;
    }
    ds->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() < 3)
    {
      continue;
    }
    double x0[3], x1[3], x2[3], e1[3], e2[3], n[3];
    ds->GetPoint(ids->GetId(0), x0);
    ds->GetPoint(ids->GetId(1), x1);
    ds->GetPoint(ids->GetId(2), x2);
    vtkMath::Subtract(x1, x0, e1);
    vtkMath::Subtract(x2, x0, e2);
    vtkMath::Cross(e1, e2, n);
    if (!haveRef && vtkMath::Norm(n) > 0.0)
    {
      std::copy(n, n + 3, ref);
      haveRef = true;
    }
    const double s = vtkMath::Dot(n, ref) < 0.0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      p.N[k] += s * n[k];
    }
  }
  const vtkIdType np = ds->GetNumberOfPoints();
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3];
    ds->GetPoint(i, x);
    for (int k = 0; k < 3; ++k)
    {
      p.C[k] += x[k] / static_cast<double>(np);
    }
  }
  if (!(vtkMath::Normalize(p.N) > 0.0))
  {
    p.Why = "its 2D cells are degenerate (no normal)";
    return p;
  }
  p.Tolerance = Tolerance(ds);
  double worst = 0.0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3], d[3];
    ds->GetPoint(i, x);
    vtkMath::Subtract(x, p.C, d);
    worst = std::max(worst, std::abs(vtkMath::Dot(d, p.N)));
  }
  if (!(worst <= p.Tolerance))
  {
    std::ostringstream s;
    s << "it is a curved surface (its points lie up to " << worst
      << " from the plane of its cells)";
    p.Why = s.str();
    p.Curved = true;
    return p;
  }
  p.Planar = true;
  return p;
}

} // namespace

Plane PlaneOf(vtkDataSet* ds)
{
  int dims[3];
  double cols[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  if (auto* img = vtkImageData::SafeDownCast(ds))
  {
    img->GetDimensions(dims);
    const double* d = img->GetDirectionMatrix()->GetData();
    for (int c = 0; c < 3; ++c)
    {
      for (int r = 0; r < 3; ++r)
      {
        cols[c][r] = d[3 * r + c];
      }
    }
    return StructuredPlane(ds, dims, cols);
  }
  if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
  {
    rg->GetDimensions(dims);
    return StructuredPlane(ds, dims, cols);
  }
  return PointSetPlane(ds);
}

/// The planes of input's leaves, agreed: the common plane (Planar), 3D
/// (ThreeD: every leaf is), or why neither.
Plane CommonPlane(vtkDataObject* input)
{
  Plane common;
  bool first = true, anyThreeD = false, anyPlanar = false;
  ForEachLeaf(input,
    [&](vtkDataSet* ds, int index, const char*)
    {
      if (!common.Why.empty())
      {
        return;
      }
      const Plane p = PlaneOf(ds);
      const std::string where =
        vtkCompositeDataSet::SafeDownCast(input) ? "block " + std::to_string(index) + ": " : "";
      anyThreeD = anyThreeD || p.ThreeD;
      anyPlanar = anyPlanar || p.Planar;
      if (!p.ThreeD && !p.Planar)
      {
        common = p;
        common.Why = where + p.Why;
        return;
      }
      if (anyThreeD && anyPlanar)
      {
        common.Why = "some blocks are 3D and some planar";
        return;
      }
      if (p.Planar && first)
      {
        common = p;
        first = false;
      }
      else if (p.Planar)
      {
        double cross[3], d[3];
        vtkMath::Cross(common.N, p.N, cross);
        vtkMath::Subtract(p.C, common.C, d);
        if (vtkMath::Norm(cross) > 1e-6 ||
          std::abs(vtkMath::Dot(d, common.N)) > std::max(common.Tolerance, p.Tolerance))
        {
          common.Why = where + "it lies in another plane than the blocks before it";
          common.Planar = false;
        }
        common.Tolerance = std::max(common.Tolerance, p.Tolerance);
      }
    });
  if (common.Why.empty() && anyThreeD)
  {
    common.ThreeD = true;
  }
  return common;
}

} // namespace planar
} // namespace flowvolumes
