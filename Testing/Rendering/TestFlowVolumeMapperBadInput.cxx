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

int TestFlowVolumeMapperBadInput(int, char*[])
{
  auto good = fvrtest::TornadoVolume(10);
  vtkNew<vtkFlowVolumeMapper> mapper;
  vtkNew<fvtest::Messages> counter;
  counter->Watch(mapper);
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
  if (fvrtest::Blank(rw) || counter->Errors || counter->Warnings)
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
    const bool blank = fvrtest::Blank(rw);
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
  // Nothing stale: good input drawn, then an empty grid draws nothing.
  mapper->SetInputData(good);
  rw->Render();
  expect("empty grid after a good one", [&] { mapper->SetInputData(empty); }, false, false);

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
  mapper->SetInputData(good);
  rw->Render();
  expect("only non-tetrahedral cells", [&] { mapper->SetInputData(hexes); }, true, false);
  // An empty input leaves nothing behind: the same bad input after it (same
  // message) is refused again with its error, not silenced as a repeat.
  expect("empty grid after bad input", [&] { mapper->SetInputData(empty); }, false, false);
  expect("the same non-tetrahedral cells again", [&] { mapper->SetInputData(hexes); }, true, false);

  // One tet whose point id is 1e9 in a 4-point grid: an error, nothing drawn.
  vtkNew<vtkUnstructuredGrid> farId;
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
  expect("point id 1e9 in a 4-point grid", [&] { mapper->SetInputData(farId); }, true, false);

  // All tets degenerate (coplanar points): says so, not "out of GPU memory".
  vtkNew<vtkUnstructuredGrid> flat;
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
  expect("all tets degenerate", [&] { mapper->SetInputData(flat); }, false, true);
  if (counter->Text.find("all 2 tetrahedra are degenerate") == std::string::npos ||
    counter->Text.find("GPU") != std::string::npos)
  {
    std::printf("FAILED: the degenerate grid's message is \"%s\"\n", counter->Text.c_str());
    rc = EXIT_FAILURE;
  }

  // Bad cells among good ones: a warning, the bad cells not drawn, the rest
  // exactly as without them (same points, same tets in the same order).
  mapper->SetInputData(good);
  rw->Render();
  auto goodImage = fvrtest::Pixels(rw);
  auto withExtra = [&](const std::function<void(vtkUnstructuredGrid*)>& add) {
    auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
    g->DeepCopy(good);
    add(g);
    return g;
  };
  auto sameAs = [&](const char* name, vtkUnstructuredGrid* bad, vtkUnsignedCharArray* reference) {
    counter->Errors = counter->Warnings = 0;
    mapper->SetInputData(bad);
    rw->Render();
    auto img = fvrtest::Pixels(rw);
    long diff = 0;
    for (vtkIdType i = 0; i < img->GetNumberOfValues(); ++i)
    {
      diff += img->GetValue(i) != reference->GetValue(i);
    }
    std::printf("%s: %d errors, %d warnings (\"%s\"), %ld values differ from the reference\n",
      name, counter->Errors, counter->Warnings, counter->Text.c_str(), diff);
    if (diff || counter->Errors || counter->Warnings != 1 || fvrtest::Blank(rw))
    {
      std::printf("FAILED: %s\n", name);
      rc = EXIT_FAILURE;
    }
  };
  const vtkIdType n = good->GetNumberOfPoints();
  auto outOfRange = withExtra([&](vtkUnstructuredGrid* g) {
    const vtkIdType a[4] = { 0, 1, 2, 1000000000 }, b[4] = { 0, 1, 2, -5 }, c[4] = { 0, 1, 2, n };
    g->InsertNextCell(VTK_TETRA, 4, a);
    g->InsertNextCell(VTK_TETRA, 4, b);
    g->InsertNextCell(VTK_TETRA, 4, c);
  });
  sameAs("point ids out of range", outOfRange, goodImage);
  auto threeIds = withExtra([&](vtkUnstructuredGrid* g) {
    const vtkIdType a[3] = { 0, 1, 2 };
    g->InsertNextCell(VTK_TETRA, 3, a);
  });
  sameAs("a VTK_TETRA with 3 point ids", threeIds, goodImage);
  auto mixed = withExtra([&](vtkUnstructuredGrid* g) {
    const vtkIdType hex[8] = { 0, 1, 2, 3, 4, 5, 6, 7 }, tri[3] = { 0, 1, 2 }, v[1] = { 0 };
    g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
    g->InsertNextCell(VTK_TRIANGLE, 3, tri);
    g->InsertNextCell(VTK_VERTEX, 1, v);
  });
  sameAs("mixed cell types", mixed, goodImage);
  if (counter->Text.find("3 not VTK_TETRA") == std::string::npos)
  {
    std::printf("FAILED: the mixed grid's message should count 3 non-tetrahedral cells\n");
    rc = EXIT_FAILURE;
  }
  // A NaN point: the tets using it are dropped; the reference is the grid
  // without them.
  {
    auto nan = withExtra([](vtkUnstructuredGrid*) {});
    nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    nan->GetPoints()->SetPoint(7, 0, std::numeric_limits<double>::infinity(), 0);
    vtkNew<vtkUnstructuredGrid> without;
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
    rw->Render();
    auto reference = fvrtest::Pixels(rw);
    std::printf("NaN points: reference %lld tets uploaded; %lld of %lld cells use them\n",
      static_cast<long long>(mapper->GetNumberOfUploadedTets()),
      static_cast<long long>(nan->GetNumberOfCells() - without->GetNumberOfCells()),
      static_cast<long long>(nan->GetNumberOfCells()));
    sameAs("NaN and Inf points", nan, reference);
  }

  // Tau above the float range: fully opaque smoke (clamped, one warning),
  // the same image as a large finite tau but for the thinnest silhouette
  // pixels, and every drawn pixel the smoke colour.
  {
    mapper->SetInputData(good);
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
      if (counter->Warnings != 1 || counter->Errors || lit == 0 || notOpaque ||
        diff > lit / 100)
      {
        std::printf("FAILED: Tau %g should give opaque smoke with one warning\n", tau);
        rc = EXIT_FAILURE;
      }
    }
    mapper->SetTau(20.0);
  }

  // Host memory running out (simulated with MaximumHostBytes): an error
  // naming the bytes, nothing drawn; smaller data under the same limit draws.
  {
    auto small = fvrtest::TornadoVolume(2);
    const vtkIdType limit = vtkFlowVolumeMapper::EstimateHostBytes(
      small->GetNumberOfPoints(), small->GetNumberOfCells(), vtkFlowVolumeMapper::EXACT, false);
    expect("out of host memory",
      [&] {
        mapper->SetInputData(good);
        mapper->SetMaximumHostBytes(limit);
      },
      true, false);
    if (counter->Text.find("out of host memory") == std::string::npos ||
      counter->Text.find("bytes") == std::string::npos)
    {
      std::printf("FAILED: the message is \"%s\"\n", counter->Text.c_str());
      rc = EXIT_FAILURE;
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
      rc = EXIT_FAILURE;
    }
    mapper->SetMaximumHostBytes(0);
    mapper->SetInputData(good);
  }

  // Floating properties: NaN refused (the value stays), out of range clamped,
  // each with a message naming the property.
  auto refused = [&](const char* name, const std::function<void()>& set, bool error) {
    counter->Errors = counter->Warnings = 0;
    counter->Text.clear();
    set();
    const bool named = counter->Text.find(name) != std::string::npos;
    if ((error ? counter->Errors : counter->Warnings) != 1 || !named)
    {
      std::printf("FAILED: %s: %d errors, %d warnings, \"%s\"\n", name, counter->Errors,
        counter->Warnings, counter->Text.c_str());
      rc = EXIT_FAILURE;
    }
  };
  const double nanValue = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  refused("Tau", [&] { mapper->SetTau(nanValue); }, true);
  refused("SmokeColor", [&] { mapper->SetSmokeColor(nanValue, 1, 1); }, true);
  refused("SmokeColor", [&] { mapper->SetSmokeColor(2, 1, 1); }, false);
  refused("PuffPeriod", [&] { mapper->SetPuffPeriod(0.0); }, true);
  refused("PuffPeriod", [&] { mapper->SetPuffPeriod(nanValue); }, true);
  refused("PuffDutyCycle", [&] { mapper->SetPuffDutyCycle(nanValue); }, true);
  refused("PuffPhase", [&] { mapper->SetPuffPhase(inf); }, true);
  // A period that is 0 as a float, a mode that does not exist.
  refused("PuffPeriod", [&] { mapper->SetPuffPeriod(1e-300); }, true);
  refused("CompositeMode", [&] { mapper->SetCompositeMode(3); }, true);
  refused("CompositeMode", [&] { mapper->SetCompositeMode(-1); }, true);
  const int mode = mapper->GetCompositeMode();
  // Out of [0, 1]: clamped with a warning (then set back).
  refused("PuffDutyCycle", [&] { mapper->SetPuffDutyCycle(2.0); }, false);
  const bool clamped = mapper->GetPuffDutyCycle() == 1.0;
  mapper->SetPuffDutyCycle(0.5);
  if (mapper->GetTau() != 20.0 || mapper->GetSmokeColor()[0] != 1.0 ||
    mapper->GetPuffPeriod() != 10.0 || mapper->GetPuffDutyCycle() != 0.5 ||
    mapper->GetPuffPhase() != 0.0 || mode != vtkFlowVolumeMapper::EXACT || !clamped)
  {
    std::printf("FAILED: a refused value was stored\n");
    rc = EXIT_FAILURE;
  }

  expect("tau < 0 (clamped to 0)",
    [&] {
      mapper->SetInputData(good);
      mapper->SetTau(-1.0);
    },
    false, true);
  if (mapper->GetTau() != 0.0)
  {
    std::printf("FAILED: tau < 0 should be clamped to 0\n");
    rc = EXIT_FAILURE;
  }
  expect("tau = 0", [&] { mapper->SetTau(0.0); }, false, false);

  // Back to good input: drawn again.
  counter->Errors = counter->Warnings = 0;
  mapper->SetTau(20.0);
  rw->Render();
  if (fvrtest::Blank(rw) || counter->Errors)
  {
    std::printf("FAILED: good input not drawn after bad input\n");
    rc = EXIT_FAILURE;
  }
  return rc;
}
