// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeRayIntegrator.h"

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkFlowVolumeRayIntegrator);

//------------------------------------------------------------------------------
vtkFlowVolumeRayIntegrator::~vtkFlowVolumeRayIntegrator()
{
  this->SetScaleArrayName(nullptr);
  if (this->HitCounts)
  {
    this->HitCounts->Delete();
  }
}

//------------------------------------------------------------------------------
vtkIntArray* vtkFlowVolumeRayIntegrator::GetHitCounts()
{
  if (!this->HitCounts)
  {
    this->HitCounts = vtkIntArray::New();
  }
  return this->HitCounts;
}

namespace
{
/// Of the two opposite outward normals of a shared face, exactly one is
/// "positive": its first non-zero component is positive.
bool Owns(const double n[4])
{
  for (int d = 0; d < 3; ++d)
  {
    if (n[d] != 0.0)
    {
      return n[d] > 0.0;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeRayIntegrator::ComputeOpticalDepth(
  vtkUnstructuredGrid* grid, vtkRenderer* ren, vtkDoubleArray* out)
{
  int w, h, x0, y0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  out->Fill(0.0);
  vtkIntArray* hits = this->GetHitCounts();
  hits->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  hits->Fill(0);
  int* H = hits->GetPointer(0);
  const vtkIdType n = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      return false;
    }
  }
  // World <- normalized device coordinates, from the camera.
  vtkCamera* cam = ren->GetActiveCamera();
  const double aspect = static_cast<double>(w) / h;
  vtkNew<vtkMatrix4x4> m;
  m->DeepCopy(cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  vtkNew<vtkMatrix4x4> inv;
  vtkMatrix4x4::Invert(m, inv);
  auto unproject = [&](double nx, double ny, double nz, double p[3]) {
    const double in[4] = { nx, ny, nz, 1.0 };
    double o[4];
    inv->MultiplyPoint(in, o);
    for (int k = 0; k < 3; ++k)
    {
      p[k] = o[k] / o[3];
    }
  };
  auto project = [&](const double x[3], double ndc[3]) {
    const double in[4] = { x[0], x[1], x[2], 1.0 };
    double o[4];
    m->MultiplyPoint(in, o);
    for (int k = 0; k < 3; ++k)
    {
      ndc[k] = o[k] / o[3];
    }
    return o[3] > 0.0;
  };
  // Ray of each pixel centre: origin on the near plane, unit direction.
  std::vector<double> ro(3 * static_cast<std::size_t>(w) * h), rd(ro.size());
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double nx = (i + 0.5) / w * 2.0 - 1.0, ny = (j + 0.5) / h * 2.0 - 1.0;
      double a[3], b[3];
      unproject(nx, ny, -1.0, a);
      unproject(nx, ny, 1.0, b);
      const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const std::size_t q = 3 * (static_cast<std::size_t>(j) * w + i);
      for (int k = 0; k < 3; ++k)
      {
        ro[q + k] = a[k];
        rd[q + k] = d[k] / len;
      }
    }
  }
  vtkDataArray* scale =
    this->ScaleArrayName ? grid->GetCellData()->GetArray(this->ScaleArrayName) : nullptr;
  double* D = out->GetPointer(0);
  // Serial over tets (pixels are shared): exact, and fast enough for tests.
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < n; ++c)
  {
    grid->GetCellPoints(c, ids);
    double v[4][3], ndc[4][3];
    bool front = true;
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(ids->GetId(k), v[k]);
      front = project(v[k], ndc[k]) && front;
    }
    const double tau = this->Tau * (scale ? scale->GetComponent(c, 0) : 1.0);
    if (!(tau > 0.0))
    {
      continue;
    }
    // Outward face planes (n . x <= d inside).
    static const int F[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
    double P[4][4];
    bool ok = true;
    for (int k = 0; k < 4; ++k)
    {
      const double* a = v[F[k][0]];
      const double u[3] = { v[F[k][1]][0] - a[0], v[F[k][1]][1] - a[1], v[F[k][1]][2] - a[2] };
      const double t[3] = { v[F[k][2]][0] - a[0], v[F[k][2]][1] - a[1], v[F[k][2]][2] - a[2] };
      double nn[3] = { u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2],
        u[0] * t[1] - u[1] * t[0] };
      const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      if (!(len > 0.0))
      {
        ok = false;
        break;
      }
      const double side = nn[0] * (v[k][0] - a[0]) + nn[1] * (v[k][1] - a[1]) + nn[2] * (v[k][2] - a[2]);
      const double sgn = side > 0.0 ? -1.0 : 1.0;
      for (int d = 0; d < 3; ++d)
      {
        P[k][d] = sgn * nn[d] / len;
      }
      P[k][3] = P[k][0] * a[0] + P[k][1] * a[1] + P[k][2] * a[2];
    }
    if (!ok)
    {
      continue;
    }
    // Distances below this (1e-12 of the tet's size) are "on a face plane".
    double extent2 = 0.0;
    for (int k = 1; k < 4; ++k)
    {
      extent2 = std::max(extent2,
        (v[k][0] - v[0][0]) * (v[k][0] - v[0][0]) + (v[k][1] - v[0][1]) * (v[k][1] - v[0][1]) +
          (v[k][2] - v[0][2]) * (v[k][2] - v[0][2]));
    }
    const double onPlane = 1e-12 * std::sqrt(extent2);
    // Pixels to test: the screen box (all of it if the tet reaches behind the eye).
    int i0 = 0, i1 = w - 1, j0 = 0, j1 = h - 1;
    if (front)
    {
      double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
      for (int k = 0; k < 4; ++k)
      {
        for (int d = 0; d < 2; ++d)
        {
          lo[d] = std::min(lo[d], ndc[k][d]);
          hi[d] = std::max(hi[d], ndc[k][d]);
        }
      }
      i0 = std::max(0, static_cast<int>(std::floor((lo[0] + 1.0) * 0.5 * w - 0.5)));
      i1 = std::min(w - 1, static_cast<int>(std::ceil((hi[0] + 1.0) * 0.5 * w - 0.5)));
      j0 = std::max(0, static_cast<int>(std::floor((lo[1] + 1.0) * 0.5 * h - 0.5)));
      j1 = std::min(h - 1, static_cast<int>(std::ceil((hi[1] + 1.0) * 0.5 * h - 0.5)));
    }
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        const std::size_t q = 3 * (static_cast<std::size_t>(j) * w + i);
        const double* o = &ro[q];
        const double* d = &rd[q];
        double tin = 0.0, tout = 1e300;
        bool miss = false;
        for (int k = 0; k < 4 && !miss; ++k)
        {
          const double den = P[k][0] * d[0] + P[k][1] * d[1] + P[k][2] * d[2];
          const double num = P[k][3] - (P[k][0] * o[0] + P[k][1] * o[1] + P[k][2] * o[2]);
          if (std::abs(den) <= 1e-12)
          {
            // Parallel to the face (within round-off): outside it, or in its
            // plane, where the two tets sharing the face would both claim
            // the ray: the one whose outward normal is lexicographically
            // positive does.
            if (num < -onPlane || (num <= onPlane && !Owns(P[k])))
            {
              miss = true;
            }
          }
          else if (den > 0.0)
          {
            tout = std::min(tout, num / den);
          }
          else
          {
            tin = std::max(tin, num / den);
          }
        }
        if (!miss && tout > tin)
        {
          D[static_cast<std::size_t>(j) * w + i] += tau * (tout - tin);
          ++H[static_cast<std::size_t>(j) * w + i];
        }
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRayIntegrator::Composite(vtkDoubleArray* depth, const double c[3],
  const double background[3], vtkUnsignedCharArray* rgb)
{
  const vtkIdType n = depth->GetNumberOfTuples();
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double t = std::exp(-depth->GetValue(i));
    for (int k = 0; k < 3; ++k)
    {
      const double v = c[k] * (1.0 - t) + background[k] * t;
      rgb->SetValue(3 * i + k, static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, v)))));
    }
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRayIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tau: " << this->Tau << "\n";
  os << indent << "ScaleArrayName: " << (this->ScaleArrayName ? this->ScaleArrayName : "(none)")
     << "\n";
}
