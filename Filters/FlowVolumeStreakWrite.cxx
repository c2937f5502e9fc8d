// SPDX-License-Identifier: BSD-3-Clause
// The output of a StreakVolume (FlowVolumeStreak.h): the surfaces in view,
// the prisms between them as tets with the builder's arrays, the warnings.
#include "FlowVolumeStreak.h"

#include "FlowVolumeGeometry.h"
#include "FlowVolumeStreakInternals.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flowvolumes
{
namespace
{
/// A surface of the view: its vertex particles, its release time, the
/// images of its vertices at release + dt (nullptr: not yet dt old).
struct ViewSurface
{
  const std::vector<Particle>* V;
  double Release;
  const std::vector<std::array<double, 3>>* Image;
  bool Unresolved; ///< a split it asked for was refused (StreakSurface::Unresolved)
};

using Tet = std::array<std::int64_t, 4>;

/**
 * Layer k of the output: the prisms between the younger surface (points
 * from bottom) and the older one (points from top), three tets each by the
 * global vertex order, measured as the builder measures them (flag 0: a
 * dead prism, 1: dropped, 2: kept, 3: kept, inverted, 4: left out, folded).
 */
class LayerWriter
{
public:
  LayerWriter(const StreakVolume::Internals& s, BuilderOutput& out)
    : S(s)
    , Out(out)
  {
  }

  void Write(int k, std::int64_t bottom, std::int64_t top, const ViewSurface& younger,
    const ViewSurface& older, bool full);

private:
  void Measure(std::int64_t bottom, std::int64_t top, const ViewSurface& younger,
    const ViewSurface& older, bool full);
  void Append(int k);

  const StreakVolume::Internals& S;
  BuilderOutput& Out;
  std::vector<Tet> Tets;
  std::vector<unsigned char> Flag;
  std::vector<double> Volumes6;
  std::vector<double> Density;
};

//------------------------------------------------------------------------------
void LayerWriter::Measure(std::int64_t bottom, std::int64_t top, const ViewSurface& younger,
  const ViewSurface& older, bool full)
{
  const std::vector<Triangle>& tris = this->S.Tris;
  const std::size_t nt = tris.size();
  this->Tets.resize(3 * nt);
  this->Flag.assign(3 * nt, 0);
  this->Volumes6.assign(3 * nt, 0.0);
  this->Density.assign(3 * nt, 1.0);
  const double tol = this->S.Options.DegenerateVolumeTolerance;
  const double* pts = this->Out.Points.data();
  const auto active = [&](const ViewSurface& w, int v)
  { return (*w.V)[v].State == ParticleState::Active; };
  vtkSMPTools::For(0, static_cast<vtkIdType>(nt),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        const Triangle& tri = tris[t];
        bool moving = false;
        for (int k = 0; k < 3; ++k)
        {
          moving = moving || active(younger, tri[k]) || active(older, tri[k]);
        }
        if (!moving)
        {
          continue; // flag 0: all six stopped
        }
        int s[3] = { tri[0], tri[1], tri[2] };
        std::sort(s, s + 3);
        const bool even = (s[0] == tri[0] && s[1] == tri[1]) ||
          (s[0] == tri[1] && s[1] == tri[2]) || (s[0] == tri[2] && s[1] == tri[0]);
        const std::int64_t bp = bottom + s[0], bq = bottom + s[1], br = bottom + s[2];
        const std::int64_t tp = top + s[0], tq = top + s[1], tr = top + s[2];
        Tet* tets = &this->Tets[3 * t];
        tets[0] = { bp, bq, br, tp };
        tets[1] = { bq, br, tp, tq };
        tets[2] = { br, tp, tq, tr };
        for (int j = 0; j < 3; ++j)
        {
          Tet& tet = tets[j];
          if (!even)
          {
            std::swap(tet[0], tet[1]);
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
          const std::size_t i = 3 * t + j;
          if (!(std::abs(v6) > tol * l2 * std::sqrt(l2)) || l2 < this->S.Collapsed2)
          {
            this->Flag[i] = 1;
            continue;
          }
          this->Flag[i] = v6 < 0.0 ? 3 : 2;
          this->Volumes6[i] = v6;
          if (full && older.Image)
          {
            // The layer when it was complete: the younger surface on the
            // seed, the older one at its image.
            const double* q[4];
            for (int c = 0; c < 4; ++c)
            {
              q[c] = tet[c] >= top ? (*older.Image)[tet[c] - top].data()
                                   : this->S.P[tet[c] - bottom].data();
            }
            const double d = std::abs(Volume6(q[0], q[1], q[2], q[3]) / v6);
            this->Density[i] = std::isfinite(d) ? d : 0.0;
          }
        }
      }
    });
  // A prism with an inverted tet is left out whole (DropFoldedPrisms).
  BuilderCounters& c = this->Out.Counters;
  for (std::size_t t = 0; t < nt; ++t)
  {
    const unsigned char* f = &this->Flag[3 * t];
    if (f[0] == 0 && f[1] == 0 && f[2] == 0)
    {
      c.DroppedTets += 3; // all six vertices stopped
      continue;
    }
    if (!this->S.Options.DropFoldedPrisms || (f[0] != 3 && f[1] != 3 && f[2] != 3))
    {
      continue;
    }
    ++c.FoldedPrisms;
    for (int j = 0; j < 3; ++j)
    {
      if (f[j] >= 2)
      {
        this->Flag[3 * t + j] = 4;
        ++c.FoldedTets;
        c.FoldedVolume += std::abs(this->Volumes6[3 * t + j]) / 6.0;
        c.FoldedNetVolume += this->Volumes6[3 * t + j] / 6.0;
      }
    }
  }
}

//------------------------------------------------------------------------------
void LayerWriter::Append(int k)
{
  const BuilderOptions& o = this->S.Options;
  BuilderCounters& c = this->Out.Counters;
  std::size_t kept = 0;
  for (unsigned char f : this->Flag)
  {
    kept += f == 2 || f == 3;
    c.DroppedTets += f == 1;
    c.InvertedTets += f == 3;
  }
  if (o.Use32BitIds && this->Out.GetNumberOfPoints() > 0x7fffffff)
  {
    throw std::overflow_error("more than 2^31 points with 32-bit ids");
  }
  std::int64_t* ids = o.Use32BitIds ? nullptr : this->Out.Connectivity.grow(4 * kept);
  std::int32_t* ids32 = o.Use32BitIds ? this->Out.Connectivity32.grow(4 * kept) : nullptr;
  int* cs = this->Out.CellStep.grow(kept);
  double* vol = o.ComputeVolume ? this->Out.Volume.grow(kept) : nullptr;
  double* den = o.ComputeDensityScale ? this->Out.DensityScale.grow(kept) : nullptr;
  for (std::size_t i = 0; i < this->Flag.size(); ++i)
  {
    if (this->Flag[i] != 2 && this->Flag[i] != 3)
    {
      continue;
    }
    for (int j = 0; j < 4; ++j)
    {
      if (ids32)
      {
        *ids32++ = static_cast<std::int32_t>(this->Tets[i][j]);
      }
      else
      {
        *ids++ = this->Tets[i][j];
      }
    }
    *cs++ = k;
    const double v = std::abs(this->Volumes6[i]) / 6.0;
    c.WrittenVolume += v;
    if (vol)
    {
      *vol++ = v;
    }
    if (den)
    {
      *den++ = this->Density[i];
    }
  }
}

//------------------------------------------------------------------------------
void LayerWriter::Write(int k, std::int64_t bottom, std::int64_t top, const ViewSurface& younger,
  const ViewSurface& older, bool full)
{
  this->Measure(bottom, top, younger, older, full);
  this->Append(k);
}

/// The points of surface w as surface k; the id of the first.
std::int64_t WriteSurface(
  const StreakVolume::Internals& s, const ViewSurface& w, int k, BuilderOutput& out)
{
  const std::int64_t first = out.GetNumberOfPoints();
  const std::size_t n = w.V->size();
  double* x = out.Points.grow(3 * n);
  double* time = out.PointTime.grow(n);
  int* step = out.PointStep.grow(n);
  unsigned char* state = out.PointState.grow(n);
  double* seed = s.Options.ComputeSeedPoints ? out.SeedPoints.grow(3 * n) : nullptr;
  for (std::size_t v = 0; v < n; ++v)
  {
    const Particle& p = (*w.V)[v];
    std::copy(p.X, p.X + 3, x + 3 * v);
    time[v] = p.T - w.Release;
    step[v] = k;
    state[v] = static_cast<unsigned char>(p.State);
    if (seed)
    {
      std::copy(s.P[v].begin(), s.P[v].end(), seed + 3 * v);
    }
    BuilderCounters& c = out.Counters;
    c.VerticesLeftDomain += p.State == ParticleState::LeftDomain;
    c.VerticesInvalidVelocity += p.State == ParticleState::InvalidVelocity;
    c.VerticesStalled += p.State == ParticleState::Stalled;
  }
  return first;
}

/// The surfaces in view, youngest first.
std::vector<ViewSurface> Views(const StreakVolume::Internals& s)
{
  std::vector<ViewSurface> views;
  const int oldest = s.G + (s.OnGrid ? 0 : 1) - s.Options.NumberOfSteps;
  if (!s.OnGrid)
  {
    views.push_back({ &s.ViewSeed, s.ViewTime, nullptr, false });
  }
  for (std::size_t i = s.Surfaces.size(); i-- > 0;)
  {
    const StreakSurface& r = s.Surfaces[i];
    if (r.Index < oldest)
    {
      break;
    }
    views.push_back(
      { s.OnGrid ? &r.V : &s.ViewV[i], r.Time, r.HasImages ? &r.VImage : nullptr, r.Unresolved });
  }
  return views;
}

/// The views written: up to the first unresolved one (excluded).
std::size_t ResolvedViews(const std::vector<ViewSurface>& views)
{
  std::size_t n = 0;
  while (n < views.size() && !views[n].Unresolved)
  {
    ++n;
  }
  return n;
}
} // namespace

