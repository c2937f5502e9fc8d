// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeFront.h"

#include "FlowVolumeGeometry.h"

#include <algorithm>
#include <cmath>

namespace flowvolumes
{

//------------------------------------------------------------------------------
Front::Front(ParticlePool& pool, const RefinementOptions& options, BuilderCounters& counters)
  : Pool(pool)
  , Options(options)
  , Counters(counters)
{
  this->Refine = options.Enabled && (options.MaximumEdgeLength > 0.0 || options.MaximumAngle > 0.0);
  this->CosMaximumAngle = options.MaximumAngle > 0.0
    ? std::cos(std::min(180.0, options.MaximumAngle) * 3.14159265358979323846 / 180.0)
    : -2.0;
  this->MaximumLength2 = options.MaximumEdgeLength > 0.0
    ? options.MaximumEdgeLength * options.MaximumEdgeLength * (1.0 + 1e-8) // round-off slack
    : HUGE_VAL;
}

//------------------------------------------------------------------------------
void Front::Start(std::vector<int> vertexParticles, std::vector<Triangle> triangles)
{
  this->VertexParticles = std::move(vertexParticles);
  this->Triangles = std::move(triangles);
  this->FirstNewVertex = static_cast<int>(this->VertexParticles.size());
}

//------------------------------------------------------------------------------
void Front::RefineSeed()
{
  if (this->Refine && this->Options.MaximumEdgeLength > 0.0)
  {
    for (int pass = 0; pass < 64; ++pass)
    {
      this->BuildEdges(this->Pool.GetStartTime(), nullptr); // midpoints at the exact edge midpoints
      // Only the length test applies on the flat seed.
      std::vector<int> splits = this->ChooseSplits(0);
      splits.erase(std::remove_if(splits.begin(), splits.end(),
                     [&](int e) {
                       return Dist2(this->X(this->Edges[e].A), this->X(this->Edges[e].B)) <=
                         this->MaximumLength2;
                     }),
        splits.end());
      if (splits.empty())
      {
        break;
      }
      this->StartChildren();
      this->Split(splits);
      this->Triangles.assign(this->Children.begin(), this->Children.end());
      std::vector<int> fresh(
        this->VertexParticles.begin() + this->FirstNewVertex, this->VertexParticles.end());
      const std::vector<SampleStatus> ss = this->Pool.SampleVelocities(fresh);
      for (std::size_t i = 0; i < fresh.size(); ++i)
      {
        Particle& p = this->Pool.Get(fresh[i]);
        p.HasV = ss[i] == SampleStatus::Ok;
        if (!p.HasV)
        {
          p.State = StoppedState(ss[i]);
        }
      }
    }
    for (auto& e : this->Edges)
    {
      if (e.Midpoint >= 0)
      {
        this->Pool.Free(e.Midpoint);
      }
    }
    this->Edges.clear();
    this->EdgeIndex.clear();
    this->FirstNewVertex = static_cast<int>(this->VertexParticles.size());
  }
  if (this->Refine)
  {
    this->FirstNewVertex = static_cast<int>(this->VertexParticles.size());
    this->BuildEdges(this->Pool.GetStartTime(), nullptr); // exact midpoints on S0
  }
}

//------------------------------------------------------------------------------
void Front::GetSurface(SeedSurface& surface) const
{
  const int nv = this->GetNumberOfVertices();
  surface.Points.resize(3 * static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v)
  {
    std::copy(this->X(v), this->X(v) + 3, &surface.Points[3 * static_cast<std::size_t>(v)]);
  }
  surface.Triangles.clear();
  surface.Triangles.reserve(3 * this->Triangles.size());
  for (const Triangle& t : this->Triangles)
  {
    surface.Triangles.insert(surface.Triangles.end(), { t[0], t[1], t[2] });
  }
}

//------------------------------------------------------------------------------
int Front::BuildEdges(double tNow, std::vector<int>* readvect)
{
  int made = 0;
  std::vector<FrontEdge> edges;
  std::unordered_map<std::uint64_t, int> index;
  edges.reserve(this->Triangles.size() * 3 / 2 + 16);
  index.reserve(this->Triangles.size() * 2 + 16);
  for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
  {
    const Triangle& tri = this->Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      auto ins = index.emplace(EdgeKey(a, b), static_cast<int>(edges.size()));
      if (ins.second)
      {
        edges.push_back({ std::min(a, b), std::max(a, b), -1, t, -1, false });
      }
      else
      {
        FrontEdge& e = edges[ins.first->second];
        if (e.SecondTriangle < 0)
        {
          e.SecondTriangle = t;
        }
        else
        {
          e.NonManifold = true;
        }
      }
    }
  }
  // Carry midpoints of edges that survive; free those of edges that vanished
  // (split edges handed theirs to the new vertex already: Midpoint == -1).
  for (auto& old : this->Edges)
  {
    if (old.Midpoint < 0)
    {
      continue;
    }
    auto it = index.find(EdgeKey(old.A, old.B));
    if (it != index.end())
    {
      edges[it->second].Midpoint = old.Midpoint;
    }
    else
    {
      this->Pool.Free(old.Midpoint);
    }
  }
  for (auto& e : edges)
  {
    if (e.Midpoint < 0)
    {
      this->MakeMidpoint(e, tNow, readvect);
      ++made;
    }
  }
  this->Edges.swap(edges);
  this->EdgeIndex.swap(index);
  return made;
}

