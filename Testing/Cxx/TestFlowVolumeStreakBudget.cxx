// SPDX-License-Identifier: BSD-3-Clause
// A streak volume whose refinement a budget cuts short
// (flowvolumes::StreakVolume, FlowVolumeStreak.h "Unresolved smoke"): the
// 3D double gyre stretches old smoke faster than a small vertex cap lets
// the surfaces be refined. The surfaces that ask for a refused split and
// the older ones must be left out (no layer spanning the box), counted
// (GetTruncation) and warned; the rest written as without the cut;
// incremental == from scratch still bit for bit.
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeGeometry.h"
#include "FlowVolumeStreak.h"
#include "FlowVolumeTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace
{
namespace fv = flowvolumes;
const double Pi = 3.14159265358979323846;
const std::int64_t Cap = 1500; // the vertex cap
const double Box[6] = { 0, 2, 0, 1, 0, 1 };

void Gyre(const double x[3], double t, double v[3])
{
  fv::flows::DoubleGyre3D(x, t, v, 0.1, 0.25, 2 * Pi / 10);
}

fv::BuilderOptions Options(std::int64_t cap)
{
  fv::BuilderOptions o;
  o.TimeStep = 0.25;
  o.StartTime = 0.0;
  o.NumberOfSteps = 40;
  o.Refinement.MaximumEdgeLength = 0.03;
  o.Refinement.MaximumAngle = 3.0; // the length decides
  o.Refinement.MaximumNumberOfVertices = cap;
  return o;
}

fv::SeedSurface Seed()
{
  fv::SeedSurface s;
  const double c[3] = { 0.55, 0.5, 0.5 }, u[3] = { 1, 0, 0 }, w[3] = { 0, 0, 1 };
  fv::Disk(c, u, w, 0.07, 16, 2, s);
  return s;
}

struct Measures
{
  double LongestEdge = 0.0;
  double LongestSurfaceEdge = 0.0; ///< between two points of one surface
  double Volume = 0.0;
  double ReleasedVolume = 0.0; ///< each tet's volume when its layer was complete
  int Layers = 0;
  bool Finite = true;
};

Measures Measure(const fv::BuilderOutput& out)
{
  Measures m;
  for (std::size_t i = 0; i < out.Points.size(); ++i)
  {
    m.Finite = m.Finite && std::isfinite(out.Points[i]);
  }
  for (std::size_t i = 0; i < out.PointTime.size(); ++i)
  {
    m.Finite = m.Finite && std::isfinite(out.PointTime[i]);
  }
  for (std::int64_t c = 0; c < out.GetNumberOfTets(); ++c)
  {
    const std::int64_t* t = out.Connectivity.data() + 4 * c;
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        const double l =
          std::sqrt(fv::Dist2(out.Points.data() + 3 * t[a], out.Points.data() + 3 * t[b]));
        m.LongestEdge = std::max(m.LongestEdge, l);
        if (out.PointStep[t[a]] == out.PointStep[t[b]])
        {
          m.LongestSurfaceEdge = std::max(m.LongestSurfaceEdge, l);
        }
      }
    }
    m.Volume += out.Volume[c];
    m.ReleasedVolume += out.Volume[c] * out.DensityScale[c];
    m.Finite = m.Finite && std::isfinite(out.Volume[c]) && std::isfinite(out.DensityScale[c]);
    m.Layers = std::max(m.Layers, out.CellStep[c] + 1);
  }
  return m;
}

bool Same(const fv::BuilderOutput& a, const fv::BuilderOutput& b)
{
  return a.Points.size() == b.Points.size() && a.Connectivity.size() == b.Connectivity.size() &&
    std::memcmp(a.Points.data(), b.Points.data(), a.Points.size() * sizeof(double)) == 0 &&
    std::memcmp(a.Connectivity.data(), b.Connectivity.data(),
      a.Connectivity.size() * sizeof(std::int64_t)) == 0;
}
} // namespace

