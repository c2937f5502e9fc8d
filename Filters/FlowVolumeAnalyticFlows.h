// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeAnalyticFlows.h
 * @brief Analytic flows, steady v(x) and unsteady v(x, t): demo fields and
 * flows with exact answers.
 *
 * Used by vtkAnalyticFlowSource (sampled on image data) and, unsampled, by
 * the tests and benchmarks. The unsteady ones (UnsteadyRotation,
 * UnsteadyStrain, DoubleGyre3D, UnsteadyABC) are divergence-free; the two
 * linear ones have closed-form flow maps phi(x0, t0 -> t) beside them.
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

/// Integral of sin(f s) over s from t0 to t, without cancellation for small
/// f (t - t0): 2 sin(f m) sin(f h) / f with m the midpoint, h the half span.
inline double SinIntegral(double f, double t0, double t)
{
  const double h = 0.5 * (t - t0), m = 0.5 * (t + t0);
  const double u = f * h;
  const double sinc = std::abs(u) < 1e-8 ? 1.0 - u * u / 6.0 : std::sin(u) / u;
  return std::sin(f * m) * 2.0 * h * sinc;
}

/// Integral of cos(f s) over s from t0 to t (as SinIntegral).
inline double CosIntegral(double f, double t0, double t)
{
  const double h = 0.5 * (t - t0), m = 0.5 * (t + t0);
  const double u = f * h;
  const double sinc = std::abs(u) < 1e-8 ? 1.0 - u * u / 6.0 : std::sin(u) / u;
  return std::cos(f * m) * 2.0 * h * sinc;
}

/**
 * Rotation about z at a varying rate with a varying axial speed:
 * v = omega(t) (-y, x, 0) + (0, 0, w(t)), omega(t) = Omega (1 + eps sin(f t)),
 * w(t) = W (1 + eps cos(f t)). Divergence-free; the flow map is a rigid
 * motion (UnsteadyRotationMap).
 */
inline void UnsteadyRotation(
  const double p[3], double t, double v[3], double omega, double eps, double f, double axial)
{
  const double rate = omega * (1.0 + eps * std::sin(f * t));
  v[0] = -rate * p[1];
  v[1] = rate * p[0];
  v[2] = axial * (1.0 + eps * std::cos(f * t));
}

/**
 * The flow map of UnsteadyRotation from (x0, t0) to time t: the rotation by
 * the angle Omega ((t - t0) + eps int sin(f s) ds) about z and the lift
 * W ((t - t0) + eps int cos(f s) ds) along it (integrals over [t0, t]).
 */
inline void UnsteadyRotationMap(const double x0[3], double t0, double t, double x[3], double omega,
  double eps, double f, double axial)
{
  const double angle = omega * ((t - t0) + eps * SinIntegral(f, t0, t));
  const double lift = axial * ((t - t0) + eps * CosIntegral(f, t0, t));
  const double c = std::cos(angle), s = std::sin(angle);
  const double x1 = c * x0[0] - s * x0[1];
  const double y1 = s * x0[0] + c * x0[1];
  x[0] = x1;
  x[1] = y1;
  x[2] = x0[2] + lift;
}

/**
 * A plane strain at a varying rate: v = s(t) (x, -y, 0),
 * s(t) = S (1 + eps sin(f t)). Divergence-free (the flow map has
 * determinant 1: UnsteadyStrainMap).
 */
inline void UnsteadyStrain(
  const double p[3], double t, double v[3], double rate, double eps, double f)
{
  const double s = rate * (1.0 + eps * std::sin(f * t));
  v[0] = s * p[0];
  v[1] = -s * p[1];
  v[2] = 0.0;
}

/**
 * The flow map of UnsteadyStrain from (x0, t0) to t: x = x0 exp(I),
 * y = y0 exp(-I), z = z0, with I = S ((t - t0) + eps int sin(f s) ds).
 */
inline void UnsteadyStrainMap(
  const double x0[3], double t0, double t, double x[3], double rate, double eps, double f)
{
  const double integral = rate * ((t - t0) + eps * SinIntegral(f, t0, t));
  x[0] = x0[0] * std::exp(integral);
  x[1] = x0[1] * std::exp(-integral);
  x[2] = x0[2];
}

