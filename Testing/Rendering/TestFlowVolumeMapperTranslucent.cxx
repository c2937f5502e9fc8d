// SPDX-License-Identifier: BSD-3-Clause
// The smoke with a translucent plane (opacity 0.5, unlit blue) crossing it,
// against an independent reference: the exact optical depth
// (vtkFlowVolumeRayIntegrator) clipped at the plane, in front (Df) and
// behind (Db), composited per pixel by depth in double precision:
//   smoke(Df) over (plane over (smoke(Db) over background))
// in each setting of the renderer:
//   peel:      depth peeling + depth peeling for volumes (ParaView's
//              default): the smoke split inside VTK's dual depth peeling;
//   plain:     no depth peeling (VTK's order-independent translucency pass);
//   novolumes: depth peeling, no depth peeling for volumes;
// in the last two VTK draws the volume after the translucent geometry and
// the mapper draws the plane again to composite the smoke with it.
// Pixels next to the smoke's silhouette or the plane's edge are left out.
// Bounds: Exact 2/255 (one 8-bit rounding of each of the two parts inside
// the peeling; after the translucent geometry, the 8-bit frame's own
// rounding and the final one); ExpTexture and LinearAlpha, and with
// antialiasing: their own error against the exact integral without the
// plane (same view, measured here) plus 2 levels.
// Variants: fxaa (the renderer's FXAA), msaa (an 8-sample window), wrapped
// (the plane drawn by a vtkProp that is not a vtkProp3D and hands its keys
// to the actor inside it, as VTK's widget representations do).
// Usage: TestFlowVolumeMapperTranslucent exact|exptexture|linearalpha
//          peel|plain|novolumes [fxaa|msaa|wrapped] [-V baseline.png -T dir]
#include "vtkFlowVolumePeelingSplit.h"

#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkActor.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
const double SmokeColor[3] = { 1.0, 0.55, 0.15 };
const double PlaneColor[3] = { 0.2, 0.4, 1.0 };
const double PlaneOpacity = 0.5;
const double Background[3] = { 0.1, 0.1, 0.14 };

/// A vtkProp (not a vtkProp3D) drawing an actor inside it, which it hands
/// its keys when it draws its opaque geometry, as VTK's widget
/// representations do (vtkImplicitPlaneRepresentation::BuildRepresentation).
class WrapperProp : public vtkProp
{
public:
  static WrapperProp* New();
  vtkTypeMacro(WrapperProp, vtkProp);
  vtkActor* GetInner() { return this->Inner; }
  void GetActors(vtkPropCollection* pc) override { this->Inner->GetActors(pc); }
  double* GetBounds() override { return this->Inner->GetBounds(); }
  vtkTypeBool HasTranslucentPolygonalGeometry() override
  {
    return this->Inner->HasTranslucentPolygonalGeometry();
  }
  int RenderOpaqueGeometry(vtkViewport* v) override
  {
    this->Inner->SetPropertyKeys(this->GetPropertyKeys());
    return this->Inner->RenderOpaqueGeometry(v);
  }
  int RenderTranslucentPolygonalGeometry(vtkViewport* v) override
  {
    return this->Inner->RenderTranslucentPolygonalGeometry(v);
  }
  void ReleaseGraphicsResources(vtkWindow* w) override { this->Inner->ReleaseGraphicsResources(w); }

private:
  vtkNew<vtkActor> Inner;
};
vtkStandardNewMacro(WrapperProp);

/// Stage recognition of VTK 9.2's code, and the fallback for other code.
bool ClassifyStages()
{
  using S = vtkFlowVolumePeelingSplit;
  const bool ok =
    S::Classify("uniform sampler2D outerDepthTex;\nuniform sampler2D innerDepthTex;") ==
      S::OutsidePeels &&
    S::Classify("uniform sampler2D outerDepthTex;\nuniform sampler2D innerDepthTex;\nuniform "
                "sampler2D lastFrontColorTex;") == S::InsidePeels &&
    S::Classify("uniform sampler2D depthRangeTex;") == S::InsidePeels &&
    S::Classify("//VTK::DepthPeeling::Dec\n") == S::Unrecognised &&
    S::Classify("uniform sampler2D someOtherName;") == S::Unrecognised;
  if (!ok)
  {
    std::printf("FAILED: the peeling stage classification\n");
  }
  return ok;
}

double Over(double front, double alpha, double back)
{
  return front * alpha + back * (1.0 - alpha);
}

/// The per-pixel reference (RGB, 8-bit rounded) from Df, Db and the plane's
/// coverage.
void Reference(vtkDoubleArray* front, vtkDoubleArray* back, const std::vector<char>& covered,
  vtkUnsignedCharArray* rgb)
{
  const vtkIdType n = front->GetNumberOfTuples();
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double df = front->GetValue(i), db = back->GetValue(i);
    for (int k = 0; k < 3; ++k)
    {
      double v = Background[k];
      if (!covered[i])
      {
        v = Over(SmokeColor[k], 1.0 - std::exp(-(df + db)), v);
      }
      else
      {
        v = Over(SmokeColor[k], 1.0 - std::exp(-db), v);
        v = Over(PlaneColor[k], PlaneOpacity, v);
        v = Over(SmokeColor[k], 1.0 - std::exp(-df), v);
      }
      rgb->SetValue(3 * i + k, static_cast<unsigned char>(std::lround(255.0 * v)));
    }
  }
}

