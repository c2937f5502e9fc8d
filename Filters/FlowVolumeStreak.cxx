// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeStreak.h"

#include "FlowVolumeBuilder.h"
#include "FlowVolumeFront.h"
#include "FlowVolumeGeometry.h"
#include "FlowVolumeParticlePool.h"
#include "FlowVolumeStreakInternals.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace flowvolumes
{
namespace
{
/// Release intervals one AdvanceTo may cross at most (a view time far
/// beyond would take the machine for hours: refused instead of a hang).
constexpr double MaximumIntervalsPerCall = 1e6;
/// View times this close to a release time (in dt) are taken as it.
constexpr double SnapFraction = 1e-9;

/// Sample the velocity of the particles ps (at their X and T, in one
/// SampleMany): those outside the field or at a non-finite velocity stop.
void SampleParticles(const Field& field, const IntegratorOptions& options,
  std::vector<Particle>& ps, IntegratorCounters& counters)
{
  if (ps.empty())
  {
    return;
  }
  ParticlePool pool(field, options, false, counters);
  std::vector<int> ids(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    ids[i] = pool.New(ps[i].X, ps[i].T, ps[i].X);
  }
  const std::vector<SampleStatus> ss = pool.SampleVelocities(ids);
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    std::copy(pool.Get(ids[i]).V, pool.Get(ids[i]).V + 3, ps[i].V);
    ps[i].HasV = ss[i] == SampleStatus::Ok;
    if (!ps[i].HasV)
    {
      ps[i].State = StoppedState(ss[i]);
    }
  }
}

} // namespace

//------------------------------------------------------------------------------
void AdvectParticles(const Field& field, const IntegratorOptions& options,
  const std::vector<Particle*>& ps, double tEnd, double horizon, IntegratorCounters& counters)
{
  if (ps.empty())
  {
    return;
  }
  ParticlePool pool(field, options, false, counters);
  pool.SetHorizon(horizon);
  std::vector<int> ids(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    ids[i] = pool.New(ps[i]->X, ps[i]->T, ps[i]->X);
    pool.Get(ids[i]) = std::move(*ps[i]); // moved: its dense step is not copied
  }
  pool.Advect(ids, tEnd);
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    *ps[i] = std::move(pool.Get(ids[i]));
  }
}

//------------------------------------------------------------------------------
StreakVolume::Internals::Internals(const SeedSurface& seed, const BuilderOptions& options)
  : InputSeed(seed)
  , Options(options)
{
  this->Integrator = options.Integrator;
  this->Integrator.TimeStep = options.TimeStep;
  this->Integrator.StartTime = options.StartTime;
  const RefinementOptions& r = options.Refinement;
  this->Refine = r.Enabled && (r.MaximumEdgeLength > 0.0 || r.MaximumAngle > 0.0);
  this->CosMaximumAngle = r.MaximumAngle > 0.0
    ? std::cos(std::min(180.0, r.MaximumAngle) * 3.14159265358979323846 / 180.0)
    : -2.0;
  this->MaximumLength2 = r.MaximumEdgeLength > 0.0
    ? r.MaximumEdgeLength * r.MaximumEdgeLength * (1.0 + 1e-8) // round-off slack, as Front
    : HUGE_VAL;
}

//------------------------------------------------------------------------------
double StreakVolume::Internals::Horizon(double tEnd) const
{
  return this->Options.Windowed ? tEnd : HUGE_VAL;
}

//------------------------------------------------------------------------------
double StreakVolume::Internals::ReleaseTime(int j) const
{
  return this->Options.StartTime + j * this->Options.TimeStep;
}

//------------------------------------------------------------------------------
void StreakVolume::Internals::Reset()
{
  const SeedSurface seed = this->InputSeed;
  const BuilderOptions options = this->Options;
  *this = Internals(seed, options);
}

//------------------------------------------------------------------------------
// The seed checked, oriented along the flow at t0, clipped to the field and
// refined to the length limit, as the builder does (SetUpSeed,
// Front::RefineSeed); its edges; release 0.
std::string StreakVolume::Internals::Start(const Field& field)
{
  ParticlePool pool(field, this->Integrator, false, this->Counters.Integration);
  std::vector<int> vertexParticles;
  std::vector<Triangle> triangles;
  SeedReport report;
  const std::string error = SetUpSeed(this->InputSeed, pool, vertexParticles, triangles, report);
  this->Counters.DegenerateSeedTriangles += report.DegenerateTriangles;
  this->Counters.SeedVerticesOutside += report.VerticesOutside;
  this->Counters.SeedTrianglesOutside += report.TrianglesOutside;
  if (!error.empty())
  {
    return error;
  }
  Front front(pool, this->Options.Refinement, this->Counters);
  front.Start(std::move(vertexParticles), std::move(triangles));
  // The collapse scale of the builder (Build::Start).
  const double noise = this->Integrator.Method == IntegratorOptions::DOPRI5
    ? 10.0 * this->Integrator.AbsoluteTolerance
    : 0.0;
  const double seedEdge2 = report.LongestEdge2;
  this->Collapsed2 = std::max(1e-18 * seedEdge2, std::min(noise * noise, 1e-6 * seedEdge2));
  front.SetCollapsedLength2(this->Collapsed2);
  front.RefineSeed();
  SeedSurface refined;
  front.GetSurface(refined);
  const std::size_t nv = refined.Points.size() / 3;
  this->P.resize(nv);
  for (std::size_t v = 0; v < nv; ++v)
  {
    std::copy(&refined.Points[3 * v], &refined.Points[3 * v] + 3, this->P[v].data());
  }
  this->Tris = front.GetTriangles();
  for (int t = 0; t < static_cast<int>(this->Tris.size()); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Attach(this->AddEdge(this->Tris[t][k], this->Tris[t][(k + 1) % 3]), t);
    }
  }
  this->G = 0;
  this->Release(field, 0);
  this->Started = true;
  return std::string();
}

