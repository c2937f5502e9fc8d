// SPDX-License-Identifier: BSD-3-Clause
// Mapper fuzz: vtkFlowVolumeMapper renders, offscreen, random inputs in all
// modes (Exact, ExpTexture, LinearAlpha) with random Tau, colour, puff and
// density settings: random tetrahedral grids (NaN / Inf / huge / denormal
// points, bad connectivity, short cells, mixed cell types, degenerate tets,
// odd cell arrays), flow volumes of random filter cases
// (FlowVolumeFuzzInputs.h) and inputs of other types. Checks: no crash or
// hang; the cells the mapper must skip (vtkFlowVolumeMapper.h: not
// VTK_TETRA, not 4 ids, ids out of range, NaN/Inf points, bad density or
// layer values where used), counted here independently, are named in one
// warning ("k of n cells are not drawn", an error when none is left) and
// the image equals, pixel for pixel, that of the grid without them; a flow
// volume the filter built renders without error; good input still draws
// after every tenth case.
//
// Usage: TestFlowVolumeMapperFuzz [cases] [first seed] [--skip=s1,s2,...]
//   [--report-only] [--verbose]   (default 200 cases from seed 1; case i
//   uses seed first + i; a crash prints the seed and the case)
#include "FlowVolumeFuzzCrashReport.h"
#include "FlowVolumeFuzzInputs.h"
#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCullerCollection.h>
#include <vtkIdList.h>
#include <vtkLogger.h>
#include <vtkMath.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
class QuietOutput : public vtkOutputWindow
{
public:
  static QuietOutput* New() { return new QuietOutput; }
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char*) override {}
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};

/// A cell array of a random type, sometimes with the wrong tuple count or
/// components, values special or not.
vtkSmartPointer<vtkDataArray> CellArray(fvfuzz::Rng& r, const char* name, vtkIdType n, bool step)
{
  vtkSmartPointer<vtkDataArray> a;
  const int t = r.I(4);
  a.TakeReference(vtkDataArray::CreateDataArray(t == 0 ? VTK_FLOAT
      : t == 1                                         ? VTK_DOUBLE
      : t == 2                                         ? VTK_INT
                                                       : VTK_UNSIGNED_CHAR));
  a->SetName(name);
  a->SetNumberOfComponents(r.P(0.9) ? 1 : 3);
  const vtkIdType m = r.P(0.9) ? n : std::max<vtkIdType>(0, n + r.Range(-3, 3));
  a->SetNumberOfTuples(m);
  const bool integral = t >= 2;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    double v = step ? r.Range(0, 9) : r.LogU(1e-3, 1e3);
    if (r.P(0.05))
    {
      v = integral ? -r.Range(0, 100) : r.Special();
    }
    if (integral)
    {
      v = std::min(std::max(v, a->GetDataTypeMin()), a->GetDataTypeMax());
    }
    a->SetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents(), v);
  }
  return a;
}

