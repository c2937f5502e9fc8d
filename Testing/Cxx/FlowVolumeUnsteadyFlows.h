// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeUnsteadyFlows.h
 * @brief Shared pieces of the tests of unsteady flows: the four unsteady
 * analytic flows with test parameters, their exact flow maps (closed form,
 * or an independent reference RK4 with small fixed steps written here, not
 * the project's integrator), seeds, and the vertex error of a build.
 */
#ifndef FlowVolumeUnsteadyFlows_h
#define FlowVolumeUnsteadyFlows_h

#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeField.h"
#include "FlowVolumeSeed.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace fvunsteady
{
namespace fv = flowvolumes;
namespace flows = flowvolumes::flows;

constexpr double TwoPi = 6.283185307179586;

/// An unsteady flow with what the tests need.
struct Flow
{
  std::string Name;
  std::function<void(const double*, double, double*)> V;
  /// The closed-form flow map (x0, t0 -> t); empty: the reference RK4.
  std::function<void(const double*, double, double, double*)> Map;
  double Bounds[6];
  double Center[3]; ///< the seed's centre
  double Radius;    ///< the seed's radius
  /// The largest rate of the flow (1 / time): max |dv/dx| and the
  /// frequency of its modulation, for the a priori RK4 bound.
  double Rate;
};

/// Test parameters: rotation Omega 1, eps 0.5, f 2 pi, W 0.5; strain S 1,
/// eps 0.5, f 2 pi; double gyre A 0.1, eps 0.25, w 2 pi; ABC eps 0.5, f 2 pi.
inline std::vector<Flow> Flows()
{
  std::vector<Flow> f(4);
  f[0].Name = "unsteady rotation";
  f[0].V = [](const double* x, double t, double* v)
  { flows::UnsteadyRotation(x, t, v, 1.0, 0.5, TwoPi, 0.5); };
  f[0].Map = [](const double* x0, double t0, double t, double* x)
  { flows::UnsteadyRotationMap(x0, t0, t, x, 1.0, 0.5, TwoPi, 0.5); };
  f[1].Name = "unsteady strain";
  f[1].V = [](const double* x, double t, double* v)
  { flows::UnsteadyStrain(x, t, v, 1.0, 0.5, TwoPi); };
  f[1].Map = [](const double* x0, double t0, double t, double* x)
  { flows::UnsteadyStrainMap(x0, t0, t, x, 1.0, 0.5, TwoPi); };
  f[2].Name = "3D double gyre";
  f[2].V = [](const double* x, double t, double* v)
  { flows::DoubleGyre3D(x, t, v, 0.1, 0.25, TwoPi); };
  f[3].Name = "unsteady ABC";
  f[3].V = [](const double* x, double t, double* v) { flows::UnsteadyABC(x, t, v, 0.5, TwoPi); };
  const double boxes[4][6] = { { -3, 3, -3, 3, -3, 6 }, { -10, 10, -10, 10, -10, 10 },
    { 0, 2, 0, 1, 0, 1 }, { -10, 10, -10, 10, -10, 10 } };
  const double centres[4][3] = { { 0.5, 0.0, 0.0 }, { 0.5, 0.3, 0.1 }, { 1.0, 0.2, 0.5 },
    { 0.5, 0.5, 0.5 } };
  const double radii[4] = { 0.2, 0.15, 0.1, 0.05 };
  const double rates[4] = { TwoPi, TwoPi, TwoPi, 4.0 };
  for (int i = 0; i < 4; ++i)
  {
    std::copy(boxes[i], boxes[i] + 6, f[i].Bounds);
    std::copy(centres[i], centres[i] + 3, f[i].Center);
    f[i].Radius = radii[i];
    f[i].Rate = rates[i];
  }
  return f;
}

/// The reference: classic RK4 with steps of at most h from (x0, t0) to t
/// (t < t0: backward), written here independently of the project's
/// integrator.
inline void Reference(
  const Flow& flow, const double x0[3], double t0, double t, double h, double x[3])
{
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(t - t0) / h)));
  const double dt = (t - t0) / n;
  std::copy(x0, x0 + 3, x);
  for (int i = 0; i < n; ++i)
  {
    const double s = t0 + i * dt;
    double k1[3], k2[3], k3[3], k4[3], y[3];
    flow.V(x, s, k1);
    for (int d = 0; d < 3; ++d)
    {
      y[d] = x[d] + 0.5 * dt * k1[d];
    }
    flow.V(y, s + 0.5 * dt, k2);
    for (int d = 0; d < 3; ++d)
    {
      y[d] = x[d] + 0.5 * dt * k2[d];
    }
    flow.V(y, s + 0.5 * dt, k3);
    for (int d = 0; d < 3; ++d)
    {
      y[d] = x[d] + dt * k3[d];
    }
    flow.V(y, s + dt, k4);
    for (int d = 0; d < 3; ++d)
    {
      x[d] += dt / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d]);
    }
  }
}

