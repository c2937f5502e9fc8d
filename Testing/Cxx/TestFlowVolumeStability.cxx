// SPDX-License-Identifier: BSD-3-Clause
// Stiff and extreme advection cases, each with an exact or bounded answer:
// the filter stays finite, never hangs, and counts and says what happened.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>

namespace
{
/// An Analytic Flow (closed form through UseAnalyticField).
vtkSmartPointer<vtkImageData> Analytic(
  const std::function<void(vtkAnalyticFlowSource*)>& setup, double lo = -1.0, double hi = 1.0)
{
  vtkNew<vtkAnalyticFlowSource> src;
  src->SetModelBounds(lo, hi, lo, hi, lo, hi);
  src->SetDimensions(5, 5, 5);
  setup(src);
  src->Update();
  return src->GetOutput();
}

/// An image field v(x) sampled at its points.
vtkSmartPointer<vtkImageData> Sampled(
  const std::function<void(const double*, double*)>& f, int n, double origin, double spacing)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(n, n, n);
  img->SetOrigin(origin, origin, origin);
  img->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(img->GetNumberOfPoints());
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i)
  {
    double x[3], u[3];
    img->GetPoint(i, x);
    f(x, u);
    v->SetTuple(i, u);
  }
  img->GetPointData()->SetVectors(v);
  return img;
}

struct Result
{
  vtkSmartPointer<vtkUnstructuredGrid> Out;
  int Errors = 0;
  int Warnings = 0;
  std::string Text;
  double Count(const char* name) const { return fvtest::Count(this->Out, name); }
};

/// Run the filter on a field with the common invariants checked: no
/// non-finite value in any output array or point; conforming when asked.
bool Run(const char* name, vtkDataObject* field,
  const std::function<void(vtkFlowVolumeFilter*)>& setup, Result& r, bool conforming = true)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputData(field);
  fv->ComputeSeedPointsOn();
  fv->SetClampSeedToBounds(0);
  setup(fv);
  fv->Update();
  r.Out = fv->GetOutput();
  r.Errors = obs->Errors;
  r.Warnings = obs->Warnings;
  r.Text = obs->All;
  vtkUnstructuredGrid* out = r.Out;
  std::printf("%s: %lld tets, %lld points, %d errors, %d warnings %s\n", name,
    static_cast<long long>(out->GetNumberOfCells()),
    static_cast<long long>(out->GetNumberOfPoints()), r.Errors, r.Warnings, r.Text.c_str());
  for (vtkFieldData* fd : { static_cast<vtkFieldData*>(out->GetPointData()),
         static_cast<vtkFieldData*>(out->GetCellData()) })
  {
    for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* arr = fd->GetArray(a);
      for (vtkIdType i = 0; arr && i < arr->GetNumberOfValues(); ++i)
      {
        if (!std::isfinite(arr->GetComponent(i / arr->GetNumberOfComponents(),
              static_cast<int>(i % arr->GetNumberOfComponents()))))
        {
          std::printf("FAILED %s: non-finite value in %s\n", name, arr->GetName());
          return false;
        }
      }
    }
  }
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      std::printf("FAILED %s: non-finite point\n", name);
      return false;
    }
  }
  if (conforming && out->GetNumberOfCells() > 0)
  {
    const std::string conf =
      fvtest::CheckFilterConformity(fv.GetPointer(), fv->GetNumberOfSteps(), false);
    if (!conf.empty())
    {
      std::printf("FAILED %s: %s\n", name, conf.c_str());
      return false;
    }
  }
  return true;
}

/// Largest distance of a point at time t from the exact flow map of its
/// pre-image (SeedPoint), for points with the given VertexState (-1: all).
double MaxError(vtkUnstructuredGrid* out,
  const std::function<void(const double* x0, double t, double* x)>& phi, int state = -1)
{
  vtkDataArray* seed = out->GetPointData()->GetArray("SeedPoint");
  vtkDataArray* time = out->GetPointData()->GetArray("Time");
  vtkDataArray* st = out->GetPointData()->GetArray("VertexState");
  double worst = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (state >= 0 && st->GetComponent(i, 0) != state)
    {
      continue;
    }
    double x0[3], x[3], e[3];
    seed->GetTuple(i, x0);
    out->GetPoint(i, x);
    phi(x0, time->GetComponent(i, 0), e);
    worst = std::max(worst,
      std::sqrt((x[0] - e[0]) * (x[0] - e[0]) + (x[1] - e[1]) * (x[1] - e[1]) +
        (x[2] - e[2]) * (x[2] - e[2])));
  }
  return worst;
}

