// SPDX-License-Identifier: BSD-3-Clause
// The mapper against an exact CPU ray integral of the same tets
// (vtkFlowVolumeRayIntegrator, double precision, orthographic): Exact mode
// within 1/255 at every pixel away from the silhouette; ExpTexture within a
// documented bound; LinearAlpha's error reported. Shuffling the cell order
// leaves the Exact image unchanged within 1/255 (order independence).
#include "vtkFlowVolumeRayIntegrator.h"

#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using fvrtest::Compare;
using fvrtest::CompareWithExact;
using fvrtest::ExactImage;
using fvrtest::Stats;

int TestFlowVolumeMapperReference(int, char*[])
{
  const int w = 320, h = 240;
  const double color[3] = { 1.0, 0.6, 0.2 }, bg[3] = { 0.0, 0.0, 0.0 };
  auto tets = fvrtest::TornadoVolume();

  vtkNew<vtkFlowVolumeMapper> mapper;
  mapper->SetInputData(tets);
  mapper->SetSmokeColor(color[0], color[1], color[2]);
  mapper->SetTau(6.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(bg[0], bg[1], bg[2]);
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> rw;
  rw->SetMultiSamples(0);
  rw->SetSize(w, h);
  rw->AddRenderer(ren);
  if (!vtkFlowVolumeMapper::IsSupported(rw))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0.6, 0.65, 0.06);
  cam->SetPosition(0.9, -0.1, 0.6);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  ren->ResetCameraClippingRange();

  // The exact reference.
  vtkNew<vtkFlowVolumeRayIntegrator> ray;
  ray->SetTau(6.0);
  vtkNew<vtkDoubleArray> depth;
  rw->Render();
  vtkNew<vtkUnsignedCharArray> reference;
  if (!ExactImage(ray, tets, ren, color, bg, depth, reference))
  {
    return EXIT_FAILURE;
  }
  double dmax = 0.0;
  for (vtkIdType i = 0; i < depth->GetNumberOfTuples(); ++i)
  {
    dmax = std::max(dmax, depth->GetValue(i));
  }

  const char* names[] = { "LinearAlpha", "ExpTexture", "Exact" };
  Stats s[3];
  for (int mode = 0; mode < 3; ++mode)
  {
    mapper->SetCompositeMode(mode);
    rw->Render();
    s[mode] = Compare(fvrtest::Pixels(rw), reference, depth, ray->GetHitCounts(), w, h);
    std::printf("%s against the exact ray integral (%d tets, max optical depth %.3g): max error "
                "%d/255, mean %.3f/255 over %ld pixels; up to %d tets per ray, (error - 1) / tets "
                "<= %.3f\n",
      names[mode], static_cast<int>(tets->GetNumberOfCells()), dmax, s[mode].Max, s[mode].Mean,
      s[mode].Pixels, s[mode].MaxHits, s[mode].MaxPerHit);
  }
  int rc = EXIT_SUCCESS;
  if (s[2].Max > 1)
  {
    std::printf("FAILED: Exact mode differs by %d/255 (bound 1/255)\n", s[2].Max);
    rc = EXIT_FAILURE;
  }
  // ExpTexture composites each of the k tets a ray crosses in 8 bits, and
  // every blend rounds: the documented bound is 1 + k levels (one level per
  // fragment), checked pixel by pixel.
  if (s[1].MaxPerHit > 1.0)
  {
    std::printf("FAILED: ExpTexture error above 1 + (tets crossed) levels (%.3f per tet)\n",
      s[1].MaxPerHit);
    rc = EXIT_FAILURE;
  }

  // Perspective: the thickness is computed per pixel along the true ray, so
  // Exact mode matches the reference there too.
  {
    cam->ParallelProjectionOff();
    ren->ResetCamera();
    ren->ResetCameraClippingRange();
    mapper->SetCompositeModeToExact();
    rw->Render();
    Stats sp;
    if (!CompareWithExact(rw, ren, ray, tets, color, bg, sp))
    {
      return EXIT_FAILURE;
    }
    std::printf("Exact, perspective: max error %d/255, mean %.3f/255 over %ld pixels\n", sp.Max,
      sp.Mean, sp.Pixels);
    if (sp.Max > 1)
    {
      std::printf("FAILED: perspective Exact differs by %d/255\n", sp.Max);
      rc = EXIT_FAILURE;
    }
    // Puff phase and colour changes draw differently without an upload.
    const int uploads = mapper->GetNumberOfUploads();
    mapper->PuffsOn();
    rw->Render();
    const int withPuffs = mapper->GetNumberOfUploads(); // the step array is uploaded once
    auto a = fvrtest::Pixels(rw);
    mapper->SetPuffPhase(2.5);
    mapper->SetSmokeColor(0.3, 0.8, 1.0);
    cam->Azimuth(10);
    rw->Render();
    auto b = fvrtest::Pixels(rw);
    int changed = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      changed += a->GetValue(i) != b->GetValue(i);
    }
    std::printf("uploads: %d before puffs, %d with puffs, %d after phase/colour/camera changes; "
                "%d values changed\n",
      uploads, withPuffs, mapper->GetNumberOfUploads(), changed);
    if (uploads < 1 || mapper->GetNumberOfUploads() != withPuffs || changed == 0)
    {
      std::printf("FAILED: a phase or camera change re-uploaded, or changed nothing\n");
      rc = EXIT_FAILURE;
    }
    mapper->PuffsOff();
    mapper->SetSmokeColor(color[0], color[1], color[2]);
    // Compressible: tau times DensityScale per tet; every interior face
    // carries a jump of tau, and the sum still matches the exact integral.
    mapper->CompressibleOn();
    rw->Render();
    vtkNew<vtkFlowVolumeRayIntegrator> cray;
    cray->SetTau(6.0);
    cray->SetScaleArrayName("DensityScale");
    Stats sc;
    if (!CompareWithExact(rw, ren, cray, tets, color, bg, sc))
    {
      return EXIT_FAILURE;
    }
    std::printf("Exact, compressible, perspective: max error %d/255, mean %.3f/255\n", sc.Max,
      sc.Mean);
    if (sc.Max > 1)
    {
      std::printf("FAILED: compressible Exact differs by %d/255\n", sc.Max);
      rc = EXIT_FAILURE;
    }
    mapper->CompressibleOff();
    cam->Azimuth(-10);
    cam->ParallelProjectionOn();
    ren->ResetCamera();
    ren->ResetCameraClippingRange();
  }

  // A folded mesh (what inverted tets make): two tets on the same side of
  // their shared face, one given with negative orientation. Exact mode must
  // count the overlap twice, as the per-tet integral does.
  {
    vtkNew<vtkUnstructuredGrid> fold;
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    p->InsertNextPoint(0.45, 0.55, 0.0);
    p->InsertNextPoint(0.75, 0.55, 0.0);
    p->InsertNextPoint(0.6, 0.8, 0.0);
    p->InsertNextPoint(0.6, 0.62, 0.12);
    p->InsertNextPoint(0.62, 0.66, 0.06);
    fold->SetPoints(p);
    const vtkIdType a[4] = { 0, 1, 2, 3 };
    const vtkIdType b[4] = { 1, 0, 2, 4 }; // negative orientation on purpose
    fold->InsertNextCell(VTK_TETRA, 4, a);
    fold->InsertNextCell(VTK_TETRA, 4, b);
    mapper->SetInputData(fold);
    mapper->SetCompositeModeToExact();
    ren->ResetCamera();
    ren->ResetCameraClippingRange();
    rw->Render();
    Stats sf;
    if (!CompareWithExact(rw, ren, ray, fold, color, bg, sf))
    {
      return EXIT_FAILURE;
    }
    std::printf("Exact, folded mesh: max error %d/255, mean %.3f/255 over %ld pixels (up to %d "
                "tets per ray)\n",
      sf.Max, sf.Mean, sf.Pixels, sf.MaxHits);
    if (sf.Max > 1 || sf.MaxHits < 2)
    {
      std::printf("FAILED: folded mesh\n");
      rc = EXIT_FAILURE;
    }
    mapper->SetInputData(tets);
    ren->ResetCamera();
    ren->ResetCameraClippingRange();
  }

  // Order independence: the same tets, shuffled.
  vtkNew<vtkUnstructuredGrid> shuffled;
  shuffled->DeepCopy(tets);
  {
    const vtkIdType n = tets->GetNumberOfCells();
    std::vector<vtkIdType> order(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      order[i] = i;
    }
    vtkNew<vtkMinimalStandardRandomSequence> rnd;
    rnd->SetSeed(7);
    for (vtkIdType i = n - 1; i > 0; --i)
    {
      rnd->Next();
      std::swap(order[i], order[static_cast<vtkIdType>(rnd->GetValue() * (i + 1)) % (i + 1)]);
    }
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkIdList> ids;
    for (vtkIdType i = 0; i < n; ++i)
    {
      tets->GetCellPoints(order[i], ids);
      cells->InsertNextCell(ids);
    }
    shuffled->SetCells(VTK_TETRA, cells);
    shuffled->GetCellData()->Initialize();
  }
  mapper->SetCompositeModeToExact();
  mapper->SetInputData(tets);
  rw->Render();
  auto first = fvrtest::Pixels(rw);
  mapper->SetInputData(shuffled);
  rw->Render();
  auto second = fvrtest::Pixels(rw);
  int worst = 0;
  for (vtkIdType i = 0; i < first->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(int(first->GetValue(i)) - int(second->GetValue(i))));
  }
  std::printf("shuffled cell order: max difference %d/255 over the whole image\n", worst);
  if (worst > 1)
  {
    std::printf("FAILED: order dependence %d/255\n", worst);
    rc = EXIT_FAILURE;
  }
  return rc;
}
