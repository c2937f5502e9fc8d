// SPDX-License-Identifier: BSD-3-Clause
// Path volumes in the core: flowvolumes::Builder in an unsteady
// FunctionField with BuilderOptions::StartTime t0 != 0 (S_n at t0 + n dt).
// Four divergence-free unsteady flows (FlowVolumeUnsteadyFlows.h): rotation
// with a varying rate and axial speed and a varying strain against their
// closed-form flow maps, the 3D double gyre and the unsteady ABC flow
// against an independent reference RK4 (steps of 1e-4). Checked:
//  - every vertex of S_n against the exact position of its seed point at
//    t0 + n dt: DOPRI5 within its tolerance times its steps, RK4 within its
//    a priori bound and with its order (4) as the sub-steps shrink;
//  - each layer's tet volume against the same tets on the exact points, and
//    the volume enclosed by a closed seed (a sphere) carried to S_n against
//    the seed's own (the flows are divergence-free: for the linear two the
//    flow map is affine with determinant 1, so the polyhedron's volume is
//    kept exactly);
//  - conformity (every interior face shared by exactly two tets);
//  - upstream (Direction::Backward through RunBuild) against the flow map
//    backward in time from t0;
//  - a steady field at StartTime != 0 gives the points of StartTime 0.
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeBuilder.h"
#include "FlowVolumeCoreGrid.h"
#include "FlowVolumeRun.h"
#include "FlowVolumeTestUtilities.h"
#include "FlowVolumeUnsteadyFlows.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace
{
namespace fv = flowvolumes;
using fvunsteady::Flow;

constexpr double T0 = 0.3;  // the release time
constexpr double Dt = 0.05; // between surfaces
constexpr int Steps = 20;   // so S_N is at t0 + 1, one period of the modulation

fv::BuilderOptions Options(fv::IntegratorOptions::MethodType method, int subSteps, double tol)
{
  fv::BuilderOptions opt;
  opt.TimeStep = Dt;
  opt.StartTime = T0;
  opt.NumberOfSteps = Steps;
  opt.Integrator.Method = method;
  opt.Integrator.SubSteps = subSteps;
  opt.Integrator.AbsoluteTolerance = tol;
  opt.Integrator.RelativeTolerance = tol;
  opt.Refinement.Enabled = false; // every vertex a particle from S0
  opt.ComputeSeedPoints = true;
  return opt;
}

bool Build(const fv::Field& field, const fv::SeedSurface& seed, const fv::BuilderOptions& opt,
  fv::Direction direction, fv::BuilderOutput& out)
{
  std::string msg;
  const fv::Builder::Result r = fv::RunBuild(field, seed, opt, direction, 1, nullptr, out, msg);
  if (r != fv::Builder::Success)
  {
    std::printf("build failed: %s\n", msg.c_str());
  }
  return r == fv::Builder::Success;
}

/// DOPRI5 at tolerance 1e-10: the vertex errors within the tolerance times
/// the accepted sub-steps of a particle (each step's local error is held
/// under the tolerance; the global error is at most their sum, here with a
/// factor 10 for the growth of earlier errors over one time unit), the
/// layer volumes, conformity.
int CheckDopri(const Flow& flow, const fv::Field& field)
{
  const double tol = 1e-10;
  const fv::SeedSurface seed = fvunsteady::Disk(flow, T0, 16);
  fv::BuilderOutput out;
  FV_CHECK(
    Build(field, seed, Options(fv::IntegratorOptions::DOPRI5, 4, tol), fv::Direction::Forward, out),
    "%s", flow.Name.c_str());
  const fvunsteady::VertexErrors e = fvunsteady::Measure(flow, out, T0, Dt);
  const double particles = static_cast<double>(seed.Points.size() / 3);
  const double stepsPerParticle = out.Counters.Integration.Steps / particles;
  const double scale = 1.0 +
    std::sqrt(flow.Center[0] * flow.Center[0] + flow.Center[1] * flow.Center[1] +
      flow.Center[2] * flow.Center[2]);
  const double bound = 10.0 * tol * scale * stepsPerParticle;
  std::vector<double> built, exact;
  fvunsteady::LayerVolumes(flow, out, T0, Dt, built, exact);
  double worstLayer = 0.0;
  for (std::size_t l = 0; l < built.size(); ++l)
  {
    worstLayer = std::max(worstLayer, std::abs(built[l] / exact[l] - 1.0));
  }
  std::printf("%s, DOPRI5 tol %g: %lld points, max vertex error %.3g (bound %.3g: %.0f steps "
              "per particle), age array error %.3g, layer volume vs exact points %.3g\n",
    flow.Name.c_str(), tol, static_cast<long long>(e.Points), e.Max, bound, stepsPerParticle,
    e.TimeArray, worstLayer);
  FV_CHECK(e.Points == (Steps + 1) * static_cast<std::int64_t>(particles), "%s points %lld",
    flow.Name.c_str(), static_cast<long long>(e.Points));
  FV_CHECK(e.Max <= bound, "%s: vertex error %g > %g", flow.Name.c_str(), e.Max, bound);
  FV_CHECK(e.TimeArray <= 1e-12, "%s: age error %g", flow.Name.c_str(), e.TimeArray);
  FV_CHECK(static_cast<int>(built.size()) == Steps, "%s layers", flow.Name.c_str());
  FV_CHECK(worstLayer <= 1e-6, "%s: layer volume error %g", flow.Name.c_str(), worstLayer);
  FV_CHECK(out.Counters.FrozenVertices() == 0, "%s: frozen", flow.Name.c_str());
  FV_CHECK(out.Counters.FoldedPrisms == 0 && out.Counters.DroppedTets == 0 &&
      out.Counters.InvertedTets == 0,
    "%s: %lld folded prisms, %lld dropped tets, %lld inverted", flow.Name.c_str(),
    static_cast<long long>(out.Counters.FoldedPrisms),
    static_cast<long long>(out.Counters.DroppedTets),
    static_cast<long long>(out.Counters.InvertedTets));
  const std::string conf = fvtest::CheckConformity(fvtest::ToGrid(out), Steps, true);
  FV_CHECK(conf.empty(), "%s: %s", flow.Name.c_str(), conf.c_str());
  // With refinement (re-advected midpoints: exact positions too) the mesh
  // still conforms and the inserted vertices are on the flow map.
  fv::BuilderOptions ref = Options(fv::IntegratorOptions::DOPRI5, 4, tol);
  ref.Refinement.Enabled = true;
  ref.Refinement.MaximumEdgeLength = 0.6 * flow.Radius;
  ref.Refinement.Midpoints = fv::RefinementOptions::Readvect;
  fv::BuilderOutput refined;
  FV_CHECK(Build(field, seed, ref, fv::Direction::Forward, refined), "%s", flow.Name.c_str());
  const fvunsteady::VertexErrors er = fvunsteady::Measure(flow, refined, T0, Dt);
  std::printf("  refined: %lld splits, %lld points, max vertex error %.3g\n",
    static_cast<long long>(refined.Counters.Splits), static_cast<long long>(er.Points), er.Max);
  FV_CHECK(refined.Counters.Splits > 0, "%s: no splits", flow.Name.c_str());
  // Where a refined layer folds (the double gyre shears the disk; a prism
  // or two of the thinner refined layers fold), the mesh conforms around
  // the holes left: against the same run with the folds kept.
  fv::BuilderOutput kept;
  ref.DropFoldedPrisms = false;
  FV_CHECK(Build(field, seed, ref, fv::Direction::Forward, kept), "%s", flow.Name.c_str());
  const std::string rconf =
    fvtest::CheckConformityWithFolds(fvtest::ToGrid(refined), fvtest::ToGrid(kept), Steps);
  std::printf("  refined: %lld folded prisms left out, conformity %s\n",
    static_cast<long long>(refined.Counters.FoldedPrisms), rconf.empty() ? "ok" : rconf.c_str());
  FV_CHECK(refined.Counters.FoldedPrisms <= 4, "%s refined: %lld folded prisms", flow.Name.c_str(),
    static_cast<long long>(refined.Counters.FoldedPrisms));
  FV_CHECK(rconf.empty(), "%s refined: %s", flow.Name.c_str(), rconf.c_str());
  return EXIT_SUCCESS;
}

/// RK4 with 1, 2, 4, 8 sub-steps per layer: the error within the a priori
/// bound of classic RK4, T L^5 h^4 R / 120 times 10 (L: the flow's rate,
/// R: the largest distance moved or held, 1 here; the local error per step
/// is about (L h)^5 R / 120), and falling as h^4 (observed order 3.5 .. 4.7
/// between consecutive halvings while the error is above 1e-12).
int CheckRK4(const Flow& flow, const fv::Field& field)
{
  const fv::SeedSurface seed = fvunsteady::Disk(flow, T0, 16);
  double previous = 0.0;
  for (int sub = 1; sub <= 8; sub *= 2)
  {
    fv::BuilderOutput out;
    FV_CHECK(Build(field, seed, Options(fv::IntegratorOptions::RK4, sub, 0.0),
               fv::Direction::Forward, out),
      "%s", flow.Name.c_str());
    const double err = fvunsteady::Measure(flow, out, T0, Dt).Max;
    const double h = Dt / sub, T = Steps * Dt, L = flow.Rate;
    const double bound = 10.0 * T * std::pow(L, 5) * std::pow(h, 4) / 120.0;
    const double order = previous > 0.0 ? std::log2(previous / err) : 0.0;
    std::printf("%s, RK4 h = %g: max vertex error %.3g (bound %.3g)%s%.2f\n", flow.Name.c_str(), h,
      err, bound, previous > 0.0 ? ", order " : "", order);
    FV_CHECK(err <= bound, "%s RK4 h %g: error %g > %g", flow.Name.c_str(), h, err, bound);
    if (previous > 1e-12 && err > 1e-12)
    {
      FV_CHECK(order >= 3.5 && order <= 4.7, "%s RK4: order %g", flow.Name.c_str(), order);
    }
    previous = err;
  }
  return EXIT_SUCCESS;
}

/// A closed seed (a sphere of 128 triangles) carried to every S_n: the
/// volume it encloses against the seed's (the flow keeps volumes). For the
/// linear flows the flow map is affine with determinant 1 and the
/// polyhedron's volume is kept exactly (to the integration error); for the
/// double gyre and ABC the faces of S_n are flat approximations of the
/// curved image of the seed's, the volume is kept to that approximation.
int CheckEnclosedVolume(const Flow& flow, const fv::Field& field, double bound)
{
  const fv::SeedSurface sphere = fvunsteady::Sphere(flow.Center, flow.Radius, 2);
  fv::BuilderOptions opt = Options(fv::IntegratorOptions::DOPRI5, 4, 1e-12);
  opt.DropFoldedPrisms = false; // a closed surface: its back half moves into the volume
  fv::BuilderOutput out;
  FV_CHECK(Build(field, sphere, opt, fv::Direction::Forward, out), "%s", flow.Name.c_str());
  // The surface S_n on the seed's triangles: each output point to the seed
  // point it came from (its SeedPoint).
  std::map<std::array<double, 3>, std::size_t> index;
  const std::size_t ns = sphere.Points.size() / 3;
  for (std::size_t i = 0; i < ns; ++i)
  {
    index[{ sphere.Points[3 * i], sphere.Points[3 * i + 1], sphere.Points[3 * i + 2] }] = i;
  }
  std::vector<std::vector<double>> surfaces(Steps + 1, std::vector<double>(3 * ns, HUGE_VAL));
  for (std::int64_t p = 0; p < out.GetNumberOfPoints(); ++p)
  {
    const double* s = &out.SeedPoints[3 * p];
    auto it = index.find({ s[0], s[1], s[2] });
    FV_CHECK(it != index.end(), "%s: a point without its seed point", flow.Name.c_str());
    std::copy(
      &out.Points[3 * p], &out.Points[3 * p] + 3, &surfaces[out.PointStep[p]][3 * it->second]);
  }
  const double v0 = fvunsteady::Enclosed(sphere, surfaces[0].data());
  double worst = 0.0;
  for (int n = 1; n <= Steps; ++n)
  {
    for (double c : surfaces[n])
    {
      FV_CHECK(c != HUGE_VAL, "%s: S_%d misses a point", flow.Name.c_str(), n);
    }
    worst = std::max(worst, std::abs(fvunsteady::Enclosed(sphere, surfaces[n].data()) / v0 - 1.0));
  }
  std::printf("%s: closed seed (%zu points), enclosed volume of S_n / S_0 - 1: worst %.3g "
              "(bound %.3g)\n",
    flow.Name.c_str(), ns, worst, bound);
  FV_CHECK(v0 > 0.0, "%s: seed volume %g", flow.Name.c_str(), v0);
  FV_CHECK(worst <= bound, "%s: enclosed volume error %g > %g", flow.Name.c_str(), worst, bound);
  return EXIT_SUCCESS;
}

/// Upstream: Direction::Backward in RunBuild, point step indices -n, every
/// vertex against the flow map from t0 back to t0 - n dt.
int CheckUpstream(const Flow& flow, const fv::Field& field)
{
  const double tol = 1e-10;
  const fv::SeedSurface seed = fvunsteady::Disk(flow, T0, 16);
  fv::BuilderOutput out;
  FV_CHECK(Build(field, seed, Options(fv::IntegratorOptions::DOPRI5, 4, tol),
             fv::Direction::Backward, out),
    "%s", flow.Name.c_str());
  int lowest = 0;
  for (std::int64_t i = 0; i < out.GetNumberOfPoints(); ++i)
  {
    lowest = std::min(lowest, out.PointStep[i]);
  }
  const fvunsteady::VertexErrors e = fvunsteady::Measure(flow, out, T0, Dt);
  std::printf("%s upstream: surfaces down to S_%d (t = %g), max vertex error %.3g, age array "
              "error %.3g\n",
    flow.Name.c_str(), lowest, T0 + lowest * Dt, e.Max, e.TimeArray);
  FV_CHECK(lowest == -Steps, "%s upstream: lowest step %d", flow.Name.c_str(), lowest);
  FV_CHECK(e.Max <= 1e-7, "%s upstream: vertex error %g", flow.Name.c_str(), e.Max);
  FV_CHECK(e.TimeArray <= 1e-12, "%s upstream: age error %g", flow.Name.c_str(), e.TimeArray);
  return EXIT_SUCCESS;
}

/// A steady field released at t0 != 0 gives, point for point, the flow
/// volume released at 0: RK4 bit for bit where t0 + n dt is exact in binary
/// (dt = 1/16), to round-off else (the integrator's sub-step times are
/// absolute, t0 + ..., so their rounding, and with DOPRI5 the step sizes
/// taken from them, differ from those of t0 = 0 in the last bits).
int CheckSteadyStartTime()
{
  const double box[6] = { -10, 10, -10, 10, -10, 10 };
  fv::FunctionField abc([](const double* x, double* v) { fv::flows::ABC(x, v); }, box);
  const double c[3] = { 0.5, 0.5, 0.5 }, u[3] = { 1, 0, 0 }, w[3] = { 0, 1, 0 };
  fv::SeedSurface seed;
  fv::Disk(c, u, w, 0.1, 16, 2, seed);
  for (int method = 0; method < 2; ++method)
  {
    for (const double dt : { 0.0625, 0.05 })
    {
      for (const double t0 : { 1.0, 0.3, -2.75 })
      {
        fv::BuilderOptions opt =
          Options(static_cast<fv::IntegratorOptions::MethodType>(method), 4, 1e-8);
        opt.TimeStep = dt;
        opt.Refinement.Enabled = true; // the default refinement, angle 10 degrees
        opt.Refinement.MaximumEdgeLength = 0.05;
        opt.StartTime = 0.0;
        fv::BuilderOutput a, b;
        FV_CHECK(Build(abc, seed, opt, fv::Direction::Both, a), "steady");
        opt.StartTime = t0;
        FV_CHECK(Build(abc, seed, opt, fv::Direction::Both, b), "steady at %g", t0);
        FV_CHECK(a.GetNumberOfPoints() == b.GetNumberOfPoints() &&
            a.GetNumberOfTets() == b.GetNumberOfTets(),
          "steady at t0 %g: %lld / %lld points", t0, static_cast<long long>(a.GetNumberOfPoints()),
          static_cast<long long>(b.GetNumberOfPoints()));
        double d = 0.0, dtime = 0.0;
        for (std::size_t i = 0; i < a.Points.size(); ++i)
        {
          d = std::max(d, std::abs(a.Points[i] - b.Points[i]));
        }
        for (std::size_t i = 0; i < a.PointTime.size(); ++i)
        {
          dtime = std::max(dtime, std::abs(a.PointTime[i] - b.PointTime[i]));
        }
        const bool same =
          std::memcmp(a.Points.data(), b.Points.data(), a.Points.size() * sizeof(double)) == 0;
        const bool exactTimes = dt == 0.0625 && method == 0;
        std::printf("steady ABC, %s, dt %g, StartTime %g vs 0: %lld points, %s (max "
                    "difference %.3g), age array difference %.3g\n",
          method ? "DOPRI5" : "RK4", dt, t0, static_cast<long long>(a.GetNumberOfPoints()),
          same ? "bit for bit" : "not bit for bit", d, dtime);
        FV_CHECK(!exactTimes || same, "steady at t0 %g, dt %g: not bit for bit (%g)", t0, dt, d);
        FV_CHECK(d <= 1e-13, "steady at t0 %g, dt %g: points differ by %g", t0, dt, d);
        FV_CHECK(dtime <= 1e-12, "steady at t0 %g: ages differ by %g", t0, dtime);
      }
    }
  }
  return EXIT_SUCCESS;
}
} // namespace