double MaxNorm(vtkUnstructuredGrid* out, int step)
{
  vtkDataArray* si = out->GetPointData()->GetArray("StepIndex");
  double m = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (si->GetComponent(i, 0) >= step)
    {
      double x[3];
      out->GetPoint(i, x);
      m = std::max(m, std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
    }
  }
  return m;
}

/// Stiff linear sink v = -lambda x with dt = 1: finite, no vertex taken
/// for one that left the field, RK4 shortened (counted and warned) or the
/// sub-step cap reached (counted and warned); S_1 at the sink.
int TestStiffSink()
{
  for (double lambda : { 1e3, 1e4, 1e6 })
  {
    auto field = Analytic(
      [&](vtkAnalyticFlowSource* s)
      {
        s->SetFlowTypeToLinear();
        s->SetMatrix(-lambda, 0, 0, 0, -lambda, 0, 0, 0, -lambda);
      });
    for (int integrator : { 0, 1 })
    {
      Result r;
      char name[64];
      std::snprintf(name, sizeof(name), "sink %g %s", lambda, integrator ? "DOPRI5" : "RK4");
      FV_CHECK(Run(
                 name, field,
                 [&](vtkFlowVolumeFilter* f)
                 {
                   f->SetUseAnalyticField(1);
                   f->SetSeedCenter(0.5, 0.2, 0.1);
                   f->SetSeedRadius(0.1);
                   f->SetNumberOfSides(6);
                   f->SetTimeStep(1.0);
                   f->SetNumberOfSteps(2);
                   f->SetIntegrator(integrator);
                   f->SetMaximumNumberOfSubSteps(20000); // lambda 1e6 reaches it: counted, warned
                 },
                 r, false),
        "%s", name);
      FV_CHECK(r.Errors == 0 && r.Out->GetNumberOfCells() > 0, "%s: no flow volume", name);
      FV_CHECK(r.Count("VerticesLeftDomain") == 0, "%s: %g vertices said to leave the field", name,
        r.Count("VerticesLeftDomain"));
      FV_CHECK(r.Count("FrozenVertices") == r.Count("VerticesStalled"), "%s", name);
      if (integrator == 0)
      {
        FV_CHECK(r.Count("StabilityLimitedSubSteps") > 0 && r.Warnings > 0,
          "%s: RK4 beyond its stability limit went unreported", name);
      }
      if (r.Count("VerticesStalled") > 0)
      {
        FV_CHECK(r.Text.find("sub-step cap") != std::string::npos, "%s: no warning", name);
      }
      // Every vertex past S0 is at the sink: |x| below the tolerance scale.
      const double m = MaxNorm(r.Out, 1);
      FV_CHECK(m < 1e-4, "%s: S_1 is %g from the sink", name, m);
    }
  }
  return EXIT_SUCCESS;
}

/// A uniform field: exact positions x0 + v t, equal layer volumes.
int TestUniformField()
{
  auto field = Analytic(
    [](vtkAnalyticFlowSource* s)
    {
      s->SetFlowTypeToUniform();
      s->SetUniformVector(0.3, -0.2, 0.1);
    },
    -2.0, 2.0);
  Result r;
  FV_CHECK(Run(
             "uniform", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedCenter(0.1, 0.2, -0.1);
               f->SetSeedRadius(0.3);
               f->SetTimeStep(0.5);
               f->SetNumberOfSteps(6);
             },
             r),
    "uniform");
  const double e = MaxError(r.Out,
    [](const double* x0, double t, double* x)
    {
      x[0] = x0[0] + 0.3 * t;
      x[1] = x0[1] - 0.2 * t;
      x[2] = x0[2] + 0.1 * t;
    });
  FV_CHECK(e < 1e-13, "uniform: vertex error %g", e);
  const std::vector<double> layers = fvtest::LayerVolumes(r.Out);
  for (double v : layers)
  {
    FV_CHECK(std::abs(v / layers[0] - 1.0) < 1e-12, "uniform: layer volume %g vs %g", v, layers[0]);
  }
  FV_CHECK(r.Count("Splits") == 0 && r.Count("InvertedTets") == 0, "uniform: splits or inversions");
  return EXIT_SUCCESS;
}

