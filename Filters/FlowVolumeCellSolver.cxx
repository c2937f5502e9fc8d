// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCellSolver.h"

#include <vtkCell.h>
#include <vtkCellType.h>
#include <vtkDataSet.h>
#include <vtkGenericCell.h>
#include <vtkHigherOrderTetra.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>

namespace flowvolumes
{
namespace datasetfield
{

Family FamilyOf(int type)
{
  switch (type)
  {
    case VTK_QUADRATIC_TETRA:
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return Family::Tetra;
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_TRIQUADRATIC_HEXAHEDRON:
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return Family::Hexahedron;
    case VTK_QUADRATIC_WEDGE:
    case VTK_QUADRATIC_LINEAR_WEDGE:
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      return Family::Wedge;
    default:
      return Family::Other;
  }
}

void CellSolver::AddBezierTables(vtkDataSet* ds, vtkGenericCell* cell)
{
  const bool rational = ds->GetPointData()->GetRationalWeights() != nullptr;
  for (vtkIdType id = 0; id < ds->GetNumberOfCells(); ++id)
  {
    if (ds->GetCellType(id) == VTK_BEZIER_TETRAHEDRON && !this->Tables.count(ds->GetCellSize(id)))
    {
      ds->GetCell(id, cell);
      this->BuildBernstein(cell, rational);
    }
  }
}

double CellSolver::MinWeight(const double* w, vtkIdType n)
{
  double m = HUGE_VAL;
  for (vtkIdType i = 0; i < n; ++i)
  {
    m = std::min(m, w[i]);
  }
  return m;
}

double CellSolver::ConvexWeight(const double* w, vtkIdType n)
{
  double m = HUGE_VAL;
  int nonzero = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (w[i] != 0.0)
    {
      ++nonzero;
      m = std::min(m, w[i]);
    }
  }
  return n <= 4 ? MinWeight(w, n) : (nonzero >= 4 ? m : 0.0);
}

Family CellSolver::NonLinear(vtkCell* cell)
{
  return cell->IsLinear() ? Family::Other : FamilyOf(cell->GetCellType());
}

double CellSolver::Distance(Family family, const double pc[3])
{
  const double r = pc[0], s = pc[1], t = pc[2];
  switch (family)
  {
    case Family::Tetra:
      return std::min(std::min(r, s), std::min(t, 1.0 - r - s - t));
    case Family::Hexahedron:
      return std::min(std::min(std::min(r, 1.0 - r), std::min(s, 1.0 - s)), std::min(t, 1.0 - t));
    default: // wedge
      return std::min(std::min(std::min(r, s), 1.0 - r - s), std::min(t, 1.0 - t));
  }
}

bool CellSolver::Locate(Scratch& scratch, vtkCell* cell, vtkIdType id, const double x[3],
  double pc[3], double* w, double& mw) const
{
  const Family family = NonLinear(cell);
  if (family != Family::Other)
  {
    const double third = 1.0 / 3.0;
    pc[0] = pc[1] = pc[2] = family == Family::Tetra ? 0.25 : 0.5;
    if (family == Family::Wedge)
    {
      pc[0] = pc[1] = third;
    }
    if (this->Solve(scratch, cell, id, x, pc, w))
    {
      mw = Distance(family, pc);
      return mw >= -Band;
    }
  }
  double closest[3], dist2;
  int subId;
  if (cell->EvaluatePosition(x, closest, subId, pc, dist2, w) != 1 ||
    !(dist2 <= this->SquaredTolerance))
  {
    return false;
  }
  mw = this->Inside(scratch, cell, id, x, pc, w);
  return true;
}

double CellSolver::Inside(
  Scratch& scratch, vtkCell* cell, vtkIdType id, const double x[3], double pc[3], double* w) const
{
  const Family family = NonLinear(cell);
  if (family == Family::Other)
  {
    return cell->GetCellType() == VTK_CONVEX_POINT_SET ? ConvexWeight(w, cell->GetNumberOfPoints())
                                                       : MinWeight(w, cell->GetNumberOfPoints());
  }
  this->Solve(scratch, cell, id, x, pc, w);
  return Distance(family, pc);
}

void CellSolver::Functions(vtkCell* cell, const double q[3], double* w) const
{
  if (cell->GetCellType() == VTK_BEZIER_TETRAHEDRON)
  {
    auto it = this->Tables.find(cell->GetNumberOfPoints());
    if (it != this->Tables.end())
    {
      EvalBernstein(it->second, q, w);
      return;
    }
  }
  cell->InterpolateFunctions(q, w);
}

void CellSolver::EvalBernstein(const Bernstein& b, const double q[3], double* w)
{
  const double bary[4] = { q[0], q[1], q[2], 1.0 - q[0] - q[1] - q[2] };
  double pw[4][32];
  for (int j = 0; j < 4; ++j)
  {
    const double l = bary[b.Lambda[j]];
    pw[j][0] = 1.0;
    for (int e = 1; e <= b.Order; ++e)
    {
      pw[j][e] = pw[j][e - 1] * l;
    }
  }
  for (std::size_t k = 0; k < b.Exponents.size(); ++k)
  {
    const auto& e = b.Exponents[k];
    w[k] = b.Coefficients[k] * pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]] * pw[3][e[3]];
  }
}