/// A random tetrahedral grid, sometimes with one flaw of the mapper's
/// documented input (non-tetra cells, bad ids, non-finite points).
vtkSmartPointer<vtkUnstructuredGrid> RandomGrid(fvfuzz::Rng& r)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataType(r.P(0.5) ? VTK_FLOAT : VTK_DOUBLE);
  const int np = r.Range(4, 200);
  double scale = 1.0;
  const int sm = r.I(12);
  if (sm == 0)
  {
    scale = r.P(0.5) ? r.LogU(1e20, 1e38) : r.LogU(1e-38, 1e-20);
  }
  else if (sm == 1)
  {
    scale = r.P(0.5) ? 1e300 : 1e-310;
  }
  for (int i = 0; i < np; ++i)
  {
    pts->InsertNextPoint(scale * r.U(), scale * r.U(), scale * r.U());
  }
  ug->SetPoints(pts);
  const int nt = r.Range(0, 300);
  const int flaw = r.I(14);
  static const char* flaws[] = { "none", "id-1e9", "id<0", "id=npts", "short", "mixed", "nan-pt",
    "inf-pt", "degenerate", "all-degenerate", "none", "none", "none", "none" };
  ug->Allocate(nt);
  for (int c = 0; c < nt; ++c)
  {
    vtkIdType ids[8];
    for (vtkIdType& id : ids)
    {
      id = r.I(np);
    }
    if (flaw == 9 || (flaw == 8 && r.P(0.3)))
    {
      ids[1] = ids[2] = ids[3] = ids[0];
    }
    if (c == 0 && flaw >= 1 && flaw <= 3)
    {
      ids[r.I(4)] = flaw == 1 ? 1000000000 : flaw == 2 ? -1 : np;
    }
    if (c == 0 && flaw == 4)
    {
      ug->InsertNextCell(VTK_TETRA, 3, ids);
      continue;
    }
    if (c == 0 && flaw == 5)
    {
      static const int types[] = { VTK_HEXAHEDRON, VTK_TRIANGLE, VTK_WEDGE, VTK_VERTEX,
        VTK_QUADRATIC_TETRA };
      static const int counts[] = { 8, 3, 6, 1, 10 };
      const int k = r.I(5);
      vtkIdType q[10];
      for (int j = 0; j < 10; ++j)
      {
        q[j] = r.I(np);
      }
      ug->InsertNextCell(types[k], counts[k], q);
      continue;
    }
    ug->InsertNextCell(VTK_TETRA, 4, ids);
  }
  if ((flaw == 6 || flaw == 7) && nt > 0)
  {
    const vtkIdType* ids;
    vtkIdType n;
    ug->GetCells()->GetCellAtId(0, n, ids);
    pts->SetPoint(ids[0], flaw == 6 ? std::nan("") : HUGE_VAL, 0.5, 0.5);
  }
  if (r.P(0.5))
  {
    ug->GetCellData()->AddArray(CellArray(r, "DensityScale", nt, false));
  }
  if (r.P(0.5))
  {
    ug->GetCellData()->AddArray(CellArray(r, "StepIndex", nt, true));
  }
  r.Say("grid " + std::to_string(np) + "pts " + std::to_string(nt) + "tets scale" +
    fvfuzz::Num(scale) + " flaw=" + flaws[flaw]);
  return ug;
}

/// The cell array `name` as the mapper uses it (present, enough values), or
/// nullptr.
vtkDataArray* UsedArray(vtkUnstructuredGrid* ug, bool used, const char* name)
{
  vtkDataArray* a = used && name ? ug->GetCellData()->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() >= ug->GetNumberOfCells() ? a : nullptr;
}

/// Which cells the mapper must skip, from its documented rules
/// (vtkFlowVolumeMapper.h), computed here independently of its code.
std::vector<bool> MustSkip(vtkUnstructuredGrid* ug, vtkFlowVolumeMapper* m, vtkIdType& count)
{
  const vtkIdType nc = ug->GetNumberOfCells(), np = ug->GetNumberOfPoints();
  vtkDataArray* density = UsedArray(ug, m->GetCompressible(), m->GetDensityArrayName());
  vtkDataArray* step = UsedArray(ug, m->GetPuffs(), m->GetStepArrayName());
  std::vector<bool> skip(static_cast<std::size_t>(nc), false);
  count = 0;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    vtkNew<vtkIdList> ids;
    ug->GetCellPoints(c, ids);
    bool bad = ug->GetCellType(c) != VTK_TETRA || ids->GetNumberOfIds() != 4;
    for (vtkIdType k = 0; !bad && k < 4; ++k)
    {
      const vtkIdType id = ids->GetId(k);
      bad = id < 0 || id >= np;
      double x[3];
      if (!bad)
      {
        ug->GetPoints()->GetPoint(id, x);
        bad = !std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]);
      }
    }
    const double d = density ? density->GetComponent(c, 0) : 1.0;
    bad =
      bad || !(d >= 0.0 && std::isfinite(d)) || (step && !std::isfinite(step->GetComponent(c, 0)));
    skip[static_cast<std::size_t>(c)] = bad;
    count += bad ? 1 : 0;
  }
  return skip;
}

/// `ug` without the cells `skip` marks (same points; cell arrays filtered
/// alike, a short one kept short so that the mapper ignores it again).
vtkSmartPointer<vtkUnstructuredGrid> Without(vtkUnstructuredGrid* ug, const std::vector<bool>& skip)
{
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(ug->GetPoints());
  out->Allocate(ug->GetNumberOfCells());
  vtkCellData* in = ug->GetCellData();
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* src = in->GetArray(a);
    vtkSmartPointer<vtkDataArray> dst;
    dst.TakeReference(src->NewInstance());
    dst->SetName(src->GetName());
    dst->SetNumberOfComponents(src->GetNumberOfComponents());
    if (src->GetNumberOfTuples() >= ug->GetNumberOfCells())
    {
      for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
      {
        if (!skip[static_cast<std::size_t>(c)])
        {
          dst->InsertNextTuple(src->GetTuple(c));
        }
      }
    }
    out->GetCellData()->AddArray(dst);
  }
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    if (!skip[static_cast<std::size_t>(c)])
    {
      vtkNew<vtkIdList> ids;
      ug->GetCellPoints(c, ids);
      out->InsertNextCell(ug->GetCellType(c), ids);
    }
  }
  return out;
}

