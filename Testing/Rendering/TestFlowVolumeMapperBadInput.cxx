// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkFlowVolumeMapper: an empty grid (also after a good one:
// nothing stale), only non-tetrahedral cells, a point id of 1e9, a grid of
// degenerate tets: each an error or warning (silence for the empty grid),
// no crash, nothing drawn. Point ids out of range, a 3-id tetra, mixed cell
// types, NaN/Inf points among good cells: one warning, the bad cells not
// drawn, the image exactly that of the good cells. Tau 1e39 and +Inf:
// opaque smoke, one warning. Host memory running out (MaximumHostBytes): an
// error, nothing drawn, smaller data then drawn. NaN and out-of-range
// floating properties: refused or clamped, naming the property.
#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCommand.h>
#include <vtkHexahedron.h>
#include <vtkIdList.h>
#include <vtkPoints.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
/// The window, the mapper watched by a message counter, and the good input
/// (a tornado flow volume) every case starts from or comes back to.
struct Scene
{
  vtkSmartPointer<vtkUnstructuredGrid> Good = fvrtest::TornadoVolume(10);
  vtkNew<vtkFlowVolumeMapper> Mapper;
  vtkNew<fvtest::Messages> Counter;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  /// Shared by the empty-grid cases (the same object each time).
  vtkNew<vtkUnstructuredGrid> Empty;
  /// Every grid given to the mapper stays alive to the end of the test, as
  /// when it was one function (the mapper knows its last upload by pointer).
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> Inputs;
  int Result = EXIT_SUCCESS;

  vtkUnstructuredGrid* Keep(vtkSmartPointer<vtkUnstructuredGrid> grid)
  {
    this->Inputs.push_back(grid);
    return grid;
  }

  void Fail() { this->Result = EXIT_FAILURE; }

  /// Runs setup and renders: nothing must be drawn, with an error and a
  /// warning exactly as expected.
  void Expect(const char* name, const std::function<void()>& setup, bool error, bool warning)
  {
    vtkRenderWindow* rw = this->Window;
    fvtest::Messages* counter = this->Counter;
    counter->Errors = counter->Warnings = 0;
    setup();
    rw->Render();
    const bool blank = fvrtest::Blank(rw);
    std::printf("%s: %d errors, %d warnings, %s\n", name, counter->Errors, counter->Warnings,
      blank ? "nothing drawn" : "DRAWN");
    if (!blank || (error && counter->Errors == 0) || (warning && counter->Warnings == 0) ||
      (!error && counter->Errors) || (!warning && counter->Warnings))
    {
      std::printf("FAILED: %s\n", name);
      this->Fail();
    }
  }

  /// Renders bad: one warning, no error, and exactly the reference image.
  void SameAs(const char* name, vtkUnstructuredGrid* bad, vtkUnsignedCharArray* reference)
  {
    vtkRenderWindow* rw = this->Window;
    fvtest::Messages* counter = this->Counter;
    counter->Errors = counter->Warnings = 0;
    this->Mapper->SetInputData(bad);
    rw->Render();
    auto img = fvrtest::Pixels(rw);
    long diff = 0;
    for (vtkIdType i = 0; i < img->GetNumberOfValues(); ++i)
    {
      diff += img->GetValue(i) != reference->GetValue(i);
    }
    std::printf("%s: %d errors, %d warnings (\"%s\"), %ld values differ from the reference\n", name,
      counter->Errors, counter->Warnings, counter->Text.c_str(), diff);
    if (diff || counter->Errors || counter->Warnings != 1 || fvrtest::Blank(rw))
    {
      std::printf("FAILED: %s\n", name);
      this->Fail();
    }
  }

  /// The good grid with cells (or changes) added by add.
  vtkUnstructuredGrid* WithExtra(const std::function<void(vtkUnstructuredGrid*)>& add)
  {
    auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
    g->DeepCopy(this->Good);
    add(g);
    return this->Keep(g);
  }

