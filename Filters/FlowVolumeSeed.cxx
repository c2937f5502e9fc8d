// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeSeed.h"

#include "FlowVolumeGeometry.h"
#include "FlowVolumeParticlePool.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace flowvolumes
{
namespace
{

/// The points the seed's triangles use (valid ids, counted once).
std::int64_t UsedPoints(const SeedSurface& seed)
{
  const std::int64_t np = static_cast<std::int64_t>(seed.Points.size() / 3);
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  std::int64_t n = 0;
  for (std::int64_t id : seed.Triangles)
  {
    if (id >= 0 && id < np && !used[id])
    {
      used[id] = 1;
      ++n;
    }
  }
  return n;
}

/// The usable triangles of seed, their points renumbered as vertices in
/// point-id order.
struct UsableSeed
{
  std::vector<double> Points; ///< xyz of each vertex
  std::vector<Triangle> Triangles;
};

/// Keep the triangles of seed with three distinct finite points that are not
/// degenerate (counted in report, with the longest edge); "" or the error.
std::string CheckSeed(const SeedSurface& seed, UsableSeed& usable, SeedReport& report)
{
  using Id = std::int64_t;
  const Id nPts = static_cast<Id>(seed.Points.size() / 3);
  const std::size_t nTris = seed.Triangles.size() / 3;
  std::vector<int> vertexOf(static_cast<std::size_t>(nPts), -1);
  std::vector<std::array<Id, 3>> tris;
  tris.reserve(nTris);
  for (std::size_t t = 0; t < nTris; ++t)
  {
    const Id* ids = &seed.Triangles[3 * t];
    bool ok = true;
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= nPts)
      {
        std::ostringstream s;
        s << "seed triangle " << t << " refers to point " << ids[k] << " of " << nPts;
        return s.str();
      }
      const double* x = &seed.Points[3 * ids[k]];
      ok = ok && std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    }
    if (ok)
    {
      const double* a = &seed.Points[3 * ids[0]];
      const double* b = &seed.Points[3 * ids[1]];
      const double* c = &seed.Points[3 * ids[2]];
      const double l2 = std::max({ Dist2(a, b), Dist2(b, c), Dist2(c, a) });
      report.LongestEdge2 = std::max(report.LongestEdge2, l2);
      ok = ids[0] != ids[1] && ids[1] != ids[2] && ids[2] != ids[0] && l2 > 0.0 &&
        !Degenerate(a, b, c);
    }
    if (!ok)
    {
      ++report.DegenerateTriangles;
      continue;
    }
    tris.push_back({ ids[0], ids[1], ids[2] });
    for (int k = 0; k < 3; ++k)
    {
      vertexOf[ids[k]] = 0;
    }
  }
  if (tris.empty())
  {
    return "the seed has no non-degenerate polygon";
  }
  // Vertex ids follow point ids: a deterministic global order.
  int nv = 0;
  for (Id i = 0; i < nPts; ++i)
  {
    if (vertexOf[i] == 0)
    {
      vertexOf[i] = nv++;
      usable.Points.insert(usable.Points.end(), &seed.Points[3 * i], &seed.Points[3 * i] + 3);
    }
  }
  usable.Triangles.reserve(tris.size());
  for (const auto& t : tris)
  {
    usable.Triangles.push_back({ vertexOf[t[0]], vertexOf[t[1]], vertexOf[t[2]] });
  }
  return std::string();
}

