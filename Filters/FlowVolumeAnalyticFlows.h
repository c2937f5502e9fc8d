// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeAnalyticFlows.h
 * @brief Analytic steady flows: demo fields and flows with exact answers.
 *
 * Used by vtkAnalyticFlowSource (sampled on image data) and, unsampled, by
 * the tests and benchmarks.
 */
#ifndef FlowVolumeAnalyticFlows_h
#define FlowVolumeAnalyticFlows_h

#include <cmath>

namespace flowvolumes
{
namespace flows
{

/**
 * Roger Crawfis' procedural tornado on the unit cube (the "simulated tornado"
 * of the paper; after his gen_tornado, at a given time). A funnel whose
 * centre and radius drift with height; the magnitude has a jump (Crawfis'
 * own comment: "it produces a discontinuity in the magnitude").
 */
inline void Tornado(const double p[3], double v[3], double time = 0.0)
{
  const double x = p[0], y = p[1], z = p[2];
  const double xc = 0.5 + 0.1 * std::sin(0.04 * time + 10.0 * z);
  const double yc = 0.5 + 0.1 * std::cos(0.03 * time + 3.0 * z);
  const double r = 0.1 + 0.4 * z * z + 0.1 * z * std::sin(8.0 * z);
  const double r2 = 0.2 + 0.1 * z;
  double temp = std::sqrt((y - yc) * (y - yc) + (x - xc) * (x - xc));
  double scale = std::abs(r - temp);
  scale = scale > r2 ? 0.8 - scale : 1.0;
  double z0 = 0.1 * (0.1 - temp * z);
  if (z0 < 0.0)
  {
    z0 = 0.0;
  }
  temp = std::sqrt(temp * temp + z0 * z0);
  scale = (r + r2 - temp) * scale / (temp + 1e-11);
  scale = scale / (1.0 + z);
  v[0] = scale * (y - yc) + 0.1 * (x - xc);
  v[1] = scale * -(x - xc) + 0.1 * (y - yc);
  v[2] = scale * z0;
}

/// Solid-body rotation about the z axis: v = (0, 0, omega) x p.
inline void Rotation(const double p[3], double v[3], double omega = 1.0)
{
  v[0] = -omega * p[1];
  v[1] = omega * p[0];
  v[2] = 0.0;
}

/// Linear flow v = A p (A row-major 3x3); flow map exp(A t).
inline void Linear(const double a[9], const double p[3], double v[3])
{
  for (int i = 0; i < 3; ++i)
  {
    v[i] = a[3 * i] * p[0] + a[3 * i + 1] * p[1] + a[3 * i + 2] * p[2];
  }
}

/// Arnold-Beltrami-Childress flow: divergence-free, chaotic.
inline void ABC(const double p[3], double v[3], double A = std::sqrt(3.0),
  double B = std::sqrt(2.0), double C = 1.0)
{
  v[0] = A * std::sin(p[2]) + C * std::cos(p[1]);
  v[1] = B * std::sin(p[0]) + A * std::cos(p[2]);
  v[2] = C * std::sin(p[1]) + B * std::cos(p[0]);
}

/**
 * Hill's spherical vortex of radius a, axis z, in the frame moving with it
 * (speed U): inside, u_z = 1.5 U (1 - (2 s^2 + z^2)/a^2), u_s = 1.5 U z s / a^2;
 * outside, the potential flow past the sphere. Divergence-free everywhere.
 */
inline void Hill(const double p[3], double v[3], double U = 1.0, double a = 1.0)
{
  const double s2 = p[0] * p[0] + p[1] * p[1];
  const double z = p[2];
  const double r2 = s2 + z * z;
  double uz, usOverS;
  if (r2 <= a * a)
  {
    uz = 1.5 * U * (1.0 - (2.0 * s2 + z * z) / (a * a));
    usOverS = 1.5 * U * z / (a * a);
  }
  else
  {
    const double a3 = a * a * a;
    const double r5 = r2 * r2 * std::sqrt(r2);
    const double r3 = r2 * std::sqrt(r2);
    uz = -U * (1.0 - a3 / r3) - 1.5 * U * a3 * s2 / r5;
    usOverS = 1.5 * U * a3 * z / r5;
  }
  v[0] = usOverS * p[0];
  v[1] = usOverS * p[1];
  v[2] = uz;
}

/**
 * The parameters of one analytic flow as a flat list, the layout of the
 * field-data array "AnalyticFlow" that vtkAnalyticFlowSource attaches to its
 * output: type (0 tornado, 1 rotation, 2 linear, 3 ABC, 4 Hill, 5 uniform),
 * tornado time, omega, the 3x3 matrix (row-major), the uniform vector.
 */
constexpr int NumberOfParameters = 16;

/// v(x) of the flow described by `params` (see NumberOfParameters).
inline void Evaluate(const double params[NumberOfParameters], const double p[3], double v[3])
{
  switch (static_cast<int>(params[0]))
  {
    case 0:
      Tornado(p, v, params[1]);
      break;
    case 1:
      Rotation(p, v, params[2]);
      break;
    case 2:
      Linear(params + 3, p, v);
      break;
    case 3:
      ABC(p, v);
      break;
    case 4:
      Hill(p, v);
      break;
    default:
      v[0] = params[12];
      v[1] = params[13];
      v[2] = params[14];
      break;
  }
}

/**
 * The geometry an analytic flow was sampled on, the layout of the
 * field-data array "AnalyticFlowGeometry" of vtkAnalyticFlowSource's output:
 * origin (3), spacing (3), direction matrix (9, row-major), whole extent (6).
 */
constexpr int NumberOfGeometryValues = 21;

inline void PackGeometry(const double origin[3], const double spacing[3], const double direction[9],
  const int wholeExtent[6], double out[NumberOfGeometryValues])
{
  for (int i = 0; i < 3; ++i)
  {
    out[i] = origin[i];
    out[3 + i] = spacing[i];
  }
  for (int i = 0; i < 9; ++i)
  {
    out[6 + i] = direction[i];
  }
  for (int i = 0; i < 6; ++i)
  {
    out[15 + i] = wholeExtent[i];
  }
}

/**
 * Why an image of this geometry (its own extent `extent`) is not the one
 * `packed` describes, or nullptr when it is: origin, spacing and direction
 * equal, the extent inside the whole extent (a piece or a crop of it).
 */
inline const char* GeometryDiffers(const double packed[NumberOfGeometryValues],
  const double origin[3], const double spacing[3], const double direction[9], const int extent[6])
{
  for (int i = 0; i < 3; ++i)
  {
    if (!(packed[i] == origin[i]))
    {
      return "its origin";
    }
    if (!(packed[3 + i] == spacing[i]))
    {
      return "its spacing";
    }
  }
  for (int i = 0; i < 9; ++i)
  {
    if (!(packed[6 + i] == direction[i]))
    {
      return "its direction matrix";
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!(extent[2 * i] >= packed[15 + 2 * i] && extent[2 * i + 1] <= packed[16 + 2 * i]))
    {
      return "its extent";
    }
  }
  return nullptr;
}

} // namespace flows
} // namespace flowvolumes

#endif
