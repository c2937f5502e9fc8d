// SPDX-License-Identifier: BSD-3-Clause
// The refinement of a StreakVolume (FlowVolumeStreak.h): the edges to split
// in any surface, the split of the common triangulation, and the new
// vertices and midpoints of every surface.
#include "FlowVolumeStreak.h"

#include "FlowVolumeGeometry.h"
#include "FlowVolumeParticlePool.h"
#include "FlowVolumeStreakInternals.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace flowvolumes
{
namespace
{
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
  const std::vector<int> wanted = splits;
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
  this->MarkUnresolved(std::vector<int>(wanted.begin() + splits.size(), wanted.end()));
  return splits;
}

//------------------------------------------------------------------------------
// Which surfaces asked for a refused split (older than the fresh release,
// which is the seed as refined): a function of the state alone.
void StreakVolume::Internals::MarkUnresolved(const std::vector<int>& refused)
{
  const int ns = static_cast<int>(this->Surfaces.size());
  vtkSMPTools::For(0, ns,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        StreakSurface& s = this->Surfaces[i];
        s.Unresolved = false;
        for (std::size_t j = 0; j < refused.size() && s.Index != this->G && !s.Unresolved; ++j)
        {
          const StreakEdge& r = this->Edges[refused[j]];
          double ab2;
          s.Unresolved = WantsSplit(s.V[r.A], s.M[refused[j]], s.V[r.B], this->Collapsed2,
            this->MaximumLength2, this->CosMaximumAngle, ab2);
        }
      }
    });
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
      const double image = s.Time + this->Options.TimeStep;
      AdvectParticles(
        field, this->Integrator, ps, image, this->Horizon(image), this->Counters.Integration);
      for (int e : exact[i])
      {
        std::copy(s.M[e].X, s.M[e].X + 3, s.MImage[e].data());
      }
    }
    all.insert(all.end(), ps.begin(), ps.end());
  }
  AdvectParticles(field, this->Integrator, all, this->StateTime(), this->Horizon(this->StateTime()),
    this->Counters.Integration);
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

} // namespace flowvolumes
