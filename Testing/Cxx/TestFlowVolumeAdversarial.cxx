// SPDX-License-Identifier: BSD-3-Clause
// Regression cases of the filter-level defects found by adversarial input
// (the filter, the builder and the integrator; the field sampling and the
// mapper have their own tests):
//  - RK4 at a jump of the field (cell vectors, a converging discontinuity)
//    keeps its nominal step: no thrash to the sub-step cap;
//  - progress is reported inside a layer, and abort is honoured there;
//  - a huge TimeStep in a field that is never left: no vertex is counted as
//    having left the field;
//  - |v| of 1e160 and 1e-165 is not "zero"; a normal of (1e200, 1e200, 0) is
//    not "not finite";
//  - NaN in every floating property is refused with a message naming it;
//  - blanked points (HIDDENPOINT) are warned about;
//  - a NaN point of the seed source does not reach the seed output;
//  - integer properties below their least value, an angle above 180 and a
//    negative tolerance are refused by name (no silent clamp);
//  - a seed source above the vertex cap is refused; a seed of size 1e89 is
//    not degenerate; a seed 1e-7 of the field is warned about (DOPRI5 noise);
//    a seed that makes only needles says so; a missing array is named;
//  - a huge seed under an address-space limit: an error, no abort (in a
//    child process; not under the sanitizers, which abort on any failed
//    allocation by design).
#include "FlowVolumeTestUtilities.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include "vtkFlowVolumeFilter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define FV_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FV_SANITIZED 1
#endif
#endif

namespace
{
/// [0,1]^3 image, n points per axis, v(x) given (point or cell vectors).
vtkSmartPointer<vtkImageData> Image(
  int n, bool cells, const std::function<void(const double*, double*)>& f)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(n, n, n);
  img->SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1));
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  const vtkIdType m = cells ? img->GetNumberOfCells() : img->GetNumberOfPoints();
  v->SetNumberOfTuples(m);
  for (vtkIdType i = 0; i < m; ++i)
  {
    double x[3], w[3];
    if (cells)
    {
      int sub;
      double pc[3] = { 0.5, 0.5, 0.5 }, wt[8];
      img->GetCell(i)->EvaluateLocation(sub, pc, x, wt);
    }
    else
    {
      img->GetPoint(i, x);
    }
    f(x, w);
    v->SetTuple(i, w);
  }
  (cells ? static_cast<vtkDataSetAttributes*>(img->GetCellData()) : img->GetPointData())
    ->SetVectors(v);
  return img;
}

void Rotation(const double* x, double* v)
{
  v[0] = -(x[1] - 0.5);
  v[1] = x[0] - 0.5;
  v[2] = 0.0;
}

