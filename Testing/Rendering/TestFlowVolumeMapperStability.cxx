// SPDX-License-Identifier: BSD-3-Clause
// Extreme rendering cases for vtkFlowVolumeMapper (Exact mode) against the
// exact ray integral: needle tetrahedra (aspect 1e4), 1e-12 volumes,
// coincident vertices, tau from 1e-6 to 1e6 (smooth saturation), 1000 thin
// layers at small tau (no banding), a 1e6 coordinate offset (no jitter), and
// a mesh over the texture-buffer limit (a clear error, nothing drawn).
#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkPoints.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
/// A flow volume of a uniform flow along +x: a slab of `steps` layers of
/// total length `length`, seed radius r around (0, 0, 0) normal to x.
vtkSmartPointer<vtkUnstructuredGrid> Slab(
  double r, double length, int steps, int sides = 8, double offset = 0.0)
{
  vtkNew<vtkAnalyticFlowSource> src;
  src->SetFlowTypeToUniform();
  src->SetUniformVector(1, 0, 0);
  src->SetModelBounds(
    offset - 1, offset + length + 1, offset - 1, offset + 1, offset - 1, offset + 1);
  src->SetDimensions(3, 3, 3);
  vtkNew<vtkFlowVolumeFilter> fv;
  fv->SetInputConnection(src->GetOutputPort());
  fv->SetSeedCenter(offset, offset, offset);
  fv->SetSeedRadius(r);
  fv->SetNumberOfSides(sides);
  fv->SetTimeStep(length / steps);
  fv->SetNumberOfSteps(steps);
  fv->SetIntegratorToRungeKutta4();
  fv->SetNumberOfSubSteps(1);
  fv->SetNumberOfThreads(1);
  fv->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(fv->GetOutput());
  return out;
}

/// The mapper (Exact mode, errors and warnings counted) and the exact
/// reference in a 160 x 120 window.
struct Scene
{
  vtkNew<vtkFlowVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Ren;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkFlowVolumeRayIntegrator> Ray;
  vtkNew<fvtest::Messages> Messages;
  double Color[3] = { 1.0, 0.6, 0.2 };
  double Bg[3] = { 0.0, 0.0, 0.0 };
  /// The statistics of the last Check the reference did not refuse (shared
  /// by the cases, as one function's variable was).
  fvrtest::Stats Last;
  int Result = EXIT_SUCCESS;

  Scene()
  {
    this->Mapper->SetSmokeColor(this->Color);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Messages);
    this->Mapper->AddObserver(vtkCommand::WarningEvent, this->Messages);
    this->Volume->SetMapper(this->Mapper);
    this->Ren->SetBackground(this->Bg);
    this->Ren->AddVolume(this->Volume);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(160, 120);
    this->Window->AddRenderer(this->Ren);
  }

  /// Show grid with tau, camera looking at `focus` from direction `from`,
  /// parallel projection of half-height `scale`; compare with the exact
  /// integral. Returns the max error in levels (-1: the reference refused).
  int Check(vtkUnstructuredGrid* grid, double tau, const double focus[3], const double from[3],
    double scale, fvrtest::Stats& s)
  {
    this->Mapper->SetInputData(grid);
    this->Mapper->SetTau(tau);
    this->Ray->SetTau(tau);
    vtkCamera* cam = this->Ren->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(focus[0], focus[1], focus[2]);
    cam->SetPosition(focus[0] + from[0], focus[1] + from[1], focus[2] + from[2]);
    cam->SetViewUp(0, 0, 1);
    cam->SetParallelScale(scale);
    this->Ren->ResetCameraClippingRange();
    this->Window->Render();
    if (!fvrtest::CompareWithExact(
          this->Window, this->Ren, this->Ray, grid, this->Color, this->Bg, s))
    {
      return -1;
    }
    return s.Max;
  }

  void Fail() { this->Result = EXIT_FAILURE; }
};

/// The mean of the window's RGB values.
double MeanLevel(vtkRenderWindow* rw)
{
  auto px = fvrtest::Pixels(rw);
  double sum = 0.0;
  for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
  {
    sum += px->GetValue(i);
  }
  return sum / std::max<vtkIdType>(1, px->GetNumberOfValues());
}

