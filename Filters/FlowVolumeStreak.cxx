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

/// The particles ps advanced to tEnd, threaded (or collectively) by a
/// ParticlePool made for this call: the pool's arithmetic, so a particle
/// moves as it would in the builder.
void AdvectParticles(const Field& field, const IntegratorOptions& options,
  const std::vector<Particle*>& ps, double tEnd, IntegratorCounters& counters)
{
  if (ps.empty())
  {
    return;
  }
  ParticlePool pool(field, options, false, counters);
  std::vector<int> ids(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    ids[i] = pool.New(ps[i]->X, ps[i]->T, ps[i]->X);
    pool.Get(ids[i]) = *ps[i];
  }
  pool.Advect(ids, tEnd);
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    *ps[i] = pool.Get(ids[i]);
  }
}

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

/// Whether the particles a, d, b (an edge's ends and midpoint) ask for a
/// split: longer than maxLength2 or bent beyond cosMaxAngle at d (the
/// builder's test, Front::ChooseSplits); |ab|^2 in ab2 (-1: not counted).
bool WantsSplit(const Particle& a, const Particle& d, const Particle& b, double collapsed2,
  double maxLength2, double cosMaxAngle, double& ab2)
{
  ab2 = -1.0;
  if (a.State != ParticleState::Active || b.State != ParticleState::Active ||
    d.State != ParticleState::Active)
  {
    return false;
  }
  const double l2 = Dist2(a.X, b.X);
  if (l2 < collapsed2)
  {
    return false;
  }
  ab2 = l2;
  if (l2 > maxLength2)
  {
    return true;
  }
  if (cosMaxAngle > -1.5)
  {
    const double u[3] = { d.X[0] - a.X[0], d.X[1] - a.X[1], d.X[2] - a.X[2] };
    const double w[3] = { b.X[0] - d.X[0], b.X[1] - d.X[1], b.X[2] - d.X[2] };
    const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (nu > 0.0 && nw > 0.0)
    {
      return (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) < cosMaxAngle * nu * nw;
    }
  }
  return false;
}
} // namespace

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
  AdvectParticles(field, this->Integrator, ps, tNext, this->Counters.Integration);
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
// The edges to split: in any surface longer than the limit or bent at its
// midpoint; longest first (the longest in any surface; ties by vertex ids),
// under the vertex cap and the tet budget.
std::vector<int> StreakVolume::Internals::ChooseSplits()
{
  const int ne = static_cast<int>(this->Edges.size());
  std::vector<double> len(ne, -1.0);
  vtkSMPTools::For(0, ne,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType ei = begin; ei < end; ++ei)
      {
        const StreakEdge& r = this->Edges[ei];
        if (!r.Alive || r.NonManifold)
        {
          continue;
        }
        bool split = false;
        double worst = 0.0;
        for (const StreakSurface& s : this->Surfaces)
        {
          double ab2;
          split = WantsSplit(s.V[r.A], s.M[ei], s.V[r.B], this->Collapsed2, this->MaximumLength2,
                    this->CosMaximumAngle, ab2) ||
            split;
          worst = std::max(worst, ab2);
        }
        len[ei] = split ? worst : -1.0;
      }
    });
  std::vector<int> splits;
  for (int e = 0; e < ne; ++e)
  {
    if (len[e] >= 0.0)
    {
      splits.push_back(e);
    }
  }
  std::sort(splits.begin(), splits.end(),
    [&](int i, int j)
    {
      if (len[i] != len[j])
      {
        return len[i] > len[j];
      }
      return EdgeKey(this->Edges[i].A, this->Edges[i].B) <
        EdgeKey(this->Edges[j].A, this->Edges[j].B);
    });
  const std::int64_t nv = static_cast<std::int64_t>(this->P.size());
  const std::int64_t room =
    std::max<std::int64_t>(0, this->Options.Refinement.MaximumNumberOfVertices - nv);
  if (static_cast<std::int64_t>(splits.size()) > room)
  {
    this->Counters.SplitsRefusedByCap += static_cast<std::int64_t>(splits.size()) - room;
    if (this->Counters.CapReachedAtStep < 0)
    {
      this->Counters.CapReachedAtStep = this->G;
    }
    splits.resize(static_cast<std::size_t>(room));
  }
  // Each split adds at most two triangles; N layers of 3 tets a triangle.
  const std::int64_t budget = this->Options.MaximumNumberOfTets;
  if (budget > 0)
  {
    const std::int64_t triangles =
      budget / (3 * static_cast<std::int64_t>(this->Options.NumberOfSteps));
    const std::int64_t more =
      std::max<std::int64_t>(0, (triangles - static_cast<std::int64_t>(this->Tris.size())) / 2);
    if (static_cast<std::int64_t>(splits.size()) > more)
    {
      this->Streak.SplitsRefusedByTetBudget += static_cast<std::int64_t>(splits.size()) - more;
      splits.resize(static_cast<std::size_t>(more));
    }
  }
  return splits;
}