double Seconds(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A filter on field with a small seed at c, observed.
vtkSmartPointer<vtkFlowVolumeFilter> Filter(
  vtkImageData* field, fvtest::Messages* obs, double cx = 0.5, double cy = 0.5, double cz = 0.5)
{
  auto f = vtkSmartPointer<vtkFlowVolumeFilter>::New();
  obs->Watch(f);
  obs->Watch(f->GetExecutive());
  f->SetInputData(field);
  f->SetSeedCenter(cx, cy, cz);
  f->SetSeedRadius(0.05);
  f->SetNumberOfSides(8);
  f->SetTimeStep(0.1);
  f->SetNumberOfSteps(4);
  return f;
}

int JumpCase()
{
  // Cell vectors: (1, 0.1, 0) left of x = 0.5, (-3, 0.1, 0) right of it. A
  // particle reaching the face meets a jump of 4 |v|: not stiffness.
  auto field = Image(3, true,
    [](const double* x, double* v)
    {
      v[0] = x[0] < 0.5 ? 1.0 : -3.0;
      v[1] = 0.1;
      v[2] = 0.0;
    });
  vtkNew<fvtest::Messages> obs;
  auto f = Filter(field, obs, 0.35, 0.5, 0.5);
  f->SetIntegrator(vtkFlowVolumeFilter::RUNGE_KUTTA_4);
  f->SetNumberOfSubSteps(4);
  f->RefinementOff();
  f->AlignSeedWithFlowOff();
  f->SetSeedNormal(1, 0, 0);
  f->SetNumberOfSteps(5);
  const double s = Seconds([&] { f->Update(); });
  vtkUnstructuredGrid* out = f->GetOutput();
  const double accepted = fvtest::Count(out, "AcceptedSubSteps");
  const double stalled = fvtest::Count(out, "VerticesStalled");
  // The seed's vertices (the seed output).
  const double vertices =
    static_cast<double>(vtkPolyData::SafeDownCast(f->GetOutputDataObject(1))->GetNumberOfPoints());
  std::printf("jump: %.3f s, %g accepted sub-steps, %g stalled, %g limited\n", s, accepted, stalled,
    fvtest::Count(out, "StabilityLimitedSubSteps"));
  FV_CHECK(obs->Errors == 0, "jump: %s", obs->All.c_str());
  FV_CHECK(stalled == 0, "jump: %g vertices ran to the sub-step cap", stalled);
  // At most the nominal 4 sub-steps per layer and vertex, plus a few
  // shortened ones at the face.
  FV_CHECK(
    accepted <= 2.0 * 4 * 5 * vertices, "jump: %g sub-steps for %g vertices", accepted, vertices);
  return EXIT_SUCCESS;
}

int ProgressCase()
{
  auto field = Image(9, false, Rotation);
  // Slow particles (2000 RK4 sub-steps per layer): progress inside a layer.
  vtkNew<fvtest::Messages> obs;
  auto f = Filter(field, obs, 0.6, 0.5, 0.5);
  f->SetIntegrator(vtkFlowVolumeFilter::RUNGE_KUTTA_4);
  f->SetNumberOfSubSteps(2000);
  f->SetNumberOfSteps(2);
  f->RefinementOff();
  int events = 0;
  auto count = vtkSmartPointer<vtkCallbackCommand>::New();
  count->SetClientData(&events);
  count->SetCallback([](vtkObject*, unsigned long, void* cd, void*) { ++*static_cast<int*>(cd); });
  f->AddObserver(vtkCommand::ProgressEvent, count);
  f->Update();
  std::printf("progress: %d events for 2 layers\n", events);
  FV_CHECK(f->GetOutput()->GetNumberOfCells() > 0 && obs->Errors == 0, "progress run");
  FV_CHECK(events > 2 * 4, "progress: %d events, expected several per layer", events);
  // Abort at the first report inside the first layer: nothing more is done.
  vtkNew<fvtest::Messages> obs2;
  auto g = Filter(field, obs2, 0.6, 0.5, 0.5);
  g->SetIntegrator(vtkFlowVolumeFilter::RUNGE_KUTTA_4);
  g->SetNumberOfSubSteps(2000);
  g->SetNumberOfSteps(2);
  g->RefinementOff();
  struct AbortState
  {
    bool Requested = false;
    int After = 0; // reports inside the run after the request
  } state;
  auto abort = vtkSmartPointer<vtkCallbackCommand>::New();
  abort->SetClientData(&state);
  abort->SetCallback(
    [](vtkObject* o, unsigned long, void* cd, void*)
    {
      auto* alg = static_cast<vtkFlowVolumeFilter*>(o);
      auto* st = static_cast<AbortState*>(cd);
      const double p = alg->GetProgress();
      if (st->Requested && p < 1.0)
      {
        ++st->After;
      }
      if (!st->Requested && p > 0.0 && p < 0.45)
      {
        alg->SetAbortExecute(1);
        st->Requested = true;
      }
    });
  g->AddObserver(vtkCommand::ProgressEvent, abort);
  g->Update();
  std::printf("abort: requested %d, %d reports after it, %lld cells\n", state.Requested,
    state.After, static_cast<long long>(g->GetOutput()->GetNumberOfCells()));
  FV_CHECK(state.Requested, "abort: no progress report inside the first layer");
  FV_CHECK(g->GetOutput()->GetNumberOfCells() == 0 && g->GetOutput()->GetNumberOfPoints() == 0,
    "abort: the output is not empty");
  FV_CHECK(state.After == 0, "abort: %d reports after the request: it ran on", state.After);
  return EXIT_SUCCESS;
}

int HugeTimeStepCase()
{
  auto field = Image(9, false, Rotation);
  for (int method : { vtkFlowVolumeFilter::RUNGE_KUTTA_4, vtkFlowVolumeFilter::DORMAND_PRINCE_5 })
  {
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs, 0.7, 0.5, 0.5);
    f->SetIntegrator(method);
    f->SetTimeStep(1e20);
    f->SetNumberOfSteps(1);
    f->SetMaximumNumberOfSubSteps(500);
    f->RefinementOff();
    f->Update();
    vtkUnstructuredGrid* out = f->GetOutput();
    const double left = fvtest::Count(out, "VerticesLeftDomain");
    const double stalled = fvtest::Count(out, "VerticesStalled");
    std::printf("dt 1e20 (%s): left %g, stalled %g\n", method ? "DOPRI5" : "RK4", left, stalled);
    FV_CHECK(left == 0, "dt 1e20: %g vertices reported as leaving a field they never leave", left);
    FV_CHECK(stalled > 0, "dt 1e20: the sub-step cap should stop the vertices");
  }
  return EXIT_SUCCESS;
}