/// Random mapper settings.
void Configure(fvfuzz::Rng& r, vtkFlowVolumeMapper* m, bool& texelLimit)
{
  m->SetCompositeMode(r.I(3));
  static const char* modes[] = { "LinearAlpha", "ExpTexture", "Exact" };
  std::string d = std::string("| ") + modes[m->GetCompositeMode()];
  double tau = r.LogU(1e-2, 1e2);
  if (r.P(0.1))
  {
    static const double t[] = { 0.0, -1.0, 1e39, 1e300, 4e-320, HUGE_VAL };
    tau = r.P(0.5) ? t[r.I(6)] : r.Special();
  }
  m->SetTau(tau);
  d += " tau" + fvfuzz::Num(tau);
  double c[3] = { r.U(), r.U(), r.U() };
  if (r.P(0.05))
  {
    c[r.I(3)] = r.P(0.5) ? r.Special() : r.U(-5, 5);
    d += " colour=" + fvfuzz::Num(c[0]) + "," + fvfuzz::Num(c[1]) + "," + fvfuzz::Num(c[2]);
  }
  m->SetSmokeColor(c);
  m->SetCompressible(r.P(0.3));
  static const char* densityNames[] = { "DensityScale", "Missing", nullptr, "StepIndex" };
  m->SetDensityArrayName(densityNames[r.I(4)]);
  if (m->GetCompressible())
  {
    d += std::string(" compressible:") +
      (m->GetDensityArrayName() ? m->GetDensityArrayName() : "null");
  }
  m->SetPuffs(r.P(0.3));
  m->SetPuffPeriod(r.P(0.9) ? r.U(0.5, 20) : r.Special());
  m->SetPuffDutyCycle(r.P(0.9) ? r.U() : r.Special());
  m->SetPuffPhase(r.P(0.9) ? r.U(-10, 10) : r.Special());
  static const char* stepNames[] = { "StepIndex", "Missing", nullptr, "DensityScale" };
  m->SetStepArrayName(stepNames[r.I(4)]);
  if (m->GetPuffs())
  {
    d += " puffs period" + fvfuzz::Num(m->GetPuffPeriod()) + " duty" +
      fvfuzz::Num(m->GetPuffDutyCycle()) + " phase" + fvfuzz::Num(m->GetPuffPhase()) + " " +
      (m->GetStepArrayName() ? m->GetStepArrayName() : "null");
  }
  texelLimit = r.P(0.05);
  m->SetMaximumTextureBufferTexels(texelLimit ? r.Range(1, 400) : 0);
  if (texelLimit)
  {
    d += " texels" + std::to_string(m->GetMaximumTextureBufferTexels());
  }
  m->SetSuspendWhileInteracting(r.P(0.1));
  r.Say(d);
}

/// The camera of every case before its own changes: looking down -z at
/// the visible props (the orientation is reset, so that no case inherits a
/// camera left degenerate by the one before).
void StandardView(vtkRenderer* ren, bool parallel)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(0, 0, 1);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelProjection(parallel);
  ren->ResetCamera();
}

/// The camera inside the data: at the centre of the finite bounds, looking
/// down -z (position and focal point distinct). Nothing changes when the
/// input has no finite bounds (empty, or not a data set).
void CameraInside(vtkRenderer* ren, vtkDataObject* input)
{
  auto* ds = vtkDataSet::SafeDownCast(input);
  double b[6];
  if (!ds)
  {
    return;
  }
  ds->GetBounds(b);
  if (!vtkMath::AreBoundsInitialized(b) || !std::isfinite(b[0] + b[1] + b[2] + b[3] + b[4] + b[5]))
  {
    return;
  }
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double d = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(c);
  cam->SetFocalPoint(c[0], c[1], c[2] - (d > 0.0 && std::isfinite(d) ? d : 1.0));
  ren->ResetCameraClippingRange();
}