/// Sets the composite mode named `mode`; false (with a message) for an unknown name.
bool SetMode(vtkFlowVolumeMapper* mapper, const std::string& mode)
{
  if (mode == "exptexture")
  {
    mapper->SetCompositeModeToExpTexture();
  }
  else if (mode == "linearalpha")
  {
    mapper->SetCompositeModeToLinearAlpha();
  }
  else if (mode == "exact")
  {
    mapper->SetCompositeModeToExact();
  }
  else
  {
    std::printf("unknown mode %s\n", mode.c_str());
    return false;
  }
  return true;
}

/// The plane y = centre crossing the smoke (bounds b), larger than it in x and z.
void MakePlane(vtkActor* actor, const double b[6], const double centre[3])
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(b[0] - 0.1, centre[1], b[4] - 0.1);
  plane->SetPoint1(b[1] + 0.1, centre[1], b[4] - 0.1);
  plane->SetPoint2(b[0] - 0.1, centre[1], b[5] + 0.1);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(PlaneColor[0], PlaneColor[1], PlaneColor[2]);
  actor->GetProperty()->SetOpacity(PlaneOpacity);
  actor->GetProperty()->LightingOff();
}

/// The pixels where the plane alone differs from the background.
std::vector<char> Coverage(vtkUnsignedCharArray* planeOnly)
{
  const vtkIdType n = planeOnly->GetNumberOfTuples();
  std::vector<char> covered(static_cast<std::size_t>(n), 0);
  for (vtkIdType p = 0; p < n; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      covered[p] = covered[p] ||
        std::abs(planeOnly->GetValue(3 * p + k) - std::lround(255 * Background[k])) > 2;
    }
  }
  return covered;
}

/// Whether the 3x3 neighbourhood of (i, j) is all inside or all outside.
template <typename Inside>
bool Uniform(int i, int j, int w, Inside inside)
{
  const bool c = inside((j)*w + i);
  for (int dj = -1; dj <= 1; ++dj)
  {
    for (int di = -1; di <= 1; ++di)
    {
      if (inside((j + dj) * w + i + di) != c)
      {
        return false;
      }
    }
  }
  return true;
}

/// Largest and mean channel difference over the pixels away from the
/// smoke's silhouette and the plane's edge.
fvrtest::Stats CompareAway(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b, vtkDoubleArray* depth,
  const std::vector<char>& covered, int w, int h)
{
  fvrtest::Stats s;
  double sum = 0.0;
  for (int j = 1; j + 1 < h; ++j)
  {
    for (int i = 1; i + 1 < w; ++i)
    {
      if (!Uniform(i, j, w, [&](vtkIdType p) { return depth->GetValue(p) > 0.0; }) ||
        !Uniform(i, j, w, [&](vtkIdType p) { return covered[p] != 0; }))
      {
        continue;
      }
      const vtkIdType p = static_cast<vtkIdType>(j) * w + i;
      for (int k = 0; k < 3; ++k)
      {
        const int d = std::abs(int(a->GetValue(3 * p + k)) - int(b->GetValue(3 * p + k)));
        s.Max = std::max(s.Max, d);
        sum += d;
      }
      ++s.Pixels;
    }
  }
  s.Mean = sum / std::max(1L, 3 * s.Pixels);
  return s;
}
}

