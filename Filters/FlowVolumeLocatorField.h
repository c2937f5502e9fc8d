// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeLocatorField.h
 * @brief The field of a dataset with explicit cells (unstructured,
 * structured and polydata grids, mapped grids): a vtkStaticCellLocator, the
 * particle's last cell tried first, and a canonical choice of cell near
 * faces (independent of the search order, the hint and the piece of a
 * parallel run). Private to the module.
 */
#ifndef FlowVolumeLocatorField_h
#define FlowVolumeLocatorField_h

#include "FlowVolumeDataSetFieldInternals.h"

#include <memory>

class vtkDataSet;

namespace flowvolumes
{
namespace datasetfield
{

/// The field of ds (its cells checked: CheckFieldCells; 3D: CheckGeometry)
/// with vectors (point vectors, interpolated with the cell's weights, or
/// cell vectors where cell is true). Polyhedra and higher-order wedges are
/// sampled one thread at a time (vtkPolyhedron draws from vtkMath's global
/// random sequence; VTK's higher-order wedges share a function-static
/// triangle). T: float or double.
template <typename T>
std::unique_ptr<Leaf> NewLocatorField(vtkDataSet* ds, VectorArray<T>&& vectors, bool cell);

} // namespace datasetfield
} // namespace flowvolumes

#endif
