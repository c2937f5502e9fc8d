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

namespace
{
/// The tornado flow volume in a 320 x 240 window, the mapper in smoke colour
/// over black, and the exact reference (tau 6) it is compared with.
struct Scene
{
  const int W = 320, H = 240;
  const double Color[3] = { 1.0, 0.6, 0.2 }, Background[3] = { 0.0, 0.0, 0.0 };
  vtkSmartPointer<vtkUnstructuredGrid> Tets = fvrtest::TornadoVolume();
  vtkNew<vtkFlowVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkFlowVolumeRayIntegrator> Ray;
  int Result = EXIT_SUCCESS;

  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }
  void Fail() { this->Result = EXIT_FAILURE; }
  void ResetCamera()
  {
    this->Renderer->ResetCamera();
    this->Renderer->ResetCameraClippingRange();
  }
};

// Each case returns false when the test cannot go on (the reference refused
// a grid); a failed check marks the scene's Result and goes on.

/// The three modes against the exact ray integral (parallel projection):
/// Exact within 1/255, ExpTexture within its documented bound, LinearAlpha
/// reported.
bool ModesAgainstExact(Scene& s)
{
  const int w = s.W, h = s.H;
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkRenderWindow* rw = s.Window;
  vtkFlowVolumeRayIntegrator* ray = s.Ray;
  auto& tets = s.Tets;
  // The exact reference.
  vtkNew<vtkDoubleArray> depth;
  rw->Render();
  vtkNew<vtkUnsignedCharArray> reference;
  if (!ExactImage(ray, tets, s.Renderer, s.Color, s.Background, depth, reference))
  {
    return false;
  }
  double dmax = 0.0;
  for (vtkIdType i = 0; i < depth->GetNumberOfTuples(); ++i)
  {
    dmax = std::max(dmax, depth->GetValue(i));
  }

  const char* names[] = { "LinearAlpha", "ExpTexture", "Exact" };
  Stats st[3];
  for (int mode = 0; mode < 3; ++mode)
  {
    mapper->SetCompositeMode(mode);
    rw->Render();
    st[mode] = Compare(fvrtest::Pixels(rw), reference, depth, ray->GetHitCounts(), w, h);
    std::printf("%s against the exact ray integral (%d tets, max optical depth %.3g): max error "
                "%d/255, mean %.3f/255 over %ld pixels; up to %d tets per ray, (error - 1) / tets "
                "<= %.3f\n",
      names[mode], static_cast<int>(tets->GetNumberOfCells()), dmax, st[mode].Max, st[mode].Mean,
      st[mode].Pixels, st[mode].MaxHits, st[mode].MaxPerHit);
  }
  if (st[2].Max > 1)
  {
    std::printf("FAILED: Exact mode differs by %d/255 (bound 1/255)\n", st[2].Max);
    s.Fail();
  }
  // ExpTexture composites each of the k tets a ray crosses in 8 bits, and
  // every blend rounds: the documented bound is 1 + k levels (one level per
  // fragment), checked pixel by pixel.
  if (st[1].MaxPerHit > 1.0)
  {
    std::printf(
      "FAILED: ExpTexture error above 1 + (tets crossed) levels (%.3f per tet)\n", st[1].MaxPerHit);
    s.Fail();
  }
  return true;
}

/// Perspective: the thickness is computed per pixel along the true ray, so
/// Exact mode matches the reference there too. Leaves the perspective view.
bool PerspectiveExact(Scene& s)
{
  s.Camera()->ParallelProjectionOff();
  s.ResetCamera();
  s.Mapper->SetCompositeModeToExact();
  s.Window->Render();
  Stats sp;
  if (!CompareWithExact(s.Window, s.Renderer, s.Ray, s.Tets, s.Color, s.Background, sp))
  {
    return false;
  }
  std::printf("Exact, perspective: max error %d/255, mean %.3f/255 over %ld pixels\n", sp.Max,
    sp.Mean, sp.Pixels);
  if (sp.Max > 1)
  {
    std::printf("FAILED: perspective Exact differs by %d/255\n", sp.Max);
    s.Fail();
  }
  return true;
}

