// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeInputChecks.h"

#include "vtkFlowVolumeHostBudget.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

//------------------------------------------------------------------------------
std::string vtkFlowVolumeInputChecks::IndexProblem(vtkUnstructuredGridBase* input)
{
  const vtkIdType nCells = input->GetNumberOfCells();
  const vtkIdType nPts = input->GetNumberOfPoints();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
  if (grid &&
    (!grid->GetCellTypesArray() || grid->GetCellTypesArray()->GetNumberOfValues() < nCells))
  {
    return "the grid's cell types array is shorter than its " + std::to_string(nCells) +
      " cells; nothing is drawn.";
  }
  if (nPts > 0xffffffffLL)
  {
    return std::to_string(nPts) + " points are too many for 32-bit indices; nothing is drawn.";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeInputChecks::TexelProblem(vtkIdType cells, vtkIdType limit)
{
  const vtkIdType need = 4 * cells;
  if ((limit > 0 && need > limit) || need > 0x7fffffffLL)
  {
    return std::to_string(cells) + " tetrahedra need " + std::to_string(need) +
      " texels of texture buffer, more than the limit of " + std::to_string(limit) +
      " (GL_MAX_TEXTURE_BUFFER_SIZE, or MaximumTextureBufferTexels); nothing is drawn. "
      "Split the flow volume (fewer steps per piece) or run it in parallel.";
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkDataArray* vtkFlowVolumeInputChecks::CellArray(vtkUnstructuredGridBase* input, const char* name,
  const char* property, const char* fallback, std::string& problem)
{
  vtkDataArray* a = name ? input->GetCellData()->GetArray(name) : nullptr;
  const std::string what = std::string(property) + ": the cell array '" + (name ? name : "") + "'";
  if (!a)
  {
    problem = what + " is missing; " + fallback + ".";
    return nullptr;
  }
  if (a->GetNumberOfTuples() < input->GetNumberOfCells())
  {
    problem = what + " has " + std::to_string(a->GetNumberOfTuples()) + " values for " +
      std::to_string(input->GetNumberOfCells()) + " cells: ignored; " + fallback + ".";
    return nullptr;
  }
  return a;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeInputChecks::OutOfHostMemory(vtkIdType cells, const char* what,
  const vtkFlowVolumeHostBudget& budget, vtkIdType estimate, vtkIdType maximumHostBytes)
{
  return std::string("out of host memory preparing ") + std::to_string(cells) +
    " cells for the GPU (" + what + "): an allocation of " + std::to_string(budget.Request) +
    " bytes failed with " + std::to_string(budget.Used) + " held; the upload needs up to " +
    std::to_string(estimate) + " bytes (" + std::to_string(estimate / cells) +
    " per cell) besides the input" +
    (maximumHostBytes > 0
        ? ", more than MaximumHostBytes (" + std::to_string(maximumHostBytes) + ")"
        : std::string()) +
    "; nothing is drawn.";
}
