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
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkFlowVolumeRayIntegrator);

//------------------------------------------------------------------------------
vtkFlowVolumeRayIntegrator::vtkFlowVolumeRayIntegrator()
{
  this->SetTimeArrayName("Time");
}

//------------------------------------------------------------------------------
vtkFlowVolumeRayIntegrator::~vtkFlowVolumeRayIntegrator()
{
  this->SetScaleArrayName(nullptr);
  this->SetTimeArrayName(nullptr);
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

/// True when every cell of grid is a VTK_TETRA.
bool AllTetrahedra(vtkUnstructuredGrid* grid)
{
  const vtkIdType n = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      return false;
    }
  }
  return true;
}

/// World point p of the normalized device coordinates (nx, ny, nz), through
/// the inverse of the camera's composite projection.
void Unproject(vtkMatrix4x4* inverse, double nx, double ny, double nz, double p[3])
{
  const double in[4] = { nx, ny, nz, 1.0 };
  double o[4];
  inverse->MultiplyPoint(in, o);
  for (int k = 0; k < 3; ++k)
  {
    p[k] = o[k] / o[3];
  }
}

/// Normalized device coordinates of world point x through the camera's
/// composite projection; false when x is not in front of the eye.
bool Project(vtkMatrix4x4* projection, const double x[3], double ndc[3])
{
  const double in[4] = { x[0], x[1], x[2], 1.0 };
  double o[4];
  projection->MultiplyPoint(in, o);
  for (int k = 0; k < 3; ++k)
  {
    ndc[k] = o[k] / o[3];
  }
  return o[3] > 0.0;
}

/// The ray of each pixel centre of a Width x Height viewport: origin on the
/// near plane and unit direction, three values per pixel, row by row from
/// the bottom.
struct PixelRays
{
  int Width = 0;
  int Height = 0;
  std::vector<double> Origins;
  std::vector<double> Directions;
};

/// Fills rays for a width x height viewport from the inverse projection.
void ComputePixelRays(vtkMatrix4x4* inverse, int width, int height, PixelRays& rays)
{
  const int w = width, h = height;
  rays.Width = w;
  rays.Height = h;
  rays.Origins.assign(3 * static_cast<std::size_t>(w) * h, 0.0);
  rays.Directions.assign(rays.Origins.size(), 0.0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double nx = (i + 0.5) / w * 2.0 - 1.0, ny = (j + 0.5) / h * 2.0 - 1.0;
      double a[3], b[3];
      Unproject(inverse, nx, ny, -1.0, a);
      Unproject(inverse, nx, ny, 1.0, b);
      const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const std::size_t q = 3 * (static_cast<std::size_t>(j) * w + i);
      for (int k = 0; k < 3; ++k)
      {
        rays.Origins[q + k] = a[k];
        rays.Directions[q + k] = d[k] / len;
      }
    }
  }
}

/// One tetrahedron as the pixel rays meet it.
struct Tetrahedron
{
  /// The four corners in world coordinates.
  double Corners[4][3];
  /// The corners in normalized device coordinates.
  double ScreenCorners[4][3];
  /// Whether all four corners are in front of the eye.
  bool InFront = true;
  /// Outward face planes (n . x <= d inside): unit normal, then d.
  double Planes[4][4];
  /// Distances below this (1e-12 of the tet's size) are "on a face plane".
  double OnPlane = 0.0;
};

/// Corners of cell c of grid, in the world and on the screen.
void ProjectCorners(vtkUnstructuredGrid* grid, vtkIdType c, vtkIdList* ids,
  vtkMatrix4x4* projection, Tetrahedron& tet)
{
  grid->GetCellPoints(c, ids);
  tet.InFront = true;
  for (int k = 0; k < 4; ++k)
  {
    grid->GetPoint(ids->GetId(k), tet.Corners[k]);
    tet.InFront = Project(projection, tet.Corners[k], tet.ScreenCorners[k]) && tet.InFront;
  }
}

/// The half-space n . x <= d of tet (corner ids `ids`) where the linear
/// interpolation of the corners' |time| is <= growth: n the time's
/// gradient, d = growth - (time - n . x). False for a degenerate tet.
bool GrowthHalfSpace(
  const Tetrahedron& tet, vtkDataArray* time, vtkIdList* ids, double growth, double clip[4])
{
  const double(*p)[3] = tet.Corners;
  double T[4], e[3][3];
  for (int k = 0; k < 4; ++k)
  {
    T[k] = std::abs(time->GetComponent(ids->GetId(k), 0));
  }
  for (int k = 0; k < 3; ++k)
  {
    for (int d = 0; d < 3; ++d)
    {
      e[k][d] = p[k + 1][d] - p[0][d];
    }
  }
  // (p_k - p_0) . n = T_k - T_0, by Cramer's rule.
  auto cross = [&](int a, int b, int d)
  { return e[a][(d + 1) % 3] * e[b][(d + 2) % 3] - e[a][(d + 2) % 3] * e[b][(d + 1) % 3]; };
  const double det = e[0][0] * cross(1, 2, 0) + e[0][1] * cross(1, 2, 1) + e[0][2] * cross(1, 2, 2);
  if (!(det != 0.0))
  {
    return false;
  }
  for (int d = 0; d < 3; ++d)
  {
    clip[d] = ((T[1] - T[0]) * cross(1, 2, d) + (T[2] - T[0]) * cross(2, 0, d) +
                (T[3] - T[0]) * cross(0, 1, d)) /
      det;
  }
  clip[3] = growth - T[0] + clip[0] * p[0][0] + clip[1] * p[0][1] + clip[2] * p[0][2];
  return true;
}

