// SPDX-License-Identifier: BSD-3-Clause
// Growing smoke (vtkFlowVolumeMapper's Growth) against the exact CPU ray
// integral of the same clip (vtkFlowVolumeRayIntegrator::SetGrowthTime):
// Exact mode within 1/255 at growth times inside a layer, at a layer
// boundary and past the end, parallel and perspective, with puffs and
// compressible smoke, and upstream (negative Time); ExpTexture within its
// documented bound; LinearAlpha reported. Growth time changes never upload;
// a NaN growth time is refused.
#include "vtkFlowVolumeRayIntegrator.h"

#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

using fvrtest::CompareWithExact;
using fvrtest::Stats;

namespace
{
/// The tornado flow volume (40 layers of 0.06 time units: Time 0 .. 2.4)
/// in a 320 x 240 window, tau 6, smoke over black.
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
  vtkNew<fvtest::Messages> Counter;
  int Result = EXIT_SUCCESS;

  void Fail() { this->Result = EXIT_FAILURE; }
  void ResetCamera()
  {
    this->Renderer->ResetCamera();
    this->Renderer->ResetCameraClippingRange();
  }
  /// Renders at growth time g and compares with the reference (ray) of the
  /// same clip; false when the reference refused the grid.
  bool Compare(double g, vtkFlowVolumeRayIntegrator* ray, vtkUnstructuredGrid* grid, Stats& st)
  {
    this->Mapper->SetGrowthTime(g);
    ray->SetGrowthTime(g);
    this->Window->Render();
    return CompareWithExact(
      this->Window, this->Renderer, ray, grid, this->Color, this->Background, st);
  }
};

/// The host peak of the last upload is within EstimateHostBytes with growth.
void CheckHostPeak(Scene& s)
{
  vtkFlowVolumeMapper* m = s.Mapper;
  const vtkIdType estimate = vtkFlowVolumeMapper::EstimateHostBytes(
    s.Tets->GetNumberOfPoints(), s.Tets->GetNumberOfCells(), m->GetCompositeMode(), false, true);
  std::printf("mode %d with growth: host peak %lld bytes, estimate %lld\n", m->GetCompositeMode(),
    static_cast<long long>(m->GetLastHostPeakBytes()), static_cast<long long>(estimate));
  if (m->GetLastHostPeakBytes() > estimate || m->GetLastHostPeakBytes() == 0)
  {
    std::printf("FAILED: the host peak exceeds the estimate\n");
    s.Fail();
  }
}

int Differences(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b)
{
  int n = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    n += a->GetValue(i) != b->GetValue(i);
  }
  return n;
}

/// Exact mode at several growth times, parallel then perspective: within
/// 1/255 of the exact clip; one upload for all of them; each image differs
/// from the previous one; past the largest Time the image is the ungrown one.
bool ExactAtSeveralTimes(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  mapper->SetCompositeModeToExact();
  mapper->GrowthOff();
  s.Window->Render();
  auto whole = fvrtest::Pixels(s.Window);
  mapper->GrowthOn();
  s.Window->Render();
  const int uploads = mapper->GetNumberOfUploads();
  CheckHostPeak(s);
  // 0.63: inside layer 10 (0.60 .. 0.66); 1.2: a layer boundary; 1.83:
  // inside layer 30; 5: past the end (2.4).
  const double times[] = { 0.63, 1.2, 1.83, 5.0 };
  for (int persp = 0; persp < 2; ++persp)
  {
    s.Renderer->GetActiveCamera()->SetParallelProjection(persp ? 0 : 1);
    s.ResetCamera();
    vtkSmartPointer<vtkUnsignedCharArray> previous;
    for (double g : times)
    {
      Stats st;
      if (!s.Compare(g, s.Ray, s.Tets, st))
      {
        return false;
      }
      auto px = fvrtest::Pixels(s.Window);
      const int changed = previous ? Differences(previous, px) : -1; // -1: first
      std::printf("Exact, growth time %g, %s: max error %d/255, mean %.3f/255 over %ld pixels; "
                  "%d values changed from the previous time\n",
        g, persp ? "perspective" : "parallel", st.Max, st.Mean, st.Pixels, changed);
      if (st.Max > 1 || changed == 0)
      {
        std::printf("FAILED: Exact growth at %g\n", g);
        s.Fail();
      }
      previous = px;
      if (g == 5.0 && !persp)
      {
        int worst = 0;
        for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
        {
          worst = std::max(worst, std::abs(int(px->GetValue(i)) - int(whole->GetValue(i))));
        }
        std::printf("fully grown against growth off: max difference %d/255\n", worst);
        if (worst > 1)
        {
          std::printf("FAILED: the fully grown smoke is not the whole smoke\n");
          s.Fail();
        }
      }
    }
  }
  std::printf("uploads: %d with growth on, %d after %d growth times and a camera change\n", uploads,
    mapper->GetNumberOfUploads(), 8);
  if (mapper->GetNumberOfUploads() != uploads)
  {
    std::printf("FAILED: a growth time change uploaded geometry\n");
    s.Fail();
  }
  s.Renderer->GetActiveCamera()->ParallelProjectionOn();
  s.ResetCamera();
  return true;
}