int TestFlowVolumeMapperTranslucent(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "exact";
  const std::string setting = argc > 2 ? argv[2] : "peel";
  if (setting != "peel" && setting != "plain" && setting != "novolumes")
  {
    std::printf("unknown setting %s\n", setting.c_str());
    return EXIT_FAILURE;
  }
  const bool peel = setting != "plain";
  const bool peelVolumes = setting == "peel";
  // Optional third argument: fxaa (the renderer's FXAA) or msaa (an 8-sample
  // window), as ParaView's view settings can turn on, or wrapped.
  const std::string variant = argc > 3 && argv[3][0] != '-' ? argv[3] : "";
  const std::string antialias = variant == "wrapped" ? "" : variant;
  if (!ClassifyStages())
  {
    return EXIT_FAILURE;
  }
  const int w = 320, h = 240;
  auto tets = fvrtest::TornadoVolume();
  vtkNew<vtkFlowVolumeMapper> mapper;
  mapper->SetInputData(tets);
  mapper->SetSmokeColor(SmokeColor[0], SmokeColor[1], SmokeColor[2]);
  mapper->SetTau(12.0);
  if (!SetMode(mapper, mode))
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  double b[6];
  tets->GetBounds(b);
  const double centre[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  vtkNew<WrapperProp> wrapper;
  vtkNew<vtkActor> actor;
  MakePlane(variant == "wrapped" ? wrapper->GetInner() : actor.GetPointer(), b, centre);
  vtkProp* planeProp = variant == "wrapped" ? static_cast<vtkProp*>(wrapper) : actor;
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(Background[0], Background[1], Background[2]);
  ren->AddVolume(volume);
  ren->AddViewProp(planeProp);
  ren->SetUseDepthPeeling(peel);
  ren->SetUseDepthPeelingForVolumes(peelVolumes);
  ren->SetMaximumNumberOfPeels(4);
  ren->SetOcclusionRatio(0.0);
  ren->SetUseFXAA(antialias == "fxaa");
  vtkNew<vtkRenderWindow> rw;
  rw->SetMultiSamples(antialias == "msaa" ? 8 : 0);
  rw->SetSize(w, h);
  rw->AddRenderer(ren);
  if (!vtkFlowVolumeMapper::IsSupported(rw))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0.6, 0.65, 0.06);
  cam->SetPosition(1.0, -0.2, 0.7); // on the y < centre side of the plane
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  ren->ResetCameraClippingRange();
  vtkNew<fvtest::Messages> messages;
  messages->Watch(mapper);

  // The plane alone: its coverage.
  volume->VisibilityOff();
  rw->Render();
  auto planeOnly = fvrtest::Pixels(rw);
  volume->VisibilityOn();
  const std::vector<char> covered = Coverage(planeOnly);
  if (antialias == "msaa" && peel && std::count(covered.begin(), covered.end(), 1) == 0)
  {
    // VTK 9.2's dual depth peeling in a multisampled window draws no
    // translucent geometry on some drivers (llvmpipe: GL errors in the
    // pass, the plane alone covers no pixel, with no FlowVolumes object in
    // the scene), so there is nothing to composite the smoke with.
    std::printf("SKIP: depth peeling in this 8-sample window draws no translucent geometry "
                "(the plane alone covers 0 pixels): a VTK / driver limit\n");
    return 125;
  }
  // The smoke alone, against the exact integral: this mode's own error.
  planeProp->VisibilityOff();
  rw->Render();
  vtkNew<vtkFlowVolumeRayIntegrator> ray;
  ray->SetTau(12.0);
  fvrtest::Stats alone;
  if (!fvrtest::CompareWithExact(rw, ren, ray, tets, SmokeColor, Background, alone))
  {
    return EXIT_FAILURE;
  }
  planeProp->VisibilityOn();
  // The exact parts in front of and behind the plane.
  vtkNew<vtkDoubleArray> front, back, whole;
  const double towards[3] = { 0.0, 1.0, 0.0 }, away[3] = { 0.0, -1.0, 0.0 };
  ray->SetClipPlane(centre, towards);
  ray->ComputeOpticalDepth(tets, ren, front);
  ray->SetClipPlane(centre, away);
  ray->ComputeOpticalDepth(tets, ren, back);
  ray->RemoveClipPlane();
  ray->ComputeOpticalDepth(tets, ren, whole);
  vtkNew<vtkUnsignedCharArray> reference;
  Reference(front, back, covered, reference);

  rw->Render();
  auto image = fvrtest::Pixels(rw);
  const fvrtest::Stats st = CompareAway(image, reference, whole, covered, w, h);
  const long coveredPixels = static_cast<long>(std::count(covered.begin(), covered.end(), 1));
  // Exact: 2 levels of 8-bit rounding (see the top); the 8-bit modes and
  // antialiasing: their own error on the smoke alone, plus 2.
  const int bound = mode == "exact" && antialias.empty() ? 2 : alone.Max + 2;
  const char* settingName = setting == "peel" ? "depth peeling + peeling for volumes"
    : setting == "plain"                      ? "no depth peeling"
                                              : "depth peeling, no peeling for volumes";
  std::printf("%s, %s: smoke alone vs exact: max %d/255; with the plane (%ld pixels covered) vs "
              "the reference: max %d/255, mean %.3f/255 over %ld pixels (bound %d/255); %d "
              "warnings\n",
    (mode + (variant.empty() ? "" : " + " + variant)).c_str(), settingName, alone.Max,
    coveredPixels, st.Max, st.Mean, st.Pixels, bound, messages->Warnings);
  int result = EXIT_SUCCESS;
  if (st.Max > bound || coveredPixels < w * h / 10)
  {
    std::printf("FAILED: the image differs from the reference beyond the bound\n");
    result = EXIT_FAILURE;
  }
  // Interleaved in every setting: nothing to warn about.
  if (messages->Warnings != 0 || messages->Errors != 0)
  {
    std::printf(
      "FAILED: %d warnings, %d errors (expected none)\n", messages->Warnings, messages->Errors);
    result = EXIT_FAILURE;
  }
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "-V")
    {
      const int rv = vtkRegressionTestImageThreshold(rw, 0.05);
      result = rv == vtkRegressionTester::PASSED ? result : EXIT_FAILURE;
    }
  }
  return result;
}