/// The outward face planes of tet; false when a face is degenerate (zero
/// normal), in which case the tet is not drawn.
bool ComputeFacePlanes(Tetrahedron& tet)
{
  static const int F[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  const double(*v)[3] = tet.Corners;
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
      return false;
    }
    const double side =
      nn[0] * (v[k][0] - a[0]) + nn[1] * (v[k][1] - a[1]) + nn[2] * (v[k][2] - a[2]);
    const double sgn = side > 0.0 ? -1.0 : 1.0;
    double* plane = tet.Planes[k];
    for (int d = 0; d < 3; ++d)
    {
      plane[d] = sgn * nn[d] / len;
    }
    plane[3] = plane[0] * a[0] + plane[1] * a[1] + plane[2] * a[2];
  }
  return true;
}

/// 1e-12 of the tet's size: the largest distance from corner 0 to another.
double OnPlaneDistance(const Tetrahedron& tet)
{
  const double(*v)[3] = tet.Corners;
  double extent2 = 0.0;
  for (int k = 1; k < 4; ++k)
  {
    extent2 = std::max(extent2,
      (v[k][0] - v[0][0]) * (v[k][0] - v[0][0]) + (v[k][1] - v[0][1]) * (v[k][1] - v[0][1]) +
        (v[k][2] - v[0][2]) * (v[k][2] - v[0][2]));
  }
  return 1e-12 * std::sqrt(extent2);
}

/// Pixels a tet may cover, inclusive: its screen box, or the whole viewport
/// when it reaches behind the eye.
struct PixelBox
{
  int I0, I1, J0, J1;
};

PixelBox ScreenBox(const Tetrahedron& tet, int w, int h)
{
  int i0 = 0, i1 = w - 1, j0 = 0, j1 = h - 1;
  if (tet.InFront)
  {
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (int k = 0; k < 4; ++k)
    {
      for (int d = 0; d < 2; ++d)
      {
        lo[d] = std::min(lo[d], tet.ScreenCorners[k][d]);
        hi[d] = std::max(hi[d], tet.ScreenCorners[k][d]);
      }
    }
    i0 = std::max(0, static_cast<int>(std::floor((lo[0] + 1.0) * 0.5 * w - 0.5)));
    i1 = std::min(w - 1, static_cast<int>(std::ceil((hi[0] + 1.0) * 0.5 * w - 0.5)));
    j0 = std::max(0, static_cast<int>(std::floor((lo[1] + 1.0) * 0.5 * h - 0.5)));
    j1 = std::min(h - 1, static_cast<int>(std::ceil((hi[1] + 1.0) * 0.5 * h - 0.5)));
  }
  return { i0, i1, j0, j1 };
}