int ExtremeSpeedCase()
{
  for (double s : { 1e160, 1e-165, 1e300, 1e-300 })
  {
    auto field = Image(5, false,
      [s](const double*, double* v)
      {
        v[0] = s / 3.0;
        v[1] = 2.0 * s / 3.0;
        v[2] = 2.0 * s / 3.0;
      });
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs);
    f->SetNumberOfSteps(1);
    f->SetTimeStep(0.01 / s);
    f->Update();
    vtkDataArray* n = f->GetOutput()->GetFieldData()->GetArray("SeedNormal");
    double nu[3] = { 0, 0, 0 };
    if (n)
    {
      n->GetTuple(0, nu);
    }
    std::printf("|v| = %g: normal (%g %g %g), %lld cells: %s\n", s, nu[0], nu[1], nu[2],
      static_cast<long long>(f->GetOutput()->GetNumberOfCells()), obs->All.c_str());
    FV_CHECK(obs->All.find("align") == std::string::npos, "|v| %g: not aligned", s);
    FV_CHECK(std::abs(nu[0] - 1.0 / 3) < 1e-12 && std::abs(nu[1] - 2.0 / 3) < 1e-12 &&
        std::abs(nu[2] - 2.0 / 3) < 1e-12,
      "|v| %g: normal (%g %g %g)", s, nu[0], nu[1], nu[2]);
    FV_CHECK(f->GetOutput()->GetNumberOfCells() > 0, "|v| %g: no flow volume", s);
  }
  auto field = Image(5, false, Rotation);
  vtkNew<fvtest::Messages> obs;
  auto f = Filter(field, obs, 0.7, 0.5, 0.5);
  f->AlignSeedWithFlowOff();
  f->SetSeedNormal(1e200, 1e200, 0);
  f->Update();
  vtkDataArray* n = f->GetOutput()->GetFieldData()->GetArray("SeedNormal");
  FV_CHECK(obs->Errors == 0 && n && std::abs(n->GetComponent(0, 0) - std::sqrt(0.5)) < 1e-15,
    "normal (1e200, 1e200, 0) refused: %s", obs->All.c_str());
  return EXIT_SUCCESS;
}

/// A property set to a bad value: (its name, the setter).
using PropertyCase = std::pair<const char*, std::function<void(vtkFlowVolumeFilter*)>>;