/// Views from -y and from -x.
const double Side[3] = { 0.0, -5.0, 0.0 }, Front[3] = { -5.0, 0.0, 0.0 };

/// Needle tetrahedra: a seed of radius 1e-4 swept 1 along x in one layer
/// (aspect 1e4), seen end-on so the rays run the length of the needles.
void Needles(Scene& sc)
{
  fvrtest::Stats& s = sc.Last;
  auto g = Slab(1e-4, 1.0, 1);
  const double f[3] = { 0.5, 0.0, 0.0 };
  const int e = sc.Check(g, 1.0, f, Front, 1.5e-4, s);
  std::printf("needles (aspect 1e4, %lld tets): max error %d/255, mean %.3f\n",
    static_cast<long long>(g->GetNumberOfCells()), e, s.Mean);
  if (e < 0 || e > 2)
  {
    std::printf("FAILED: needle tetrahedra\n");
    sc.Fail();
  }
}

/// Volumes of 1e-12: a seed of radius 1e-4 swept 1e-4 (tets ~1e-13..1e-12).
void TinyVolumes(Scene& sc)
{
  fvrtest::Stats& s = sc.Last;
  auto g = Slab(1e-4, 1e-4, 1);
  const double f[3] = { 0.5e-4, 0.0, 0.0 };
  const int e = sc.Check(g, 1e3, f, Side, 2e-4, s);
  std::printf("1e-12 volumes: max error %d/255, mean %.3f\n", e, s.Mean);
  if (e < 0 || e > 2)
  {
    std::printf("FAILED: tiny tetrahedra\n");
    sc.Fail();
  }
}

/// Coincident vertices: a slab with one tet collapsed (a vertex moved onto
/// another): nothing non-finite, no holes or speckles elsewhere.
void CoincidentVertices(Scene& sc)
{
  fvrtest::Stats& s = sc.Last;
  auto g = Slab(0.5, 1.0, 4);
  vtkNew<vtkPoints> pts;
  pts->DeepCopy(g->GetPoints());
  const vtkIdType* ids;
  vtkIdType n;
  g->GetCells()->GetCellAtId(0, n, ids);
  double x[3];
  pts->GetPoint(ids[0], x);
  pts->SetPoint(ids[1], x);
  auto h = vtkSmartPointer<vtkUnstructuredGrid>::New();
  h->ShallowCopy(g);
  h->SetPoints(pts);
  const double f[3] = { 0.5, 0.0, 0.0 };
  const int e = sc.Check(h, 2.0, f, Side, 0.7, s);
  std::printf("coincident vertices: max error %d/255, mean %.3f\n", e, s.Mean);
  if (e < 0 || e > 2)
  {
    std::printf("FAILED: coincident vertices\n");
    sc.Fail();
  }
}

/// tau from 1e-6 to 1e6 on a unit slab seen along x: the exact answer at
/// every tau (1 level), so the image goes smoothly from the background to
/// the opaque smoke colour, never beyond it.
void TauRange(Scene& sc)
{
  fvrtest::Stats& s = sc.Last;
  auto g = Slab(0.5, 1.0, 4);
  const double f[3] = { 0.5, 0.0, 0.0 };
  double last = -1.0;
  for (double tau : { 1e-6, 1e-3, 1e-1, 1.0, 10.0, 1e3, 1e6 })
  {
    const int e = sc.Check(g, tau, f, Front, 0.3, s);
    const double mean = MeanLevel(sc.Window);
    std::printf("tau %g: max error %d/255, mean level %.2f\n", tau, e, mean);
    if (e < 0 || e > 1 || mean + 1e-9 < last)
    {
      std::printf("FAILED: tau %g (error %d, mean %.2f after %.2f)\n", tau, e, mean, last);
      sc.Fail();
    }
    last = mean;
  }
  // Opaque: every pixel of the smoke is the smoke colour.
  const double opaque = (255.0 * (sc.Color[0] + sc.Color[1] + sc.Color[2])) / 3.0;
  if (std::abs(last - opaque) > 1.0)
  {
    std::printf(
      "FAILED: tau 1e6 does not saturate to the smoke colour (%.2f vs %.2f)\n", last, opaque);
    sc.Fail();
  }
}