int TestFlowVolumePathVolume(int, char*[])
{
  const std::vector<Flow> flows = fvunsteady::Flows();
  // The reference RK4's own error (steps 1e-4 against 2e-4, Richardson:
  // the difference times 16/15), at the end of the longest interval.
  for (const Flow& flow : flows)
  {
    if (flow.Map)
    {
      continue;
    }
    double a[3], b[3];
    fvunsteady::Reference(flow, flow.Center, T0, T0 + Steps * Dt, 1e-4, a);
    fvunsteady::Reference(flow, flow.Center, T0, T0 + Steps * Dt, 2e-4, b);
    const double est = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                         (a[2] - b[2]) * (a[2] - b[2])) /
      15.0;
    std::printf("%s: reference RK4 error estimate %.3g\n", flow.Name.c_str(), est);
    FV_CHECK(est <= 1e-12, "%s: reference error %g", flow.Name.c_str(), est);
  }
  for (const Flow& flow : flows)
  {
    fv::FunctionField field(fv::FunctionField::UnsteadyFunction(flow.V), flow.Bounds);
    FV_CHECK(!field.IsSteady(), "unsteady field steady");
    if (CheckDopri(flow, field) != EXIT_SUCCESS || CheckRK4(flow, field) != EXIT_SUCCESS ||
      CheckEnclosedVolume(flow, field, flow.Map ? 1e-9 : 2e-3) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    if ((flow.Name == "unsteady rotation" || flow.Name == "3D double gyre") &&
      CheckUpstream(flow, field) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return CheckSteadyStartTime();
}
