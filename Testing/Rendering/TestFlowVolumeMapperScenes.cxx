// SPDX-License-Identifier: BSD-3-Clause
// Regression baselines of vtkFlowVolumeMapper, one scene per argument:
//   exact | exptexture | linearalpha   the three modes (perspective)
//   opaque       an opaque sphere cutting through the smoke
//   parallel     parallel projection
//   inside       the camera inside the smoke
//   compressible tau times DensityScale (a divergent linear flow)
//   puffs        smoke puffs (period 8 layers, duty 0.5, phase 3)
//   growth-early growing smoke at time 0.63 (inside layer 10 of 40)
//   growth-late  growing smoke at time 1.83 (inside layer 30)
//   growth-puffs growing smoke at time 1.83 with the puffs above
// Usage: TestFlowVolumeMapperScenes <scene> -V <baseline.png> -T <dir>
#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkSphereSource.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
/// The puffs and growth scenes' settings; false for the other scenes.
bool PuffsAndGrowth(const std::string& scene, vtkFlowVolumeMapper* mapper)
{
  const bool growth = scene.compare(0, 7, "growth-") == 0;
  if (scene == "puffs" || scene == "growth-puffs")
  {
    mapper->PuffsOn();
    mapper->SetPuffPeriod(8);
    mapper->SetPuffDutyCycle(0.5);
    mapper->SetPuffPhase(3);
  }
  if (growth)
  {
    mapper->GrowthOn();
    mapper->SetGrowthTime(scene == "growth-early" ? 0.63 : 1.83);
  }
  return growth || scene == "puffs";
}
}

int TestFlowVolumeMapperScenes(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "exact";
  vtkSmartPointer<vtkUnstructuredGrid> tets;
  if (scene == "compressible")
  {
    vtkNew<vtkAnalyticFlowSource> lin;
    lin->SetFlowTypeToLinear();
    lin->SetModelBounds(-3, 3, -3, 3, -3, 3);
    lin->SetDimensions(5, 5, 5);
    const double a[9] = { 0.3, 1.2, 0, 0, -0.1, 0, 0, 0, 0.2 };
    lin->SetMatrix(a);
    vtkNew<vtkFlowVolumeFilter> fv;
    fv->SetInputConnection(lin->GetOutputPort());
    fv->SetSeedCenter(0.3, 0.4, 0.0);
    fv->SetSeedRadius(0.25);
    fv->SetTimeStep(0.1);
    fv->SetNumberOfSteps(16);
    fv->SetNumberOfThreads(1);
    fv->Update();
    tets = vtkSmartPointer<vtkUnstructuredGrid>::New();
    tets->ShallowCopy(fv->GetOutput());
  }
  else
  {
    tets = fvrtest::TornadoVolume();
  }

  vtkNew<vtkFlowVolumeMapper> mapper;
  mapper->SetInputData(tets);
  mapper->SetSmokeColor(1.0, 0.55, 0.15);
  mapper->SetTau(12.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.1, 0.1, 0.14);
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> rw;
  rw->SetMultiSamples(0);
  rw->SetSize(400, 300);
  rw->AddRenderer(ren);
  if (!vtkFlowVolumeMapper::IsSupported(rw))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0.6, 0.65, 0.06);
  cam->SetPosition(1.0, -0.2, 0.7);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();

  if (scene == "exptexture")
  {
    mapper->SetCompositeModeToExpTexture();
  }
  else if (scene == "linearalpha")
  {
    mapper->SetCompositeModeToLinearAlpha();
  }
  else if (scene == "opaque")
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.62, 0.66, 0.06);
    sphere->SetRadius(0.12);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> pm;
    pm->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(pm);
    actor->GetProperty()->SetColor(0.6, 0.7, 0.9);
    ren->AddActor(actor);
  }
  else if (scene == "parallel")
  {
    cam->ParallelProjectionOn();
    ren->ResetCamera();
  }
  else if (scene == "inside")
  {
    // Inside the smoke: at the centroid of a tet of layer 10, looking
    // downstream (toward the same place in layer 20).
    vtkDataArray* layer = tets->GetCellData()->GetArray("StepIndex");
    double from[3] = { 0, 0, 0 }, to[3] = { 0, 0, 0 };
    int nf = 0, nt = 0;
    for (vtkIdType c = 0; c < tets->GetNumberOfCells() && (nf == 0 || nt == 0); ++c)
    {
      const int l = static_cast<int>(layer->GetComponent(c, 0));
      if ((l == 10 && nf == 0) || (l == 20 && nt == 0))
      {
        double* target = l == 10 ? from : to;
        vtkNew<vtkIdList> ids;
        tets->GetCellPoints(c, ids);
        for (int k = 0; k < 4; ++k)
        {
          double p[3];
          tets->GetPoint(ids->GetId(k), p);
          for (int d = 0; d < 3; ++d)
          {
            target[d] += 0.25 * p[d];
          }
        }
        (l == 10 ? nf : nt) = 1;
      }
    }
    cam->SetPosition(from);
    cam->SetFocalPoint(to);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(60);
    cam->SetClippingRange(1e-4, 10.0);
  }
  else if (scene == "compressible")
  {
    mapper->CompressibleOn();
    mapper->SetTau(3.0);
    cam->SetFocalPoint(1.2, 0.9, 0.1);
    cam->SetPosition(0.6, -3.5, 3.0);
    ren->ResetCamera();
  }
  else if (!PuffsAndGrowth(scene, mapper) && scene != "exact")
  {
    std::printf("unknown scene %s\n", scene.c_str());
    return EXIT_FAILURE;
  }
  if (scene != "inside")
  {
    ren->ResetCameraClippingRange();
  }
  rw->Render();
  const int rv = vtkRegressionTestImageThreshold(rw, 0.05);
  return rv == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
