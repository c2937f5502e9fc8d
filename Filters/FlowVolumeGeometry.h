// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeGeometry.h
 * @brief Small geometry helpers of the FlowVolumes core: distances, cross
 * products, tetrahedron volumes, the degenerate-triangle test and the key of
 * an edge. ScaledNorm and Degenerate must not overflow or underflow: vectors
 * from 1e-300 to 1e300 are scaled by their largest component before any
 * square is formed.
 */
#ifndef FlowVolumeGeometry_h
#define FlowVolumeGeometry_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace flowvolumes
{

/// |v| without overflow or underflow of the squares; NaN or Inf components
/// give a non-finite result (or 0 when every component is 0).
inline double ScaledNorm(const double v[3])
{
  const double m = std::max({ std::abs(v[0]), std::abs(v[1]), std::abs(v[2]) });
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return m;
  }
  const double a = v[0] / m, b = v[1] / m, c = v[2] / m;
  return m * std::sqrt(a * a + b * b + c * c);
}

/// |b - a|^2.
inline double Dist2(const double* a, const double* b)
{
  const double x = b[0] - a[0], y = b[1] - a[1], z = b[2] - a[2];
  return x * x + y * y + z * z;
}

/// r = u x v.
inline void Cross(const double u[3], const double v[3], double r[3])
{
  r[0] = u[1] * v[2] - u[2] * v[1];
  r[1] = u[2] * v[0] - u[0] * v[2];
  r[2] = u[0] * v[1] - u[1] * v[0];
}

/// 6 x signed volume of (p0, p1, p2, p3); positive for VTK's tetra ordering.
inline double Volume6(const double* p0, const double* p1, const double* p2, const double* p3)
{
  const double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double b[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double c[3] = { p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2] };
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// Whether triangle abc is degenerate (area below 1e-12 of its longest
/// edge squared), judged on edges scaled to their largest component so
/// that neither the squares nor the cross product overflow or underflow.
inline bool Degenerate(const double* a, const double* b, const double* c)
{
  double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double w[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
  double m = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    m = std::max({ m, std::abs(u[k]), std::abs(v[k]), std::abs(w[k]) });
  }
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return true;
  }
  for (int k = 0; k < 3; ++k)
  {
    u[k] /= m;
    v[k] /= m;
    w[k] /= m;
  }
  double n[3];
  Cross(u, v, n);
  const double zero[3] = { 0.0, 0.0, 0.0 };
  const double l2 = std::max({ Dist2(zero, u), Dist2(zero, v), Dist2(zero, w) });
  const double area2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  return !(area2 > 1e-24 * l2 * l2);
}

/// The key of the undirected edge a-b (vertex ids >= 0): the same for b-a.
inline std::uint64_t EdgeKey(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

} // namespace flowvolumes

#endif