//------------------------------------------------------------------------------
// Split edge e of the common triangulation at its parameter midpoint: the
// new vertex, the halves (midpoints on the parabola through the ends and
// the new vertex), and across each triangle holding e a new edge (straight
// middle) and a new triangle. The recipes go to ops, in the order of the
// new edge ids.
void StreakVolume::Internals::SplitEdge(int e, std::vector<SplitOp>& ops)
{
  const StreakEdge r = this->Edges[e];
  this->Edges[e].Alive = false;
  this->EdgeIndex.erase(EdgeKey(r.A, r.B));
  const int m = static_cast<int>(this->P.size());
  std::array<double, 3> pm;
  this->EdgeMidpoint(e, pm.data());
  this->P.push_back(pm);
  ops.push_back({ SplitOp::Vertex, e, -1, -1, -1 });
  const int ha = this->AddEdge(r.A, m);
  ops.push_back({ SplitOp::Parabola, ha, r.A, m, r.B });
  const int hb = this->AddEdge(m, r.B);
  ops.push_back({ SplitOp::Parabola, hb, r.B, m, r.A });
  ++this->Counters.Splits;
  for (const int t : { r.T0, r.T1 })
  {
    if (t < 0)
    {
      continue;
    }
    const Triangle tri = this->Tris[t];
    int i = 0;
    while (i < 3 && EdgeKey(tri[i], tri[(i + 1) % 3]) != EdgeKey(r.A, r.B))
    {
      ++i;
    }
    if (i == 3)
    {
      continue; // not held any more (cannot happen with two triangles an edge)
    }
    const int p0 = tri[i], p1 = tri[(i + 1) % 3], p2 = tri[(i + 2) % 3];
    const int t2 = static_cast<int>(this->Tris.size());
    this->Tris[t] = { p0, m, p2 };
    this->Tris.push_back({ m, p1, p2 });
    StreakEdge& moved = this->Edges[this->EdgeIndex.at(EdgeKey(p1, p2))];
    moved.T0 = moved.T0 == t ? t2 : moved.T0;
    moved.T1 = moved.T1 == t ? t2 : moved.T1;
    const int across = this->AddEdge(m, p2);
    ops.push_back({ SplitOp::Linear, across, m, p2, -1 });
    this->Attach(across, t);
    this->Attach(across, t2);
    this->Attach(p0 == r.A ? ha : hb, t);
    this->Attach(p1 == r.A ? ha : hb, t2);
  }
}

//------------------------------------------------------------------------------
// One refinement pass at the state time: choose, split the triangulation,
// then give every surface its new vertices and midpoints.
void StreakVolume::Internals::RefinePass(const Field& field, bool history)
{
  const std::vector<int> splits = this->ChooseSplits();
  if (splits.empty())
  {
    return;
  }
  std::vector<SplitOp> ops;
  for (int e : splits)
  {
    this->SplitEdge(e, ops);
  }
  const int ns = static_cast<int>(this->Surfaces.size());
  std::vector<std::vector<int>> exact(ns);
  vtkSMPTools::For(0, ns,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        this->ApplySplits(this->Surfaces[i], ops, history, exact[i]);
      }
    });
  // The exact ones: from the release point and time, through the image at
  // release + dt, to the state time.
  std::vector<Particle*> all;
  for (int i = 0; i < ns; ++i)
  {
    StreakSurface& s = this->Surfaces[i];
    std::vector<Particle*> ps;
    for (int e : exact[i])
    {
      ps.push_back(&s.M[e]);
    }
    this->Streak.ExactParticles += static_cast<std::int64_t>(ps.size());
    if (s.HasImages)
    {
      AdvectParticles(
        field, this->Integrator, ps, s.Time + this->Options.TimeStep, this->Counters.Integration);
      for (int e : exact[i])
      {
        std::copy(s.M[e].X, s.M[e].X + 3, s.MImage[e].data());
      }
    }
    all.insert(all.end(), ps.begin(), ps.end());
  }
  AdvectParticles(field, this->Integrator, all, this->StateTime(), this->Counters.Integration);
  for (int i = 0; i < ns; ++i)
  {
    if (this->Surfaces[i].Index != this->G && !history)
    {
      for (const SplitOp& op : ops)
      {
        this->Streak.EstimatedParticles += op.Kind != SplitOp::Vertex;
      }
    }
  }
}

//------------------------------------------------------------------------------
// The splits ops in surface s: each new vertex is its edge's midpoint
// particle; each new edge's midpoint is on the seed (the release just
// made), estimated from its neighbours (with its image alike), or, with
// history, left on the seed at the release time for AdvectExact (its id
// added to exact).
void StreakVolume::Internals::ApplySplits(
  StreakSurface& s, const std::vector<SplitOp>& ops, bool history, std::vector<int>& exact) const
{
  const bool fresh = s.Index == this->G;
  for (const SplitOp& op : ops)
  {
    if (op.Kind == SplitOp::Vertex)
    {
      s.V.push_back(s.M[op.Edge]);
      if (s.HasImages)
      {
        s.VImage.push_back(s.MImage[op.Edge]);
      }
      continue;
    }
    Particle q;
    std::array<double, 3> image = { 0, 0, 0 };
    if (fresh || history)
    {
      this->EdgeMidpoint(op.Edge, q.X);
      q.T = s.Time;
      if (!fresh)
      {
        exact.push_back(op.Edge);
      }
    }
    else
    {
      const double a = op.Kind == SplitOp::Parabola ? 0.375 : 0.5;
      const double d = op.Kind == SplitOp::Parabola ? 0.75 : 0.5;
      const double b = op.Kind == SplitOp::Parabola ? -0.125 : 0.0;
      const int yb = op.Kind == SplitOp::Parabola ? op.Y : op.X;
      for (int k = 0; k < 3; ++k)
      {
        q.X[k] = a * s.V[op.X].X[k] + d * s.V[op.D].X[k] + b * s.V[yb].X[k];
        if (s.HasImages)
        {
          image[k] = a * s.VImage[op.X][k] + d * s.VImage[op.D][k] + b * s.VImage[yb][k];
        }
      }
      q.T = this->StateTime();
    }
    s.M.resize(std::max(s.M.size(), static_cast<std::size_t>(op.Edge) + 1));
    s.M[op.Edge] = q;
    if (s.HasImages)
    {
      s.MImage.resize(s.M.size());
      s.MImage[op.Edge] = image;
    }
  }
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
  AdvectParticles(field, this->Integrator, ps, T, this->Counters.Integration);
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