//------------------------------------------------------------------------------
int StreakVolume::Internals::AddEdge(int a, int b)
{
  auto ins = this->EdgeIndex.emplace(EdgeKey(a, b), static_cast<int>(this->Edges.size()));
  if (ins.second)
  {
    this->Edges.push_back({ std::min(a, b), std::max(a, b), -1, -1, false, true });
  }
  return ins.first->second;
}

//------------------------------------------------------------------------------
void StreakVolume::Internals::Attach(int e, int t)
{
  StreakEdge& r = this->Edges[e];
  if (r.T0 < 0)
  {
    r.T0 = t;
  }
  else if (r.T1 < 0)
  {
    r.T1 = t;
  }
  else
  {
    r.NonManifold = true;
  }
}

//------------------------------------------------------------------------------
void StreakVolume::Internals::EdgeMidpoint(int e, double m[3]) const
{
  const StreakEdge& r = this->Edges[e];
  for (int k = 0; k < 3; ++k)
  {
    m[k] = 0.5 * (this->P[r.A][k] + this->P[r.B][k]);
  }
}

//------------------------------------------------------------------------------
// Release j: a particle at every seed point and edge midpoint, at t_j.
void StreakVolume::Internals::Release(const Field& field, int j)
{
  StreakSurface s;
  s.Index = j;
  s.Time = this->ReleaseTime(j);
  s.V.resize(this->P.size());
  for (std::size_t v = 0; v < this->P.size(); ++v)
  {
    std::copy(this->P[v].begin(), this->P[v].end(), s.V[v].X);
    s.V[v].T = s.Time;
  }
  SampleParticles(field, this->Integrator, s.V, this->Counters.Integration);
  if (this->Refine)
  {
    s.M.resize(this->Edges.size());
    for (std::size_t e = 0; e < this->Edges.size(); ++e)
    {
      this->EdgeMidpoint(static_cast<int>(e), s.M[e].X);
      s.M[e].T = s.Time;
    }
  }
  this->Surfaces.push_back(std::move(s));
  ++this->Streak.Releases;
}

//------------------------------------------------------------------------------
// From release G to G+1: drop the release that grows older than N dt,
// advance every live particle, keep the images of the release that reached
// age dt, release the seed, refine.
void StreakVolume::Internals::Step(const Field& field, bool history)
{
  const int next = this->G + 1;
  const double tNext = this->ReleaseTime(next);
  while (
    !this->Surfaces.empty() && this->Surfaces.front().Index < next - this->Options.NumberOfSteps)
  {
    this->Surfaces.pop_front();
    ++this->Streak.DroppedReleases;
  }
  std::vector<Particle*> ps;
  for (StreakSurface& s : this->Surfaces)
  {
    for (Particle& p : s.V)
    {
      if (p.State == ParticleState::Active)
      {
        ps.push_back(&p);
      }
    }
    for (std::size_t e = 0; e < s.M.size(); ++e)
    {
      if (this->Edges[e].Alive && s.M[e].State == ParticleState::Active)
      {
        ps.push_back(&s.M[e]);
      }
    }
  }
  this->Streak.AdvancedParticles += static_cast<std::int64_t>(ps.size());
  AdvectParticles(
    field, this->Integrator, ps, tNext, this->Horizon(tNext), this->Counters.Integration);
  for (StreakSurface& s : this->Surfaces)
  {
    if (s.Index == this->G)
    {
      s.StoreImages();
    }
  }
  this->G = next;
  this->Release(field, next);
  if (this->Refine)
  {
    this->RefinePass(field, history);
  }
  ++this->Streak.GridSteps;
}

//------------------------------------------------------------------------------
void StreakSurface::StoreImages()
{
  this->VImage.resize(this->V.size());
  for (std::size_t v = 0; v < this->V.size(); ++v)
  {
    std::copy(this->V[v].X, this->V[v].X + 3, this->VImage[v].data());
  }
  this->MImage.resize(this->M.size());
  for (std::size_t e = 0; e < this->M.size(); ++e)
  {
    std::copy(this->M[e].X, this->M[e].X + 3, this->MImage[e].data());
  }
  this->HasImages = true;
}