/// One tetrahedron filling the view: good input that must draw.
vtkSmartPointer<vtkUnstructuredGrid> OneTet()
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(0, 0, 0);
  p->InsertNextPoint(1, 0, 0);
  p->InsertNextPoint(0, 1, 0);
  p->InsertNextPoint(0, 0, 1);
  ug->SetPoints(p);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  ug->InsertNextCell(VTK_TETRA, 4, ids);
  return ug;
}

/// The skipped cells of a grid input: counted in the mapper's message (an
/// error when none is left, nothing drawn), and the image equals that of
/// the grid without them. Returns false with `why` on a failure; `why` is
/// "skipped" when there were cells to skip and all is as documented.
bool CheckSkipped(vtkDataObject* input, vtkFlowVolumeMapper* m, fvtest::Messages* counter,
  vtkRenderWindow* rw, bool blank, bool texelLimit, std::string& why)
{
  auto* ug = vtkUnstructuredGrid::SafeDownCast(input);
  vtkIdType k = 0;
  if (!ug || ug->GetNumberOfCells() == 0 || ug->GetNumberOfPoints() == 0 || texelLimit)
  {
    return true; // nothing validated, or refused as a whole before validation
  }
  const auto skip = MustSkip(ug, m, k);
  const std::string said =
    std::to_string(k) + " of " + std::to_string(ug->GetNumberOfCells()) + " cells are not drawn";
  const bool named = counter->All.find(said) != std::string::npos;
  const bool spanError = counter->All.find("float range") != std::string::npos;
  if (k == 0)
  {
    why = counter->All.find("cells are not drawn") == std::string::npos
      ? ""
      : "cells skipped that the documented rules keep: " + counter->All;
    return why.empty();
  }
  if (spanError)
  {
    why = "skipped";
    return true; // the whole input is refused first
  }
  if (!named)
  {
    why = "expected \"" + said + "\", got: " + counter->All;
    return false;
  }
  if (k == ug->GetNumberOfCells())
  {
    why = counter->Errors == 0 || !blank
      ? "nothing left to draw, yet no error or drawn: " + counter->All
      : "skipped";
    return why == "skipped";
  }
  // The image of the grid without the skipped cells, same settings and view.
  auto px = fvrtest::Pixels(rw);
  m->SetInputData(Without(ug, skip));
  rw->Render();
  auto ref = fvrtest::Pixels(rw);
  m->SetInputDataObject(input);
  for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
  {
    if (px->GetValue(i) != ref->GetValue(i))
    {
      why = "the image differs from that of the grid without its " + std::to_string(k) +
        " skipped cells (value " + std::to_string(i) + ": " + std::to_string(px->GetValue(i)) +
        " instead of " + std::to_string(ref->GetValue(i)) + ")";
      return false;
    }
  }
  why = "skipped";
  return true;
}

/// The command line: [cases] [first seed] [--skip=s1,s2,...] [--report-only]
/// [--verbose].
struct Options
{
  int Cases = 200;
  std::uint64_t First = 1;
  bool ReportOnly = false;
  bool Verbose = false;
  std::set<std::uint64_t> Skip;
};

Options ParseArguments(int argc, char* argv[])
{
  Options o;
  o.Cases = argc > 1 && argv[1][0] != '-' ? std::atoi(argv[1]) : 200;
  o.First = argc > 2 && argv[2][0] != '-' ? std::strtoull(argv[2], nullptr, 10) : 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    o.ReportOnly = o.ReportOnly || a == "--report-only";
    o.Verbose = o.Verbose || a == "--verbose";
    if (a.rfind("--skip=", 0) == 0)
    {
      const char* p = a.c_str() + 7;
      while (*p)
      {
        char* end;
        o.Skip.insert(std::strtoull(p, &end, 10));
        p = *end ? end + 1 : end;
      }
    }
  }
  return o;
}

/// The mapper, watched by a message counter, in a 96 x 72 window that culls
/// nothing.
struct Scene
{
  vtkNew<vtkFlowVolumeMapper> Mapper;
  vtkNew<fvtest::Messages> Counter;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  Scene()
  {
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Counter);
    this->Mapper->AddObserver(vtkCommand::WarningEvent, this->Counter);
    this->Volume->SetMapper(this->Mapper);
    this->Renderer->SetBackground(0, 0, 0);
    // Every input reaches the mapper: VTK's frustum culler drops a volume of
    // tiny extent (1e-29) that fills the view, and the mapper would never be
    // asked to validate it.
    this->Renderer->GetCullers()->RemoveAllItems();
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(96, 72);
    this->Window->AddRenderer(this->Renderer);
  }
};

