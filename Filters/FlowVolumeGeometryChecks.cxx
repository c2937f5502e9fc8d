// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeGeometryChecks.h"

#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkRectilinearGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

const char* AxisName(int r)
{
  static const char* names[3] = { "x", "y", "z" };
  return names[r];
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
          " coordinates do not increase strictly (index " + std::to_string(k) + "); they must";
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
    why = maxDim == 2
      ? "it has no 3D cells, only polygons (a surface)"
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

} // namespace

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

} // namespace datasetfield
} // namespace flowvolumes