/// A field that is zero everywhere: a warning, an empty output, the counts.
int TestZeroField()
{
  auto field = Analytic(
    [](vtkAnalyticFlowSource* s)
    {
      s->SetFlowTypeToUniform();
      s->SetUniformVector(0, 0, 0);
    });
  // The automatic time step has no speed to go by: an error that says so.
  Result a;
  Run(
    "zero field, automatic time step", field, [](vtkFlowVolumeFilter* f) { f->SetSeedRadius(0.2); },
    a);
  FV_CHECK(a.Errors >= 1 && a.Text.find("velocity is zero") != std::string::npos &&
      a.Out->GetNumberOfCells() == 0 && a.Out->GetNumberOfPoints() == 0,
    "zero field, automatic time step: no error naming the zero velocity");
  Result r;
  FV_CHECK(Run(
             "zero field", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedRadius(0.2);
               f->SetTimeStep(0.05);
               f->SetNumberOfSteps(20);
             },
             r),
    "zero field");
  FV_CHECK(r.Errors == 0 && r.Warnings > 0 && r.Text.find("empty") != std::string::npos,
    "zero field: no warning that the volume is empty");
  FV_CHECK(r.Out->GetNumberOfCells() == 0 && r.Out->GetNumberOfPoints() == 0,
    "zero field: partial output");
  FV_CHECK(r.Count("VelocityEvaluations") > 0, "zero field: counts lost");
  return EXIT_SUCCESS;
}

/// A line of stagnation across the seed (v = (0, 0, x)): the flow leaves
/// the seed upwards on one side, downwards on the other. Exact positions
/// (x, y, z + x t), nothing inverted.
int TestStagnationLine()
{
  auto field = Analytic(
    [](vtkAnalyticFlowSource* s)
    {
      s->SetFlowTypeToLinear();
      s->SetMatrix(0, 0, 0, 0, 0, 0, 1, 0, 0);
    });
  Result r;
  FV_CHECK(Run(
             "stagnation line", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetUseAnalyticField(1);
               f->SetAlignSeedWithFlow(0);
               f->SetSeedCenter(0, 0, 0);
               f->SetSeedNormal(0, 0, 1);
               f->SetSeedRadius(0.4);
               f->SetTimeStep(0.2);
               f->SetNumberOfSteps(5);
             },
             r, false),
    "stagnation line"); // two lobes meeting at the line: new boundary there
  const double e = MaxError(r.Out,
    [](const double* x0, double t, double* x)
    {
      x[0] = x0[0];
      x[1] = x0[1];
      x[2] = x0[2] + x0[0] * t;
    });
  FV_CHECK(e < 1e-9, "stagnation line: vertex error %g", e);
  // Seed triangles are oriented along the flow at their centroids, so the
  // half that moves down is not inverted.
  FV_CHECK(r.Count("InvertedTets") == 0 && r.Out->GetNumberOfCells() > 0,
    "stagnation line: %g inverted", r.Count("InvertedTets"));
  return EXIT_SUCCESS;
}

/// A point vortex |v| = 1/r sampled with the singular axis on grid
/// points (Inf there), the seed across the core: vertices that reach the
/// core cells stop there (flagged), the others circle at their radius.
int TestVortexCore()
{
  auto field = Sampled(
    [](const double* x, double* v)
    {
      const double r2 = x[0] * x[0] + x[1] * x[1];
      v[0] = -x[1] / r2;
      v[1] = x[0] / r2;
      v[2] = 0.2;
      if (!(r2 > 0.0))
      {
        v[0] = v[1] = std::numeric_limits<double>::infinity();
      }
    },
    33, -1.0, 1.0 / 16.0);
  Result r;
  FV_CHECK(Run(
             "vortex core", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedCenter(0.0, 0.0, -0.5);
               f->SetAlignSeedWithFlow(0);
               f->SetSeedNormal(0, 0, 1);
               f->SetSeedRadius(0.5);
               f->SetTimeStep(0.05);
               f->SetNumberOfSteps(10);
               f->SetMaximumNumberOfVertices(4000);
             },
             r),
    "vortex core");
  FV_CHECK(r.Count("VerticesInvalidVelocity") > 0, "vortex core: nothing stopped at the core");
  FV_CHECK(r.Out->GetNumberOfCells() > 0, "vortex core: empty");
  // Active vertices well away from the core keep their radius (a sampled
  // 1/r field: a few percent).
  vtkDataArray* seed = r.Out->GetPointData()->GetArray("SeedPoint");
  vtkDataArray* st = r.Out->GetPointData()->GetArray("VertexState");
  double worst = 0.0;
  for (vtkIdType i = 0; i < r.Out->GetNumberOfPoints(); ++i)
  {
    double x0[3], x[3];
    seed->GetTuple(i, x0);
    r.Out->GetPoint(i, x);
    const double r0 = std::hypot(x0[0], x0[1]);
    if (st->GetComponent(i, 0) == 0 && r0 > 0.3)
    {
      worst = std::max(worst, std::abs(std::hypot(x[0], x[1]) / r0 - 1.0));
    }
  }
  FV_CHECK(worst < 0.05, "vortex core: radius drifts by %g", worst);
  return EXIT_SUCCESS;
}

