// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeLayer.h"

#include "FlowVolumeGeometry.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flowvolumes
{

//------------------------------------------------------------------------------
Layer::Layer(ParticlePool& pool, const BuilderOptions& options, BuilderOutput& out)
  : Pool(pool)
  , Options(options)
  , Out(out)
{
}

//------------------------------------------------------------------------------
Layer::Id Layer::EmitPoint(int particle, int step)
{
  const Particle& p = this->Pool.Get(particle);
  double* x = this->Out.Points.grow(3);
  x[0] = p.X[0];
  x[1] = p.X[1];
  x[2] = p.X[2];
  this->Out.PointTime.push_back(p.T - this->Pool.GetStartTime());
  this->Out.PointStep.push_back(step);
  this->Out.PointState.push_back(static_cast<unsigned char>(p.State));
  if (this->Options.ComputeSeedPoints)
  {
    double* s = this->Out.SeedPoints.grow(3);
    for (int k = 0; k < 3; ++k)
    {
      s[k] = this->Pool.Seed(particle)[k];
    }
  }
  if (this->Options.ComputeDensityScale)
  {
    this->PointParticle.push_back(particle);
  }
  return static_cast<Id>(this->Out.PointTime.size()) - 1;
}

//------------------------------------------------------------------------------
void Layer::EmitSeedSurface(const Front& front, int numberOfSteps)
{
  const int nv0 = front.GetNumberOfVertices();
  this->VertexPoint.resize(nv0);
  this->VertexDone.resize(nv0);
  for (int v = 0; v < nv0; ++v)
  {
    this->VertexPoint[v] = this->EmitPoint(front.VertexParticle(v), 0);
    this->VertexDone[v] = this->Pool.Get(front.VertexParticle(v)).State != ParticleState::Active;
  }
  this->Reserve(front, numberOfSteps);
}

//------------------------------------------------------------------------------
// Without refinement the sizes are known; with it they are a lower bound.
void Layer::Reserve(const Front& front, int numberOfSteps)
{
  const std::size_t nt = front.GetTriangles().size();
  const std::size_t nv = static_cast<std::size_t>(front.GetNumberOfVertices());
  std::size_t tets = 3 * nt * static_cast<std::size_t>(numberOfSteps);
  std::size_t pts = nv * static_cast<std::size_t>(numberOfSteps + 1);
  // The work budget ends the run at most one layer past it: no more.
  const std::int64_t budget = this->Options.MaximumNumberOfTets;
  if (budget > 0 && nt > 0)
  {
    const std::size_t layers = static_cast<std::size_t>(budget) / (3 * nt) + 2;
    tets = std::min(tets, 3 * nt * layers);
    pts = std::min(pts, nv * (layers + 1));
  }
  this->Out.Points.reserve(3 * pts);
  this->Out.PointTime.reserve(pts);
  this->Out.PointStep.reserve(pts);
  this->Out.PointState.reserve(pts);
  if (this->Options.Use32BitIds)
  {
    this->Out.Connectivity32.reserve(4 * tets);
  }
  else
  {
    this->Out.Connectivity.reserve(4 * tets);
  }
  this->Out.CellStep.reserve(tets);
  if (this->Options.ComputeVolume)
  {
    this->Out.Volume.reserve(tets);
  }
  if (this->Options.ComputeDensityScale)
  {
    this->Out.DensityScale.reserve(tets);
    this->PointParticle.reserve(pts);
  }
  if (this->Options.ComputeSeedPoints)
  {
    this->Out.SeedPoints.reserve(3 * pts);
  }
}

//------------------------------------------------------------------------------
void Layer::EmitSurface(const Front& front, int step)
{
  this->BottomPoint = this->VertexPoint;
  for (int v = 0; v < front.GetNumberOfVertices(); ++v)
  {
    if (this->VertexDone[v])
    {
      continue;
    }
    const int part = front.VertexParticle(v);
    const Particle& p = this->Pool.Get(part);
    if (p.State != ParticleState::Active)
    {
      const double* last = &this->Out.Points[3 * this->VertexPoint[v]];
      if (p.X[0] == last[0] && p.X[1] == last[1] && p.X[2] == last[2])
      {
        // It stopped without moving: its last point is where the front ends.
        this->Out.PointState[this->VertexPoint[v]] = static_cast<unsigned char>(p.State);
        this->VertexDone[v] = 1;
        continue;
      }
    }
    this->VertexPoint[v] = this->EmitPoint(part, step);
    this->VertexDone[v] = p.State != ParticleState::Active;
  }
}

//------------------------------------------------------------------------------
void Layer::BuildPrisms(const Front& front)
{
  const std::vector<Triangle>& triangles = front.GetTriangles();
  const std::vector<Id>& bottom = this->BottomPoint;
  const int nt = static_cast<int>(triangles.size());
  this->FirstTet.resize(nt);
  this->DeadPrism.resize(nt);
  // Three slots per prism, chained 3t -> 3t+1 -> 3t+2; bisection appends.
  this->Tets.resize(3 * static_cast<std::size_t>(nt));
  this->NextTet.resize(3 * static_cast<std::size_t>(nt));
  vtkSMPTools::For(0, nt,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType ti = begin; ti < end; ++ti)
      {
        const int t = static_cast<int>(ti);
        const Triangle& tri = triangles[t];
        Tet* tets = &this->Tets[3 * t];
        int* next = &this->NextTet[3 * t];
        this->FirstTet[t] = 3 * t;
        next[0] = 3 * t + 1;
        next[1] = 3 * t + 2;
        next[2] = -1;
        if (bottom[tri[0]] == this->VertexPoint[tri[0]] &&
          bottom[tri[1]] == this->VertexPoint[tri[1]] &&
          bottom[tri[2]] == this->VertexPoint[tri[2]])
        {
          // All three stopped before this layer: nothing moves any more.
          this->DeadPrism[t] = 1;
          this->FirstTet[t] = -1;
          for (int k = 0; k < 3; ++k)
          {
            tets[k] = { -1, -1, -1, -1 };
          }
          continue;
        }
        this->DeadPrism[t] = 0;
        // Sort by vertex id: p < q < r; even permutations keep the orientation.
        int s[3] = { tri[0], tri[1], tri[2] };
        std::sort(s, s + 3);
        const bool even = (s[0] == tri[0] && s[1] == tri[1]) ||
          (s[0] == tri[1] && s[1] == tri[2]) || (s[0] == tri[2] && s[1] == tri[0]);
        const Id bp = bottom[s[0]], bq = bottom[s[1]], br = bottom[s[2]];
        const Id tp = this->VertexPoint[s[0]], tq = this->VertexPoint[s[1]],
                 tr = this->VertexPoint[s[2]];
        tets[0] = { bp, bq, br, tp };
        tets[1] = { bq, br, tp, tq };
        tets[2] = { br, tp, tq, tr };
        if (!even)
        {
          for (int k = 0; k < 3; ++k)
          {
            std::swap(tets[k][0], tets[k][1]);
          }
        }
      }
    });
}