/// Clips the ray o + t d (t >= 0) against the face planes of tet: true, with
/// the entry and exit parameters, when the ray crosses it. A ray in a shared
/// face's plane belongs to one of the two tets (see Owns).
bool ClipRay(const Tetrahedron& tet, const double* o, const double* d, double& tin, double& tout)
{
  tin = 0.0;
  tout = 1e300;
  bool miss = false;
  for (int k = 0; k < 4 && !miss; ++k)
  {
    const double* plane = tet.Planes[k];
    const double den = plane[0] * d[0] + plane[1] * d[1] + plane[2] * d[2];
    const double num = plane[3] - (plane[0] * o[0] + plane[1] * o[1] + plane[2] * o[2]);
    if (std::abs(den) <= 1e-12)
    {
      // Parallel to the face (within round-off): outside it, or in its
      // plane, where the two tets sharing the face would both claim
      // the ray: the one whose outward normal is lexicographically
      // positive does.
      if (num < -tet.OnPlane || (num <= tet.OnPlane && !Owns(plane)))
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
  return !miss && tout > tin;
}

/// Shortens [tin, tout] of the ray o + t d to where n . x <= c (clip: n, c);
/// true when something is left.
bool ClipToHalfSpace(
  const double* clip, const double* o, const double* d, double& tin, double& tout)
{
  const double den = clip[0] * d[0] + clip[1] * d[1] + clip[2] * d[2];
  const double num = clip[3] - (clip[0] * o[0] + clip[1] * o[1] + clip[2] * o[2]);
  if (den > 0.0)
  {
    tout = std::min(tout, num / den);
  }
  else if (den < 0.0)
  {
    tin = std::max(tin, num / den);
  }
  else if (num < 0.0)
  {
    return false;
  }
  return tout > tin;
}

/// Adds tau times the chord length of tet to the depth of every pixel of box
/// whose ray crosses it, and counts the hit; only the part of the chord in
/// the half-spaces clip and grown (n . x <= d), where given.
void AccumulateTetrahedron(const Tetrahedron& tet, double tau, const PixelRays& rays,
  const PixelBox& box, const double* clip, const double* grown, double* depth, int* hits)
{
  const int w = rays.Width;
  for (int j = box.J0; j <= box.J1; ++j)
  {
    for (int i = box.I0; i <= box.I1; ++i)
    {
      const std::size_t q = 3 * (static_cast<std::size_t>(j) * w + i);
      double tin, tout;
      if (ClipRay(tet, &rays.Origins[q], &rays.Directions[q], tin, tout) &&
        (!clip || ClipToHalfSpace(clip, &rays.Origins[q], &rays.Directions[q], tin, tout)) &&
        (!grown || ClipToHalfSpace(grown, &rays.Origins[q], &rays.Directions[q], tin, tout)))
      {
        depth[static_cast<std::size_t>(j) * w + i] += tau * (tout - tin);
        ++hits[static_cast<std::size_t>(j) * w + i];
      }
    }
  }
}
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRayIntegrator::SetClipPlane(const double origin[3], const double normal[3])
{
  this->UseClipPlane = true;
  for (int k = 0; k < 3; ++k)
  {
    this->ClipPlane[k] = normal[k];
  }
  this->ClipPlane[3] = normal[0] * origin[0] + normal[1] * origin[1] + normal[2] * origin[2];
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRayIntegrator::SetGrowthTime(double time)
{
  this->UseGrowth = true;
  this->GrowthTime = time;
  this->Modified();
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
  vtkIntArray* hitCounts = this->GetHitCounts();
  hitCounts->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  hitCounts->Fill(0);
  vtkDataArray* time = this->UseGrowth && this->TimeArrayName
    ? grid->GetPointData()->GetArray(this->TimeArrayName)
    : nullptr;
  if (!AllTetrahedra(grid) || (this->UseGrowth && !time))
  {
    return false;
  }
  // World <- normalized device coordinates, from the camera.
  vtkCamera* cam = ren->GetActiveCamera();
  const double aspect = static_cast<double>(w) / h;
  vtkNew<vtkMatrix4x4> projection;
  projection->DeepCopy(cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(projection, inverse);
  PixelRays rays;
  ComputePixelRays(inverse, w, h, rays);
  vtkDataArray* scale =
    this->ScaleArrayName ? grid->GetCellData()->GetArray(this->ScaleArrayName) : nullptr;
  double* depth = out->GetPointer(0);
  int* hits = hitCounts->GetPointer(0);
  // Serial over tets (pixels are shared): exact, and fast enough for tests.
  vtkNew<vtkIdList> ids;
  const vtkIdType n = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    Tetrahedron tet;
    ProjectCorners(grid, c, ids, projection, tet);
    const double tau = this->Tau * (scale ? scale->GetComponent(c, 0) : 1.0);
    if (!(tau > 0.0) || !ComputeFacePlanes(tet))
    {
      continue;
    }
    tet.OnPlane = OnPlaneDistance(tet);
    double grown[4];
    if (time && !GrowthHalfSpace(tet, time, ids, this->GrowthTime, grown))
    {
      continue;
    }
    AccumulateTetrahedron(tet, tau, rays, ScreenBox(tet, w, h),
      this->UseClipPlane ? this->ClipPlane : nullptr, time ? grown : nullptr, depth, hits);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRayIntegrator::Composite(
  vtkDoubleArray* depth, const double c[3], const double background[3], vtkUnsignedCharArray* rgb)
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
      rgb->SetValue(3 * i + k,
        static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, v)))));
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
  os << indent << "ClipPlane: ";
  if (this->UseClipPlane)
  {
    os << this->ClipPlane[0] << " " << this->ClipPlane[1] << " " << this->ClipPlane[2] << " "
       << this->ClipPlane[3] << "\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "GrowthTime: ";
  if (this->UseGrowth)
  {
    os << this->GrowthTime << "\n";
  }
  else
  {
    os << "(no growth)\n";
  }
  os << indent << "TimeArrayName: " << (this->TimeArrayName ? this->TimeArrayName : "(none)")
     << "\n";
}