/// Grazing exit: a uniform field at 0.01 rad through the top face. Each
/// vertex stops on the face at its exact crossing time.
int TestGrazingExit()
{
  auto thin = Sampled(
    [](const double*, double* v)
    {
      v[0] = 1.0;
      v[1] = 0.0;
      v[2] = 0.01;
    },
    5, 0.0, 0.25);
  // z in [0, 1]; the seed just below the top, so its upper vertices cross
  // the face z = 1 at a 0.01 rad grazing angle within the run.
  Result g;
  FV_CHECK(Run(
             "grazing exit (thin)", thin,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedCenter(0.05, 0.5, 0.985);
               f->SetSeedRadius(0.01);
               f->SetTimeStep(0.1);
               f->SetNumberOfSteps(9);
             },
             g),
    "grazing exit (thin)");
  vtkDataArray* st = g.Out->GetPointData()->GetArray("VertexState");
  vtkDataArray* seed = g.Out->GetPointData()->GetArray("SeedPoint");
  vtkDataArray* time = g.Out->GetPointData()->GetArray("Time");
  int exits = 0;
  double worstZ = 0.0, worstT = 0.0;
  for (vtkIdType i = 0; i < g.Out->GetNumberOfPoints(); ++i)
  {
    if (st->GetComponent(i, 0) != 1)
    {
      continue;
    }
    ++exits;
    double x0[3], x[3];
    seed->GetTuple(i, x0);
    g.Out->GetPoint(i, x);
    worstZ = std::max(worstZ, std::abs(x[2] - 1.0));
    worstT = std::max(worstT, std::abs(time->GetComponent(i, 0) - (1.0 - x0[2]) / 0.01));
  }
  FV_CHECK(exits > 0, "grazing exit: no vertex left the field");
  FV_CHECK(worstZ < 1e-9 && worstT < 1e-7, "grazing exit: %g from the face, %g from the time",
    worstZ, worstT);
  return EXIT_SUCCESS;
}

/// Seed partly outside the field and a seed on the boundary face.
int TestSeedOutsideOrOnBoundary()
{
  auto field = Analytic(
    [](vtkAnalyticFlowSource* s)
    {
      s->SetFlowTypeToUniform();
      s->SetUniformVector(1.0, 0.0, 0.0);
    });
  Result r;
  FV_CHECK(Run(
             "seed partly outside", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedCenter(0.0, 0.9, 0.0);
               f->SetSeedRadius(0.3);
               f->SetTimeStep(0.1);
               f->SetNumberOfSteps(4);
             },
             r),
    "seed partly outside");
  FV_CHECK(r.Count("SeedVerticesOutside") > 0 && r.Count("SeedTrianglesOutside") > 0 &&
      r.Warnings > 0 && r.Out->GetNumberOfCells() > 0,
    "seed partly outside: not reported");
  // The seed is clipped to the field: no tet joins a point that never
  // entered it, so every point of the flow volume lies in the field's box.
  double fb[6], worst = 0.0;
  field->GetBounds(fb);
  for (vtkIdType i = 0; i < r.Out->GetNumberOfPoints(); ++i)
  {
    const double* x = r.Out->GetPoint(i);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max({ worst, fb[2 * k] - x[k], x[k] - fb[2 * k + 1] });
    }
  }
  FV_CHECK(worst <= 1e-12, "seed partly outside: a point %g outside the field", worst);
  Result b;
  FV_CHECK(Run(
             "seed on the boundary", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedCenter(-1.0, 0.0, 0.0);
               f->SetSeedRadius(0.3);
               f->SetTimeStep(0.1);
               f->SetNumberOfSteps(4);
             },
             b),
    "seed on the boundary");
  FV_CHECK(b.Errors == 0 && b.Out->GetNumberOfCells() > 0 && b.Count("FrozenVertices") == 0,
    "seed on the boundary: %g frozen", b.Count("FrozenVertices"));
  return EXIT_SUCCESS;
}