/// The unit vectors u, w spanning the plane normal to v.
inline void Plane(const double v[3], double u[3], double w[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double e[3] = { v[0] / n, v[1] / n, v[2] / n };
  const double a[3] = { std::abs(e[0]) < 0.9 ? 1.0 : 0.0, std::abs(e[0]) < 0.9 ? 0.0 : 1.0, 0.0 };
  u[0] = a[1] * e[2] - a[2] * e[1];
  u[1] = a[2] * e[0] - a[0] * e[2];
  u[2] = a[0] * e[1] - a[1] * e[0];
  const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int k = 0; k < 3; ++k)
  {
    u[k] /= un;
  }
  w[0] = e[1] * u[2] - e[2] * u[1];
  w[1] = e[2] * u[0] - e[0] * u[2];
  w[2] = e[0] * u[1] - e[1] * u[0];
}

/// A disk of `sides` sides about the flow's seed centre, across the flow
/// at time t0.
inline fv::SeedSurface Disk(const Flow& flow, double t0, int sides, int rings = 2)
{
  double v[3], u[3], w[3];
  flow.V(flow.Center, t0, v);
  Plane(v, u, w);
  fv::SeedSurface s;
  fv::Disk(flow.Center, u, w, flow.Radius, sides, rings, s);
  return s;
}

/// The exact position of every point of a build (3 per point): Exact of
/// its seed point (SeedPoints, the build needs ComputeSeedPoints) from t0 to
/// t0 + n dt, n its step index (negative upstream). The reference RK4
/// carries each seed point once through its surfaces in order.
inline std::vector<double> ExactPoints(
  const Flow& flow, const fv::BuilderOutput& out, double t0, double dt)
{
  const std::int64_t np = out.GetNumberOfPoints();
  std::vector<double> ex(3 * np);
  std::map<std::array<double, 3>, std::vector<std::int64_t>> bySeed;
  for (std::int64_t i = 0; i < np; ++i)
  {
    const double* s = &out.SeedPoints[3 * i];
    bySeed[{ s[0], s[1], s[2] }].push_back(i);
  }
  for (auto& kv : bySeed)
  {
    std::vector<std::int64_t>& ids = kv.second;
    std::sort(ids.begin(), ids.end(),
      [&](std::int64_t a, std::int64_t b)
      { return std::abs(out.PointStep[a]) < std::abs(out.PointStep[b]); });
    double x[3] = { kv.first[0], kv.first[1], kv.first[2] };
    double t = t0;
    for (std::int64_t i : ids)
    {
      const double tn = t0 + out.PointStep[i] * dt;
      if (flow.Map)
      {
        flow.Map(kv.first.data(), t0, tn, &ex[3 * i]);
        continue;
      }
      double y[3];
      Reference(flow, x, t, tn, 1e-4, y);
      std::copy(y, y + 3, x);
      std::copy(y, y + 3, &ex[3 * i]);
      t = tn;
    }
  }
  return ex;
}

/// The vertex errors of a build against ExactPoints.
struct VertexErrors
{
  double Max = 0.0;
  double TimeArray = 0.0; ///< largest |PointTime - n dt| (the age array)
  std::int64_t Points = 0;
};