int TestFlowVolumeStreakBudget(int, char*[])
{
  const fv::FunctionField field(fv::FunctionField::UnsteadyFunction(Gyre), Box);
  const double T = 10.0; // 40 releases of dt 0.25
  // Resolved: no budget in the way, nothing left out.
  fv::StreakVolume full(Seed(), Options(1000000));
  FV_CHECK(full.AdvanceTo(field, 3.0, false).empty(), "resolved run");
  fv::BuilderOutput ref;
  full.Write(ref);
  const Measures r = Measure(ref);
  FV_CHECK(
    full.GetTruncation().LayersLeftOut == 0 && r.Layers == 12, "resolved: %d layers", r.Layers);

  fv::StreakVolume capped(Seed(), Options(Cap));
  FV_CHECK(capped.AdvanceTo(field, 5.5, false).empty(), "capped, first part");
  FV_CHECK(capped.AdvanceTo(field, T, false).empty(), "capped, the rest");
  fv::BuilderOutput out;
  capped.Write(out);
  const Measures m = Measure(out);
  const fv::StreakTruncation cut = capped.GetTruncation();
  const std::string warnings = capped.Warnings(out);
  std::printf("capped at %lld vertices: %d of 40 layers written (%d left out, ends at age %g), "
              "volume %g, longest tet edge %g (%g in a surface); %lld splits refused\n",
    static_cast<long long>(Cap), m.Layers, cut.LayersLeftOut, cut.EndAge, m.Volume, m.LongestEdge,
    m.LongestSurfaceEdge, static_cast<long long>(out.Counters.SplitsRefusedByCap));
  std::printf("stopped vertices written: %lld; dropped tets %lld, folded %lld\n",
    static_cast<long long>(out.Counters.FrozenVertices()),
    static_cast<long long>(out.Counters.DroppedTets),
    static_cast<long long>(out.Counters.FoldedTets));
  FV_CHECK(out.Counters.SplitsRefusedByCap > 0, "the cap was not reached: no test");
  FV_CHECK(cut.LayersLeftOut > 0 && cut.LayersLeftOut + m.Layers == 40, "%d left out, %d written",
    cut.LayersLeftOut, m.Layers);
  FV_CHECK(
    m.Layers > 0 && std::fabs(cut.EndAge - m.Layers * 0.25) < 1e-9, "ends at age %g", cut.EndAge);
  FV_CHECK(m.Finite, "NaN or Inf in the output");
  // A tet edge: a surface edge (split beyond MaximumEdgeLength, stretched
  // for at most a release interval) plus a path over dt (|v| <= 0.75 in this gyre).
  const double bound = 4 * 0.03 + 0.75 * 0.25;
  const double most = Pi * 0.07 * 0.07 * 0.75 * 0.25;
  FV_CHECK(m.LongestSurfaceEdge < 2 * 0.03, "a surface edge of %g", m.LongestSurfaceEdge);
  FV_CHECK(m.LongestEdge < bound, "a tet edge of %g (bound %g)", m.LongestEdge, bound);
  // At most the seed's area times |v| dt a layer; incompressible: the
  // volume now is the volume each layer had when it
  // was complete (as the resolved run's layers have).
  FV_CHECK(
    std::fabs(m.Volume - m.ReleasedVolume) < 0.1 * m.ReleasedVolume && m.Volume < most * m.Layers,
    "volume %g, at release %g, for %d layers (at most %g a layer)", m.Volume, m.ReleasedVolume,
    m.Layers, most);
  FV_CHECK(warnings.find("streak volume ends at age") != std::string::npos &&
      warnings.find("Maximum Vertices") != std::string::npos,
    "no truncation warning: %s", warnings.c_str());
  // The state is unchanged by the cut: incremental == from scratch.
  fv::StreakVolume scratch(Seed(), Options(Cap));
  FV_CHECK(scratch.AdvanceTo(field, T, false).empty(), "from scratch");
  fv::BuilderOutput again;
  scratch.Write(again);
  FV_CHECK(Same(out, again) && scratch.GetTruncation().LayersLeftOut == cut.LayersLeftOut,
    "incremental and from scratch differ");
  return EXIT_SUCCESS;
}
