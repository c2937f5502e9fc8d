// SPDX-License-Identifier: BSD-3-Clause
// The curvilinear field of a 3D structured grid (the walk in index space,
// the hexahedra inverted in place) gives the locator field's answers bit for
// bit: on warped grids (and one with a collapsed face), with float and double points and vectors,
// point and cell vectors, blanked cells, a fold-free grid seen through particles that move by small
// steps (the hint carried as the integrator carries it), jumps across the grid, points on shared
// faces, edges and nodes, and points just outside; the status, the vector, the claim, the cell and
// the hint left behind all compared exactly.
#include "FlowVolumeCurvilinearField.h"
#include "FlowVolumeFieldComparison.h"
#include "FlowVolumeLocatorField.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

namespace
{
using namespace flowvolumes;
using namespace flowvolumes::datasetfield;
using flowvolumes::testing::Compare;
using flowvolumes::testing::Counts;

/// A warped n0 x n1 x n2 grid of [0,1]^3 (amplitude a; float or double
/// points) with a smooth point and cell vector field.
vtkSmartPointer<vtkStructuredGrid> Warped(int n0, int n1, int n2, double a, bool dbl)
{
  auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
  sg->SetDimensions(n0, n1, n2);
  vtkNew<vtkPoints> pts;
  pts->SetDataType(dbl ? VTK_DOUBLE : VTK_FLOAT);
  vtkSmartPointer<vtkDataArray> pv, cv;
  pv.TakeReference(dbl ? static_cast<vtkDataArray*>(vtkDoubleArray::New()) : vtkFloatArray::New());
  cv.TakeReference(dbl ? static_cast<vtkDataArray*>(vtkDoubleArray::New()) : vtkFloatArray::New());
  pv->SetName("v");
  pv->SetNumberOfComponents(3);
  cv->SetName("c");
  cv->SetNumberOfComponents(3);
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < n2; ++k)
  {
    for (int j = 0; j < n1; ++j)
    {
      for (int i = 0; i < n0; ++i)
      {
        const double u = i / (n0 - 1.0), v = j / (n1 - 1.0), w = k / (n2 - 1.0);
        const double x = u + a * std::sin(pi * v) * std::sin(2 * pi * w);
        const double y = v + a * std::sin(pi * w) * std::sin(2 * pi * u);
        const double z = w + a * std::sin(pi * u) * std::sin(2 * pi * v);
        pts->InsertNextPoint(x, y, z);
        pv->InsertNextTuple3(-(y - 0.5) + 0.1 * z, x - 0.5, 0.3 * std::sin(3 * x));
      }
    }
  }
  sg->SetPoints(pts);
  for (vtkIdType c = 0; c < sg->GetNumberOfCells(); ++c)
  {
    cv->InsertNextTuple3(std::cos(0.01 * c), std::sin(0.013 * c), 0.5);
  }
  sg->GetPointData()->SetVectors(pv);
  sg->GetCellData()->SetVectors(cv);
  return sg;
}