//------------------------------------------------------------------------------
// The surfaces at the view time T: on a release time, the state itself;
// else copies of the vertices of the releases in view carried to T, and the
// seed at T.
void StreakVolume::Internals::MakeView(const Field& field, double T, bool onGrid)
{
  this->OnGrid = onGrid;
  this->ViewTime = T;
  this->ViewV.assign(this->Surfaces.size(), std::vector<Particle>());
  this->ViewSeed.clear();
  if (onGrid)
  {
    return;
  }
  std::vector<Particle*> ps;
  for (std::size_t i = 0; i < this->Surfaces.size(); ++i)
  {
    if (this->Surfaces[i].Index < this->G + 1 - this->Options.NumberOfSteps)
    {
      continue;
    }
    this->ViewV[i] = this->Surfaces[i].V;
    for (Particle& p : this->ViewV[i])
    {
      if (p.State == ParticleState::Active)
      {
        ps.push_back(&p);
      }
    }
  }
  this->Streak.ViewParticles += static_cast<std::int64_t>(ps.size());
  AdvectParticles(field, this->Integrator, ps, T, this->Horizon(T), this->Counters.Integration);
  this->ViewSeed.resize(this->P.size());
  for (std::size_t v = 0; v < this->P.size(); ++v)
  {
    std::copy(this->P[v].begin(), this->P[v].end(), this->ViewSeed[v].X);
    this->ViewSeed[v].T = T;
  }
  SampleParticles(field, this->Integrator, this->ViewSeed, this->Counters.Integration);
}

//------------------------------------------------------------------------------
// Why T cannot be a view time (empty: it can), and the release index it
// brings the state to (g) and whether T is that release time (onGrid).
std::string StreakVolume::Internals::Target(double T, int& g, bool& onGrid) const
{
  const double t0 = this->Options.StartTime, dt = this->Options.TimeStep;
  std::ostringstream e;
  e.precision(17);
  if (!std::isfinite(T))
  {
    e << "the view time of a streak volume must be finite (it is " << T << ")";
    return e.str();
  }
  if (this->Started && T < this->ViewTime)
  {
    e << "the view time went backwards, from " << this->ViewTime << " to " << T
      << ": a streak volume only advances; start a new one (from StartTime)";
    return e.str();
  }
  const double x = (T - t0) / dt;
  if (x < -SnapFraction)
  {
    e << "the view time " << T << " is before StartTime " << t0 << ": nothing is released yet";
    return e.str();
  }
  if (x - (this->Started ? this->G : 0) > MaximumIntervalsPerCall ||
    x > std::numeric_limits<int>::max() - 2.0)
  {
    e << "the view time " << T << " is " << x << " release intervals (TimeStep " << dt
      << ") after StartTime, more than a streak volume advances in one go ("
      << MaximumIntervalsPerCall << "): use a larger TimeStep or a later StartTime";
    return e.str();
  }
  g = std::max(0, static_cast<int>(std::floor(x)));
  while (this->ReleaseTime(g + 1) <= T)
  {
    ++g;
  }
  while (g > 0 && this->ReleaseTime(g) > T)
  {
    --g;
  }
  onGrid = T - this->ReleaseTime(g) <= SnapFraction * dt;
  if (this->ReleaseTime(g + 1) - T <= SnapFraction * dt)
  {
    ++g;
    onGrid = true;
  }
  if (this->Started)
  {
    g = std::max(g, this->G);
  }
  return std::string();
}

//------------------------------------------------------------------------------
StreakVolume::StreakVolume(const SeedSurface& seed, const BuilderOptions& options)
  : I(new Internals(seed, options))
{
}

//------------------------------------------------------------------------------
StreakVolume::~StreakVolume() = default;

//------------------------------------------------------------------------------
std::string StreakVolume::AdvanceTo(const Field& field, double T, bool history)
{
  Internals& s = *this->I;
  std::string error = CheckBuilderOptions(s.Options);
  int g = 0;
  bool onGrid = false;
  if (error.empty())
  {
    error = s.Target(T, g, onGrid);
  }
  if (!error.empty())
  {
    return error;
  }
  try
  {
    if (!s.Started)
    {
      error = s.Start(field);
      if (!error.empty())
      {
        s.Reset();
        return error;
      }
    }
    while (s.G < g)
    {
      s.Step(field, history);
    }
    s.MakeView(field, T, onGrid);
  }
  catch (const AbortSignal&)
  {
    error = "aborted";
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory";
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  if (!error.empty())
  {
    s.Reset();
  }
  return error;
}

//------------------------------------------------------------------------------
double StreakVolume::GetTime() const
{
  return this->I->Started ? this->I->ViewTime : std::numeric_limits<double>::quiet_NaN();
}

//------------------------------------------------------------------------------
double StreakVolume::GetStateTime() const
{
  return this->I->StateTime();
}

//------------------------------------------------------------------------------
bool StreakVolume::IsStarted() const
{
  return this->I->Started;
}

//------------------------------------------------------------------------------
std::int64_t StreakVolume::GetNumberOfVertices() const
{
  return static_cast<std::int64_t>(this->I->P.size());
}

//------------------------------------------------------------------------------
const StreakCounters& StreakVolume::GetStreakCounters() const
{
  return this->I->Streak;
}

} // namespace flowvolumes
