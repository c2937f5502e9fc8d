// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeStreakFlows.h
 * @brief Unsteady affine flows with closed-form flow maps, for the streak
 * volume tests (TestFlowVolumeStreak).
 */
#ifndef FlowVolumeStreakFlows_h
#define FlowVolumeStreakFlows_h

#include <cmath>
#include <functional>

namespace fvtest
{

/// An unsteady affine flow with its closed-form flow map x(t) of the
/// particle at x0 at time ts, the determinant of that map, and the flux
/// per unit seed area through the seed plane at time t.
struct Flow
{
  const char* Name;
  std::function<void(const double*, double, double*)> V;
  std::function<void(const double*, double, double, double*)> Map;
  std::function<double(double, double)> Jacobian;
  std::function<double(double, double)> FluxIntegral; ///< over [a, b], per unit area
  double Center[3], U[3], W[3];                       ///< the seed disk's plane
  double Box[6];
};

/// Rotation about z at the rate 0.8 + 0.4 t, axial speed 1 + 0.5 t.
Flow Rotation()
{
  Flow f{ "rotation", nullptr, nullptr, nullptr, nullptr, { 0.3, 0.1, 0.0 }, { 1, 0, 0 },
    { 0, 1, 0 }, { -5, 5, -5, 5, -1, 30 } };
  f.V = [](const double* x, double t, double* v)
  {
    const double om = 0.8 + 0.4 * t;
    v[0] = -om * x[1];
    v[1] = om * x[0];
    v[2] = 1.0 + 0.5 * t;
  };
  f.Map = [](const double* x0, double ts, double t, double* x)
  {
    const double th = 0.8 * (t - ts) + 0.2 * (t * t - ts * ts);
    x[0] = std::cos(th) * x0[0] - std::sin(th) * x0[1];
    x[1] = std::sin(th) * x0[0] + std::cos(th) * x0[1];
    x[2] = x0[2] + (t - ts) + 0.25 * (t * t - ts * ts);
  };
  f.Jacobian = [](double, double) { return 1.0; };
  f.FluxIntegral = [](double a, double b) { return (b - a) + 0.25 * (b * b - a * a); };
  return f;
}

/// A strain s(t) (x, -y) with s = 0.8 + 0.4 sin 2t, axial speed 1 + 0.3 t:
/// the surfaces stretch along x (the refinement splits them).
Flow Strain()
{
  Flow f{ "strain", nullptr, nullptr, nullptr, nullptr, { 0.2, 0.1, 0.0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { -20, 20, -20, 20, -1, 30 } };
  f.V = [](const double* x, double t, double* v)
  {
    const double s = 0.8 + 0.4 * std::sin(2.0 * t);
    v[0] = s * x[0];
    v[1] = -s * x[1];
    v[2] = 1.0 + 0.3 * t;
  };
  f.Map = [](const double* x0, double ts, double t, double* x)
  {
    const double S = 0.8 * (t - ts) + 0.2 * (std::cos(2.0 * ts) - std::cos(2.0 * t));
    x[0] = x0[0] * std::exp(S);
    x[1] = x0[1] * std::exp(-S);
    x[2] = x0[2] + (t - ts) + 0.15 * (t * t - ts * ts);
  };
  f.Jacobian = [](double, double) { return 1.0; };
  f.FluxIntegral = [](double a, double b) { return (b - a) + 0.15 * (b * b - a * a); };
  return f;
}

/// Compressible: a drift plus v_z = g(t) z, g = 0.5 + 0.5 t (the density
/// scale is 1 / det of the map since the layer was complete).
Flow Compressible()
{
  Flow f{ "compressible", nullptr, nullptr, nullptr, nullptr, { 0.0, 0.0, 1.0 }, { 1, 0, 0 },
    { 0, 1, 0 }, { -5, 5, -5, 5, 0.1, 100 } };
  f.V = [](const double* x, double t, double* v)
  {
    v[0] = 0.2;
    v[1] = 0.1 * std::sin(t);
    v[2] = (0.5 + 0.5 * t) * x[2];
  };
  f.Map = [](const double* x0, double ts, double t, double* x)
  {
    x[0] = x0[0] + 0.2 * (t - ts);
    x[1] = x0[1] + 0.1 * (std::cos(ts) - std::cos(t));
    x[2] = x0[2] * std::exp(0.5 * (t - ts) + 0.25 * (t * t - ts * ts));
  };
  f.Jacobian = [](double ts, double t)
  { return std::exp(0.5 * (t - ts) + 0.25 * (t * t - ts * ts)); };
  f.FluxIntegral = nullptr; // not divergence-free
  return f;
}

} // namespace fvtest

#endif