  /// Renders the good input.
  void DrawGood()
  {
    this->Mapper->SetInputData(this->Good);
    this->Window->Render();
  }
};

/// An empty grid draws nothing, silently, also after a good one (nothing stale).
void EmptyGrid(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  s.Expect(
    "empty grid", [&] { mapper->SetInputData(s.Empty); }, false, false);
  // Nothing stale: good input drawn, then an empty grid draws nothing.
  s.DrawGood();
  s.Expect(
    "empty grid after a good one", [&] { mapper->SetInputData(s.Empty); }, false, false);
}

/// One hexahedron.
vtkSmartPointer<vtkUnstructuredGrid> OneHexahedron()
{
  auto hexes = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> p;
  for (int k = 0; k < 8; ++k)
  {
    p->InsertNextPoint(0.5 + 0.1 * (k & 1), 0.5 + 0.1 * ((k >> 1) & 1), 0.1 * (k >> 2));
  }
  hexes->SetPoints(p);
  const vtkIdType ids[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
  hexes->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  return hexes;
}

/// Only non-tetrahedral cells: an error each time, also after an empty grid.
void NonTetrahedralCells(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkUnstructuredGrid* hexes = s.Keep(OneHexahedron());
  s.DrawGood();
  s.Expect(
    "only non-tetrahedral cells", [&] { mapper->SetInputData(hexes); }, true, false);
  // An empty input leaves nothing behind: the same bad input after it (same
  // message) is refused again with its error, not silenced as a repeat.
  s.Expect(
    "empty grid after bad input", [&] { mapper->SetInputData(s.Empty); }, false, false);
  s.Expect(
    "the same non-tetrahedral cells again", [&] { mapper->SetInputData(hexes); }, true, false);
}

/// One tet whose point id is 1e9 in a 4-point grid: an error, nothing drawn.
void FarPointId(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkUnstructuredGrid* farId = s.Keep(vtkSmartPointer<vtkUnstructuredGrid>::New());
  {
    vtkNew<vtkPoints> p;
    p->InsertNextPoint(0.5, 0.5, 0);
    p->InsertNextPoint(0.6, 0.5, 0);
    p->InsertNextPoint(0.5, 0.6, 0);
    p->InsertNextPoint(0.5, 0.5, 0.1);
    farId->SetPoints(p);
    const vtkIdType ids[4] = { 0, 1, 2, 1000000000 };
    farId->InsertNextCell(VTK_TETRA, 4, ids);
  }
  s.Expect(
    "point id 1e9 in a 4-point grid", [&] { mapper->SetInputData(farId); }, true, false);
}

/// All tets degenerate (coplanar points): says so, not "out of GPU memory".
void AllDegenerate(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkUnstructuredGrid* flat = s.Keep(vtkSmartPointer<vtkUnstructuredGrid>::New());
  {
    vtkNew<vtkPoints> p;
    for (int k = 0; k < 5; ++k)
    {
      p->InsertNextPoint(0.5 + 0.1 * (k & 1), 0.5 + 0.1 * (k >> 1), 0.0);
    }
    flat->SetPoints(p);
    const vtkIdType a[4] = { 0, 1, 2, 3 }, b[4] = { 1, 2, 3, 4 };
    flat->InsertNextCell(VTK_TETRA, 4, a);
    flat->InsertNextCell(VTK_TETRA, 4, b);
  }
  s.Expect(
    "all tets degenerate", [&] { mapper->SetInputData(flat); }, false, true);
  if (s.Counter->Text.find("all 2 tetrahedra are degenerate") == std::string::npos ||
    s.Counter->Text.find("GPU") != std::string::npos)
  {
    std::printf("FAILED: the degenerate grid's message is \"%s\"\n", s.Counter->Text.c_str());
    s.Fail();
  }
}

/// Bad cells among good ones (point ids out of range, a 3-id tetra, other
/// cell types): a warning, the bad cells not drawn, the rest exactly as
/// without them (same points, same tets in the same order).
void BadCellsAmongGood(Scene& s)
{
  s.DrawGood();
  auto goodImage = fvrtest::Pixels(s.Window);
  const vtkIdType n = s.Good->GetNumberOfPoints();
  auto outOfRange = s.WithExtra(
    [&](vtkUnstructuredGrid* g)
    {
      const vtkIdType a[4] = { 0, 1, 2, 1000000000 }, b[4] = { 0, 1, 2, -5 }, c[4] = { 0, 1, 2, n };
      g->InsertNextCell(VTK_TETRA, 4, a);
      g->InsertNextCell(VTK_TETRA, 4, b);
      g->InsertNextCell(VTK_TETRA, 4, c);
    });
  s.SameAs("point ids out of range", outOfRange, goodImage);
  auto threeIds = s.WithExtra(
    [&](vtkUnstructuredGrid* g)
    {
      const vtkIdType a[3] = { 0, 1, 2 };
      g->InsertNextCell(VTK_TETRA, 3, a);
    });
  s.SameAs("a VTK_TETRA with 3 point ids", threeIds, goodImage);
  auto mixed = s.WithExtra(
    [&](vtkUnstructuredGrid* g)
    {
      const vtkIdType hex[8] = { 0, 1, 2, 3, 4, 5, 6, 7 }, tri[3] = { 0, 1, 2 }, v[1] = { 0 };
      g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
      g->InsertNextCell(VTK_TRIANGLE, 3, tri);
      g->InsertNextCell(VTK_VERTEX, 1, v);
    });
  s.SameAs("mixed cell types", mixed, goodImage);
  if (s.Counter->Text.find("3 not VTK_TETRA") == std::string::npos)
  {
    std::printf("FAILED: the mixed grid's message should count 3 non-tetrahedral cells\n");
    s.Fail();
  }
}

/// A NaN and an Inf point: the tets using them are dropped; the reference is
/// the grid without them.
void NonFinitePoints(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  auto nan = s.WithExtra([](vtkUnstructuredGrid*) {});
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  nan->GetPoints()->SetPoint(7, 0, std::numeric_limits<double>::infinity(), 0);
  vtkUnstructuredGrid* without = s.Keep(vtkSmartPointer<vtkUnstructuredGrid>::New());
  without->SetPoints(nan->GetPoints());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nan->GetNumberOfCells(); ++c)
  {
    nan->GetCellPoints(c, ids);
    bool uses = false;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      uses = uses || ids->GetId(k) == 3 || ids->GetId(k) == 7;
    }
    if (!uses)
    {
      without->InsertNextCell(nan->GetCellType(c), ids);
    }
  }
  mapper->SetInputData(without);
  s.Window->Render();
  auto reference = fvrtest::Pixels(s.Window);
  std::printf("NaN points: reference %lld tets uploaded; %lld of %lld cells use them\n",
    static_cast<long long>(mapper->GetNumberOfUploadedTets()),
    static_cast<long long>(nan->GetNumberOfCells() - without->GetNumberOfCells()),
    static_cast<long long>(nan->GetNumberOfCells()));
  s.SameAs("NaN and Inf points", nan, reference);
}