//------------------------------------------------------------------------------
// A new edge's midpoint particle, estimated or re-advected.
void Front::MakeMidpoint(FrontEdge& e, double tNow, std::vector<int>* readvect)
{
  const int pa = this->VertexParticles[e.A], pb = this->VertexParticles[e.B];
  double seed[3], x[3];
  for (int k = 0; k < 3; ++k)
  {
    seed[k] = 0.5 * (this->Pool.Seed(pa)[k] + this->Pool.Seed(pb)[k]);
  }
  if (readvect)
  {
    e.Midpoint = this->Pool.New(seed, this->Pool.GetStartTime(), seed);
    readvect->push_back(e.Midpoint);
    return;
  }
  // Is this edge half of an edge split at this step? Then a parabola
  // through A, D (the new vertex) and B; otherwise a straight midpoint.
  int m = -1, other = -1, far = -1;
  for (int side = 0; side < 2 && m < 0; ++side)
  {
    const int cand = side ? e.B : e.A, end = side ? e.A : e.B;
    if (cand >= this->FirstNewVertex &&
      cand - this->FirstNewVertex < static_cast<int>(this->NewVertexParents.size()))
    {
      const auto& par = this->NewVertexParents[cand - this->FirstNewVertex];
      if (par[0] == end || par[1] == end)
      {
        m = cand;
        other = end;
        far = par[0] == end ? par[1] : par[0];
      }
    }
  }
  if (m >= 0)
  {
    const double* A = this->X(other);
    const double* D = this->X(m);
    const double* B = this->X(far);
    for (int k = 0; k < 3; ++k)
    {
      x[k] = 0.375 * A[k] + 0.75 * D[k] - 0.125 * B[k];
    }
  }
  else
  {
    const double* A = this->X(e.A);
    const double* B = this->X(e.B);
    for (int k = 0; k < 3; ++k)
    {
      x[k] = 0.5 * (A[k] + B[k]);
    }
  }
  e.Midpoint = this->Pool.New(x, tNow, seed);
}

//------------------------------------------------------------------------------
std::vector<int> Front::ChooseSplits(int step)
{
  std::vector<int> splits;
  for (int e = 0; e < static_cast<int>(this->Edges.size()); ++e)
  {
    const FrontEdge& r = this->Edges[e];
    if (r.NonManifold || r.Midpoint < 0)
    {
      continue;
    }
    const Particle& a = this->Pool.Get(this->VertexParticles[r.A]);
    const Particle& b = this->Pool.Get(this->VertexParticles[r.B]);
    const Particle& d = this->Pool.Get(r.Midpoint);
    if (a.State != ParticleState::Active || b.State != ParticleState::Active ||
      d.State != ParticleState::Active)
    {
      continue;
    }
    const double ab2 = Dist2(a.X, b.X);
    if (ab2 < this->CollapsedLength2)
    {
      continue;
    }
    bool split = ab2 > this->MaximumLength2;
    if (!split && this->CosMaximumAngle > -1.5)
    {
      const double u[3] = { d.X[0] - a.X[0], d.X[1] - a.X[1], d.X[2] - a.X[2] };
      const double w[3] = { b.X[0] - d.X[0], b.X[1] - d.X[1], b.X[2] - d.X[2] };
      const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      if (nu > 0.0 && nw > 0.0)
      {
        split = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) < this->CosMaximumAngle * nu * nw;
      }
    }
    if (split)
    {
      splits.push_back(e);
    }
  }
  // Longest first (ties by vertex ids): one order for every cell.
  std::vector<double> len(this->Edges.size(), 0.0);
  for (int e : splits)
  {
    len[e] = Dist2(this->X(this->Edges[e].A), this->X(this->Edges[e].B));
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
  const std::int64_t room = std::max<std::int64_t>(0,
    this->Options.MaximumNumberOfVertices -
      static_cast<std::int64_t>(this->VertexParticles.size()));
  if (static_cast<std::int64_t>(splits.size()) > room)
  {
    this->Counters.SplitsRefusedByCap += static_cast<std::int64_t>(splits.size()) - room;
    if (this->Counters.CapReachedAtStep < 0)
    {
      this->Counters.CapReachedAtStep = step;
    }
    splits.resize(static_cast<std::size_t>(room));
  }
  return splits;
}

