// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCurvilinearField.h
 * @brief The field of a 3D curvilinear structured grid (vtkStructuredGrid,
 * PLOT3D blocks): a walk in (i, j, k) index space from the particle's last
 * cell, each hexahedron inverted in place from its eight corners, and the
 * locator field (FlowVolumeLocatorField) wherever the walk cannot decide.
 * Private to the module.
 *
 * The answers are those of the locator field: the inversion repeats VTK's
 * vtkHexahedron::EvaluatePosition operation for operation (the same
 * parametric coordinates and weights, bit for bit), the walk accepts only a
 * cell that x lies clearly inside (every weight above CellSolver::Band; in
 * a grid whose cells do not overlap, no other cell then holds x, so the
 * locator would answer the same cell), and every other case (x near a
 * face, where the canonical choice of the locator field decides; a blanked
 * or degenerate cell; Newton not converging; the walk leaving the grid or
 * taking too many steps) goes to the locator field.
 */
#ifndef FlowVolumeCurvilinearField_h
#define FlowVolumeCurvilinearField_h

#include "FlowVolumeDataSetFieldInternals.h"

#include <memory>

class vtkDataArray;
class vtkStructuredGrid;

namespace flowvolumes
{
namespace datasetfield
{

/// True when sg gets the curvilinear field: 3D (every dimension at least
/// 2), every cell a hexahedron.
bool UseCurvilinearField(vtkStructuredGrid* sg);

/// The field of sg (UseCurvilinearField) with the vectors a (point
/// vectors, or cell vectors where cell is true). T: float or double.
template <typename T>
std::unique_ptr<Leaf> NewCurvilinearField(vtkStructuredGrid* sg, vtkDataArray* a, bool cell);

} // namespace datasetfield
} // namespace flowvolumes

#endif
