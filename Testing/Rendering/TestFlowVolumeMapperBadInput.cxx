// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkFlowVolumeMapper: an empty grid, non-tetrahedral cells,
// NaN coordinates, tau < 0. Each: an error or warning (or silence for the
// empty grid), no crash, nothing drawn (the frame stays the background);
// then good input draws again.
#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCommand.h>
#include <vtkHexahedron.h>
#include <vtkPoints.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

namespace
{
class Counter : public vtkCommand
{
public:
  static Counter* New() { return new Counter; }
  void Execute(vtkObject*, unsigned long event, void*) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
  }
  int Errors = 0, Warnings = 0;
};

bool Blank(vtkRenderWindow* rw)
{
  auto px = fvrtest::Pixels(rw);
  for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
  {
    if (px->GetValue(i) != 0)
    {
      return false;
    }
  }
  return true;
}
}

int TestFlowVolumeMapperBadInput(int, char*[])
{
  auto good = fvrtest::TornadoVolume(10);
  vtkNew<vtkFlowVolumeMapper> mapper;
  vtkNew<Counter> counter;
  mapper->AddObserver(vtkCommand::ErrorEvent, counter);
  mapper->AddObserver(vtkCommand::WarningEvent, counter);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> rw;
  rw->SetMultiSamples(0);
  rw->SetSize(160, 120);
  rw->AddRenderer(ren);
  if (!vtkFlowVolumeMapper::IsSupported(rw))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  mapper->SetInputData(good);
  mapper->SetTau(20.0);
  ren->ResetCamera();
  rw->Render();
  if (Blank(rw) || counter->Errors || counter->Warnings)
  {
    std::printf("FAILED: good input not drawn (%d errors)\n", counter->Errors);
    return EXIT_FAILURE;
  }

  int rc = EXIT_SUCCESS;
  auto expect = [&](const char* name, const std::function<void()>& setup, bool error,
                  bool warning) {
    counter->Errors = counter->Warnings = 0;
    setup();
    rw->Render();
    const bool blank = Blank(rw);
    std::printf("%s: %d errors, %d warnings, %s\n", name, counter->Errors, counter->Warnings,
      blank ? "nothing drawn" : "DRAWN");
    if (!blank || (error && counter->Errors == 0) || (warning && counter->Warnings == 0) ||
      (!error && counter->Errors) || (!warning && counter->Warnings))
    {
      std::printf("FAILED: %s\n", name);
      rc = EXIT_FAILURE;
    }
  };

  vtkNew<vtkUnstructuredGrid> empty;
  expect("empty grid", [&] { mapper->SetInputData(empty); }, false, false);

  vtkNew<vtkUnstructuredGrid> hexes;
  {
    vtkNew<vtkPoints> p;
    for (int k = 0; k < 8; ++k)
    {
      p->InsertNextPoint(0.5 + 0.1 * (k & 1), 0.5 + 0.1 * ((k >> 1) & 1), 0.1 * (k >> 2));
    }
    hexes->SetPoints(p);
    const vtkIdType ids[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
    hexes->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  expect("non-tetrahedral cells", [&] { mapper->SetInputData(hexes); }, true, false);

  vtkNew<vtkUnstructuredGrid> nan;
  nan->DeepCopy(good);
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  expect("NaN coordinates", [&] { mapper->SetInputData(nan); }, true, false);

  expect("tau < 0",
    [&] {
      mapper->SetInputData(good);
      mapper->SetTau(-1.0);
    },
    false, true);
  expect("tau = 0", [&] { mapper->SetTau(0.0); }, false, false);

  // Back to good input: drawn again.
  counter->Errors = counter->Warnings = 0;
  mapper->SetTau(20.0);
  rw->Render();
  if (Blank(rw) || counter->Errors)
  {
    std::printf("FAILED: good input not drawn after bad input\n");
    rc = EXIT_FAILURE;
  }
  return rc;
}