template <typename T>
int CompareOn(vtkStructuredGrid* sg, bool cell, const char* what)
{
  vtkDataArray* a = cell ? sg->GetCellData()->GetVectors() : sg->GetPointData()->GetVectors();
  if (!UseCurvilinearField(sg))
  {
    std::printf("%s: not taken by the curvilinear field\n", what);
    return 1;
  }
  auto fast = NewCurvilinearField<T>(sg, a, cell);
  VectorArray<T> vectors;
  vectors.Read(a);
  auto slow = NewLocatorField<T>(sg, std::move(vectors), cell);
  auto cf = fast->NewCache();
  auto cs = slow->NewCache();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-0.15, 1.15), step(-0.004, 0.004);
  Counts n;
  // Particles: small steps, the hint carried per particle (as the
  // integrator does), restarted at random.
  for (int p = 0; p < 300; ++p)
  {
    double x[3] = { u(rng), u(rng), u(rng) };
    cf->Hint = cs->Hint = -1;
    for (int s = 0; s < 200; ++s)
    {
      Compare(*fast, *slow, *cf, *cs, x, n, what);
      for (double& c : x)
      {
        c += step(rng);
      }
    }
  }
  // Jumps: every sample far from the last, the stale hint kept.
  for (int s = 0; s < 20000; ++s)
  {
    const double x[3] = { u(rng), u(rng), u(rng) };
    Compare(*fast, *slow, *cf, *cs, x, n, what);
  }
  // Grid nodes, edge and face midpoints (shared by 2, 4 or 8 cells), with
  // the hint of a neighbouring cell.
  int dims[3];
  sg->GetDimensions(dims);
  for (vtkIdType c = 0; c < sg->GetNumberOfCells(); c += 7)
  {
    vtkIdType ids[8];
    const vtkIdType ci = dims[0] - 1, cj = dims[1] - 1;
    const vtkIdType i = c % ci, j = (c / ci) % cj, k = c / (ci * cj);
    const vtkIdType b = i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k);
    const vtkIdType nx = dims[0], nxy = static_cast<vtkIdType>(dims[0]) * dims[1];
    const vtkIdType o[8] = { b, b + 1, b + 1 + nx, b + nx, b + nxy, b + 1 + nxy, b + 1 + nx + nxy,
      b + nx + nxy };
    std::copy(o, o + 8, ids);
    double p[8][3];
    for (int q = 0; q < 8; ++q)
    {
      sg->GetPoint(ids[q], p[q]);
    }
    const int pairs[][4] = { { 0, 0, 0, 0 }, { 0, 1, 0, 1 }, { 0, 2, 0, 2 }, { 0, 1, 2, 3 },
      { 1, 2, 5, 6 }, { 0, 4, 0, 4 }, { 2, 3, 6, 7 } };
    for (const auto& q : pairs)
    {
      double x[3];
      for (int d = 0; d < 3; ++d)
      {
        x[d] = 0.25 * (p[q[0]][d] + p[q[1]][d] + p[q[2]][d] + p[q[3]][d]);
      }
      cf->Hint = cs->Hint = c;
      Compare(*fast, *slow, *cf, *cs, x, n, what);
    }
  }
  std::printf("%s: %lld samples (%lld inside), %lld differ\n", what, n.Samples, n.Inside, n.Differ);
  return n.Differ == 0 && n.Inside > n.Samples / 4 ? 0 : 1;
}

} // namespace

int TestFlowVolumeCurvilinearField(int, char*[])
{
  int fails = 0;
  for (const bool dbl : { false, true })
  {
    auto sg = Warped(13, 11, 9, 0.04, dbl);
    const char* kind = dbl ? "double" : "float";
    char what[96];
    std::snprintf(what, sizeof what, "warped %s, point vectors", kind);
    fails += dbl ? CompareOn<double>(sg, false, what) : CompareOn<float>(sg, false, what);
    std::snprintf(what, sizeof what, "warped %s, cell vectors", kind);
    fails += dbl ? CompareOn<double>(sg, true, what) : CompareOn<float>(sg, true, what);
  }
  // Strongly warped (Newton needs many steps, some cells nearly flat), and
  // blanked cells (the walk falls back to the locator at them).
  auto strong = Warped(9, 8, 7, 0.09, true);
  fails += CompareOn<double>(strong, false, "strongly warped");
  auto blank = Warped(10, 9, 8, 0.04, false);
  for (vtkIdType c = 5; c < blank->GetNumberOfCells(); c += 11)
  {
    blank->BlankCell(c);
  }
  fails += CompareOn<float>(blank, false, "blanked cells");
  // A pole: the nodes i = 0 of each k on one line (collapsed cells; the
  // search near faces is then the locator field's).
  auto pole = Warped(10, 9, 8, 0.0, true);
  for (int k = 0; k < 8; ++k)
  {
    for (int j = 0; j < 9; ++j)
    {
      double p[3];
      const vtkIdType id = 10 * (j + 9 * k);
      pole->GetPoint(id, p);
      pole->GetPoints()->SetPoint(id, 0.0, 0.5, p[2]);
    }
  }
  fails += CompareOn<double>(pole, false, "collapsed face");
  return fails == 0 ? 0 : 1;
}