//------------------------------------------------------------------------------
void Front::StartChildren()
{
  const int nt = static_cast<int>(this->Triangles.size());
  this->Children.assign(this->Triangles.begin(), this->Triangles.end());
  this->NextChild.assign(nt, -1);
  this->FirstChild.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    this->FirstChild[t] = t;
  }
}

//------------------------------------------------------------------------------
void Front::Split(const std::vector<int>& splits)
{
  this->FirstNewVertex = static_cast<int>(this->VertexParticles.size());
  this->NewVertexParents.clear();
  for (int e : splits)
  {
    FrontEdge& r = this->Edges[e];
    const int vm = static_cast<int>(this->VertexParticles.size());
    const int mid = r.Midpoint;
    r.Midpoint = -1; // the particle now belongs to the vertex
    this->VertexParticles.push_back(mid);
    this->NewVertexParents.push_back({ r.A, r.B });
    ++this->Counters.Splits;
    this->SplitChildren(r, vm);
  }
}

//------------------------------------------------------------------------------
// Bisect the children holding edge at the new vertex vm.
void Front::SplitChildren(const FrontEdge& edge, int vm)
{
  for (int t : { edge.FirstTriangle, edge.SecondTriangle })
  {
    if (t < 0)
    {
      continue;
    }
    for (int c = this->FirstChild[t]; c >= 0; c = this->NextChild[c])
    {
      Triangle& tri = this->Children[c];
      int i = -1;
      for (int k = 0; k < 3; ++k)
      {
        const int x = tri[k], y = tri[(k + 1) % 3];
        if ((x == edge.A && y == edge.B) || (x == edge.B && y == edge.A))
        {
          i = k;
        }
      }
      if (i < 0)
      {
        continue;
      }
      // (p0, p1, p2) with the edge p0-p1 -> (p0, m, p2) and (m, p1, p2).
      const int p0 = tri[i], p1 = tri[(i + 1) % 3], p2 = tri[(i + 2) % 3];
      tri = { p0, vm, p2 };
      this->Children.push_back({ vm, p1, p2 });
      this->NextChild.push_back(this->NextChild[c]);
      this->NextChild[c] = static_cast<int>(this->Children.size()) - 1;
      c = this->NextChild[c]; // skip the child just added
    }
  }
}

//------------------------------------------------------------------------------
void Front::ForgetSplits()
{
  this->FirstNewVertex = static_cast<int>(this->VertexParticles.size());
  this->NewVertexParents.clear();
}

//------------------------------------------------------------------------------
bool Front::Advance(const std::vector<char>& deadTriangles)
{
  bool dead = false;
  std::vector<Triangle> next;
  next.reserve(this->Children.size());
  for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
  {
    if (deadTriangles[t])
    {
      dead = true;
      continue;
    }
    for (int c = this->FirstChild[t]; c >= 0; c = this->NextChild[c])
    {
      next.push_back(this->Children[c]);
    }
  }
  this->Triangles.swap(next);
  return dead;
}

//------------------------------------------------------------------------------
void Front::CountStoppedVertices(BuilderCounters& counters) const
{
  for (int part : this->VertexParticles)
  {
    switch (this->Pool.Get(part).State)
    {
      case ParticleState::LeftDomain:
        ++counters.VerticesLeftDomain;
        break;
      case ParticleState::InvalidVelocity:
        ++counters.VerticesInvalidVelocity;
        break;
      case ParticleState::Stalled:
        ++counters.VerticesStalled;
        break;
      default:
        break;
    }
  }
}

} // namespace flowvolumes
