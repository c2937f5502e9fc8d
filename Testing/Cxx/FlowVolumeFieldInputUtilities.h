// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFieldInputUtilities.h
 * @brief Shared pieces of the field-input tests (TestFlowVolumeFieldInput,
 * TestFlowVolumeHigherOrderCells, TestFlowVolumeBadCells): a linear field,
 * the reference image, one filter run with its messages, and small
 * unstructured grids of a unit cube's points.
 */
#ifndef FlowVolumeFieldInputUtilities_h
#define FlowVolumeFieldInputUtilities_h

#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeDataSetField.h"
#include "FlowVolumeTestUtilities.h"

#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace fvfield
{
/// The linear field u = A x of the tests (row-major 3 x 3).
const double A[9] = { 0.1, -0.8, 0.0, 0.9, 0.05, 0.2, 0.0, -0.1, 0.1 };

/// u = A x at x.
inline void LinearAt(const double x[3], double u[3])
{
  for (int r = 0; r < 3; ++r)
  {
    u[r] = A[3 * r] * x[0] + A[3 * r + 1] * x[1] + A[3 * r + 2] * x[2];
  }
}

/// Point vectors "Velocity" = flow(x) on ds (the active vectors).
inline void AddLinear(
  vtkDataSet* ds, const std::function<void(const double*, double*)>& flow = LinearAt)
{
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double x[3], u[3];
    ds->GetPoint(i, x);
    flow(x, u);
    v->SetTuple(i, u);
  }
  ds->GetPointData()->SetVectors(v);
}

/// The image of TestFlowVolumeDataSets: [-2, 2]^3, 9 points per axis.
inline vtkSmartPointer<vtkImageData> Box()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 9, 9);
  image->SetOrigin(-2, -2, -2);
  image->SetSpacing(0.5, 0.5, 0.5);
  AddLinear(image);
  return image;
}

/// One filter run: its output, its error and warning counts and texts, its time.
struct Result
{
  vtkSmartPointer<vtkUnstructuredGrid> Out;
  int Errors = 0;
  int Warnings = 0;
  std::string Text;
  double Seconds = 0.0;
};

/// The filter on field with the tests' seed and settings (setup may change
/// them), its messages observed.
inline Result Run(
  vtkDataObject* field, const std::function<void(vtkFlowVolumeFilter*)>& setup = nullptr)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  obs->Watch(fv->GetExecutive());
  fv->SetInputData(field);
  fv->SetSeedCenter(0.5, 0.1, 0.0);
  fv->SetSeedRadius(0.25);
  fv->SetNumberOfSides(8);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(12);
  fv->SetAbsoluteTolerance(1e-12);
  fv->SetRelativeTolerance(1e-12);
  fv->SetMaximumEdgeLength(0.3);
  fv->ComputeSeedPointsOn();
  if (setup)
  {
    setup(fv);
  }
  const auto t0 = std::chrono::steady_clock::now();
  fv->Update();
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.Out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  r.Out->ShallowCopy(fv->GetOutput());
  r.Errors = obs->Errors;
  r.Warnings = obs->Warnings;
  r.Text = obs->All;
  return r;
}

/// n points: a unit cube's corners, then points along a curve inside it
/// (all finite, 3D spread).
inline vtkSmartPointer<vtkPoints> CubePoints(int n)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    // The 8 corners first, then points along the diagonal.
    const double t = i < 8 ? 0.0 : (i - 7.0) / (n - 6.0);
    pts->InsertNextPoint(
      i < 8 ? (i & 1) : t, i < 8 ? ((i >> 1) & 1) : t * t, i < 8 ? ((i >> 2) & 1) : 1.0 - t);
  }
  return pts;
}

/// A grid of n points with point vectors and, per cell, a type and its ids.
inline vtkSmartPointer<vtkUnstructuredGrid> Grid(
  int n, const std::vector<std::pair<int, std::vector<vtkIdType>>>& cells)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(CubePoints(n));
  for (const auto& c : cells)
  {
    ug->InsertNextCell(c.first, static_cast<vtkIdType>(c.second.size()), c.second.data());
  }
  AddLinear(ug);
  return ug;
}

/// 0, 1, ..., n - 1.
inline std::vector<vtkIdType> Iota(int n, vtkIdType first = 0)
{
  std::vector<vtkIdType> ids(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    ids[static_cast<std::size_t>(i)] = first + i;
  }
  return ids;
}

/// The error of building the field of ds ("" when it is accepted).
inline std::string FieldError(vtkDataObject* ds)
{
  flowvolumes::DataSetFieldInfo info;
  std::string error;
  auto f = flowvolumes::MakeDataSetField(
    ds,
    [](vtkDataSet* d, int& association)
    {
      association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      return d->GetPointData()->GetVectors();
    },
    info, error);
  return f ? std::string() : error;
}

/// A unit cube as a polyhedron (8 points, 6 faces).
inline vtkSmartPointer<vtkUnstructuredGrid> CubePolyhedron()
{
  const vtkIdType faces[] = { 0, 2, 6, 4, 1, 3, 7, 5, 0, 1, 5, 4, 2, 3, 7, 6, 0, 1, 3, 2, 4, 5, 7,
    6 };
  std::vector<vtkIdType> stream = { 6 };
  for (int f = 0; f < 6; ++f)
  {
    stream.push_back(4);
    stream.insert(stream.end(), faces + 4 * f, faces + 4 * f + 4);
  }
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(CubePoints(8));
  const std::vector<vtkIdType> ids = Iota(8);
  ug->InsertNextCell(VTK_POLYHEDRON, 8, ids.data(), 6, stream.data() + 1);
  AddLinear(ug);
  return ug;
}
} // namespace fvfield

#endif
