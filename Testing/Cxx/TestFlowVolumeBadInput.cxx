// SPDX-License-Identifier: BSD-3-Clause
// Bad input, one case each: a clear error (or warning), an empty output, no crash.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkCallbackCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> Field(double value, bool withVectors = true, int components = 3)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(5, 5, 5);
  img->SetSpacing(0.25, 0.25, 0.25);
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(components);
  v->SetNumberOfTuples(img->GetNumberOfPoints());
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i)
  {
    for (int k = 0; k < components; ++k)
    {
      v->SetComponent(i, k, k == 0 ? value : 0.0);
    }
  }
  vtkNew<vtkDoubleArray> s;
  s->SetName("Pressure");
  s->SetNumberOfTuples(img->GetNumberOfPoints());
  s->Fill(1.0);
  img->GetPointData()->AddArray(s);
  if (withVectors)
  {
    if (components == 3)
    {
      img->GetPointData()->SetVectors(v);
    }
    else
    {
      img->GetPointData()->AddArray(v);
    }
  }
  return img;
}

/// Run a configured filter; expect errors (or only warnings) and the given cells.
int Expect(const char* name, vtkImageData* field,
  const std::function<void(vtkFlowVolumeFilter*)>& setup, bool error, bool emptyOutput)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->GetExecutive(); // so the executive's errors reach the observer too
  obs->Watch(fv->GetExecutive());
  fv->SetInputData(field);
  fv->SetSeedCenter(0.5, 0.5, 0.5);
  fv->SetSeedRadius(0.1);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(5);
  setup(fv);
  fv->Update();
  vtkUnstructuredGrid* out = fv->GetOutput();
  std::printf("%s: %d errors, %d warnings, %lld cells: %s\n", name, obs->Errors, obs->Warnings,
    static_cast<long long>(out->GetNumberOfCells()), obs->Text.c_str());
  FV_CHECK(error ? obs->Errors > 0 : (obs->Errors == 0 && obs->Warnings > 0), "%s", name);
  FV_CHECK(emptyOutput ? out->GetNumberOfCells() == 0 && out->GetNumberOfPoints() == 0
                       : out->GetNumberOfCells() > 0,
    "%s: %lld cells", name, static_cast<long long>(out->GetNumberOfCells()));
  // Nothing non-finite in any output array.
  for (vtkFieldData* fd : { static_cast<vtkFieldData*>(out->GetPointData()),
         static_cast<vtkFieldData*>(out->GetCellData()) })
  {
    for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* arr = fd->GetArray(a);
      for (vtkIdType i = 0; arr && i < arr->GetNumberOfValues(); ++i)
      {
        FV_CHECK(std::isfinite(arr->GetComponent(i / arr->GetNumberOfComponents(),
                   static_cast<int>(i % arr->GetNumberOfComponents()))),
          "%s: non-finite value in %s", name, arr->GetName());
      }
    }
  }
  if (out->GetNumberOfPoints() > 0)
  {
    double b[6];
    out->GetBounds(b);
    for (double x : b)
    {
      FV_CHECK(std::isfinite(x), "%s: non-finite point", name);
    }
  }
  return EXIT_SUCCESS;
}

/// A good run warns about nothing: re-checked strictly.
int TestCleanRun(vtkImageData* good)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputData(good);
  fv->SetSeedCenter(0.5, 0.5, 0.5);
  fv->SetSeedRadius(0.1);
  fv->SetTimeStep(0.05);
  fv->SetNumberOfSteps(3);
  fv->Update();
  FV_CHECK(obs->Errors == 0 && obs->Warnings == 0 && fv->GetOutput()->GetNumberOfCells() > 0,
    "clean run: %s", obs->Text.c_str());
  return EXIT_SUCCESS;
}

/// One bad-input case for Expect: its name, field and settings, and what is
/// expected (an error, else only warnings; an empty output, else cells).
struct BadCase
{
  const char* Name;
  vtkSmartPointer<vtkImageData> Field;
  std::function<void(vtkFlowVolumeFilter*)> Setup;
  bool Error;
  bool EmptyOutput;
};