//------------------------------------------------------------------------------
void Layer::Bisect(const Front& front, const std::vector<int>& splits, int step)
{
  const std::vector<FrontEdge>& edges = front.GetEdges();
  int vm = front.GetFirstNewVertex();
  for (int e : splits)
  {
    const FrontEdge& r = edges[e];
    this->VertexPoint.push_back(this->EmitPoint(front.VertexParticle(vm), step));
    this->VertexDone.push_back(0);
    const Id oa = this->VertexPoint[r.A];
    const Id ob = this->VertexPoint[r.B];
    const Id om = this->VertexPoint[vm];
    ++vm;
    for (int t : { r.FirstTriangle, r.SecondTriangle })
    {
      if (t < 0)
      {
        continue;
      }
      for (int k = this->FirstTet[t]; k >= 0; k = this->NextTet[k])
      {
        Tet& tet = this->Tets[k];
        int ia = -1, ib = -1;
        for (int j = 0; j < 4; ++j)
        {
          ia = tet[j] == oa ? j : ia;
          ib = tet[j] == ob ? j : ib;
        }
        if (ia < 0 || ib < 0)
        {
          continue;
        }
        Tet other = tet;
        tet[ib] = om;
        other[ia] = om;
        this->Tets.push_back(other);
        this->NextTet.push_back(this->NextTet[k]);
        this->NextTet[k] = static_cast<int>(this->Tets.size()) - 1;
        k = this->NextTet[k];
      }
    }
  }
}

