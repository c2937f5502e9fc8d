// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeGeometry.h
 * @brief Small geometry helpers of the FlowVolumes core that must not
 * overflow or underflow: vectors from 1e-300 to 1e300 are scaled by their
 * largest component before any square is formed.
 */
#ifndef FlowVolumeGeometry_h
#define FlowVolumeGeometry_h

#include <algorithm>
#include <cmath>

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

} // namespace flowvolumes

#endif
