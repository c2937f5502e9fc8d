// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeInputChecks.h"

#include "vtkFlowVolumeHostBudget.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>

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
vtkDataArray* vtkFlowVolumeInputChecks::InputArray(vtkUnstructuredGridBase* input, bool points,
  const char* name, const char* property, const char* fallback, std::string& problem)
{
  vtkDataSetAttributes* data = points ? static_cast<vtkDataSetAttributes*>(input->GetPointData())
                                      : static_cast<vtkDataSetAttributes*>(input->GetCellData());
  vtkDataArray* a = name ? data->GetArray(name) : nullptr;
  const std::string what = std::string(property) + ": the " + (points ? "point" : "cell") +
    " array '" + (name ? name : "") + "'";
  if (!a)
  {
    problem = what + " is missing; " + fallback + ".";
    return nullptr;
  }
  const vtkIdType n = points ? input->GetNumberOfPoints() : input->GetNumberOfCells();
  if (a->GetNumberOfTuples() < n)
  {
    problem = what + " has " + std::to_string(a->GetNumberOfTuples()) + " values for " +
      std::to_string(n) + (points ? " points" : " cells") + ": ignored; " + fallback + ".";
    return nullptr;
  }
  return a;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeInputChecks::NothingToDraw(
  const std::string& invalid, vtkIdType degenerate)
{
  std::string msg = "nothing to draw: ";
  if (!invalid.empty())
  {
    return msg + invalid +
      (degenerate
          ? " The other " + std::to_string(degenerate) + " tetrahedra are degenerate (zero volume)."
          : std::string());
  }
  return msg + "all " + std::to_string(degenerate) + " tetrahedra are degenerate (zero volume).";
}

//------------------------------------------------------------------------------
void vtkFlowVolumeInputChecks::FiniteBounds(vtkUnstructuredGridBase* input, double r[6])
{
  for (int k = 0; k < 3; ++k)
  {
    r[2 * k] = VTK_DOUBLE_MAX;
    r[2 * k + 1] = -VTK_DOUBLE_MAX;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      for (int k = 0; k < 3; ++k)
      {
        r[2 * k] = std::min(r[2 * k], x[k]);
        r[2 * k + 1] = std::max(r[2 * k + 1], x[k]);
      }
    }
  }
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