/// Bad fields and settings beside the good field: each an error and an empty output.
std::vector<BadCase> BadCases(vtkImageData* good)
{
  auto none = [](vtkFlowVolumeFilter*) {};
  return {
    { "no vector array", Field(1.0, false), none, true, true },
    { "wrong vector array (1 component)", good,
      [](vtkFlowVolumeFilter* f)
      { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Pressure"); },
      true, true },
    { "wrong vector array (2 components)", Field(1.0, true, 2),
      [](vtkFlowVolumeFilter* f)
      { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity"); },
      true, true },
    { "array name that does not exist", good,
      [](vtkFlowVolumeFilter* f)
      { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Nope"); },
      true, true },
    { "seed outside the field", good, [](vtkFlowVolumeFilter* f) { f->SetSeedCenter(5, 5, 5); },
      true, true },
    { "empty seed source", good,
      [](vtkFlowVolumeFilter* f)
      {
        vtkNew<vtkPolyData> empty;
        f->SetSourceData(empty);
        f->SetSeedTypeToSource();
      },
      true, true },
    { "seed source not connected", good, [](vtkFlowVolumeFilter* f) { f->SetSeedTypeToSource(); },
      true, true },
    { "negative radius", good, [](vtkFlowVolumeFilter* f) { f->SetSeedRadius(-0.1); }, true, true },
    { "NaN radius", good,
      [](vtkFlowVolumeFilter* f) { f->SetSeedRadius(std::numeric_limits<double>::quiet_NaN()); },
      true, true },
    { "two sides", good, [](vtkFlowVolumeFilter* f) { f->SetNumberOfSides(2); }, true, true },
    { "dt = NaN", good, [](vtkFlowVolumeFilter* f) { f->SetTimeStep(std::nan("")); }, true, true },
    { "step fraction 0", good, [](vtkFlowVolumeFilter* f) { f->SetStepFraction(0.0); }, true,
      true },
    { "step fraction > 1", good, [](vtkFlowVolumeFilter* f) { f->SetStepFraction(2.0); }, true,
      true },
    { "negative tet budget", good, [](vtkFlowVolumeFilter* f) { f->SetMaximumNumberOfTets(-1); },
      true, true },
    { "dt < 0", good, [](vtkFlowVolumeFilter* f) { f->SetTimeStep(-0.1); }, true, true },
    { "minimum step above maximum", good,
      [](vtkFlowVolumeFilter* f)
      {
        f->SetMinimumStepSize(0.5);
        f->SetMaximumStepSize(0.2);
      },
      true, true },
    { "dt below the resolution of time (streak from t = 1e8, dt = 1e-9)", good,
      [](vtkFlowVolumeFilter* f)
      {
        f->SetVolumeType(vtkFlowVolumeFilter::STREAK_VOLUME);
        f->SetStartTime(1e8);
        f->SetTimeStep(1e-9);
        f->SetNumberOfSteps(5);
      },
      true, true },
    { "N < 0", good, [](vtkFlowVolumeFilter* f) { f->SetNumberOfSteps(-3); }, true, true },
    { "zero normal, no alignment", good,
      [](vtkFlowVolumeFilter* f)
      {
        f->AlignSeedWithFlowOff();
        f->SetSeedNormal(0, 0, 0);
      },
      true, true },
    { "all vectors NaN", Field(std::numeric_limits<double>::quiet_NaN()), none, true, true },
    { "all vectors Inf", Field(std::numeric_limits<double>::infinity()), none, true, true },
  };
}

/// Part of the field NaN: a warning, vertices stop where they meet it,
/// nothing non-finite in the output.
int TestPartialNaN()
{
  auto partial = Field(1.0);
  vtkDataArray* v = partial->GetPointData()->GetVectors();
  for (vtkIdType i = 0; i < partial->GetNumberOfPoints(); ++i)
  {
    double x[3];
    partial->GetPoint(i, x);
    if (x[0] >= 0.75)
    {
      v->SetComponent(i, 1, std::numeric_limits<double>::quiet_NaN());
    }
  }
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputData(partial);
  fv->SetSeedCenter(0.3, 0.5, 0.5);
  fv->SetSeedRadius(0.1);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(8);
  fv->ComputeSeedPointsOn();
  fv->Update();
  vtkUnstructuredGrid* out = fv->GetOutput();
  const double frozen = fvtest::Count(out, "VerticesInvalidVelocity");
  const std::string conf = fvtest::CheckConformity(out, 8, true);
  FV_CHECK(conf.empty(), "partial NaN: %s", conf.c_str());
  std::printf("partial NaN: %d warnings, %lld cells, %g vertices stopped at NaN\n", obs->Warnings,
    static_cast<long long>(out->GetNumberOfCells()), frozen);
  FV_CHECK(obs->Errors == 0 && obs->Warnings > 0, "partial NaN: errors %d", obs->Errors);
  FV_CHECK(out->GetNumberOfCells() > 0 && frozen > 0, "partial NaN: nothing stopped");
  // Every vertex stops at the patch, none by the sub-step cap.
  vtkIdType seedVertices = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    seedVertices += out->GetPointData()->GetArray("StepIndex")->GetComponent(i, 0) == 0;
  }
  FV_CHECK(frozen == seedVertices && fvtest::Count(out, "VerticesStalled") == 0,
    "partial NaN: %g of %lld stopped at NaN, %g stalled", frozen,
    static_cast<long long>(seedVertices), fvtest::Count(out, "VerticesStalled"));
  double b[6];
  out->GetBounds(b);
  // The patch starts at the cell whose far corner is NaN: x = 0.5.
  FV_CHECK(std::isfinite(b[1]) && b[1] <= 0.5 + 1e-9, "partial NaN: xmax %g", b[1]);
  return EXIT_SUCCESS;
}

/// ClampSeedToBounds: the same outside centre is moved onto the field's
/// bounding box; output 1 is the seed used.
int TestClampedSeed(vtkImageData* good)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputData(good);
  fv->SetSeedCenter(0.5, 0.5, 5.0);
  fv->SetSeedRadius(0.1);
  fv->SetTimeStep(0.05);
  fv->SetNumberOfSteps(3);
  fv->ClampSeedToBoundsOn();
  fv->Update();
  vtkPolyData* used = vtkPolyData::SafeDownCast(fv->GetOutputDataObject(1));
  double c[3] = { 0, 0, 0 };
  if (used && used->GetNumberOfPoints() > 0)
  {
    used->GetPoint(0, c);
  }
  std::printf("clamped seed: centre %g %g %g, %lld seed triangles, %lld tets, %d errors\n", c[0],
    c[1], c[2], used ? static_cast<long long>(used->GetNumberOfPolys()) : -1LL,
    static_cast<long long>(fv->GetOutput()->GetNumberOfCells()), obs->Errors);
  FV_CHECK(obs->Errors == 0 && fv->GetOutput()->GetNumberOfCells() > 0, "clamped seed: no output");
  FV_CHECK(used && used->GetNumberOfPolys() > 0 && std::abs(c[2] - 1.0) < 1e-12,
    "clamped seed: centre z %g", c[2]);
  return EXIT_SUCCESS;
}

/// Zero velocity at the seed centre (on the axis of a rotation): a warning,
/// and the given normal is used.
int TestZeroVelocityAtCentre()
{
  vtkNew<vtkAnalyticFlowSource> rot;
  rot->SetFlowTypeToRotation();
  rot->SetModelBounds(-1, 1, -1, 1, -1, 1);
  rot->SetDimensions(5, 5, 5);
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputConnection(rot->GetOutputPort());
  fv->SetSeedCenter(0, 0, 0);
  fv->SetSeedNormal(1, 0, 0);
  fv->SetSeedRadius(0.2);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(3);
  fv->Update();
  double n[3];
  fv->GetOutput()->GetFieldData()->GetArray("SeedNormal")->GetTuple(0, n);
  std::printf("zero velocity at the centre: %d warnings (%s), normal %g %g %g\n", obs->Warnings,
    obs->Text.c_str(), n[0], n[1], n[2]);
  FV_CHECK(obs->Errors == 0 && obs->Warnings == 1, "zero velocity: %d warnings", obs->Warnings);
  FV_CHECK(n[0] == 1.0 && n[1] == 0.0 && n[2] == 0.0, "normal not the given one");
  FV_CHECK(fv->GetOutput()->GetNumberOfCells() > 0, "zero velocity: no output");
  return EXIT_SUCCESS;
}

/// The vertex cap: refinement stops with a warning, the mesh stays valid.
int TestVertexCap()
{
  vtkNew<vtkAnalyticFlowSource> tornado;
  tornado->SetDimensions(32, 32, 32);
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputConnection(tornado->GetOutputPort());
  fv->SetSeedCenter(0.45, 0.6, 0.05);
  fv->SetSeedRadius(0.04);
  fv->SetTimeStep(0.06);
  fv->SetNumberOfSteps(30);
  fv->SetMaximumNumberOfVertices(400);
  fv->ComputeSeedPointsOn();
  fv->Update();
  vtkUnstructuredGrid* out = fv->GetOutput();
  vtkDataArray* step = out->GetPointData()->GetArray("StepIndex");
  vtkIdType largest = 0;
  std::vector<vtkIdType> perStep(31, 0);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    largest = std::max(largest, ++perStep[static_cast<int>(step->GetComponent(i, 0))]);
  }
  std::printf("vertex cap 400: %d warnings, %g splits refused, largest surface %lld vertices, "
              "%lld tets\n",
    obs->Warnings, fvtest::Count(out, "SplitsRefusedByCap"), static_cast<long long>(largest),
    static_cast<long long>(out->GetNumberOfCells()));
  FV_CHECK(obs->Errors == 0 && obs->Warnings >= 1, "cap: no warning");
  FV_CHECK(fvtest::Count(out, "SplitsRefusedByCap") > 0, "cap: not reached");
  FV_CHECK(largest <= 400, "cap: a surface has %lld vertices", static_cast<long long>(largest));
  const std::string conf = fvtest::CheckFilterConformity(fv.GetPointer(), 30, false);
  FV_CHECK(conf.empty(), "cap: %s", conf.c_str());
  return EXIT_SUCCESS;
}

