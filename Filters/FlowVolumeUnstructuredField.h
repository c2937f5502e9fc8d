// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeUnstructuredField.h
 * @brief The field of a vtkUnstructuredGrid of linear 3D cells (tetrahedra,
 * hexahedra, wedges, pyramids, voxels, mixed): a walk through face
 * neighbours (FlowVolumeFaceTable) from the particle's last cell, and the
 * locator field (FlowVolumeLocatorField) wherever the walk cannot decide.
 * Private to the module.
 *
 * The answers are those of the locator field, bit for bit: a tetrahedron's
 * barycentric coordinates repeat vtkTetra::EvaluatePosition (VTK 9.2)
 * operation for operation, a hexahedron's vtkHexahedron::EvaluatePosition
 * (FlowVolumeHexahedron.h), and wedges, pyramids and voxels are evaluated
 * by VTK's own cell; the walk accepts only a cell that x lies clearly
 * inside (every weight above CellSolver::Band: where no other cell holds x,
 * the locator would answer the same cell, weights and claim). On a face of
 * a hexahedron it makes the locator field's canonical choice itself, among
 * the hexahedra that share a point with it (the same classes, keys and
 * claim). Everything else goes to the locator field, started from the same
 * cell: x near a face of any other cell (where the canonical choice of the
 * locator field decides, also across the pieces of a parallel run), a tie,
 * a boundary or unmatched face, a degenerate cell, Newton not converging,
 * too many steps (a cycle), x in the box of another part of the grid; and a
 * grid the face table refuses (FaceTable::Build: shared faces of more than
 * two cells, folds, many parts) is the locator field's alone.
 */
#ifndef FlowVolumeUnstructuredField_h
#define FlowVolumeUnstructuredField_h

#include "FlowVolumeDataSetFieldInternals.h"

#include <cstddef>
#include <memory>
#include <string>

class vtkDataArray;
class vtkUnstructuredGrid;

namespace flowvolumes
{
namespace datasetfield
{

/// True when ug gets the unstructured field: it has cells, all of them
/// tetrahedra, hexahedra, wedges, pyramids or voxels.
bool UseUnstructuredField(vtkUnstructuredGrid* ug);

/// What building the unstructured field found (for tests and benchmarks).
struct UnstructuredFieldInfo
{
  bool Walks = false;         ///< false: the face table refused; the locator field answers
  std::string Why;            ///< why it refused
  std::size_t TableBytes = 0; ///< held by the face table
  double TableSeconds = 0.0;  ///< to build it
};

/// The field of ug (UseUnstructuredField) with the vectors a (point
/// vectors, or cell vectors where cell is true); info (optional): what the
/// build found. T: float or double.
template <typename T>
std::unique_ptr<Leaf> NewUnstructuredField(
  vtkUnstructuredGrid* ug, vtkDataArray* a, bool cell, UnstructuredFieldInfo* info = nullptr);

/// The samples the walk answered (not the locator field) with cache, a
/// cache of an unstructured field; 0 for any other cache.
long long UnstructuredWalkAnswers(const FieldCache& cache);

} // namespace datasetfield
} // namespace flowvolumes

#endif