/// 1000 thin layers of total optical depth 0.5 (tau 0.5 over a length of 1):
/// no banding, within 1 level of the exact integral.
void ThousandLayers(Scene& sc)
{
  fvrtest::Stats& s = sc.Last;
  auto g = Slab(0.5, 1.0, 1000);
  const double f[3] = { 0.5, 0.0, 0.0 };
  const int e = sc.Check(g, 0.5, f, Front, 0.3, s);
  std::printf(
    "1000 layers: max error %d/255, mean %.3f, up to %d tets per ray\n", e, s.Mean, s.MaxHits);
  if (e < 0 || e > 1)
  {
    std::printf("FAILED: 1000 layers\n");
    sc.Fail();
  }
}

/// A 1e6 offset: the same slab moved by 1e6 on every axis draws the same
/// picture (the mapper shifts coordinates before the float upload).
void LargeOffset(Scene& sc)
{
  fvrtest::Stats& s = sc.Last;
  auto a = Slab(0.5, 1.0, 4);
  const double f[3] = { 0.5, 0.0, 0.0 };
  sc.Check(a, 2.0, f, Side, 0.7, s);
  auto pa = fvrtest::Pixels(sc.Window);
  auto b = Slab(0.5, 1.0, 4, 8, 1e6);
  const double fb[3] = { 1e6 + 0.5, 1e6, 1e6 };
  const int e = sc.Check(b, 2.0, fb, Side, 0.7, s);
  auto pb = fvrtest::Pixels(sc.Window);
  int worst = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(int(pa->GetValue(i)) - int(pb->GetValue(i))));
  }
  std::printf("1e6 offset: max error against the exact integral %d/255, against the unshifted "
              "image %d/255\n",
    e, worst);
  if (e < 0 || e > 1 || worst > 1)
  {
    std::printf("FAILED: 1e6 offset\n");
    sc.Fail();
  }
}

/// Over the texture-buffer limit (lowered to 100 texels: 25 tets; the slab
/// has 96): a clear error, nothing drawn; back under it, drawn again.
void OverBufferLimit(Scene& sc)
{
  auto g = Slab(0.5, 1.0, 4);
  sc.Mapper->SetMaximumTextureBufferTexels(100);
  sc.Messages->Errors = 0;
  sc.Mapper->SetInputData(g);
  sc.Mapper->SetTau(2.0);
  vtkCamera* cam = sc.Ren->GetActiveCamera();
  cam->SetFocalPoint(0.5, 0.0, 0.0);
  cam->SetPosition(0.5, -5.0, 0.0);
  cam->SetParallelScale(0.7);
  sc.Ren->ResetCameraClippingRange();
  sc.Window->Render();
  const double blank = MeanLevel(sc.Window);
  std::printf("over the buffer limit: %d errors (%s), mean level %.2f, %lld tets uploaded\n",
    sc.Messages->Errors, sc.Messages->Text.c_str(), blank,
    static_cast<long long>(sc.Mapper->GetNumberOfUploadedTets()));
  if (sc.Messages->Errors == 0 || blank != 0.0 || sc.Mapper->GetNumberOfUploadedTets() != 0 ||
    sc.Messages->Text.find("GL_MAX_TEXTURE_BUFFER_SIZE") == std::string::npos)
  {
    std::printf("FAILED: over the buffer limit\n");
    sc.Fail();
  }
  sc.Mapper->SetMaximumTextureBufferTexels(0);
  g->Modified();
  sc.Window->Render();
  if (MeanLevel(sc.Window) == 0.0)
  {
    std::printf("FAILED: not drawn again under the limit\n");
    sc.Fail();
  }
}
}

int TestFlowVolumeMapperStability(int, char*[])
{
  Scene sc;
  if (!vtkFlowVolumeMapper::IsSupported(sc.Window))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  for (auto test : { Needles, TinyVolumes, CoincidentVertices, TauRange, ThousandLayers,
         LargeOffset, OverBufferLimit })
  {
    test(sc);
  }
  return sc.Result;
}