//------------------------------------------------------------------------------
StreakTruncation StreakVolume::GetTruncation() const
{
  StreakTruncation t;
  const Internals& s = *this->I;
  if (!s.Started)
  {
    return t;
  }
  const std::vector<ViewSurface> views = Views(s);
  const std::size_t n = ResolvedViews(views);
  if (n < views.size())
  {
    t.LayersLeftOut = static_cast<int>(views.size() - n);
    t.EndAge = s.ViewTime - views[n - 1].Release;
    t.AgeLeftOut = s.ViewTime - views.back().Release;
  }
  return t;
}

//------------------------------------------------------------------------------
void StreakVolume::Write(BuilderOutput& out) const
{
  out.Clear();
  const Internals& s = *this->I;
  out.Counters = s.Counters;
  if (!s.Started)
  {
    return;
  }
  out.Seed.Points.reserve(3 * s.P.size());
  for (const auto& p : s.P)
  {
    out.Seed.Points.insert(out.Seed.Points.end(), p.begin(), p.end());
  }
  for (const Triangle& t : s.Tris)
  {
    out.Seed.Triangles.insert(out.Seed.Triangles.end(), { t[0], t[1], t[2] });
  }
  std::vector<ViewSurface> views = Views(s);
  views.resize(ResolvedViews(views)); // the smoke ends where it is not resolved
  LayerWriter layers(s, out);
  std::int64_t bottom = WriteSurface(s, views[0], 0, out);
  const std::int64_t budget = s.Options.MaximumNumberOfTets;
  for (std::size_t k = 0; k + 1 < views.size(); ++k)
  {
    if (budget > 0 && out.GetNumberOfTets() >= budget)
    {
      out.Counters.TetBudgetReachedAtStep = static_cast<int>(k);
      break;
    }
    const std::int64_t top = WriteSurface(s, views[k + 1], static_cast<int>(k + 1), out);
    const bool full = s.OnGrid || k > 0;
    layers.Write(static_cast<int>(k), bottom, top, views[k], views[k + 1], full);
    bottom = top;
  }
}