/// Tau above the float range: fully opaque smoke (clamped, one warning),
/// the same image as a large finite tau but for the thinnest silhouette
/// pixels, and every drawn pixel the smoke colour.
void TauAboveFloatRange(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkRenderWindow* rw = s.Window;
  fvtest::Messages* counter = s.Counter;
  mapper->SetInputData(s.Good);
  mapper->SetTau(1e6);
  rw->Render();
  auto big = fvrtest::Pixels(rw);
  for (double tau : { 1e39, std::numeric_limits<double>::infinity() })
  {
    counter->Errors = counter->Warnings = 0;
    mapper->SetTau(tau);
    rw->Render();
    rw->Render();
    auto huge = fvrtest::Pixels(rw);
    long diff = 0, lit = 0, notOpaque = 0;
    for (vtkIdType i = 0; i < huge->GetNumberOfValues(); ++i)
    {
      diff += huge->GetValue(i) != big->GetValue(i);
      lit += huge->GetValue(i) != 0;
      notOpaque += huge->GetValue(i) != 0 && huge->GetValue(i) != 255;
    }
    std::printf("Tau %g: %d warnings (\"%s\"), %ld lit values, %ld not opaque, %ld differ from "
                "Tau 1e6\n",
      tau, counter->Warnings, counter->Text.c_str(), lit, notOpaque, diff);
    if (counter->Warnings != 1 || counter->Errors || lit == 0 || notOpaque || diff > lit / 100)
    {
      std::printf("FAILED: Tau %g should give opaque smoke with one warning\n", tau);
      s.Fail();
    }
  }
  mapper->SetTau(20.0);
}