inline VertexErrors Measure(const Flow& flow, const fv::BuilderOutput& out, double t0, double dt)
{
  VertexErrors e;
  const std::vector<double> ex = ExactPoints(flow, out, t0, dt);
  for (std::int64_t i = 0; i < out.GetNumberOfPoints(); ++i)
  {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      d2 += (out.Points[3 * i + k] - ex[3 * i + k]) * (out.Points[3 * i + k] - ex[3 * i + k]);
    }
    e.Max = std::max(e.Max, std::sqrt(d2));
    e.TimeArray = std::max(e.TimeArray, std::abs(out.PointTime[i] - out.PointStep[i] * dt));
    ++e.Points;
  }
  return e;
}

/// The signed volume of the tet a, b, c, d.
inline double TetVolume(const double* a, const double* b, const double* c, const double* d)
{
  double p[3], q[3], r[3];
  for (int k = 0; k < 3; ++k)
  {
    p[k] = b[k] - a[k];
    q[k] = c[k] - a[k];
    r[k] = d[k] - a[k];
  }
  return (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
           p[2] * (q[0] * r[1] - q[1] * r[0])) /
    6.0;
}

/// Per layer (cell step index |n|): the tets' total signed volume on the
/// built points, and on the exact points (the same tets, each vertex at
/// Exact of its seed point).
inline void LayerVolumes(const Flow& flow, const fv::BuilderOutput& out, double t0, double dt,
  std::vector<double>& built, std::vector<double>& exact)
{
  const std::vector<double> ex = ExactPoints(flow, out, t0, dt);
  built.clear();
  exact.clear();
  for (std::int64_t c = 0; c < out.GetNumberOfTets(); ++c)
  {
    const std::size_t l = static_cast<std::size_t>(std::abs(out.CellStep[c]));
    if (l >= built.size())
    {
      built.resize(l + 1, 0.0);
      exact.resize(l + 1, 0.0);
    }
    const std::int64_t* id = &out.Connectivity[4 * c];
    built[l] += TetVolume(&out.Points[3 * id[0]], &out.Points[3 * id[1]], &out.Points[3 * id[2]],
      &out.Points[3 * id[3]]);
    exact[l] += TetVolume(&ex[3 * id[0]], &ex[3 * id[1]], &ex[3 * id[2]], &ex[3 * id[3]]);
  }
}

/// A closed triangulated sphere about c of radius r: the octahedron with
/// each face split `levels` times into four, points pushed onto the sphere;
/// triangles turn outward.
inline fv::SeedSurface Sphere(const double c[3], double r, int levels)
{
  std::vector<std::array<double, 3>> p = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 },
    { 0, 0, 1 }, { 0, 0, -1 } };
  std::vector<std::array<std::int64_t, 3>> tri = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 },
    { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> mid;
    auto middle = [&](std::int64_t a, std::int64_t b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      std::array<double, 3> m;
      double n = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        m[k] = 0.5 * (p[a][k] + p[b][k]);
        n += m[k] * m[k];
      }
      for (int k = 0; k < 3; ++k)
      {
        m[k] /= std::sqrt(n);
      }
      p.push_back(m);
      mid[key] = static_cast<std::int64_t>(p.size()) - 1;
      return mid[key];
    };
    std::vector<std::array<std::int64_t, 3>> next;
    for (const auto& t : tri)
    {
      const std::int64_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      next.push_back({ t[0], ab, ca });
      next.push_back({ ab, t[1], bc });
      next.push_back({ ca, bc, t[2] });
      next.push_back({ ab, bc, ca });
    }
    tri = next;
  }
  fv::SeedSurface s;
  for (const auto& q : p)
  {
    for (int k = 0; k < 3; ++k)
    {
      s.Points.push_back(c[k] + r * q[k]);
    }
  }
  for (const auto& t : tri)
  {
    s.Triangles.insert(s.Triangles.end(), t.begin(), t.end());
  }
  return s;
}

/// The volume enclosed by the closed surface whose triangles are those of
/// `seed` and whose points are at pts (3 per seed point).
inline double Enclosed(const fv::SeedSurface& seed, const double* pts)
{
  const double o[3] = { 0, 0, 0 };
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    v += TetVolume(o, pts + 3 * seed.Triangles[t], pts + 3 * seed.Triangles[t + 1],
      pts + 3 * seed.Triangles[t + 2]);
  }
  return v;
}

} // namespace fvunsteady

#endif