/// ExpTexture and LinearAlpha clip each fragment's segment exactly:
/// ExpTexture keeps its documented bound (1 + one level per tet crossed),
/// LinearAlpha's error is reported with and without growth.
bool OtherModes(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  for (int mode : { vtkFlowVolumeMapper::EXP_TEXTURE, vtkFlowVolumeMapper::LINEAR_ALPHA })
  {
    mapper->SetCompositeMode(mode);
    const char* name = mode == vtkFlowVolumeMapper::EXP_TEXTURE ? "ExpTexture" : "LinearAlpha";
    mapper->GrowthOff();
    s.Ray->RemoveGrowth();
    s.Window->Render();
    Stats whole;
    if (!CompareWithExact(s.Window, s.Renderer, s.Ray, s.Tets, s.Color, s.Background, whole))
    {
      return false;
    }
    mapper->GrowthOn();
    for (double g : { 0.63, 1.83 })
    {
      Stats st;
      if (!s.Compare(g, s.Ray, s.Tets, st))
      {
        return false;
      }
      std::printf("%s, growth time %g: max error %d/255, mean %.3f/255, (error - 1) / tets <= "
                  "%.3f (without growth: max %d/255, mean %.3f/255)\n",
        name, g, st.Max, st.Mean, st.MaxPerHit, whole.Max, whole.Mean);
      if (g == 0.63)
      {
        CheckHostPeak(s);
      }
      if (mode == vtkFlowVolumeMapper::EXP_TEXTURE && st.MaxPerHit > 1.0)
      {
        std::printf("FAILED: ExpTexture growth above 1 + (tets crossed) levels\n");
        s.Fail();
      }
    }
  }
  mapper->SetCompositeModeToExact();
  return true;
}

/// Growth with puffs and compressible smoke: the reference's tau scale is
/// DensityScale where a puff is on (period 8, duty 0.5, phase 3), 0 elsewhere.
bool WithPuffsAndCompressible(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  mapper->PuffsOn();
  mapper->SetPuffPeriod(8);
  mapper->SetPuffDutyCycle(0.5);
  mapper->SetPuffPhase(3);
  mapper->CompressibleOn();
  vtkDataArray* density = s.Tets->GetCellData()->GetArray("DensityScale");
  vtkDataArray* step = s.Tets->GetCellData()->GetArray("StepIndex");
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("PuffDensity");
  scale->SetNumberOfTuples(s.Tets->GetNumberOfCells());
  for (vtkIdType c = 0; c < s.Tets->GetNumberOfCells(); ++c)
  {
    const double f = (step->GetComponent(c, 0) - 3.0) / 8.0;
    scale->SetValue(c, f - std::floor(f) < 0.5 ? density->GetComponent(c, 0) : 0.0);
  }
  s.Tets->GetCellData()->AddArray(scale);
  vtkNew<vtkFlowVolumeRayIntegrator> ray;
  ray->SetTau(6.0);
  ray->SetScaleArrayName("PuffDensity");
  s.Renderer->GetActiveCamera()->ParallelProjectionOff();
  s.ResetCamera();
  for (double g : { 0.63, 1.83 })
  {
    Stats st;
    if (!s.Compare(g, ray, s.Tets, st))
    {
      return false;
    }
    std::printf("Exact, growth time %g with puffs and compressible, perspective: max error "
                "%d/255, mean %.3f/255\n",
      g, st.Max, st.Mean);
    if (st.Max > 1)
    {
      std::printf("FAILED: growth with puffs and compressible\n");
      s.Fail();
    }
  }
  mapper->PuffsOff();
  mapper->CompressibleOff();
  s.Renderer->GetActiveCamera()->ParallelProjectionOn();
  s.ResetCamera();
  return true;
}

