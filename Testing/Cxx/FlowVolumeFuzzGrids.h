// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzGrids.h
 * @brief Random structured fuzz fields: images (extents, spacing, direction
 * matrices), rectilinear grids (bad coordinates) and structured grids
 * (warped, collapsed, inverted).
 */
#ifndef FlowVolumeFuzzGrids_h
#define FlowVolumeFuzzGrids_h

#include "FlowVolumeFuzzRandom.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fvfuzz
{

/// Dimensions with at most about maxPoints points.
inline void Dims(Rng& r, int d[3], int maxPoints, int lo = 1)
{
  for (int k = 0; k < 3; ++k)
  {
    d[k] = r.Range(lo, 14);
  }
  while (d[0] * d[1] * d[2] > maxPoints)
  {
    int& m = *std::max_element(d, d + 3);
    m = std::max(lo, m / 2);
  }
}

inline vtkSmartPointer<vtkImageData> MakeImage(Rng& r, bool quiet = false)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  int d[3];
  Dims(r, d, 3000);
  int e0[3];
  for (int k = 0; k < 3; ++k)
  {
    e0[k] = r.P(0.3) ? r.Range(-5, 5) : 0;
  }
  img->SetExtent(e0[0], e0[0] + d[0] - 1, e0[1], e0[1] + d[1] - 1, e0[2], e0[2] + d[2] - 1);
  double sp[3], o[3];
  std::string ds;
  for (int k = 0; k < 3; ++k)
  {
    sp[k] = 1.0 / std::max(1, d[k] - 1) * r.U(0.5, 2.0);
    o[k] = r.U(-1, 0);
  }
  const int sm = r.I(12);
  if (sm == 0)
  {
    sp[r.I(3)] = 0.0;
    ds = " spacing0";
  }
  else if (sm == 1)
  {
    sp[r.I(3)] *= -1.0;
    ds = " spacing<0";
  }
  else if (sm == 2)
  {
    const double s = r.P(0.5) ? r.LogU(1e100, 1e300) : r.LogU(1e-300, 1e-100);
    for (double& x : sp)
    {
      x *= s;
    }
    for (double& x : o)
    {
      x *= s;
    }
    ds = " scale" + Num(s);
  }
  else if (sm == 3)
  {
    sp[r.I(3)] = r.Special();
    ds = " spacing=" + Num(sp[0]) + "," + Num(sp[1]) + "," + Num(sp[2]);
  }
  img->SetSpacing(sp);
  img->SetOrigin(o);
  const int dm = r.I(10);
  if (dm == 0 || dm == 1)
  {
    // A random rotation (Gram-Schmidt of a random matrix).
    double m[9];
    for (double& x : m)
    {
      x = r.U(-1, 1);
    }
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < i; ++j)
      {
        double dot = 0;
        for (int k = 0; k < 3; ++k)
        {
          dot += m[3 * k + i] * m[3 * k + j];
        }
        for (int k = 0; k < 3; ++k)
        {
          m[3 * k + i] -= dot * m[3 * k + j];
        }
      }
      const double n = std::sqrt(m[i] * m[i] + m[3 + i] * m[3 + i] + m[6 + i] * m[6 + i]);
      for (int k = 0; k < 3; ++k)
      {
        m[3 * k + i] /= n;
      }
    }
    img->SetDirectionMatrix(m);
    ds += " rotated";
  }
  else if (dm == 2)
  {
    double m[9];
    for (double& x : m)
    {
      x = r.U(-1, 1);
    }
    img->SetDirectionMatrix(m);
    ds += " sheared";
  }
  else if (dm == 3)
  {
    double m[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    const int c = r.I(3);
    for (int k = 0; k < 3; ++k)
    {
      m[3 * k + c] = r.P(0.5) ? 0.0 : m[3 * k + (c + 1) % 3]; // a zero or repeated column
    }
    img->SetDirectionMatrix(m);
    ds += " singular-dir";
  }
  else if (dm == 4 && r.P(0.3))
  {
    double m[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    m[r.I(9)] = r.Special();
    img->SetDirectionMatrix(m);
    ds += " dir=" + Num(m[0]);
  }
  if (!quiet)
  {
    r.Say("image " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
      std::to_string(d[2]) + ds);
  }
  return img;
}

inline vtkSmartPointer<vtkDataArray> Coordinates(Rng& r, int n, std::string& d)
{
  vtkSmartPointer<vtkDataArray> a;
  const int t = r.I(6);
  a.TakeReference(vtkDataArray::CreateDataArray(t < 3 ? VTK_DOUBLE : t < 5 ? VTK_FLOAT : VTK_INT));
  const int m = n;
  a->SetNumberOfTuples(m);
  double x = r.U(-1, 0);
  const int mode = r.I(12);
  for (int i = 0; i < m; ++i)
  {
    a->SetComponent(i, 0, t == 5 ? std::round(x * 10) : x);
    double step = r.U(0.01, 0.3);
    if (mode == 0)
    {
      step = -step; // decreasing
    }
    else if (mode == 1)
    {
      step *= r.P(0.5) ? -1.0 : 1.0; // non-monotonic
    }
    else if (mode == 2 && r.P(0.3))
    {
      step = 0.0; // repeated
    }
    else if (mode == 3 && r.P(0.2))
    {
      step = r.Special();
    }
    x += step;
  }
  static const char* modes[] = { "dec", "nonmono", "repeat", "special" };
  if (mode < 4)
  {
    d += modes[mode];
  }
  d += ",";
  return a;
}

inline vtkSmartPointer<vtkRectilinearGrid> MakeRectilinear(Rng& r)
{
  auto g = vtkSmartPointer<vtkRectilinearGrid>::New();
  int d[3];
  Dims(r, d, 3000);
  g->SetDimensions(d);
  std::string desc;
  g->SetXCoordinates(Coordinates(r, d[0], desc));
  g->SetYCoordinates(Coordinates(r, d[1], desc));
  g->SetZCoordinates(Coordinates(r, d[2], desc));
  r.Say("rectilinear " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
    std::to_string(d[2]) + " " + desc);
  return g;
}

/// After the arrays are made (VTK itself reads the coordinates by the
/// dimensions): sometimes one coordinate array shorter than its dimension.
inline void MaybeShortenCoordinates(Rng& r, vtkRectilinearGrid* g)
{
  if (!r.P(0.05))
  {
    return;
  }
  const int axis = r.I(3);
  vtkDataArray* a = axis == 0 ? g->GetXCoordinates()
    : axis == 1               ? g->GetYCoordinates()
                              : g->GetZCoordinates();
  if (a->GetNumberOfTuples() > 1)
  {
    const int m = r.Range(1, static_cast<int>(a->GetNumberOfTuples()) - 1);
    a->SetNumberOfTuples(m);
    r.Say("short-coords" + std::to_string(axis) + "=" + std::to_string(m));
  }
}

inline vtkSmartPointer<vtkStructuredGrid> MakeStructured(Rng& r)
{
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  int d[3];
  Dims(r, d, 3000);
  g->SetDimensions(d);
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  const int mode = r.I(8);
  const double w = r.U(0, 0.3), collapse = mode == 1 ? 0.0 : 1.0;
  const int axis = r.I(3);
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        double x[3] = { i / std::max(1.0, d[0] - 1.0), j / std::max(1.0, d[1] - 1.0),
          k / std::max(1.0, d[2] - 1.0) };
        const double y[3] = { x[0] + w * std::sin(3 * x[1]), x[1] + w * std::sin(3 * x[2]),
          x[2] + w * std::sin(3 * x[0]) };
        std::copy(y, y + 3, x);
        if (mode == 0)
        {
          x[0] = x[1] = x[2] = 0.25; // every point the same
        }
        x[axis] *= collapse;
        if (mode == 2 && r.P(0.05))
        {
          x[r.I(3)] = r.Special();
        }
        if (mode == 3)
        {
          x[0] = -x[0]; // inverted cells
        }
        p->InsertNextPoint(x);
      }
    }
  }
  g->SetPoints(p);
  static const char* modes[] = { " collapsed-point", " collapsed-plane", " special-pts",
    " inverted" };
  r.Say("structured " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
    std::to_string(d[2]) + " warp" + Num(w) + (mode < 4 ? modes[mode] : ""));
  return g;
}

} // namespace fvfuzz

#endif
