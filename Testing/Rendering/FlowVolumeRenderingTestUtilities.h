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

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>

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

} // namespace fvrtest

#endif