/// Chaotic stretching: ABC for many steps reaches the vertex cap with a
/// warning; the mesh stays conforming and bounded by the cap.
int TestChaoticStretching()
{
  auto field = Analytic([](vtkAnalyticFlowSource* s) { s->SetFlowTypeToABC(); }, -50.0, 50.0);
  Result r;
  const vtkIdType cap = 2000;
  const int steps = 40;
  FV_CHECK(Run(
             "ABC to the vertex cap", field,
             [&](vtkFlowVolumeFilter* f)
             {
               f->SetUseAnalyticField(1);
               f->SetSeedCenter(0.1, 0.2, 0.3);
               f->SetSeedRadius(0.3);
               f->SetTimeStep(0.1);
               f->SetNumberOfSteps(steps);
               f->SetMaximumNumberOfVertices(cap);
             },
             r),
    "ABC");
  FV_CHECK(r.Count("SplitsRefusedByCap") > 0 && r.Text.find("vertex cap") != std::string::npos,
    "ABC: the cap was not reached or not reported");
  FV_CHECK(r.Out->GetNumberOfPoints() <= static_cast<vtkIdType>(cap) * (steps + 1) &&
      r.Out->GetNumberOfCells() <= static_cast<vtkIdType>(6) * 2 * cap * steps,
    "ABC: %lld points, %lld tets beyond the cap's bound",
    static_cast<long long>(r.Out->GetNumberOfPoints()),
    static_cast<long long>(r.Out->GetNumberOfCells()));
  return EXIT_SUCCESS;
}

/// Degenerate seeds (Source): collinear points, repeated points, a
/// non-planar quad; and a huge NumberOfSides.
int TestDegenerateSeeds()
{
  auto field = Analytic(
    [](vtkAnalyticFlowSource* s)
    {
      s->SetFlowTypeToUniform();
      s->SetUniformVector(0.0, 0.0, 1.0);
    });
  auto polygon = [](std::initializer_list<std::array<double, 3>> pts)
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> p;
    vtkNew<vtkCellArray> c;
    c->InsertNextCell(static_cast<int>(pts.size()));
    for (const auto& x : pts)
    {
      c->InsertCellPoint(p->InsertNextPoint(x.data()));
    }
    pd->SetPoints(p);
    pd->SetPolys(c);
    return pd;
  };
  auto withSource = [&](vtkPolyData* pd)
  {
    return [pd](vtkFlowVolumeFilter* f)
    {
      f->SetSeedTypeToSource();
      f->SetSourceData(pd);
      f->SetTimeStep(0.1);
      f->SetNumberOfSteps(3);
    };
  };
  Result r;
  auto collinear = polygon({ { -0.2, 0, 0 }, { 0, 0, 0 }, { 0.2, 0, 0 }, { 0.4, 0, 0 } });
  Run("collinear seed", field, withSource(collinear), r);
  FV_CHECK(r.Errors > 0 && r.Out->GetNumberOfCells() == 0, "collinear seed: no error");
  auto repeated =
    polygon({ { 0, 0, 0 }, { 0, 0, 0 }, { 0.2, 0, 0 }, { 0.2, 0, 0 }, { 0, 0.2, 0 } });
  Run("repeated points", field, withSource(repeated), r);
  FV_CHECK(r.Errors == 0 && r.Out->GetNumberOfCells() > 0, "repeated points: no flow volume");
  auto skew = polygon({ { 0, 0, 0 }, { 0.3, 0, 0.05 }, { 0.3, 0.3, 0 }, { 0, 0.3, 0.05 } });
  FV_CHECK(Run("non-planar quad", field, withSource(skew), r), "non-planar quad");
  FV_CHECK(r.Errors == 0 && r.Out->GetNumberOfCells() > 0 && r.Count("InvertedTets") == 0,
    "non-planar quad");
  Result h;
  FV_CHECK(Run(
             "huge NumberOfSides", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedRadius(0.3);
               f->SetNumberOfSides(15000);
               f->SetNumberOfSteps(2);
             },
             h),
    "huge n");
  FV_CHECK(
    h.Warnings > 0 && h.Out->GetNumberOfCells() > 0 && h.Out->GetNumberOfPoints() <= 3 * 20000,
    "huge n: %lld points", static_cast<long long>(h.Out->GetNumberOfPoints()));
  Run(
    "NumberOfSides above the vertex cap", field,
    [](vtkFlowVolumeFilter* f) { f->SetNumberOfSides(50000); }, h);
  FV_CHECK(h.Errors > 0 && h.Out->GetNumberOfCells() == 0, "n above the cap: no error");
  return EXIT_SUCCESS;
}