/**
 * A time-periodic double gyre in 3D on [0, 2] x [0, 1] x [0, 1]: Shadden's
 * double gyre in x-y (stream function psi = A sin(pi f1(x, t)) sin(pi y),
 * f1 = eps sin(w t) x^2 + (1 - 2 eps sin(w t)) x) plus a second one in x-z,
 * a quarter period behind (phi = B sin(pi f2(x, t)) sin(pi z),
 * f2 = eps cos(w t) x^2 + (1 - 2 eps cos(w t)) x, B = A / 2):
 *
 *   v = (-dpsi/dy - dphi/dz, dpsi/dx, dphi/dx).
 *
 * Divergence-free (each part is), and truly 3D: both gyres move x, so y and
 * z motions are coupled through it. No flow crosses the box's faces
 * (f1, f2 are 0 at x = 0 and 2 at x = 2), so particles stay inside. No
 * closed-form flow map. Shadden's values are A = 0.1, eps = 0.25,
 * w = 2 pi / 10.
 */
inline void DoubleGyre3D(const double p[3], double t, double v[3], double A, double eps, double w)
{
  const double pi = 3.14159265358979323846;
  const double x = p[0];
  const double a1 = eps * std::sin(w * t), a2 = eps * std::cos(w * t);
  const double f1 = a1 * x * x + (1.0 - 2.0 * a1) * x, df1 = 2.0 * a1 * x + 1.0 - 2.0 * a1;
  const double f2 = a2 * x * x + (1.0 - 2.0 * a2) * x, df2 = 2.0 * a2 * x + 1.0 - 2.0 * a2;
  const double B = 0.5 * A;
  v[0] = -pi * A * std::sin(pi * f1) * std::cos(pi * p[1]) -
    pi * B * std::sin(pi * f2) * std::cos(pi * p[2]);
  v[1] = pi * A * std::cos(pi * f1) * std::sin(pi * p[1]) * df1;
  v[2] = pi * B * std::cos(pi * f2) * std::sin(pi * p[2]) * df2;
}

/// The ABC flow with A(t) = sqrt(3) (1 + eps sin(f t)), B = sqrt(2), C = 1:
/// divergence-free at every t (no component depends on its own coordinate).
inline void UnsteadyABC(const double p[3], double t, double v[3], double eps, double f)
{
  ABC(p, v, std::sqrt(3.0) * (1.0 + eps * std::sin(f * t)));
}

/**
 * The parameters of one analytic flow as a flat list, the layout of the
 * field-data array "AnalyticFlow" that vtkAnalyticFlowSource attaches to its
 * output: type (0 tornado, 1 rotation, 2 linear, 3 ABC, 4 Hill, 5 uniform,
 * 6 unsteady rotation, 7 unsteady strain, 8 3D double gyre, 9 unsteady ABC),
 * tornado time, omega, the 3x3 matrix (row-major), the uniform vector, 0:
 * NumberOfParameters values for a steady flow. An unsteady flow (type 6 to
 * 9) has NumberOfUnsteadyParameters: those, then amplitude eps, frequency f,
 * axial speed W, strain rate S, gyre amplitude A, the time the samples were
 * taken at (for information: the closed form answers at any time), 0, 0.
 */
constexpr int NumberOfParameters = 16;
constexpr int NumberOfUnsteadyParameters = 24;

/// Whether the flow type (params[0]) is unsteady: v depends on t.
inline bool IsUnsteady(double type)
{
  return type >= 6.0 && type <= 9.0;
}

/// The number of parameters of the flow type: NumberOfParameters, or
/// NumberOfUnsteadyParameters for an unsteady one.
inline int ParameterCount(double type)
{
  return IsUnsteady(type) ? NumberOfUnsteadyParameters : NumberOfParameters;
}

/// v(x, t) of the flow described by `params` (ParameterCount(params[0])
/// values; see NumberOfParameters). A steady flow ignores t.
inline void EvaluateAt(const double* params, const double p[3], double t, double v[3])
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
    case 6:
      UnsteadyRotation(p, t, v, params[2], params[16], params[17], params[18]);
      break;
    case 7:
      UnsteadyStrain(p, t, v, params[19], params[16], params[17]);
      break;
    case 8:
      DoubleGyre3D(p, t, v, params[20], params[16], params[17]);
      break;
    case 9:
      UnsteadyABC(p, t, v, params[16], params[17]);
      break;
    default:
      v[0] = params[12];
      v[1] = params[13];
      v[2] = params[14];
      break;
  }
}

/// v(x) of the flow described by `params` (see NumberOfParameters); an
/// unsteady flow (its NumberOfUnsteadyParameters values) at t = 0.
inline void Evaluate(const double* params, const double p[3], double v[3])
{
  EvaluateAt(params, p, 0.0, v);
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
