// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeStructuredFields.h
 * @brief The fields of images and rectilinear grids: the lattice cell of x
 * in closed form (images: origin, spacing and direction matrix) or by a
 * binary search per axis (rectilinear grids), then trilinear interpolation
 * of point vectors or the cell's vector. Private to the module.
 */
#ifndef FlowVolumeStructuredFields_h
#define FlowVolumeStructuredFields_h

#include "FlowVolumeDataSetFieldInternals.h"

#include <memory>

class vtkImageData;
class vtkRectilinearGrid;

namespace flowvolumes
{
namespace datasetfield
{

/// The field of image (3D, finite, invertible geometry: CheckImage) with
/// vectors (point vectors, or cell vectors where cell is true). On the upper
/// face of the image a sample claims 1 (FieldCache::Claim): a neighbouring
/// piece's cell answers first. T: float or double.
template <typename T>
std::unique_ptr<Leaf> NewImageField(vtkImageData* image, VectorArray<T>&& vectors, bool cell);

/// The field of grid (coordinates finite and increasing: CheckRectilinear)
/// with vectors (point vectors, or cell vectors where cell is true). T:
/// float or double.
template <typename T>
std::unique_ptr<Leaf> NewRectilinearField(
  vtkRectilinearGrid* grid, VectorArray<T>&& vectors, bool cell);

} // namespace datasetfield
} // namespace flowvolumes

#endif