/// Huge coordinates and tiny scales: solid-body rotation about an axis
/// at a 1e6 offset, and the same flow shrunk by 1e-6, match the unshifted
/// run's relative accuracy.
int TestHugeAndTinyScales()
{
  double rel[3] = { 0, 0, 0 };
  const double offsets[3] = { 0.0, 1e6, 0.0 };
  const double scales[3] = { 1.0, 1.0, 1e-6 };
  for (int c = 0; c < 3; ++c)
  {
    const double o = offsets[c], s = scales[c];
    // Rotation about (o, o, *): linear, so trilinear sampling is exact.
    auto field = Sampled(
      [o](const double* x, double* v)
      {
        v[0] = -(x[1] - o);
        v[1] = x[0] - o;
        v[2] = 0.0;
      },
      9, o - 2.0 * s, 0.5 * s);
    Result r;
    char name[64];
    std::snprintf(name, sizeof(name), "rotation offset %g scale %g", o, s);
    FV_CHECK(Run(
               name, field,
               [&](vtkFlowVolumeFilter* f)
               {
                 f->SetSeedCenter(o + 1.0 * s, o, o);
                 f->SetSeedRadius(0.3 * s);
                 f->SetTimeStep(0.2);
                 f->SetNumberOfSteps(10);
                 f->SetRefinement(0);
               },
               r),
      "%s", name);
    const double e = MaxError(r.Out,
      [o](const double* x0, double t, double* x)
      {
        const double ct = std::cos(t), st = std::sin(t);
        x[0] = o + ct * (x0[0] - o) - st * (x0[1] - o);
        x[1] = o + st * (x0[0] - o) + ct * (x0[1] - o);
        x[2] = x0[2];
      });
    rel[c] = e / (0.3 * s);
    std::printf("  relative vertex error %.3g\n", rel[c]);
  }
  FV_CHECK(rel[1] < 10.0 * rel[0] + 1e-9, "1e6 offset: relative error %g vs %g", rel[1], rel[0]);
  FV_CHECK(rel[2] < 10.0 * rel[0] + 1e-12, "1e-6 scale: relative error %g vs %g", rel[2], rel[0]);
  return EXIT_SUCCESS;
}

/// A small seed under a loose tolerance is small, not collapsed: the
/// collapse scale (10x the absolute tolerance, 0.07 here) is capped at
/// 1e-3 of the seed's edge, so nothing is dropped.
int TestSmallSeedLooseTolerance()
{
  auto field = Analytic([](vtkAnalyticFlowSource* s) { s->SetFlowTypeToRotation(); }, -2.0, 2.0);
  Result r;
  FV_CHECK(Run(
             "small seed, loose tolerance", field,
             [](vtkFlowVolumeFilter* f)
             {
               f->SetSeedCenter(1.0, 0.0, 0.0);
               f->SetSeedRadius(0.01);
               f->SetNumberOfSides(64);
               f->SetTimeStep(0.1);
               f->SetNumberOfSteps(10);
               f->SetAbsoluteTolerance(1e-2);
               f->SetRelativeTolerance(1e-2);
             },
             r),
    "small seed");
  FV_CHECK(r.Out->GetNumberOfCells() > 0 && r.Count("DroppedTets") == 0,
    "small seed, loose tolerance: %g tets dropped", r.Count("DroppedTets"));
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeStability(int, char*[])
{
  for (auto test : { TestStiffSink, TestUniformField, TestZeroField, TestStagnationLine,
         TestVortexCore, TestGrazingExit, TestSeedOutsideOrOnBoundary, TestChaoticStretching,
         TestDegenerateSeeds, TestHugeAndTinyScales, TestSmallSeedLooseTolerance })
  {
    if (test() != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  std::printf("OK\n");
  return EXIT_SUCCESS;
}
