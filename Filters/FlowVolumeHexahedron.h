// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeHexahedron.h
 * @brief VTK's vtkHexahedron::EvaluatePosition (VTK 9.2) repeated operation
 * for operation on eight corners held by the caller, so that the fields
 * that walk through hexahedra (FlowVolumeCurvilinearField,
 * FlowVolumeUnstructuredField) get the locator field's parametric
 * coordinates and weights bit for bit without loading a vtkCell. Private
 * to the module.
 */
#ifndef FlowVolumeHexahedron_h
#define FlowVolumeHexahedron_h

#include <vtkMath.h>

#include <cmath>

namespace flowvolumes
{
namespace datasetfield
{

/// The locator field's Key (FlowVolumeLocatorField.cxx) of the hexahedron
/// with corners p: a fixed function of its points, in the same operations.
inline double HexahedronKey(const double p[24])
{
  double s[3] = { 0, 0, 0 };
  for (int q = 0; q < 8; ++q)
  {
    s[0] += p[3 * q];
    s[1] += p[3 * q + 1];
    s[2] += p[3 * q + 2];
  }
  return (s[0] + 1.4142135623730951 * s[1] + 1.7320508075688772 * s[2]) / 8.0;
}

/// The determinant below which VTK's vtkHexahedron::EvaluatePosition (VTK
/// 9.2) takes the hexahedron with corners p as degenerate, in its
/// operations: 1e-5 times the longest diagonal cubed, at most 1e-20.
inline double DeterminantTolerance(const double p[24])
{
  const int diagonals[4][2] = { { 0, 6 }, { 1, 7 }, { 2, 4 }, { 3, 5 } };
  double longest = 0;
  for (int i = 0; i < 4; i++)
  {
    const double d2 =
      vtkMath::Distance2BetweenPoints(p + 3 * diagonals[i][0], p + 3 * diagonals[i][1]);
    if (longest < d2)
    {
      longest = d2;
    }
  }
  const double volumeBound = std::pow(longest, 1.5);
  return 1e-20 < .00001 * volumeBound ? 1e-20 : .00001 * volumeBound;
}

/// The hexahedron's interpolation weights at pc (vtkHexahedron's, in its
/// order and with its arithmetic).
inline void TrilinearWeights(const double pc[3], double w[8])
{
  const double r = pc[0], s = pc[1], t = pc[2];
  const double rm = 1. - r, sm = 1. - s, tm = 1. - t;
  w[0] = rm * sm * tm;
  w[1] = r * sm * tm;
  w[2] = r * s * tm;
  w[3] = rm * s * tm;
  w[4] = rm * sm * t;
  w[5] = r * sm * t;
  w[6] = r * s * t;
  w[7] = rm * s * t;
}

/// One Newton iteration's sums of vtkHexahedron::EvaluatePosition (VTK
/// 9.2) at pc, in its operations: the map (fcol, before x is subtracted)
/// and its derivatives along r, s, t; w: the weights at pc.
inline void HexahedronColumns(const double p[24], const double pc[3], double w[8], double fcol[3],
  double rcol[3], double scol[3], double tcol[3])
{
  const double r = pc[0], s = pc[1], t = pc[2];
  const double rm = 1. - r, sm = 1. - s, tm = 1. - t;
  TrilinearWeights(pc, w);
  const double d[24] = { -sm * tm, sm * tm, s * tm, -s * tm, -sm * t, sm * t, s * t, -s * t,
    -rm * tm, -r * tm, r * tm, rm * tm, -rm * t, -r * t, r * t, rm * t, -rm * sm, -r * sm, -r * s,
    -rm * s, rm * sm, r * sm, r * s, rm * s };
  for (int j = 0; j < 3; j++)
  {
    fcol[j] = rcol[j] = scol[j] = tcol[j] = 0.0;
  }
  for (int i = 0; i < 8; i++)
  {
    const double* pt = p + 3 * i;
    for (int j = 0; j < 3; j++)
    {
      fcol[j] += pt[j] * w[i];
      rcol[j] += pt[j] * d[i];
      scol[j] += pt[j] * d[i + 8];
      tcol[j] += pt[j] * d[i + 16];
    }
  }
}

/// The first Newton iteration's sums of a hexahedron (HexahedronColumns at
/// its centre, where every iteration starts) and their determinant: the
/// part of an evaluation that does not depend on x, kept while a particle
/// stays in the cell.
struct HexahedronCentre
{
  double F[3], R[3], S[3], T[3];
  double Det;
};

inline void CentreColumns(const double p[24], HexahedronCentre& c)
{
  const double centre[3] = { 0.5, 0.5, 0.5 };
  double w[8];
  HexahedronColumns(p, centre, w, c.F, c.R, c.S, c.T);
  c.Det = vtkMath::Determinant3x3(c.R, c.S, c.T);
}

/// VTK's vtkHexahedron::EvaluatePosition (VTK 9.2), operation for operation
/// on the eight corners p (x, y, z each, in VTK's hexahedron order) with its
/// determinant tolerance detTolerance (DeterminantTolerance(p)): 1 with x in
/// the cell (pc within 1e-6 of the unit cube), 0 outside (Newton
/// converged), -1 where Newton fails (a degenerate cell, divergence, no
/// convergence in 10 steps). pc and w: the parametric coordinates and the
/// weights, as VTK leaves them. centre (optional): CentreColumns(p), the
/// first iteration's sums (the same values, not computed again).
inline int EvaluateHexahedron(const double p[24], double detTolerance, const double x[3],
  double pc[3], double w[8], const HexahedronCentre* centre = nullptr)
{
  constexpr double Diverged = 1.e6;
  constexpr int MaxIteration = 10;
  constexpr double Converged = 1.e-05;
  constexpr double OutsideTolerance = 1.e-06;
  double params[3] = { 0.5, 0.5, 0.5 };
  pc[0] = pc[1] = pc[2] = 0.5;
  bool converged = false;
  for (int iteration = 0; !converged && iteration < MaxIteration; iteration++)
  {
    double fcol[3], rcol[3], scol[3], tcol[3], det;
    if (iteration == 0 && centre)
    {
      for (int j = 0; j < 3; j++)
      {
        fcol[j] = centre->F[j];
        rcol[j] = centre->R[j];
        scol[j] = centre->S[j];
        tcol[j] = centre->T[j];
      }
      det = centre->Det;
    }
    else
    {
      HexahedronColumns(p, pc, w, fcol, rcol, scol, tcol);
      det = vtkMath::Determinant3x3(rcol, scol, tcol);
    }
    for (int i = 0; i < 3; i++)
    {
      fcol[i] -= x[i];
    }
    if (std::fabs(det) < detTolerance)
    {
      return -1;
    }
    pc[0] = params[0] - vtkMath::Determinant3x3(fcol, scol, tcol) / det;
    pc[1] = params[1] - vtkMath::Determinant3x3(rcol, fcol, tcol) / det;
    pc[2] = params[2] - vtkMath::Determinant3x3(rcol, scol, fcol) / det;
    if (std::fabs(pc[0] - params[0]) < Converged && std::fabs(pc[1] - params[1]) < Converged &&
      std::fabs(pc[2] - params[2]) < Converged)
    {
      converged = true;
    }
    else if (std::fabs(pc[0]) > Diverged || std::fabs(pc[1]) > Diverged ||
      std::fabs(pc[2]) > Diverged)
    {
      return -1;
    }
    else
    {
      params[0] = pc[0];
      params[1] = pc[1];
      params[2] = pc[2];
    }
  }
  if (!converged)
  {
    return -1;
  }
  const double r = pc[0], s = pc[1], t = pc[2];
  TrilinearWeights(pc, w);
  const double lo = 0.0 - OutsideTolerance, hi = 1.0 + OutsideTolerance;
  return (r >= lo && r <= hi && s >= lo && s <= hi && t >= lo && t <= hi) ? 1 : 0;
}

} // namespace datasetfield
} // namespace flowvolumes

#endif