/// The counts and times of the run, for the summary line.
struct Tally
{
  int Failures = 0, RefusedOk = 0, Drawn = 0, FilterCases = 0, RawCases = 0;
  double Slowest = 0.0, FilterSeconds = 0.0;
  std::uint64_t SlowestSeed = 0;
  std::string Failing;

  void Fail(std::uint64_t seed, const std::string& why, const std::string& desc)
  {
    std::printf("MAPPER FUZZ FAILURE seed %llu: %s\n  input: %s\n",
      static_cast<unsigned long long>(seed), why.c_str(), desc.c_str());
    std::fflush(stdout);
    this->Failing += " " + std::to_string(seed);
    ++this->Failures;
  }
};

/// The random input of a case: a flow volume of a random filter case (4 in
/// 10; mustRender when the filter built it without error), a random grid (5
/// in 10) or an empty grid, an image or a poly data.
vtkSmartPointer<vtkDataObject> MakeInput(
  fvfuzz::Rng& r, std::uint64_t seed, Tally& tally, bool& mustRender)
{
  vtkSmartPointer<vtkDataObject> input;
  const int kind = r.I(10);
  if (kind < 4)
  {
    // A flow volume of a random filter case (or its empty output).
    std::string fdesc;
    auto fv = fvfuzz::MakeCase(seed, fdesc);
    vtkNew<fvtest::Messages> fc;
    fv->AddObserver(vtkCommand::ErrorEvent, fc);
    fv->AddObserver(vtkCommand::WarningEvent, fc);
    std::snprintf(fvfuzz::Crash().Case, sizeof(fvfuzz::Crash().Case),
      "seed %llu (the filter on: %s)", static_cast<unsigned long long>(seed), fdesc.c_str());
    const auto f0 = std::chrono::steady_clock::now();
    fv->Update();
    tally.FilterSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
    auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
    out->ShallowCopy(fv->GetOutput());
    input = out;
    mustRender = fc->Errors == 0 && out->GetNumberOfCells() > 0;
    r.Say("flow-volume " + std::to_string(out->GetNumberOfCells()) + "tets of [" + fdesc + "]");
    ++tally.FilterCases;
  }
  else if (kind < 9)
  {
    input = RandomGrid(r);
    ++tally.RawCases;
  }
  else
  {
    const int k = r.I(3);
    if (k == 0)
    {
      input = vtkSmartPointer<vtkUnstructuredGrid>::New();
      r.Say("empty-grid");
    }
    else if (k == 1)
    {
      input = fvfuzz::MakeImage(r);
    }
    else
    {
      input = fvfuzz::MakePolyDataField(r);
    }
  }
  return input;
}

/// Random settings and view for input, then one render (counter cleared
/// first). Returns whether the image is blank.
bool RenderCase(
  fvfuzz::Rng& r, std::uint64_t seed, vtkDataObject* input, Scene& scene, bool& texelLimit)
{
  vtkFlowVolumeMapper* mapper = scene.Mapper;
  fvtest::Messages* counter = scene.Counter;
  vtkRenderer* ren = scene.Renderer;
  vtkRenderWindow* rw = scene.Window;
  texelLimit = false;
  Configure(r, mapper, texelLimit);
  std::snprintf(fvfuzz::Crash().Case, sizeof(fvfuzz::Crash().Case), "seed %llu: %s",
    static_cast<unsigned long long>(seed), r.Desc.c_str());
  counter->Errors = counter->Warnings = 0;
  counter->All.clear();
  mapper->SetInputDataObject(input);
  const int view = r.I(6);
  StandardView(ren, view == 1);
  if (view == 2)
  {
    CameraInside(ren, input);
  }
  rw->SetDesiredUpdateRate(r.P(0.1) ? 30.0 : 0.0001);
  rw->Render();
  return fvrtest::Blank(rw);
}