/// Drop the triangles with a vertex that did not enter the field (stopped
/// at once: outside it or at a non-finite velocity), and the vertices no
/// kept triangle uses (their particles freed; the others keep their order).
/// A tet must not join a point that never moved to advected ones.
void ClipToField(ParticlePool& pool, std::vector<int>& vertexParticles,
  std::vector<Triangle>& triangles, SeedReport& report)
{
  auto entered = [&](int v) { return pool.Get(vertexParticles[v]).HasV; };
  std::vector<Triangle> kept;
  std::vector<char> used(vertexParticles.size(), 0);
  for (const Triangle& t : triangles)
  {
    if (entered(t[0]) && entered(t[1]) && entered(t[2]))
    {
      kept.push_back(t);
      used[t[0]] = used[t[1]] = used[t[2]] = 1;
    }
  }
  report.TrianglesOutside += static_cast<std::int64_t>(triangles.size() - kept.size());
  std::vector<int> newId(vertexParticles.size(), -1), particles;
  for (std::size_t v = 0; v < vertexParticles.size(); ++v)
  {
    if (used[v])
    {
      newId[v] = static_cast<int>(particles.size());
      particles.push_back(vertexParticles[v]);
    }
    else
    {
      pool.Free(vertexParticles[v]);
    }
  }
  for (Triangle& t : kept)
  {
    t = { newId[t[0]], newId[t[1]], newId[t[2]] };
  }
  vertexParticles = std::move(particles);
  triangles = std::move(kept);
}