//------------------------------------------------------------------------------
// The geometry of every tet, in parallel: TetFlag 0 (an empty slot), 1
// (dropped: collapsed or flat), 2 (kept) or 3 (kept, inverted), with the
// volume and the density scale of those kept. DropFolded then flags the
// tets of folded prisms 4 (dropped).
void Layer::MeasureTets(int step)
{
  const double tol = this->Options.DegenerateVolumeTolerance;
  const double* pts = this->Out.Points.data();
  const std::size_t n = this->Tets.size();
  this->TetVolume6.resize(n);
  this->TetDensityScale.resize(this->Options.ComputeDensityScale ? n : 0);
  this->TetFlag.resize(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const Tet& tet = this->Tets[i];
        if (tet[0] < 0)
        {
          this->TetFlag[i] = 0; // slot of a dead prism
          continue;
        }
        if (tet[0] == tet[1] || tet[0] == tet[2] || tet[0] == tet[3] || tet[1] == tet[2] ||
          tet[1] == tet[3] || tet[2] == tet[3])
        {
          this->TetFlag[i] = 1; // collapsed on a stopped vertex
          continue;
        }
        const double* p[4] = { pts + 3 * tet[0], pts + 3 * tet[1], pts + 3 * tet[2],
          pts + 3 * tet[3] };
        double l2 = 0.0;
        for (int a = 0; a < 4; ++a)
        {
          for (int b = a + 1; b < 4; ++b)
          {
            l2 = std::max(l2, Dist2(p[a], p[b]));
          }
        }
        const double v6 = Volume6(p[0], p[1], p[2], p[3]);
        if (!(std::abs(v6) > tol * l2 * std::sqrt(l2)) || l2 < this->CollapsedLength2)
        {
          this->TetFlag[i] = 1;
          continue;
        }
        this->TetFlag[i] = v6 < 0.0 ? 3 : 2;
        this->TetVolume6[i] = v6;
        if (this->Options.ComputeDensityScale)
        {
          // Pre-image in the first layer: bottom points map to their seed on
          // S0, top points to the image of that seed at t = dt.
          const double* q[4];
          for (int k = 0; k < 4; ++k)
          {
            const int part = this->PointParticle[tet[k]];
            q[k] =
              this->Out.PointStep[tet[k]] > step ? this->Pool.Image(part) : this->Pool.Seed(part);
          }
          const double d = std::abs(Volume6(q[0], q[1], q[2], q[3]) / v6);
          this->TetDensityScale[i] = std::isfinite(d) ? d : 0.0;
        }
      }
    });
}

//------------------------------------------------------------------------------
// A prism with an inverted tet folds over: its tets overlap one another or
// its neighbours, and the inverted one cancels the overlap only in a signed
// sum. Every tet of the prism (bisected ones too) is dropped (flag 4), so
// the mesh left is conforming (a face of it is shared by the tets that
// shared it before, or by one) and free of that overlap, with a hole where
// the layer folded.
void Layer::DropFolded()
{
  for (int t = 0; t < static_cast<int>(this->FirstTet.size()); ++t)
  {
    bool folded = false;
    for (int k = this->FirstTet[t]; k >= 0 && !folded; k = this->NextTet[k])
    {
      folded = this->TetFlag[k] == 3;
    }
    if (!folded)
    {
      continue;
    }
    ++this->Out.Counters.FoldedPrisms;
    for (int k = this->FirstTet[t]; k >= 0; k = this->NextTet[k])
    {
      if (this->TetFlag[k] >= 2)
      {
        this->TetFlag[k] = 4;
        ++this->Out.Counters.FoldedTets;
        this->Out.Counters.FoldedVolume += std::abs(this->TetVolume6[k]) / 6.0;
        this->Out.Counters.FoldedNetVolume += this->TetVolume6[k] / 6.0;
      }
    }
  }
}

//------------------------------------------------------------------------------
void Layer::Finish(int step)
{
  // Geometry of every tet in parallel, then a serial append of those kept.
  this->MeasureTets(step);
  if (this->Options.DropFoldedPrisms)
  {
    this->DropFolded();
  }
  const std::size_t n = this->Tets.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    kept += this->TetFlag[i] == 2 || this->TetFlag[i] == 3;
    this->Out.Counters.DroppedTets += this->TetFlag[i] == 1;
    this->Out.Counters.InvertedTets += this->TetFlag[i] == 3;
  }
  const bool use32 = this->Options.Use32BitIds;
  if (use32 && this->Out.GetNumberOfPoints() > 0x7fffffff)
  {
    throw std::overflow_error("more than 2^31 points with 32-bit ids");
  }
  Id* c = use32 ? nullptr : this->Out.Connectivity.grow(4 * kept);
  std::int32_t* c32 = use32 ? this->Out.Connectivity32.grow(4 * kept) : nullptr;
  int* cs = this->Out.CellStep.grow(kept);
  double* vol = this->Options.ComputeVolume ? this->Out.Volume.grow(kept) : nullptr;
  double* den = this->Options.ComputeDensityScale ? this->Out.DensityScale.grow(kept) : nullptr;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (this->TetFlag[i] != 2 && this->TetFlag[i] != 3)
    {
      continue;
    }
    const Tet& tet = this->Tets[i];
    if (c32)
    {
      c32[0] = static_cast<std::int32_t>(tet[0]);
      c32[1] = static_cast<std::int32_t>(tet[1]);
      c32[2] = static_cast<std::int32_t>(tet[2]);
      c32[3] = static_cast<std::int32_t>(tet[3]);
      c32 += 4;
    }
    else
    {
      c[0] = tet[0];
      c[1] = tet[1];
      c[2] = tet[2];
      c[3] = tet[3];
      c += 4;
    }
    *cs++ = step;
    const double v = std::abs(this->TetVolume6[i]) / 6.0;
    this->Out.Counters.WrittenVolume += v;
    if (vol)
    {
      *vol++ = v;
    }
    if (den)
    {
      *den++ = this->TetDensityScale[i];
    }
  }
}

} // namespace flowvolumes