/// Each case must be an error that names its property, with an empty output.
int ExpectRefused(vtkImageData* field, const std::vector<PropertyCase>& cases)
{
  for (const auto& c : cases)
  {
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs, 0.7, 0.5, 0.5);
    c.second(f);
    f->Update();
    FV_CHECK(obs->Errors > 0 && obs->All.find(c.first) != std::string::npos &&
        f->GetOutput()->GetNumberOfCells() == 0,
      "bad %s: %s", c.first, obs->All.c_str());
  }
  return EXIT_SUCCESS;
}

int NaNPropertiesCase()
{
  auto field = Image(5, false, Rotation);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<PropertyCase> cases = {
    { "TimeStep", [=](vtkFlowVolumeFilter* f) { f->SetTimeStep(nan); } },
    { "AbsoluteTolerance", [=](vtkFlowVolumeFilter* f) { f->SetAbsoluteTolerance(nan); } },
    { "RelativeTolerance", [=](vtkFlowVolumeFilter* f) { f->SetRelativeTolerance(nan); } },
    { "MinimumStepSize", [=](vtkFlowVolumeFilter* f) { f->SetMinimumStepSize(nan); } },
    { "MaximumStepSize", [=](vtkFlowVolumeFilter* f) { f->SetMaximumStepSize(nan); } },
    { "MaximumEdgeLength", [=](vtkFlowVolumeFilter* f) { f->SetMaximumEdgeLength(nan); } },
    { "MaximumAngle", [=](vtkFlowVolumeFilter* f) { f->SetMaximumAngle(nan); } },
    { "SeedRadius", [=](vtkFlowVolumeFilter* f) { f->SetSeedRadius(nan); } },
    { "SeedCenter", [=](vtkFlowVolumeFilter* f) { f->SetSeedCenter(0.5, nan, 0.5); } },
    { "SeedNormal", [=](vtkFlowVolumeFilter* f) { f->SetSeedNormal(0, nan, 1); } },
  };
  return ExpectRefused(field, cases);
}

int HiddenPointCase()
{
  auto field = Image(5, false, Rotation);
  vtkNew<vtkUnsignedCharArray> ghost;
  ghost->SetName(vtkDataSetAttributes::GhostArrayName());
  ghost->SetNumberOfTuples(field->GetNumberOfPoints());
  ghost->Fill(0);
  ghost->SetValue(3, vtkDataSetAttributes::HIDDENPOINT);
  field->GetPointData()->AddArray(ghost);
  vtkNew<fvtest::Messages> obs;
  auto f = Filter(field, obs, 0.7, 0.5, 0.5);
  f->Update();
  FV_CHECK(obs->Errors == 0 && obs->All.find("HIDDENPOINT") != std::string::npos,
    "HIDDENPOINT not warned: %s", obs->All.c_str());
  return EXIT_SUCCESS;
}

