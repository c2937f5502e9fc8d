// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeDataSetField.h
 * @brief flowvolumes::Field over VTK data: image, rectilinear, point-set and
 * composite datasets, with point vectors (interpolated) or cell vectors
 * (piecewise constant).
 *
 *  - vtkImageData: closed-form index lookup (origin, spacing, direction
 *    matrix) and trilinear interpolation;
 *  - vtkRectilinearGrid: binary search per axis, trilinear interpolation;
 *  - any other vtkDataSet: a vtkStaticCellLocator and, per thread, the last
 *    cell found, tried first;
 *  - composite data: every non-empty leaf, the last block hit tried first.
 */
#ifndef FlowVolumeDataSetField_h
#define FlowVolumeDataSetField_h

#include "FlowVolumeField.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <functional>
#include <memory>
#include <string>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;

namespace flowvolumes
{

/// Returns the vector array of a leaf dataset and its association
/// (vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS), or nullptr.
using ArraySelector = std::function<vtkDataArray*(vtkDataSet*, int& association)>;

struct DataSetFieldInfo
{
  long long Blocks = 0;          ///< leaf datasets used
  long long Vectors = 0;         ///< vector tuples in all blocks
  long long NonFiniteVectors = 0; ///< of which NaN or Inf
  bool CellVectors = false;
  std::string ArrayName;
};

/// Build the field of input (a vtkDataSet or vtkCompositeDataSet). On error
/// returns nullptr and says why in error.
FLOWVOLUMESFILTERS_EXPORT std::unique_ptr<Field> MakeDataSetField(vtkDataObject* input, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error);

} // namespace flowvolumes

#endif