/// Good input still draws after a case.
void CheckGoodStillDraws(
  Scene& scene, vtkUnstructuredGrid* good, std::uint64_t seed, const fvfuzz::Rng& r, Tally& tally)
{
  vtkFlowVolumeMapper* mapper = scene.Mapper;
  fvtest::Messages* counter = scene.Counter;
  vtkRenderWindow* rw = scene.Window;
  counter->Errors = 0;
  mapper->SetInputData(good);
  mapper->SetTau(5.0);
  mapper->SetSmokeColor(1, 1, 1);
  mapper->SetPuffs(0);
  mapper->SetCompressible(0);
  mapper->SetMaximumTextureBufferTexels(0);
  mapper->SetSuspendWhileInteracting(0);
  StandardView(scene.Renderer, false);
  rw->Render();
  if (fvrtest::Blank(rw) || counter->Errors)
  {
    tally.Fail(seed,
      "good input not drawn after this case (" + std::to_string(counter->Errors) +
        " errors: " + counter->All + ")",
      r.Desc);
  }
}

/// Case c (seed first + c): make the input, render it with random settings
/// (at most 60 s), check what was skipped and, every tenth case and after
/// the last, that good input still draws.
void RunCase(int c, const Options& options, Scene& scene, vtkUnstructuredGrid* good, Tally& tally)
{
  const std::uint64_t seed = options.First + static_cast<std::uint64_t>(c);
  std::snprintf(fvfuzz::Crash().Case, sizeof(fvfuzz::Crash().Case), "seed %llu (making the input)",
    static_cast<unsigned long long>(seed));
  const auto c0 = std::chrono::steady_clock::now();
  alarm(60);
  fvfuzz::Rng r(seed);
  bool mustRender = false;
  vtkSmartPointer<vtkDataObject> input = MakeInput(r, seed, tally, mustRender);
  bool texelLimit = false;
  const bool blank = RenderCase(r, seed, input, scene, texelLimit);
  fvtest::Messages* counter = scene.Counter;
  std::string why;
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  alarm(0);
  if (sec > tally.Slowest)
  {
    tally.Slowest = sec;
    tally.SlowestSeed = seed;
  }
  if (options.Verbose)
  {
    std::printf("seed %llu %.3fs errors %d warnings %d %s | %s | %s\n",
      static_cast<unsigned long long>(seed), sec, counter->Errors, counter->Warnings,
      blank ? "blank" : "drawn", r.Desc.c_str(), counter->All.c_str());
  }
  tally.Drawn += blank ? 0 : 1;
  if (!CheckSkipped(input, scene.Mapper, counter, scene.Window, blank, texelLimit, why))
  {
    tally.Fail(seed, why, r.Desc);
  }
  else if (!why.empty())
  {
    ++tally.RefusedOk;
  }
  if (mustRender && !texelLimit && counter->Errors)
  {
    tally.Fail(seed, "a flow volume the filter built: mapper error: " + counter->All, r.Desc);
  }
  if (c % 10 == 9 || c == options.Cases - 1)
  {
    CheckGoodStillDraws(scene, good, seed, r, tally);
  }
}
}

int TestFlowVolumeMapperFuzz(int argc, char* argv[])
{
  const Options options = ParseArguments(argc, argv);
  vtkNew<QuietOutput> quiet;
  vtkOutputWindow::SetInstance(quiet);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  Scene scene;
  if (!vtkFlowVolumeMapper::IsSupported(scene.Window))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  fvfuzz::InstallCrashReport("MAPPER FUZZ");
  auto good = OneTet();
  Tally tally;
  tally.SlowestSeed = options.First;
  const auto t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < options.Cases; ++c)
  {
    if (!options.Skip.count(options.First + static_cast<std::uint64_t>(c)))
    {
      RunCase(c, options, scene, good, tally);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("mapper fuzz: %d cases from seed %llu (%zu skipped), %.1f s (%.1f s in the filter): "
              "%d flow volumes, %d "
              "random grids, %d drawn, %d inputs with cells skipped as documented, %d failures; "
              "slowest seed %llu "
              "%.3f s\n",
    options.Cases, static_cast<unsigned long long>(options.First), options.Skip.size(), wall,
    tally.FilterSeconds, tally.FilterCases, tally.RawCases, tally.Drawn, tally.RefusedOk,
    tally.Failures, static_cast<unsigned long long>(tally.SlowestSeed), tally.Slowest);
  if (tally.Failures)
  {
    std::printf("  failing seeds:%s\n", tally.Failing.c_str());
  }
  return tally.Failures && !options.ReportOnly ? EXIT_FAILURE : EXIT_SUCCESS;
}