//------------------------------------------------------------------------------
std::string StreakVolume::Warnings(const BuilderOutput& out) const
{
  const BuilderCounters& c = out.Counters;
  const BuilderOptions& o = this->I->Options;
  const StreakCounters& sc = this->I->Streak;
  std::ostringstream w;
  if (c.CapReachedAtStep >= 0)
  {
    w << "the vertex cap (" << o.Refinement.MaximumNumberOfVertices << ") was reached at release "
      << c.CapReachedAtStep << "; " << c.SplitsRefusedByCap << " edge splits were refused\n";
  }
  if (sc.SplitsRefusedByTetBudget > 0)
  {
    w << sc.SplitsRefusedByTetBudget << " edge splits were refused to keep " << o.NumberOfSteps
      << " layers under the work budget MaximumNumberOfTets (" << o.MaximumNumberOfTets << ")\n";
  }
  const StreakTruncation cut = this->GetTruncation();
  if (cut.LayersLeftOut > 0)
  {
    w << "the refinement budget refused splits the oldest layers need: the streak volume ends at "
         "age "
      << cut.EndAge << " (" << cut.LayersLeftOut << " layers up to age " << cut.AgeLeftOut
      << " left out; raise Maximum Vertices (" << o.Refinement.MaximumNumberOfVertices
      << ") or Maximum Tets (" << o.MaximumNumberOfTets
      << "), or lower Number Of Steps or the Time Step)\n";
  }
  if (c.TetBudgetReachedAtStep > 0)
  {
    w << "the work budget MaximumNumberOfTets (" << o.MaximumNumberOfTets
      << ") was reached at layer " << c.TetBudgetReachedAtStep
      << ": the streak volume ends there (raise MaximumNumberOfTets, or lower NumberOfSteps or "
         "MaximumNumberOfVertices)\n";
  }
  if (c.VerticesStalled > 0)
  {
    w << c.VerticesStalled << " vertices stopped: the sub-step cap per layer was reached\n";
  }
  if (c.Integration.StabilityLimited > 0)
  {
    w << c.Integration.StabilityLimited
      << " RK4 sub-steps were beyond the stability limit of the field (stiff): the step was "
         "shortened; DOPRI5 or a smaller time step is cheaper\n";
  }
  if (c.DegenerateSeedTriangles > 0)
  {
    w << c.DegenerateSeedTriangles << " degenerate seed triangles were skipped\n";
  }
  if (c.SeedVerticesOutside > 0)
  {
    w << c.SeedVerticesOutside << " seed vertices lie outside the field at StartTime: the "
      << c.SeedTrianglesOutside << " seed triangles that use them were left out\n";
  }
  const std::int64_t nTets = out.GetNumberOfTets();
  if (c.FoldedTets > 0 && c.FoldedTets * 100 > nTets + c.FoldedTets)
  {
    w << c.FoldedPrisms << " prisms (" << c.FoldedTets
      << " tetrahedra) folded over and were left out\n";
  }
  if (nTets > 0 && c.InvertedTets * 100 > nTets)
  {
    w << c.InvertedTets << " of " << nTets << " tetrahedra are inverted (their prisms fold over)\n";
  }
  if (nTets == 0 && this->I->Started && this->I->ViewTime > o.StartTime)
  {
    w << "the streak volume is empty: no tetrahedron has a positive volume\n";
  }
  return w.str();
}

} // namespace flowvolumes
