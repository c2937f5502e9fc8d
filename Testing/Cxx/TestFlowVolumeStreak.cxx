// SPDX-License-Identifier: BSD-3-Clause
// Streak volumes (flowvolumes::StreakVolume) in unsteady fields with
// closed-form flow maps: every vertex against the flow map of its release
// point and time, each layer's volume against the flux through the seed
// during its release interval, the density scale against the Jacobian of
// the flow map, conformity, incremental == from scratch (bit for bit), a
// steady field against the builder's flow volume, budgets and bad input.
#include "FlowVolumeBuilder.h"
#include "FlowVolumeCoreGrid.h"
#include "FlowVolumeGeometry.h"
#include "FlowVolumeStreak.h"
#include "FlowVolumeStreakFlows.h"
#include "FlowVolumeStreakSession.h"
#include "FlowVolumeTestUtilities.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>

namespace
{
namespace fv = flowvolumes;
using fvtest::Compressible;
using fvtest::Flow;
using fvtest::Rotation;
using fvtest::Strain;
const double Pi = 3.14159265358979323846;

fv::SeedSurface SeedOf(const Flow& f, double r, int sides, int rings)
{
  fv::SeedSurface s;
  fv::Disk(f.Center, f.U, f.W, r, sides, rings, s);
  return s;
}

fv::BuilderOptions Options()
{
  fv::BuilderOptions o;
  o.TimeStep = 0.1;
  o.StartTime = 0.05;
  o.NumberOfSteps = 6;
  o.Integrator.AbsoluteTolerance = 1e-12;
  o.Integrator.RelativeTolerance = 1e-12;
  o.Refinement.MaximumEdgeLength = 0.09;
  o.Refinement.MaximumAngle = 3.0;
  o.ComputeSeedPoints = true;
  return o;
}

/// Every point against the flow map of its release point (SeedPoints) and
/// release time (T - Time, on the release grid); the worst distance.
double WorstVertexError(
  const Flow& f, const fv::BuilderOutput& out, double T, const fv::BuilderOptions& o, int& offGrid)
{
  double worst = 0.0;
  offGrid = 0;
  for (std::int64_t i = 0; i < out.GetNumberOfPoints(); ++i)
  {
    const double ts = T - out.PointTime[i];
    const double j = (ts - o.StartTime) / o.TimeStep;
    if (ts != T && std::abs(j - std::round(j)) > 1e-9)
    {
      ++offGrid;
    }
    double x[3];
    f.Map(&out.SeedPoints[3 * i], ts, T, x);
    worst = std::max(worst, std::sqrt(fv::Dist2(x, &out.Points[3 * i])));
  }
  return worst;
}

/// Per layer (cell StepIndex): the signed volume and the release time of
/// its younger surface (T - Time of a point of surface k).
std::vector<std::array<double, 2>> Layers(const fv::BuilderOutput& out, double T)
{
  std::vector<std::array<double, 2>> layers;
  for (std::int64_t c = 0; c < out.GetNumberOfTets(); ++c)
  {
    const std::int64_t* id = &out.Connectivity[4 * c];
    const int k = out.CellStep[c];
    if (k >= static_cast<int>(layers.size()))
    {
      layers.resize(k + 1, { 0.0, 0.0 });
    }
    layers[k][0] += fv::Volume6(&out.Points[3 * id[0]], &out.Points[3 * id[1]],
                      &out.Points[3 * id[2]], &out.Points[3 * id[3]]) /
      6.0;
    for (int v = 0; v < 4; ++v)
    {
      if (out.PointStep[id[v]] == k)
      {
        layers[k][1] = T - out.PointTime[id[v]];
      }
    }
  }
  return layers;
}

int CheckClosedForm(const Flow& f, bool history)
{
  const fv::FunctionField field(f.V, f.Box);
  const fv::BuilderOptions o = Options();
  const int sides = 16;
  const double r = 0.25;
  const double area = 0.5 * sides * r * r * std::sin(2.0 * Pi / sides);
  fv::StreakVolume streak(SeedOf(f, r, sides, 2), o);
  for (const double T : { 0.05, 0.33, 0.65, 0.97, 1.234 })
  {
    const std::string err = streak.AdvanceTo(field, T, history);
    FV_CHECK(err.empty(), "%s", err.c_str());
    fv::BuilderOutput out;
    streak.Write(out);
    int offGrid = 0;
    const double worst = WorstVertexError(f, out, T, o, offGrid);
    const auto& sc = streak.GetStreakCounters();
    std::printf("%s%s T = %g: %lld points, %lld tets, %lld vertices a surface, %lld splits, "
                "%lld exact and %lld estimated new particles, worst vertex error %.3g\n",
      f.Name, history ? "" : " (estimated)", T, static_cast<long long>(out.GetNumberOfPoints()),
      static_cast<long long>(out.GetNumberOfTets()),
      static_cast<long long>(streak.GetNumberOfVertices()),
      static_cast<long long>(out.Counters.Splits), static_cast<long long>(sc.ExactParticles),
      static_cast<long long>(sc.EstimatedParticles), worst);
    FV_CHECK(offGrid == 0, "%d points released off the release times", offGrid);
    FV_CHECK(worst < (history ? 1e-9 : 2e-3), "vertex error %g", worst);
    const int expectedLayers =
      std::min(o.NumberOfSteps, static_cast<int>(std::ceil((T - o.StartTime) / o.TimeStep - 1e-9)));
    const auto layers = Layers(out, T);
    FV_CHECK(static_cast<int>(layers.size()) == expectedLayers, "%d layers, not %d",
      static_cast<int>(layers.size()), expectedLayers);
    if (T == o.StartTime)
    {
      FV_CHECK(out.GetNumberOfTets() == 0 && out.GetNumberOfPoints() > 0, "at t0: the seed only");
      continue;
    }
    auto ug = fvtest::ToGrid(out);
    const std::string conf = fvtest::CheckConformity(ug, static_cast<int>(layers.size()), true);
    FV_CHECK(conf.empty(), "%s", conf.c_str());
    FV_CHECK(out.Counters.DroppedTets == 0 && out.Counters.FoldedTets == 0, "dropped %lld",
      static_cast<long long>(out.Counters.DroppedTets));
    const double g = (T - o.StartTime) / o.TimeStep;
    const bool onGrid = std::abs(g - std::round(g)) < 1e-9;
    for (std::size_t k = 0; k < layers.size(); ++k)
    {
      const double young = layers[k][1];
      // The smoke of layer k was released between its surfaces' release
      // times: [young - dt, young], or [last release, T] for the partial one.
      double from = young - o.TimeStep, to = young;
      if (young == T && !onGrid)
      {
        from = o.StartTime + std::floor((T - o.StartTime) / o.TimeStep + 1e-9) * o.TimeStep;
      }
      if (f.FluxIntegral)
      {
        const double flux = area * f.FluxIntegral(from, to);
        const double rel = std::abs(layers[k][0] / flux - 1.0);
        FV_CHECK(rel < 1e-2, "%s layer %d: volume %.12g, flux %.12g (%g)", f.Name,
          static_cast<int>(k), layers[k][0], flux, rel);
      }
    }
    // The density scale: 1 / det of the flow map since the layer was
    // complete (the release time of its younger surface); 1 in the partial
    // layer.
    double worstDensity = 0.0;
    for (std::int64_t c = 0; c < out.GetNumberOfTets(); ++c)
    {
      const double young = layers[out.CellStep[c]][1];
      const double expected = young == T ? 1.0 : 1.0 / f.Jacobian(young, T);
      worstDensity = std::max(worstDensity, std::abs(out.DensityScale[c] / expected - 1.0));
    }
    FV_CHECK(worstDensity < (history ? 1e-6 : 5e-2), "density scale off by %g", worstDensity);
  }
  return EXIT_SUCCESS;
}

/// The worst relative difference of a full layer's volume from the flux
/// through the seed during its release interval, at T = 1.25 with time step
/// dt and the layers of 0.6 in time.
double WorstFluxError(const Flow& f, double dt)
{
  const fv::FunctionField field(f.V, f.Box);
  fv::BuilderOptions o = Options();
  o.TimeStep = dt;
  o.NumberOfSteps = static_cast<int>(std::lround(0.6 / dt));
  o.Refinement.Enabled = false;
  const int sides = 16;
  const double r = 0.25;
  const double area = 0.5 * sides * r * r * std::sin(2.0 * Pi / sides);
  fv::StreakVolume streak(SeedOf(f, r, sides, 2), o);
  const double T = 1.25;
  if (!streak.AdvanceTo(field, T, true).empty())
  {
    return HUGE_VAL;
  }
  fv::BuilderOutput out;
  streak.Write(out);
  double worst = 0.0;
  for (const auto& layer : Layers(out, T))
  {
    if (layer[1] < T)
    {
      const double flux = area * f.FluxIntegral(layer[1] - dt, layer[1]);
      worst = std::max(worst, std::abs(layer[0] / flux - 1.0));
    }
  }
  return worst;
}

/// Volume conservation: the layers' volumes converge to the fluxes. The
/// straight prisms miss the twisted side wall of the smoke by a tent on each
/// rim quadrilateral, all leaning the same way (the global vertex order
/// grows around the rim): O(dt^2) a layer, so the relative error is first
/// order in dt (and in the rim's edge length).
int CheckFluxConvergence()
{
  for (const Flow& f : { Rotation(), Strain() })
  {
    const double e1 = WorstFluxError(f, 0.1), e2 = WorstFluxError(f, 0.05),
                 e3 = WorstFluxError(f, 0.025);
    std::printf(
      "%s: layer volume / flux - 1 at dt 0.1, 0.05, 0.025: %.3g %.3g %.3g\n", f.Name, e1, e2, e3);
    FV_CHECK(e2 < 0.75 * e1 && e3 < 0.75 * e2 && e3 < 2.5e-3, "no convergence");
  }
  return EXIT_SUCCESS;
}

bool SameOutput(const fv::BuilderOutput& a, const fv::BuilderOutput& b)
{
  auto same = [](const auto& x, const auto& y)
  {
    return x.size() == y.size() &&
      (x.size() == 0 || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return same(a.Points, b.Points) && same(a.PointTime, b.PointTime) &&
    same(a.PointStep, b.PointStep) && same(a.PointState, b.PointState) &&
    same(a.Connectivity, b.Connectivity) && same(a.CellStep, b.CellStep) &&
    same(a.Volume, b.Volume) && same(a.DensityScale, b.DensityScale) &&
    same(a.SeedPoints, b.SeedPoints);
}

/// AdvanceTo(T1), AdvanceTo(T2), ... equals a fresh AdvanceTo(T2), bit for
/// bit, with and without history.
int CheckIncremental()
{
  const Flow f = Strain();
  const fv::FunctionField field(f.V, f.Box);
  for (const bool history : { true, false })
  {
    fv::StreakVolume a(SeedOf(f, 0.25, 16, 2), Options());
    const double times[] = { 0.12, 0.3, 0.31, 0.77, 0.95, 1.43 };
    for (const double T : times)
    {
      FV_CHECK(a.AdvanceTo(field, T, history).empty(), "advance to %g", T);
      fv::StreakVolume b(SeedOf(f, 0.25, 16, 2), Options());
      FV_CHECK(b.AdvanceTo(field, T, history).empty(), "fresh advance to %g", T);
      fv::BuilderOutput oa, ob;
      a.Write(oa);
      b.Write(ob);
      FV_CHECK(SameOutput(oa, ob), "incremental != from scratch at %g (history %d)", T, history);
    }
    std::printf("incremental == from scratch, bit for bit, at %zu view times (history %d)\n",
      sizeof(times) / sizeof(times[0]), history);
  }
  return EXIT_SUCCESS;
}

/// A steady field: at t0 + K dt (K >= N) the streak volume is the flow
/// volume. RK4 with dt a power of two and refinement off: the same arrays,
/// bit for bit. Refinement on (history, the builder re-advecting): the same
/// layers, every builder vertex found on its surface of the streak volume
/// at the same place.
int CheckSteady()
{
  const double box[6] = { -10, 10, -10, 10, -10, 10 };
  const fv::FunctionField abc(
    [](const double* x, double* v)
    {
      v[0] = std::sin(x[2]) + 0.8 * std::cos(x[1]);
      v[1] = 0.6 * std::sin(x[0]) + std::cos(x[2]);
      v[2] = 0.8 * std::sin(x[1]) + 0.6 * std::cos(x[0]);
    },
    box);
  const double c[3] = { 0.5, 0.5, 0.5 }, u[3] = { 1, 0, 0 }, w[3] = { 0, 1, 0 };
  fv::SeedSurface seed;
  fv::Disk(c, u, w, 0.3, 16, 2, seed);
  fv::BuilderOptions o;
  o.TimeStep = 0.125;
  o.NumberOfSteps = 8;
  o.Integrator.Method = fv::IntegratorOptions::RK4;
  o.Refinement.Enabled = false;
  o.ComputeSeedPoints = true;
  fv::BuilderOutput flow, streakOut;
  std::string msg;
  FV_CHECK(fv::Builder::Run(abc, seed, o, flow, msg) == fv::Builder::Success, "%s", msg.c_str());
  fv::StreakVolume streak(seed, o);
  for (int frame = 0; frame <= 11; ++frame)
  {
    FV_CHECK(streak.AdvanceTo(abc, frame * o.TimeStep, false).empty(), "frame %d", frame);
  }
  streak.Write(streakOut);
  FV_CHECK(SameOutput(flow, streakOut), "steady RK4: the streak volume is not the flow volume");
  std::printf("steady, RK4, no refinement: the streak volume at t0 + 11 dt is the flow volume "
              "(%lld points, %lld tets), bit for bit\n",
    static_cast<long long>(flow.GetNumberOfPoints()),
    static_cast<long long>(flow.GetNumberOfTets()));

  o.Integrator.Method = fv::IntegratorOptions::DOPRI5;
  o.Integrator.AbsoluteTolerance = 1e-11;
  o.Integrator.RelativeTolerance = 1e-11;
  o.Refinement.Enabled = true;
  o.Refinement.MaximumAngle = 5.0;
  o.Refinement.MaximumEdgeLength = 0.12;
  o.Refinement.Midpoints = fv::RefinementOptions::Readvect;
  FV_CHECK(fv::Builder::Run(abc, seed, o, flow, msg) == fv::Builder::Success, "%s", msg.c_str());
  fv::StreakVolume refined(seed, o);
  FV_CHECK(refined.AdvanceTo(abc, 1.25, true).empty(), "refined advance");
  refined.Write(streakOut);
  std::map<std::array<double, 4>, const double*> at;
  for (std::int64_t i = 0; i < streakOut.GetNumberOfPoints(); ++i)
  {
    const double* s = &streakOut.SeedPoints[3 * i];
    at[{ static_cast<double>(streakOut.PointStep[i]), s[0], s[1], s[2] }] =
      &streakOut.Points[3 * i];
  }
  std::int64_t found = 0;
  double worst = 0.0;
  for (std::int64_t i = 0; i < flow.GetNumberOfPoints(); ++i)
  {
    const double* s = &flow.SeedPoints[3 * i];
    auto it = at.find({ static_cast<double>(flow.PointStep[i]), s[0], s[1], s[2] });
    if (it != at.end())
    {
      ++found;
      worst = std::max(worst, std::sqrt(fv::Dist2(it->second, &flow.Points[3 * i])));
    }
  }
  const auto lf = Layers(flow, 0.0), ls = Layers(streakOut, 0.0);
  FV_CHECK(lf.size() == ls.size(), "%zu layers against %zu", ls.size(), lf.size());
  double worstVolume = 0.0;
  for (std::size_t k = 0; k < lf.size(); ++k)
  {
    worstVolume = std::max(worstVolume, std::abs(ls[k][0] / lf[k][0] - 1.0));
  }
  std::printf("steady, refined: %lld of %lld flow-volume vertices on the streak volume's surfaces "
              "(worst distance %.3g), %lld vertices a surface (on every one) against %lld on the "
              "flow volume's last, "
              "layer volumes within %.3g\n",
    static_cast<long long>(found), static_cast<long long>(flow.GetNumberOfPoints()), worst,
    static_cast<long long>(refined.GetNumberOfVertices()),
    static_cast<long long>(std::count(
      flow.PointStep.data(), flow.PointStep.data() + flow.PointStep.size(), o.NumberOfSteps)),
    worstVolume);
  FV_CHECK(found == flow.GetNumberOfPoints(), "%lld builder vertices not found",
    static_cast<long long>(flow.GetNumberOfPoints() - found));
  FV_CHECK(worst < 1e-7, "distance %g", worst);
  FV_CHECK(worstVolume < 1e-2, "layer volumes differ by %g", worstVolume);
  const std::string conf =
    fvtest::CheckConformity(fvtest::ToGrid(streakOut), o.NumberOfSteps, true);
  FV_CHECK(conf.empty(), "%s", conf.c_str());
  return EXIT_SUCCESS;
}

/// The per-frame work is flat: with frames at half the release interval,
/// a frame either crosses a release (every particle advanced dt, and the
/// view) or not (the view only: the vertices carried from the last release).
/// Once the streak volume is full, the particles advanced each release
/// interval (two frames) are the same, and in a steady rotation so are the
/// integration steps (within 1%).
int CheckFlatCost()
{
  const Flow f = Rotation();
  const double box[6] = { -5, 5, -5, 5, -1, 30 };
  const fv::FunctionField steady(
    [](const double* x, double* v)
    {
      v[0] = -x[1];
      v[1] = x[0];
      v[2] = 1.0;
    },
    box);
  const fv::FunctionField unsteady(f.V, f.Box);
  for (const fv::Field* field :
    { static_cast<const fv::Field*>(&steady), static_cast<const fv::Field*>(&unsteady) })
  {
    fv::BuilderOptions o = Options();
    fv::StreakVolume s(SeedOf(f, 0.25, 16, 2), o);
    std::int64_t lo = -1, hi = 0, last = 0, plo = -1, phi = 0, plast = 0;
    fv::BuilderOutput out;
    for (int frame = 0; frame <= 60; ++frame)
    {
      FV_CHECK(s.AdvanceTo(*field, o.StartTime + 0.05 * frame, false).empty(), "frame %d", frame);
      s.Write(out);
      const std::int64_t steps = out.Counters.Integration.Steps;
      const std::int64_t parts =
        s.GetStreakCounters().AdvancedParticles + s.GetStreakCounters().ViewParticles;
      if (frame % 2 == 0 && frame >= 2 * o.NumberOfSteps + 2)
      {
        lo = lo < 0 ? steps - last : std::min(lo, steps - last);
        hi = std::max(hi, steps - last);
        plo = plo < 0 ? parts - plast : std::min(plo, parts - plast);
        phi = std::max(phi, parts - plast);
      }
      if (frame % 2 == 0)
      {
        last = steps;
        plast = parts;
      }
    }
    std::printf("flat cost (%s): %lld to %lld particles advanced and %lld to %lld integration "
                "steps a release interval (two frames)\n",
      field == &steady ? "steady" : "unsteady", static_cast<long long>(plo),
      static_cast<long long>(phi), static_cast<long long>(lo), static_cast<long long>(hi));
    FV_CHECK(plo == phi, "particles per release interval from %lld to %lld",
      static_cast<long long>(plo), static_cast<long long>(phi));
    FV_CHECK(field != &steady || hi <= 1.01 * lo, "steps per release interval from %lld to %lld",
      static_cast<long long>(lo), static_cast<long long>(hi));
  }
  return EXIT_SUCCESS;
}

/// The budgets: the vertex cap and the tet budget hold, counted.
int CheckBudgets()
{
  const Flow f = Strain();
  const fv::FunctionField field(f.V, f.Box);
  fv::BuilderOptions o = Options();
  o.Refinement.MaximumNumberOfVertices = 60;
  fv::StreakVolume capped(SeedOf(f, 0.25, 16, 2), o);
  FV_CHECK(capped.AdvanceTo(field, 1.5, false).empty(), "capped");
  fv::BuilderOutput out;
  capped.Write(out);
  FV_CHECK(capped.GetNumberOfVertices() <= 60 && out.Counters.CapReachedAtStep >= 0 &&
      out.Counters.SplitsRefusedByCap > 0,
    "vertex cap: %lld vertices", static_cast<long long>(capped.GetNumberOfVertices()));
  FV_CHECK(capped.Warnings(out).find("vertex cap") != std::string::npos, "no cap warning");
  o.Refinement.MaximumNumberOfVertices = 1000000;
  o.MaximumNumberOfTets = 500;
  fv::StreakVolume budget(SeedOf(f, 0.25, 16, 2), o);
  FV_CHECK(budget.AdvanceTo(field, 1.5, false).empty(), "budget");
  budget.Write(out);
  std::printf("budgets: %lld vertices under a cap of 60; %lld tets, %d layers under a budget of "
              "500\n",
    static_cast<long long>(capped.GetNumberOfVertices()),
    static_cast<long long>(out.GetNumberOfTets()), out.Counters.TetBudgetReachedAtStep);
  // The budget refuses splits (the layers that need them left out) or ends
  // the output at the layer that reaches it.
  FV_CHECK((out.Counters.TetBudgetReachedAtStep > 0 || budget.GetTruncation().LayersLeftOut > 0) &&
      out.GetNumberOfTets() < 500 + 3 * 48,
    "tet budget: %lld tets", static_cast<long long>(out.GetNumberOfTets()));
  FV_CHECK(budget.Warnings(out).find("MaximumNumberOfTets") != std::string::npos, "no warning");
  return EXIT_SUCCESS;
}

/// The filter's session: ten frames forward advance (each frame's output
/// bit for bit a fresh build at its time, the particles advanced a frame
/// flat); a jump back, other options or another input rebuild.
int CheckSession()
{
  const Flow f = Strain();
  const fv::FunctionField field(f.V, f.Box);
  const fv::SeedSurface seed = SeedOf(f, 0.25, 16, 2);
  fv::BuilderOptions o = Options();
  fv::StreakSession session;
  std::int64_t lo = -1, hi = 0, before = 0;
  for (int frame = 0; frame < 10; ++frame)
  {
    const double T = o.StartTime + 0.8 + 0.1 * frame; // on the releases, past the full length
    FV_CHECK(session.Update(field, seed, o, 7, T, true).empty(), "frame %d", frame);
    FV_CHECK(session.GetLastAction() ==
        (frame == 0 ? fv::StreakSession::Rebuilt : fv::StreakSession::Advanced),
      "frame %d: action %d", frame, static_cast<int>(session.GetLastAction()));
    const auto& sc = session.Get()->GetStreakCounters();
    const std::int64_t work = sc.AdvancedParticles + sc.ViewParticles + sc.ExactParticles;
    if (frame > 0)
    {
      lo = lo < 0 ? work - before : std::min(lo, work - before);
      hi = std::max(hi, work - before);
    }
    before = work;
    fv::StreakVolume fresh(seed, o);
    FV_CHECK(fresh.AdvanceTo(field, T, true).empty(), "fresh %d", frame);
    fv::BuilderOutput a, b;
    session.Get()->Write(a);
    fresh.Write(b);
    FV_CHECK(SameOutput(a, b), "frame %d differs from a fresh build", frame);
  }
  std::printf("session: 10 frames forward, 1 build, %lld to %lld particles advanced a frame "
              "(each frame bit for bit a fresh build)\n",
    static_cast<long long>(lo), static_cast<long long>(hi));
  FV_CHECK(session.GetRebuilds() == 1 && hi <= 1.5 * lo, "rebuilds %lld, work %lld to %lld",
    static_cast<long long>(session.GetRebuilds()), static_cast<long long>(lo),
    static_cast<long long>(hi));
  FV_CHECK(session.Update(field, seed, o, 7, 0.5, true).empty() &&
      session.GetLastAction() == fv::StreakSession::Rebuilt,
    "a jump back rebuilds");
  o.NumberOfSteps = 5;
  FV_CHECK(session.Update(field, seed, o, 7, 0.6, true).empty() &&
      session.GetLastAction() == fv::StreakSession::Rebuilt,
    "other options rebuild");
  FV_CHECK(session.Update(field, seed, o, 8, 0.7, true).empty() &&
      session.GetLastAction() == fv::StreakSession::Rebuilt,
    "another input rebuilds");
  FV_CHECK(session.Update(field, seed, o, 8, 0.8, true).empty() &&
      session.GetLastAction() == fv::StreakSession::Advanced,
    "forward advances");
  FV_CHECK(!session.Update(field, seed, o, 8, std::nan(""), true).empty() && session.Get() &&
      session.Get()->GetTime() == 0.8,
    "a NaN time is refused, the state kept");
  return EXIT_SUCCESS;
}

/// Bad input gives an error naming the cause, never a crash; the state
/// stays usable after a refused time.
int CheckBadInput()
{
  const Flow f = Rotation();
  const fv::FunctionField field(f.V, f.Box);
  fv::StreakVolume s(SeedOf(f, 0.25, 16, 2), Options());
  fv::BuilderOutput out;
  s.Write(out);
  FV_CHECK(out.GetNumberOfPoints() == 0 && std::isnan(s.GetTime()), "output before the start");
  auto has = [](const std::string& e, const char* what)
  { return e.find(what) != std::string::npos; };
  FV_CHECK(has(s.AdvanceTo(field, std::nan(""), true), "finite"), "NaN time");
  FV_CHECK(has(s.AdvanceTo(field, HUGE_VAL, true), "finite"), "infinite time");
  FV_CHECK(has(s.AdvanceTo(field, -1.0, true), "before StartTime"), "before t0");
  FV_CHECK(has(s.AdvanceTo(field, 1e12, true), "in one go"), "a time too far");
  FV_CHECK(s.AdvanceTo(field, 0.5, true).empty(), "forward");
  s.Write(out);
  const std::int64_t tets = out.GetNumberOfTets();
  FV_CHECK(has(s.AdvanceTo(field, 0.4, true), "backwards"), "backwards");
  FV_CHECK(has(s.AdvanceTo(field, std::nan(""), true), "finite"), "NaN after start");
  s.Write(out);
  FV_CHECK(out.GetNumberOfTets() == tets && s.GetTime() == 0.5, "state kept after refusals");
  FV_CHECK(s.AdvanceTo(field, 0.7, true).empty(), "forward again");
  fv::BuilderOptions bad = Options();
  bad.TimeStep = 0.0;
  fv::StreakVolume zero(SeedOf(f, 0.25, 16, 2), bad);
  FV_CHECK(has(zero.AdvanceTo(field, 1.0, true), "TimeStep"), "TimeStep 0");
  fv::SeedSurface outside = SeedOf(f, 0.25, 16, 2);
  for (double& x : outside.Points)
  {
    x += 100.0;
  }
  fv::StreakVolume away(outside, Options());
  FV_CHECK(has(away.AdvanceTo(field, 1.0, true), "outside"), "seed outside");
  FV_CHECK(!away.IsStarted(), "started after a seed error");
  fv::StreakVolume empty(fv::SeedSurface(), Options());
  FV_CHECK(!empty.AdvanceTo(field, 1.0, true).empty(), "empty seed");
  std::printf("bad input: every case refused with its cause\n");
  return EXIT_SUCCESS;
}
/// The benchmark (not run by ctest): `FlowVolumesCxxTests TestFlowVolumeStreak
/// <data dir> --bench [sides] [frames] [history]`: a streak volume of
/// NumberOfSteps 10 in a rotation of periodic rate 1 + 0.5 sin t and axial
/// speed 1 + 0.3 sin t (its cost a time unit does not grow), seed rings of `sides`, one
/// release a frame; per-frame time min/median/max after the first 10
/// frames (filling), vertices, vertex advances per second.
int Bench(int sides, int frames, bool history)
{
  const Flow f = Rotation();
  const fv::FunctionField field(
    [](const double* x, double t, double* v)
    {
      const double om = 1.0 + 0.5 * std::sin(t);
      v[0] = -om * x[1];
      v[1] = om * x[0];
      v[2] = 1.0 + 0.3 * std::sin(t);
    },
    f.Box);
  fv::BuilderOptions o = Options();
  o.NumberOfSteps = 10;
  o.Integrator.AbsoluteTolerance = 1e-6;
  o.Integrator.RelativeTolerance = 1e-6;
  o.Refinement.MaximumEdgeLength = 0.0;
  o.ComputeSeedPoints = false;
  fv::StreakVolume s(SeedOf(f, 0.5, sides, sides / 2), o);
  std::vector<double> ms;
  fv::BuilderOutput out;
  std::int64_t advanced = 0;
  double seconds = 0.0;
  for (int frame = 0; frame <= frames + o.NumberOfSteps; ++frame)
  {
    const auto start = std::chrono::steady_clock::now();
    const std::int64_t before = s.GetStreakCounters().AdvancedParticles;
    FV_CHECK(s.AdvanceTo(field, o.StartTime + o.TimeStep * frame, history).empty(), "frame");
    s.Write(out);
    const double t =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (frame > o.NumberOfSteps)
    {
      ms.push_back(1e3 * t);
      seconds += t;
      advanced += s.GetStreakCounters().AdvancedParticles - before;
    }
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  std::printf(
    "streak bench: %d vertices a surface, %lld points, %lld tets; %d frames: per frame "
    "min %.3f median %.3f max %.3f ms (first 10 after filling: median %.3f, last 10: "
    "median %.3f); %.3g particle advances (one dt) per second\n",
    static_cast<int>(s.GetNumberOfVertices()), static_cast<long long>(out.GetNumberOfPoints()),
    static_cast<long long>(out.GetNumberOfTets()), frames, sorted.front(),
    sorted[sorted.size() / 2], sorted.back(),
    [&]
    {
      std::vector<double> a(ms.begin(), ms.begin() + 10);
      std::sort(a.begin(), a.end());
      return a[5];
    }(),
    [&]
    {
      std::vector<double> a(ms.end() - 10, ms.end());
      std::sort(a.begin(), a.end());
      return a[5];
    }(),
    advanced / seconds);
  return EXIT_SUCCESS;
}
} // namespace

int TestFlowVolumeStreak(int argc, char* argv[])
{
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--bench")
    {
      const int sides = i + 1 < argc ? std::atoi(argv[i + 1]) : 60;
      const int frames = i + 2 < argc ? std::atoi(argv[i + 2]) : 100;
      const bool history = i + 3 < argc && std::atoi(argv[i + 3]) != 0;
      return Bench(sides, std::max(20, frames), history);
    }
  }
  for (const Flow& f : { Rotation(), Strain(), Compressible() })
  {
    if (CheckClosedForm(f, true) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  if (CheckClosedForm(Strain(), false) != EXIT_SUCCESS || CheckFluxConvergence() != EXIT_SUCCESS ||
    CheckIncremental() != EXIT_SUCCESS || CheckSteady() != EXIT_SUCCESS ||
    CheckFlatCost() != EXIT_SUCCESS || CheckBudgets() != EXIT_SUCCESS ||
    CheckSession() != EXIT_SUCCESS || CheckBadInput() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