void CellSolver::BuildBernstein(vtkCell* cell, bool rational)
{
  const vtkIdType n = cell->GetNumberOfPoints();
  if (this->Tables.count(n) || n == 15 || rational)
  {
    return;
  }
  int p = 1;
  while ((p + 1) * (p + 2) * (p + 3) / 6 < n)
  {
    ++p;
  }
  if ((p + 1) * (p + 2) * (p + 3) / 6 != n || p > 30)
  {
    return;
  }
  Bernstein b;
  b.Order = p;
  std::vector<double> fact(p + 1, 1.0);
  for (int i = 1; i <= p; ++i)
  {
    fact[i] = fact[i - 1] * i;
  }
  for (vtkIdType k = 0; k < n; ++k)
  {
    vtkIdType bi[4];
    vtkHigherOrderTetra::BarycentricIndex(k, bi, p);
    b.Exponents.push_back({ static_cast<int>(bi[0]), static_cast<int>(bi[1]),
      static_cast<int>(bi[2]), static_cast<int>(bi[3]) });
    b.Coefficients.push_back(fact[p] / (fact[bi[0]] * fact[bi[1]] * fact[bi[2]] * fact[bi[3]]));
  }
  const double tests[2][3] = { { 0.13, 0.21, 0.29 }, { 0.41, 0.07, 0.17 } };
  std::vector<double> ref(2 * n), mine(n);
  cell->InterpolateFunctions(tests[0], ref.data());
  cell->InterpolateFunctions(tests[1], ref.data() + n);
  int perm[4] = { 0, 1, 2, 3 };
  do
  {
    std::copy(perm, perm + 4, b.Lambda);
    bool same = true;
    for (int t = 0; t < 2 && same; ++t)
    {
      EvalBernstein(b, tests[t], mine.data());
      for (vtkIdType k = 0; k < n && same; ++k)
      {
        same = std::abs(mine[k] - ref[t * n + k]) <= 1e-10;
      }
    }
    if (same)
    {
      this->Tables.emplace(n, std::move(b));
      return;
    }
  } while (std::next_permutation(perm, perm + 4));
}

void CellSolver::Map(vtkCell* cell, const double q[3], double* w, double out[3]) const
{
  this->Functions(cell, q, w);
  vtkPoints* pts = cell->GetPoints();
  out[0] = out[1] = out[2] = 0.0;
  for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
  {
    double p[3];
    pts->GetPoint(k, p);
    out[0] += w[k] * p[0];
    out[1] += w[k] * p[1];
    out[2] += w[k] * p[2];
  }
}

bool CellSolver::Jacobian(
  vtkCell* cell, const double q[3], const double xq[3], double* tmp, double inv[3][3]) const
{
  const double h = 1e-7;
  double col[3][3];
  for (int j = 0; j < 3; ++j)
  {
    double qj[3] = { q[0], q[1], q[2] };
    qj[j] += h;
    this->Map(cell, qj, tmp, col[j]);
    for (int i = 0; i < 3; ++i)
    {
      col[j][i] = (col[j][i] - xq[i]) / h;
    }
  }
  // col[j] is column j of the Jacobian; invert its transpose's transpose.
  double m[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m[i][j] = col[j][i];
    }
  }
  const double det = vtkMath::Determinant3x3(m);
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
  {
    return false;
  }
  vtkMath::Invert3x3(m, inv);
  return true;
}

bool CellSolver::Solve(
  Scratch& scratch, vtkCell* cell, vtkIdType id, const double x[3], double pc[3], double* w) const
{
  constexpr int MaxMaps = 12;
  const vtkIdType n = cell->GetNumberOfPoints();
  double* trial = Room(scratch.Trial, n);
  double xc[3];
  this->Map(cell, pc, w, xc);
  int maps = 1;
  double res[3] = { x[0] - xc[0], x[1] - xc[1], x[2] - xc[2] };
  double last = vtkMath::Norm(res);
  bool fresh = false; // the Jacobian was computed at pc
  while (last > 0.0 && maps < MaxMaps)
  {
    if (scratch.JacobianCell != id || id < 0)
    {
      if (maps + 4 > MaxMaps || !this->Jacobian(cell, pc, xc, trial, scratch.InverseJacobian))
      {
        scratch.JacobianCell = -1;
        break;
      }
      maps += 3;
      scratch.JacobianCell = id;
      fresh = true;
    }
    double d[3];
    vtkMath::Multiply3x3(scratch.InverseJacobian, res, d);
    if (!(std::max(std::max(std::abs(d[0]), std::abs(d[1])), std::abs(d[2])) > 1e-14))
    {
      break; // below round-off (or not finite)
    }
    const double next[3] = { pc[0] + d[0], pc[1] + d[1], pc[2] + d[2] };
    double xn[3];
    this->Map(cell, next, trial, xn);
    ++maps;
    const double rn[3] = { x[0] - xn[0], x[1] - xn[1], x[2] - xn[2] };
    const double r = vtkMath::Norm(rn);
    if (!(r < last))
    {
      if (fresh)
      {
        break; // no better with the Jacobian at pc: round-off reached
      }
      scratch.JacobianCell = -1; // an old Jacobian: compute one at pc
      continue;
    }
    if (!(r <= 0.25 * last))
    {
      scratch.JacobianCell = -1; // slow: a new Jacobian for the next step
    }
    fresh = false;
    std::copy(next, next + 3, pc);
    std::copy(xn, xn + 3, xc);
    std::copy(rn, rn + 3, res);
    std::copy(trial, trial + n, w);
    last = r;
  }
  return last * last <= this->SquaredTolerance;
}

} // namespace datasetfield
} // namespace flowvolumes
