// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCellChecks.h
 * @brief The connectivity checks of a leaf dataset (CheckFieldCells, in
 * FlowVolumeDataSetField.h, runs them): offsets and point ids in range,
 * point counts that fit the cell types (FlowVolumeCellTypeRules), the
 * polyhedra's face streams, the structured grids' points. Private to the
 * module.
 */
#ifndef FlowVolumeCellChecks_h
#define FlowVolumeCellChecks_h

#include <string>

class vtkStructuredGrid;

namespace flowvolumes
{
namespace datasetfield
{

/// A structured grid has one point per node of its dimensions; else false
/// and why.
bool CheckStructuredPoints(vtkStructuredGrid* sg, std::string& why);

} // namespace datasetfield
} // namespace flowvolumes

#endif