/// Puff phase and colour changes draw differently without an upload.
bool PuffsWithoutUpload(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkRenderWindow* rw = s.Window;
  const int uploads = mapper->GetNumberOfUploads();
  mapper->PuffsOn();
  rw->Render();
  const int withPuffs = mapper->GetNumberOfUploads(); // the step array is uploaded once
  auto a = fvrtest::Pixels(rw);
  mapper->SetPuffPhase(2.5);
  mapper->SetSmokeColor(0.3, 0.8, 1.0);
  s.Camera()->Azimuth(10);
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
    s.Fail();
  }
  mapper->PuffsOff();
  mapper->SetSmokeColor(s.Color[0], s.Color[1], s.Color[2]);
  return true;
}

/// Compressible: tau times DensityScale per tet; every interior face carries
/// a jump of tau, and the sum still matches the exact integral. Then back to
/// the parallel view of the first case.
bool CompressiblePerspective(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  mapper->CompressibleOn();
  s.Window->Render();
  vtkNew<vtkFlowVolumeRayIntegrator> cray;
  cray->SetTau(6.0);
  cray->SetScaleArrayName("DensityScale");
  Stats sc;
  if (!CompareWithExact(s.Window, s.Renderer, cray, s.Tets, s.Color, s.Background, sc))
  {
    return false;
  }
  std::printf(
    "Exact, compressible, perspective: max error %d/255, mean %.3f/255\n", sc.Max, sc.Mean);
  if (sc.Max > 1)
  {
    std::printf("FAILED: compressible Exact differs by %d/255\n", sc.Max);
    s.Fail();
  }
  mapper->CompressibleOff();
  s.Camera()->Azimuth(-10);
  s.Camera()->ParallelProjectionOn();
  s.ResetCamera();
  return true;
}

/// A folded mesh (what inverted tets make): two tets on the same side of
/// their shared face, one given with negative orientation. Exact mode must
/// count the overlap twice, as the per-tet integral does.
bool FoldedMesh(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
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
  s.ResetCamera();
  s.Window->Render();
  Stats sf;
  if (!CompareWithExact(s.Window, s.Renderer, s.Ray, fold, s.Color, s.Background, sf))
  {
    return false;
  }
  std::printf("Exact, folded mesh: max error %d/255, mean %.3f/255 over %ld pixels (up to %d "
              "tets per ray)\n",
    sf.Max, sf.Mean, sf.Pixels, sf.MaxHits);
  if (sf.Max > 1 || sf.MaxHits < 2)
  {
    std::printf("FAILED: folded mesh\n");
    s.Fail();
  }
  mapper->SetInputData(s.Tets);
  s.ResetCamera();
  return true;
}

/// The tets in a random order (a fixed seed), without cell data.
vtkSmartPointer<vtkUnstructuredGrid> Shuffled(vtkUnstructuredGrid* tets)
{
  auto shuffled = vtkSmartPointer<vtkUnstructuredGrid>::New();
  shuffled->DeepCopy(tets);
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
  return shuffled;
}

/// Order independence: the same tets, shuffled, give the same Exact image
/// within 1/255.
bool ShuffledCellOrder(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkRenderWindow* rw = s.Window;
  auto shuffled = Shuffled(s.Tets);
  mapper->SetCompositeModeToExact();
  mapper->SetInputData(s.Tets);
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
    s.Fail();
  }
  return true;
}
}

int TestFlowVolumeMapperReference(int, char*[])
{
  Scene s;
  vtkFlowVolumeMapper* mapper = s.Mapper;
  mapper->SetInputData(s.Tets);
  mapper->SetSmokeColor(s.Color[0], s.Color[1], s.Color[2]);
  mapper->SetTau(6.0);
  s.Volume->SetMapper(mapper);
  s.Renderer->SetBackground(s.Background[0], s.Background[1], s.Background[2]);
  s.Renderer->AddVolume(s.Volume);
  s.Window->SetMultiSamples(0);
  s.Window->SetSize(s.W, s.H);
  s.Window->AddRenderer(s.Renderer);
  if (!vtkFlowVolumeMapper::IsSupported(s.Window))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  vtkCamera* cam = s.Camera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0.6, 0.65, 0.06);
  cam->SetPosition(0.9, -0.1, 0.6);
  cam->SetViewUp(0, 0, 1);
  s.ResetCamera();
  s.Ray->SetTau(6.0);

  for (auto test : { ModesAgainstExact, PerspectiveExact, PuffsWithoutUpload,
         CompressiblePerspective, FoldedMesh, ShuffledCellOrder })
  {
    if (!test(s))
    {
      return EXIT_FAILURE;
    }
  }
  return s.Result;
}
