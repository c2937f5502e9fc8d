// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeRenderingTestUtilities.h
 * @brief Scenes and image helpers shared by the mapper tests.
 */
#ifndef FlowVolumeRenderingTestUtilities_h
#define FlowVolumeRenderingTestUtilities_h

#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"
#include "vtkFlowVolumeMapper.h"
#include "vtkFlowVolumeRayIntegrator.h"

#include "FlowVolumeTestMessages.h"

#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fvrtest
{

/// A flow volume of the tornado (about 40 k tets), deterministic.
inline vtkSmartPointer<vtkUnstructuredGrid> TornadoVolume(int steps = 40)
{
  vtkNew<vtkAnalyticFlowSource> src;
  src->SetDimensions(32, 32, 32);
  vtkNew<vtkFlowVolumeFilter> fv;
  fv->SetInputConnection(src->GetOutputPort());
  fv->SetSeedCenter(0.4, 0.6, 0.05);
  fv->SetSeedRadius(0.04);
  fv->SetTimeStep(0.06);
  fv->SetNumberOfSteps(steps);
  fv->SetNumberOfThreads(1);
  fv->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(fv->GetOutput());
  return out;
}

/// RGB pixels of the window's back buffer after a render.
inline vtkSmartPointer<vtkUnsignedCharArray> Pixels(vtkRenderWindow* rw)
{
  auto px = vtkSmartPointer<vtkUnsignedCharArray>::New();
  const int* s = rw->GetSize();
  rw->GetPixelData(0, 0, s[0] - 1, s[1] - 1, 0, px);
  return px;
}

struct Stats
{
  int Max = 0;
  double Mean = 0.0;
  long Pixels = 0;
  double MaxPerHit = 0.0; // error / (tets the ray crossed)
  int MaxHits = 0;
};

// Compare two RGB images on the pixels whose 3x3 neighbourhood is entirely
// inside or entirely outside the smoke (away from the silhouette).
inline Stats Compare(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b, vtkDoubleArray* depth,
  vtkIntArray* hits, int w, int h)
{
  Stats s;
  double sum = 0.0;
  for (int j = 1; j + 1 < h; ++j)
  {
    for (int i = 1; i + 1 < w; ++i)
    {
      bool any = false, all = true;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const bool in = depth->GetValue((j + dj) * w + i + di) > 0.0;
          any = any || in;
          all = all && in;
        }
      }
      if (any && !all)
      {
        continue; // silhouette
      }
      const vtkIdType p = static_cast<vtkIdType>(j) * w + i;
      for (int k = 0; k < 3; ++k)
      {
        const int d = std::abs(int(a->GetValue(3 * p + k)) - int(b->GetValue(3 * p + k)));
        s.Max = std::max(s.Max, d);
        sum += d;
        const int nk = hits->GetValue(p);
        s.MaxHits = std::max(s.MaxHits, nk);
        if (nk > 0)
        {
          s.MaxPerHit = std::max(s.MaxPerHit, double(d - 1) / nk);
        }
      }
      ++s.Pixels;
    }
  }
  s.Mean = sum / std::max(1L, 3 * s.Pixels);
  return s;
}
// The exact reference for what `ren` shows of `grid`: the optical depth per
// pixel (hit counts in `ray`) and its composited RGB image. False, with a
// message, when the integrator refuses the grid.
inline bool ExactImage(vtkFlowVolumeRayIntegrator* ray, vtkUnstructuredGrid* grid, vtkRenderer* ren,
  const double color[3], const double bg[3], vtkDoubleArray* depth, vtkUnsignedCharArray* image)
{
  if (!ray->ComputeOpticalDepth(grid, ren, depth))
  {
    std::printf("FAILED: the reference refused the grid\n");
    return false;
  }
  vtkFlowVolumeRayIntegrator::Composite(depth, color, bg, image);
  return true;
}

// The image in `rw` against the exact reference for what `ren` shows of
// `grid` (see ExactImage).
inline bool CompareWithExact(vtkRenderWindow* rw, vtkRenderer* ren, vtkFlowVolumeRayIntegrator* ray,
  vtkUnstructuredGrid* grid, const double color[3], const double bg[3], Stats& s)
{
  vtkNew<vtkDoubleArray> depth;
  vtkNew<vtkUnsignedCharArray> image;
  if (!ExactImage(ray, grid, ren, color, bg, depth, image))
  {
    return false;
  }
  const int* size = rw->GetSize();
  s = Compare(Pixels(rw), image, depth, ray->GetHitCounts(), size[0], size[1]);
  return true;
}
/// Whether the window's image is all zero (nothing drawn on black).
inline bool Blank(vtkRenderWindow* rw)
{
  auto px = Pixels(rw);
  for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
  {
    if (px->GetValue(i) != 0)
    {
      return false;
    }
  }
  return true;
}
} // namespace fvrtest

#endif