/// One direction of Upstream().
bool UpstreamDirection(Scene& s, int direction)
{
  const char* name = direction == vtkFlowVolumeFilter::BOTH ? "both directions" : "upstream";
  vtkNew<vtkAnalyticFlowSource> src;
  src->SetDimensions(32, 32, 32);
  vtkNew<vtkFlowVolumeFilter> fv;
  fv->SetInputConnection(src->GetOutputPort());
  fv->SetSeedCenter(0.5, 0.5, 0.5);
  fv->SetSeedRadius(0.04);
  fv->SetTimeStep(0.06);
  fv->SetNumberOfSteps(30);
  fv->SetIntegrationDirection(direction);
  fv->SetNumberOfThreads(1);
  fv->Update();
  vtkNew<vtkUnstructuredGrid> up;
  up->ShallowCopy(fv->GetOutput());
  double range[2];
  up->GetPointData()->GetArray("Time")->GetRange(range);
  std::printf("%s: %lld tets, Time %g .. %g\n", name,
    static_cast<long long>(up->GetNumberOfCells()), range[0], range[1]);
  const bool both = direction == vtkFlowVolumeFilter::BOTH;
  if (!(range[0] < -1.0) || (both ? !(range[1] > 1.0) : range[1] != 0.0))
  {
    std::printf("FAILED: the %s Time range is not what growth assumes\n", name);
    s.Fail();
  }
  s.Mapper->SetInputData(up);
  s.ResetCamera();
  for (double g : { 0.33, 1.23 })
  {
    Stats st;
    if (!s.Compare(g, s.Ray, up, st))
    {
      return false;
    }
    std::printf("Exact, %s, growth time %g: max error %d/255, mean %.3f/255 over %ld pixels\n",
      name, g, st.Max, st.Mean, st.Pixels);
    if (st.Max > 1 || fvrtest::Blank(s.Window))
    {
      std::printf("FAILED: %s growth\n", name);
      s.Fail();
    }
  }
  s.Mapper->SetInputData(s.Tets);
  s.ResetCamera();
  return true;
}

/// Upstream smoke (BACKWARD, and BOTH: the two halves joined at the seed):
/// Time is negative upstream (0 .. -1.8); growth uses |Time|, so it starts
/// at the seed in both halves.
bool Upstream(Scene& s)
{
  for (int direction : { vtkFlowVolumeFilter::BACKWARD, vtkFlowVolumeFilter::BOTH })
  {
    if (!UpstreamDirection(s, direction))
    {
      return false;
    }
  }
  return true;
}

/// A NaN growth time is refused with an error and the value stays;
/// PrintSelf names the settings.
bool BadValues(Scene& s)
{
  s.Counter->Reset();
  s.Mapper->SetGrowthTime(0.5);
  s.Mapper->SetGrowthTime(std::numeric_limits<double>::quiet_NaN());
  std::printf("NaN growth time: %d error(s): %s", s.Counter->Errors, s.Counter->Text.c_str());
  if (s.Counter->Errors != 1 || s.Mapper->GetGrowthTime() != 0.5)
  {
    std::printf("FAILED: a NaN growth time was not refused\n");
    s.Fail();
  }
  std::ostringstream os;
  s.Mapper->Print(os);
  if (os.str().find("GrowthTime: 0.5") == std::string::npos ||
    os.str().find("TimeArrayName: Time") == std::string::npos)
  {
    std::printf("FAILED: PrintSelf lacks the growth settings\n");
    s.Fail();
  }
  s.Counter->Reset();
  return true;
}
}

int TestFlowVolumeMapperGrowth(int, char*[])
{
  Scene s;
  vtkFlowVolumeMapper* mapper = s.Mapper;
  s.Counter->Watch(mapper);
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
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0.6, 0.65, 0.06);
  cam->SetPosition(0.9, -0.1, 0.6);
  cam->SetViewUp(0, 0, 1);
  s.ResetCamera();
  s.Ray->SetTau(6.0);
  for (auto test :
    { BadValues, ExactAtSeveralTimes, OtherModes, WithPuffsAndCompressible, Upstream })
  {
    if (!test(s))
    {
      return EXIT_FAILURE;
    }
  }
  if (s.Counter->Errors != 0)
  {
    std::printf("FAILED: unexpected errors: %s", s.Counter->All.c_str());
    s.Fail();
  }
  return s.Result;
}