/// Host memory running out (simulated with MaximumHostBytes): an error
/// naming the bytes, nothing drawn; smaller data under the same limit draws.
void OutOfHostMemory(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  vtkRenderWindow* rw = s.Window;
  fvtest::Messages* counter = s.Counter;
  vtkUnstructuredGrid* small = s.Keep(fvrtest::TornadoVolume(2));
  const vtkIdType limit = vtkFlowVolumeMapper::EstimateHostBytes(
    small->GetNumberOfPoints(), small->GetNumberOfCells(), vtkFlowVolumeMapper::EXACT, false);
  s.Expect(
    "out of host memory",
    [&]
    {
      mapper->SetInputData(s.Good);
      mapper->SetMaximumHostBytes(limit);
    },
    true, false);
  if (counter->Text.find("out of host memory") == std::string::npos ||
    counter->Text.find("bytes") == std::string::npos)
  {
    std::printf("FAILED: the message is \"%s\"\n", counter->Text.c_str());
    s.Fail();
  }
  counter->Errors = counter->Warnings = 0;
  mapper->SetInputData(small);
  rw->Render();
  std::printf("smaller data under the limit of %lld bytes: %s, peak %lld bytes\n",
    static_cast<long long>(limit), fvrtest::Blank(rw) ? "nothing drawn" : "drawn",
    static_cast<long long>(mapper->GetLastHostPeakBytes()));
  if (fvrtest::Blank(rw) || counter->Errors || mapper->GetLastHostPeakBytes() > limit)
  {
    std::printf("FAILED: smaller data not drawn under the limit\n");
    s.Fail();
  }
  mapper->SetMaximumHostBytes(0);
  mapper->SetInputData(s.Good);
}