int NaNSeedPointCase()
{
  // A seed source with a NaN point: its triangle is skipped (counted), and
  // the seed output (the seed used) holds only finite points.
  auto field = Image(5, false, Rotation);
  vtkNew<vtkPolyData> seed;
  vtkNew<vtkPoints> pts;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // In the plane y = 0.5, across the rotation's flow (+y there).
  const double xyz[5][3] = { { 0.6, 0.5, 0.4 }, { 0.7, 0.5, 0.4 }, { 0.7, 0.5, 0.5 },
    { 0.6, 0.5, 0.5 }, { nan, 0.5, 0.45 } };
  for (const auto& p : xyz)
  {
    pts->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 }, c[3] = { 3, 2, 4 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  polys->InsertNextCell(3, c);
  seed->SetPoints(pts);
  seed->SetPolys(polys);
  vtkNew<fvtest::Messages> obs;
  auto f = Filter(field, obs);
  f->SetSourceData(seed);
  f->SetSeedTypeToSource();
  f->Update();
  auto* used = vtkPolyData::SafeDownCast(f->GetOutputDataObject(1));
  bool finite = used && used->GetNumberOfPoints() == 4 && used->GetNumberOfCells() == 2;
  for (vtkIdType i = 0; used && i < used->GetNumberOfPoints(); ++i)
  {
    double p[3];
    used->GetPoint(i, p);
    finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  }
  FV_CHECK(finite && fvtest::Count(f->GetOutput(), "DegenerateSeedTriangles") == 1 &&
      f->GetOutput()->GetNumberOfCells() > 0,
    "NaN seed point: %lld points, %lld triangles used, %g degenerate, %lld tets: %s",
    static_cast<long long>(used ? used->GetNumberOfPoints() : -1),
    static_cast<long long>(used ? used->GetNumberOfCells() : -1),
    fvtest::Count(f->GetOutput(), "DegenerateSeedTriangles"),
    static_cast<long long>(f->GetOutput()->GetNumberOfCells()), obs->All.c_str());
  return EXIT_SUCCESS;
}

int IntegerPropertiesCase()
{
  // Values a clamp used to change silently: now refused, naming them.
  auto field = Image(5, false, Rotation);
  const std::vector<PropertyCase> cases = {
    { "MaximumNumberOfVertices", [](vtkFlowVolumeFilter* f) { f->SetMaximumNumberOfVertices(0); } },
    { "NumberOfSubSteps", [](vtkFlowVolumeFilter* f) { f->SetNumberOfSubSteps(0); } },
    { "MaximumNumberOfSubSteps",
      [](vtkFlowVolumeFilter* f) { f->SetMaximumNumberOfSubSteps(-5); } },
    { "NumberOfThreads", [](vtkFlowVolumeFilter* f) { f->SetNumberOfThreads(-1); } },
    { "MaximumAngle", [](vtkFlowVolumeFilter* f) { f->SetMaximumAngle(200.0); } },
    { "AbsoluteTolerance", [](vtkFlowVolumeFilter* f) { f->SetAbsoluteTolerance(-1e-6); } },
  };
  return ExpectRefused(field, cases);
}

/// A square seed source in the plane z = z0: n x n quads of size h from (x0, y0).
vtkSmartPointer<vtkPolyData> GridSeed(int n, double x0, double y0, double z0, double h)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      pts->InsertNextPoint(x0 + h * i / n, y0 + h * j / n, z0);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType q[4] = { j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1,
        (j + 1) * (n + 1) + i };
      polys->InsertNextCell(4, q);
    }
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