/// Turn each triangle so that its normal points along the flow: the
/// velocity at its centroid (all sampled at once), or where that fails the
/// sum of its vertices' velocities.
void OrientAlongFlow(
  ParticlePool& pool, const std::vector<int>& vertexParticles, std::vector<Triangle>& triangles)
{
  auto position = [&](int v) { return pool.X(vertexParticles[v]); };
  const std::size_t ntri = triangles.size();
  std::vector<double> xs(3 * ntri), ts(ntri, pool.GetStartTime()), vs(3 * ntri);
  std::vector<SampleStatus> ss(ntri);
  for (std::size_t i = 0; i < ntri; ++i)
  {
    const Triangle& t = triangles[i];
    for (int k = 0; k < 3; ++k)
    {
      xs[3 * i + k] = (position(t[0])[k] + position(t[1])[k] + position(t[2])[k]) / 3.0;
    }
  }
  pool.GetField().SampleMany(ntri, xs.data(), ts.data(), vs.data(), ss.data(), pool.GetCache());
  for (std::size_t i = 0; i < ntri; ++i)
  {
    Triangle& tri = triangles[i];
    const double* a = position(tri[0]);
    const double* b = position(tri[1]);
    const double* c = position(tri[2]);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3];
    Cross(u, w, n);
    double vel[3] = { vs[3 * i], vs[3 * i + 1], vs[3 * i + 2] };
    ++pool.GetCounters().Evaluations;
    if (ss[i] != SampleStatus::Ok)
    {
      vel[0] = vel[1] = vel[2] = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const Particle& p = pool.Get(vertexParticles[tri[k]]);
        if (p.HasV)
        {
          for (int j = 0; j < 3; ++j)
          {
            vel[j] += p.V[j];
          }
        }
      }
    }
    // The sign of n . v, scaled so that neither product overflows nor
    // underflows (|v| from 1e-300 to 1e300).
    const double vm = std::max({ std::abs(vel[0]), std::abs(vel[1]), std::abs(vel[2]) });
    const double nm = std::max({ std::abs(n[0]), std::abs(n[1]), std::abs(n[2]) });
    const double dot = vm > 0.0 && nm > 0.0 && std::isfinite(vm) && std::isfinite(nm)
      ? (n[0] / nm) * (vel[0] / vm) + (n[1] / nm) * (vel[1] / vm) + (n[2] / nm) * (vel[2] / vm)
      : n[0] * vel[0] + n[1] * vel[1] + n[2] * vel[2];
    if (dot < 0.0)
    {
      std::swap(tri[1], tri[2]);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
std::string SetUpSeed(const SeedSurface& seed, ParticlePool& pool,
  std::vector<int>& vertexParticles, std::vector<Triangle>& triangles, SeedReport& report)
{
  UsableSeed usable;
  const std::string error = CheckSeed(seed, usable, report);
  if (!error.empty())
  {
    return error;
  }
  const int nv = static_cast<int>(usable.Points.size() / 3);
  for (int v = 0; v < nv; ++v)
  {
    const double* x = &usable.Points[3 * v];
    vertexParticles.push_back(pool.New(x, pool.GetStartTime(), x));
  }
  // Velocity at every seed vertex; those outside the field stop right away.
  std::int64_t inside = 0;
  const std::vector<SampleStatus> vertexStatus = pool.SampleVelocities(vertexParticles);
  for (int v = 0; v < nv; ++v)
  {
    Particle& p = pool.Get(vertexParticles[v]);
    const SampleStatus s = vertexStatus[v];
    if (s == SampleStatus::Ok)
    {
      p.HasV = true;
      ++inside;
    }
    else
    {
      p.State = StoppedState(s);
      ++report.VerticesOutside;
    }
  }
  if (inside == 0)
  {
    return "the seed lies entirely outside the field (or where its velocity is not finite)";
  }
  triangles = std::move(usable.Triangles);
  if (report.VerticesOutside > 0)
  {
    ClipToField(pool, vertexParticles, triangles, report);
    if (triangles.empty())
    {
      return "no seed triangle lies inside the field: each has a vertex outside it (or where "
             "its velocity is not finite); " +
        std::to_string(report.VerticesOutside) + " of " + std::to_string(nv) +
        " seed vertices are outside. Move the seed into the field";
    }
  }
  OrientAlongFlow(pool, vertexParticles, triangles);
  return std::string();
}

//------------------------------------------------------------------------------
void Disk(const double c[3], const double u[3], const double w[3], double r, int ns, int rings,
  SeedSurface& seed)
{
  const double twoPi = 2.0 * 3.14159265358979323846;
  std::vector<int> first, count;
  seed.Points.assign(c, c + 3);
  seed.Triangles.clear();
  first.push_back(0);
  count.push_back(1);
  for (int k = 1; k <= rings; ++k)
  {
    const int m =
      k == rings ? ns : std::max(3, static_cast<int>(std::lround(double(ns) * k / rings)));
    first.push_back(static_cast<int>(seed.Points.size() / 3));
    count.push_back(m);
    // Inner rings sit on the polygon's inscribed shape: the radius of the
    // polygon in direction a, scaled by k / rings.
    for (int j = 0; j < m; ++j)
    {
      const double a = twoPi * j / m;
      double rr = r;
      if (k < rings)
      {
        const double sector = twoPi / ns;
        const double local = std::fmod(a, sector) - 0.5 * sector;
        rr = r * std::cos(0.5 * sector) / std::cos(local) * k / rings;
      }
      const double ca = std::cos(a), sa = std::sin(a);
      for (int d = 0; d < 3; ++d)
      {
        seed.Points.push_back(c[d] + rr * (ca * u[d] + sa * w[d]));
      }
    }
  }
  for (int k = 1; k <= rings; ++k)
  {
    const int fi = first[k - 1], mi = count[k - 1], fo = first[k], mo = count[k];
    if (mi == 1)
    {
      for (int j = 0; j < mo; ++j)
      {
        seed.Triangles.insert(seed.Triangles.end(), { fi, fo + j, fo + (j + 1) % mo });
      }
      continue;
    }
    // Zip the two rings by angle.
    int i = 0, j = 0;
    while (i < mi || j < mo)
    {
      const double nextOut = double(j + 1) / mo, nextIn = double(i + 1) / mi;
      if (j < mo && (i == mi || nextOut <= nextIn))
      {
        seed.Triangles.insert(
          seed.Triangles.end(), { fi + i % mi, fo + j % mo, fo + (j + 1) % mo });
        ++j;
      }
      else
      {
        seed.Triangles.insert(
          seed.Triangles.end(), { fi + i % mi, fo + j % mo, fi + (i + 1) % mi });
        ++i;
      }
    }
  }
}

//------------------------------------------------------------------------------
std::string MakeDiskSeed(const Field& field, const DiskSeedOptions& options, DiskSeed& disk)
{
  const double* c = options.Center;
  double n[3] = { options.Normal[0], options.Normal[1], options.Normal[2] };
  double len = ScaledNorm(n);
  if (options.AlignWithFlow)
  {
    auto sampleCache = field.NewCache();
    double v[3];
    const SampleStatus s = field.Sample(c, options.StartTime, v, *sampleCache);
    const double speed = ScaledNorm(v);
    if (s == SampleStatus::Ok && speed > 0.0 && std::isfinite(speed))
    {
      std::copy(v, v + 3, n);
      len = speed;
    }
    else
    {
      std::ostringstream w;
      w << "Cannot align the seed with the flow: the velocity at the seed centre (" << c[0] << ", "
        << c[1] << ", " << c[2] << ") is "
        << (s == SampleStatus::Outside
               ? "outside the field"
               : (s == SampleStatus::Invalid || !std::isfinite(speed) ? "not finite" : "zero"))
        << "; SeedNormal is used.";
      disk.Warnings.push_back(w.str());
    }
  }
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return "SeedNormal must be a finite non-zero vector.";
  }
  for (double& x : n)
  {
    x /= len;
  }
  std::copy(n, n + 3, disk.Normal);
  // An orthonormal basis (u, w) of the polygon's plane.
  const int least = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2])
    ? 0
    : (std::abs(n[1]) <= std::abs(n[2]) ? 1 : 2);
  double e[3] = { 0, 0, 0 };
  e[least] = 1.0;
  double u[3] = { n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0] };
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u)
  {
    x /= ul;
  }
  const double w[3] = { n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
    n[0] * u[1] - n[1] * u[0] };
  // Rings for near-equilateral triangles (ns / 2 pi), fewer when the seed
  // would exceed the vertex cap (its triangles are then elongated radially).
  const int ns = options.NumberOfSides;
  int rings = std::max(1, static_cast<int>(std::lround(ns / (2.0 * 3.14159265358979323846))));
  const double capRings = 2.0 * static_cast<double>(options.MaximumNumberOfVertices - 1) / ns - 1.0;
  if (rings > capRings)
  {
    const int fewer = std::max(1, static_cast<int>(capRings));
    std::ostringstream m;
    m << "A seed of " << ns << " sides in " << rings << " rings would exceed "
      << "MaximumNumberOfVertices (" << options.MaximumNumberOfVertices << "): triangulated in "
      << fewer << " rings instead.";
    disk.Warnings.push_back(m.str());
    rings = fewer;
  }
  Disk(c, u, w, options.Radius, ns, rings, disk.Surface);
  return std::string();
}

//------------------------------------------------------------------------------
double LongestEdge(const SeedSurface& seed)
{
  double l2 = 0.0;
  const std::int64_t np = static_cast<std::int64_t>(seed.Points.size() / 3);
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = seed.Triangles[t + k], b = seed.Triangles[t + (k + 1) % 3];
      if (a < 0 || b < 0 || a >= np || b >= np)
      {
        continue;
      }
      const double* p = &seed.Points[3 * a];
      const double* q = &seed.Points[3 * b];
      const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2]);
      if (std::isfinite(d2))
      {
        l2 = std::max(l2, d2);
      }
    }
  }
  return std::sqrt(l2);
}

//------------------------------------------------------------------------------
std::string CheckSeedSource(const SeedSurface& seed, std::int64_t maximumVertices)
{
  if (seed.Triangles.empty())
  {
    return "The seed source has no polygons.";
  }
  const std::int64_t used = UsedPoints(seed);
  if (used > maximumVertices)
  {
    return "The seed source has " + std::to_string(used) +
      " points in its polygons, more than MaximumNumberOfVertices (" +
      std::to_string(maximumVertices) +
      ", the cap on the vertices of every surface): use a coarser seed or raise the cap.";
  }
  return std::string();
}

} // namespace flowvolumes