/// Floating properties: NaN refused (the value stays), out of range clamped,
/// each with a message naming the property.
void RefusedProperties(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  fvtest::Messages* counter = s.Counter;
  auto refused = [&](const char* name, const std::function<void()>& set, bool error)
  {
    counter->Errors = counter->Warnings = 0;
    counter->Text.clear();
    set();
    const bool named = counter->Text.find(name) != std::string::npos;
    if ((error ? counter->Errors : counter->Warnings) != 1 || !named)
    {
      std::printf("FAILED: %s: %d errors, %d warnings, \"%s\"\n", name, counter->Errors,
        counter->Warnings, counter->Text.c_str());
      s.Fail();
    }
  };
  const double nanValue = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  refused(
    "Tau", [&] { mapper->SetTau(nanValue); }, true);
  refused(
    "SmokeColor", [&] { mapper->SetSmokeColor(nanValue, 1, 1); }, true);
  refused(
    "SmokeColor", [&] { mapper->SetSmokeColor(2, 1, 1); }, false);
  refused(
    "PuffPeriod", [&] { mapper->SetPuffPeriod(0.0); }, true);
  refused(
    "PuffPeriod", [&] { mapper->SetPuffPeriod(nanValue); }, true);
  refused(
    "PuffDutyCycle", [&] { mapper->SetPuffDutyCycle(nanValue); }, true);
  refused(
    "PuffPhase", [&] { mapper->SetPuffPhase(inf); }, true);
  // A period that is 0 as a float, a mode that does not exist.
  refused(
    "PuffPeriod", [&] { mapper->SetPuffPeriod(1e-300); }, true);
  refused(
    "CompositeMode", [&] { mapper->SetCompositeMode(3); }, true);
  refused(
    "CompositeMode", [&] { mapper->SetCompositeMode(-1); }, true);
  const int mode = mapper->GetCompositeMode();
  // Out of [0, 1]: clamped with a warning (then set back).
  refused(
    "PuffDutyCycle", [&] { mapper->SetPuffDutyCycle(2.0); }, false);
  const bool clamped = mapper->GetPuffDutyCycle() == 1.0;
  mapper->SetPuffDutyCycle(0.5);
  if (mapper->GetTau() != 20.0 || mapper->GetSmokeColor()[0] != 1.0 ||
    mapper->GetPuffPeriod() != 10.0 || mapper->GetPuffDutyCycle() != 0.5 ||
    mapper->GetPuffPhase() != 0.0 || mode != vtkFlowVolumeMapper::EXACT || !clamped)
  {
    std::printf("FAILED: a refused value was stored\n");
    s.Fail();
  }
}

/// Tau < 0: clamped to 0 with a warning, nothing drawn; tau = 0: silence,
/// nothing drawn.
void NegativeAndZeroTau(Scene& s)
{
  vtkFlowVolumeMapper* mapper = s.Mapper;
  s.Expect(
    "tau < 0 (clamped to 0)",
    [&]
    {
      mapper->SetInputData(s.Good);
      mapper->SetTau(-1.0);
    },
    false, true);
  if (mapper->GetTau() != 0.0)
  {
    std::printf("FAILED: tau < 0 should be clamped to 0\n");
    s.Fail();
  }
  s.Expect(
    "tau = 0", [&] { mapper->SetTau(0.0); }, false, false);
}

/// Back to good input: drawn again.
void GoodAgain(Scene& s)
{
  s.Counter->Errors = s.Counter->Warnings = 0;
  s.Mapper->SetTau(20.0);
  s.Window->Render();
  if (fvrtest::Blank(s.Window) || s.Counter->Errors)
  {
    std::printf("FAILED: good input not drawn after bad input\n");
    s.Fail();
  }
}
}

int TestFlowVolumeMapperBadInput(int, char*[])
{
  Scene s;
  s.Counter->Watch(s.Mapper);
  s.Volume->SetMapper(s.Mapper);
  s.Renderer->SetBackground(0, 0, 0);
  s.Renderer->AddVolume(s.Volume);
  s.Window->SetMultiSamples(0);
  s.Window->SetSize(160, 120);
  s.Window->AddRenderer(s.Renderer);
  if (!vtkFlowVolumeMapper::IsSupported(s.Window))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  s.Mapper->SetInputData(s.Good);
  s.Mapper->SetTau(20.0);
  s.Renderer->ResetCamera();
  s.Window->Render();
  if (fvrtest::Blank(s.Window) || s.Counter->Errors || s.Counter->Warnings)
  {
    std::printf("FAILED: good input not drawn (%d errors)\n", s.Counter->Errors);
    return EXIT_FAILURE;
  }

  for (auto test :
    { EmptyGrid, NonTetrahedralCells, FarPointId, AllDegenerate, BadCellsAmongGood, NonFinitePoints,
      TauAboveFloatRange, OutOfHostMemory, RefusedProperties, NegativeAndZeroTau, GoodAgain })
  {
    test(s);
  }
  return s.Result;
}