int SeedSizeCase()
{
  auto up = [](const double*, double* v)
  {
    v[0] = 0.1;
    v[1] = 0.2;
    v[2] = 1.0;
  };
  // A seed source with more points than the vertex cap: refused, naming both.
  {
    auto field = Image(5, false, up);
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs);
    f->SetSourceData(GridSeed(20, 0.4, 0.4, 0.2, 0.2)); // 441 points
    f->SetSeedTypeToSource();
    f->SetMaximumNumberOfVertices(400);
    f->Update();
    FV_CHECK(obs->Errors > 0 && obs->All.find("441 points") != std::string::npos &&
        obs->All.find("MaximumNumberOfVertices (400") != std::string::npos,
      "seed above the cap: %s", obs->All.c_str());
  }
  // A huge seed in a huge field (coordinates ~1e89): its triangles are not
  // degenerate (their area squared, ~1e356, would overflow). (Volumes, ~L^3,
  // hold to about 1e100.)
  {
    auto field = Image(5, false, up);
    field->SetSpacing(1e89, 1e89, 1e89);
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs);
    f->SetSourceData(GridSeed(2, 1.5e89, 1.5e89, 1e89, 1e89));
    f->SetSeedTypeToSource();
    f->SetTimeStep(1e88);
    f->SetNumberOfSteps(2);
    f->Update();
    FV_CHECK(obs->Errors == 0 && fvtest::Count(f->GetOutput(), "DegenerateSeedTriangles") == 0 &&
        f->GetOutput()->GetNumberOfCells() > 0,
      "seed of size 1e89: %s", obs->All.c_str());
  }
  // A seed 1e-7 of the field (DOPRI5): warned that the tolerance is near the
  // seed's size; 1e-2: no such warning.
  for (double r : { 1e-2, 1e-7 })
  {
    auto field = Image(9, false, Rotation);
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs, 0.7, 0.5, 0.5);
    f->SetSeedRadius(r);
    f->SetNumberOfSteps(3);
    f->Update();
    const bool warned = obs->All.find("integration noise") != std::string::npos;
    FV_CHECK(obs->Errors == 0 && warned == (r < 1e-3), "seed radius %g: %s", r, obs->All.c_str());
  }
  // A seed 1e-9 of what the flow moves it per step: only needles, dropped;
  // the message says why and what helps.
  {
    auto field = Image(5, false, up);
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs);
    f->SetSeedRadius(1e-10);
    f->SetTimeStep(0.1);
    f->SetIntegrator(vtkFlowVolumeFilter::RUNGE_KUTTA_4);
    f->Update();
    FV_CHECK(
      f->GetOutput()->GetNumberOfCells() == 0 && obs->All.find("needles") != std::string::npos,
      "needles: %lld tets: %s", static_cast<long long>(f->GetOutput()->GetNumberOfCells()),
      obs->All.c_str());
  }
  return EXIT_SUCCESS;
}

int MissingArrayCase()
{
  auto field = Image(5, false, Rotation);
  vtkNew<fvtest::Messages> obs;
  auto f = Filter(field, obs, 0.7, 0.5, 0.5);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Momentum");
  f->Update();
  FV_CHECK(obs->Errors > 0 && obs->All.find("point array 'Momentum'") != std::string::npos,
    "missing array not named: %s", obs->All.c_str());
  return EXIT_SUCCESS;
}

int HugeSeedCase()
{
#ifdef FV_SANITIZED
  std::printf("huge seed: skipped under the sanitizers (a failed allocation aborts there)\n");
  return EXIT_SUCCESS;
#else
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0)
  {
    // 1.5 GB of address space above what the process uses now.
    long pages = 0;
    if (FILE* s = std::fopen("/proc/self/statm", "r"))
    {
      if (std::fscanf(s, "%ld", &pages) != 1)
      {
        pages = 0;
      }
      std::fclose(s);
    }
    const rlim_t limit = static_cast<rlim_t>(pages) * sysconf(_SC_PAGESIZE) + (1536L << 20);
    struct rlimit rl = { limit, limit };
    setrlimit(RLIMIT_AS, &rl);
    auto field = Image(5, false, Rotation);
    vtkNew<fvtest::Messages> obs;
    auto f = Filter(field, obs, 0.7, 0.5, 0.5);
    f->SetNumberOfSides(10000000);
    f->SetMaximumNumberOfVertices(100000000);
    f->Update();
    std::printf("huge seed (child): %d errors: %s\n", obs->Errors, obs->Text.c_str());
    std::fflush(stdout);
    _exit(obs->Errors > 0 && f->GetOutput()->GetNumberOfCells() == 0 &&
          obs->All.find("memory") != std::string::npos
        ? 0
        : 3);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  FV_CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "huge seed: the child %s %d",
    WIFEXITED(status) ? "exited with" : "died of signal",
    WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
  return EXIT_SUCCESS;
#endif
}
}

int TestFlowVolumeAdversarial(int, char*[])
{
  int rc = EXIT_SUCCESS;
  for (auto* c : { JumpCase, ProgressCase, HugeTimeStepCase, ExtremeSpeedCase, NaNPropertiesCase,
         HiddenPointCase, NaNSeedPointCase, IntegerPropertiesCase, SeedSizeCase, MissingArrayCase,
         HugeSeedCase })
  {
    if (c() != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  return rc;
}