/// Abort from a progress observer: an empty output, no partial volume.
int TestAbort()
{
  vtkNew<vtkAnalyticFlowSource> tornado;
  tornado->SetDimensions(16, 16, 16);
  vtkNew<vtkFlowVolumeFilter> fv;
  fv->SetInputConnection(tornado->GetOutputPort());
  fv->SetSeedCenter(0.35, 0.45, 0.4);
  fv->SetSeedRadius(0.04);
  fv->SetNumberOfSteps(50);
  int calls = 0;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&calls);
  cb->SetCallback(
    [](vtkObject* caller, unsigned long, void* cd, void* data)
    {
      int& n = *static_cast<int*>(cd);
      if (++n == 10)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
      (void)data;
    });
  fv->AddObserver(vtkCommand::ProgressEvent, cb);
  fv->Update();
  std::printf("abort: %d progress events, %lld cells\n", calls,
    static_cast<long long>(fv->GetOutput()->GetNumberOfCells()));
  FV_CHECK(calls >= 10 && calls < 50, "progress events %d", calls);
  FV_CHECK(fv->GetOutput()->GetNumberOfCells() == 0 && fv->GetOutput()->GetNumberOfPoints() == 0,
    "abort left a partial output");
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeBadInput(int, char*[])
{
  auto good = Field(1.0);
  if (TestCleanRun(good) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  int rc = EXIT_SUCCESS;
  for (const BadCase& c : BadCases(good))
  {
    if (Expect(c.Name, c.Field, c.Setup, c.Error, c.EmptyOutput) != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  const std::function<int()> tests[] = { TestPartialNaN, [&] { return TestClampedSeed(good); },
    TestZeroVelocityAtCentre, TestVertexCap, TestAbort };
  for (const auto& test : tests)
  {
    if (test() != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return rc;
}
