// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCoreGrid.h
 * @brief A core output (flowvolumes::BuilderOutput, 64-bit ids) as a
 * vtkUnstructuredGrid, for the shared checks of FlowVolumeTestUtilities.h.
 */
#ifndef FlowVolumeCoreGrid_h
#define FlowVolumeCoreGrid_h

#include "FlowVolumeBuilderOptions.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

namespace fvtest
{

/// The points (with StepIndex, SeedPoint, VertexState: the output needs
/// ComputeSeedPoints) and tets (with StepIndex) of o.
inline vtkSmartPointer<vtkUnstructuredGrid> ToGrid(const flowvolumes::BuilderOutput& o)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const vtkIdType np = o.GetNumberOfPoints();
  pts->SetNumberOfPoints(np);
  vtkNew<vtkIntArray> step;
  step->SetName("StepIndex");
  vtkNew<vtkDoubleArray> seed;
  seed->SetName("SeedPoint");
  seed->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> state;
  state->SetName("VertexState");
  for (vtkIdType i = 0; i < np; ++i)
  {
    pts->SetPoint(i, &o.Points[3 * i]);
    step->InsertNextValue(o.PointStep[i]);
    seed->InsertNextTuple(&o.SeedPoints[3 * i]);
    state->InsertNextValue(o.PointState[i]);
  }
  ug->SetPoints(pts);
  ug->GetPointData()->AddArray(step);
  ug->GetPointData()->AddArray(seed);
  ug->GetPointData()->AddArray(state);
  vtkNew<vtkIntArray> layer;
  layer->SetName("StepIndex");
  ug->Allocate(o.GetNumberOfTets());
  for (vtkIdType c = 0; c < o.GetNumberOfTets(); ++c)
  {
    const vtkIdType ids[4] = { o.Connectivity[4 * c], o.Connectivity[4 * c + 1],
      o.Connectivity[4 * c + 2], o.Connectivity[4 * c + 3] };
    ug->InsertNextCell(VTK_TETRA, 4, ids);
    layer->InsertNextValue(o.CellStep[c]);
  }
  ug->GetCellData()->AddArray(layer);
  return ug;
}

} // namespace fvtest

#endif
