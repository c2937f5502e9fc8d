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
 *  - composite data: every non-empty leaf, the particle's last block tried
 *    first; where blocks overlap, a canonical choice (MakeDataSetField).
 *
 * Per-cell buffers are sized from the largest cell of each leaf (Lagrange
 * cells, polyhedra). Non-linear cells (quadratic, Lagrange, Bezier) are
 * classified by their parametric coordinates, polished by Newton's method.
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
class vtkImageData;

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
  /// Composite input: blocks skipped because they have no thickness (2D
  /// images, surfaces, lines), and why the first was (the filter warns).
  long long FlatBlocks = 0;
  std::string FlatReason;
  /// Composite input: pairs of blocks of one level (AMR) whose domains
  /// overlap, and of those the pairs whose vectors differ (by more than
  /// 1e-5 relative) at points of the overlap sampled at construction: the
  /// filter warns. Where blocks overlap the answer is canonical (see
  /// MakeDataSetField).
  long long OverlappingBlockPairs = 0;
  long long DisagreeingBlockPairs = 0;
};

/// Build the field of input (a vtkDataSet or vtkCompositeDataSet). On error
/// returns nullptr and says why in error. A flow volume needs a 3D field: a
/// dataset without thickness (an image or rectilinear grid of one point, or
/// zero extent, along an axis, a singular direction matrix, points in one
/// plane, only 0D/1D/2D cells) is an error; in a composite such blocks are
/// skipped (info.FlatBlocks). Rectilinear coordinates must be finite, as
/// many as the points and strictly increasing.
///
/// Composite input: where blocks overlap, a point is answered by a cell not
/// flagged REFINEDCELL or HIDDENCELL (vtkGhostType) if any holds it, then by
/// the finest AMR level, a finite vector, the cell the whole field would
/// choose (FieldCache::Claim) and the first block in traversal order:
/// independent of the hint and the thread.
FLOWVOLUMESFILTERS_EXPORT std::unique_ptr<Field> MakeDataSetField(vtkDataObject* input, const ArraySelector& select,
  DataSetFieldInfo& info, std::string& error);

/// The closed form of vtkAnalyticFlowSource carried by image (field-data
/// arrays "AnalyticFlow" and "AnalyticFlowGeometry") into params. False (and
/// why) when it carries none, when it is not finite, when the image's
/// origin, spacing or direction differ from those it was sampled on or its
/// extent lies outside that whole extent (the image was moved: the closed
/// form would be evaluated at moved points), or when the image is flat.
FLOWVOLUMESFILTERS_EXPORT bool ReadAnalyticMarker(
  vtkImageData* image, double params[16], std::string& error);

} // namespace flowvolumes

#endif
