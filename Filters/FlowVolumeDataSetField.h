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
 * classified by their parametric coordinates, polished by Newton's method;
 * Bezier tetrahedra are evaluated in closed form (VTK's functions cost
 * 4^order). Polyhedral leaves are sampled one thread at a time
 * (vtkPolyhedron draws from vtkMath's global random sequence).
 *
 * The implementation is split by concept; FlowVolumeDataSetFieldInternals.h
 * lists the pieces.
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
  long long Blocks = 0;           ///< leaf datasets used
  long long Vectors = 0;          ///< vector tuples in all blocks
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
/// returns nullptr and says why in error. Every leaf's cells are validated
/// first (CheckFieldCells): a malformed cell is an error naming the block
/// (in a composite), the cell, its type and the cause. A flow volume needs a 3D field: a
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
FLOWVOLUMESFILTERS_EXPORT std::unique_ptr<Field> MakeDataSetField(
  vtkDataObject* input, const ArraySelector& select, DataSetFieldInfo& info, std::string& error);

/// One pass over the cells of ds (in parallel, vtkSMPTools): true when VTK
/// can read and sample every cell; else false and why, naming the first bad
/// cell, its type and the cause. Refused: a point id out of range; offsets
/// outside the connectivity; a point count that does not fit the cell's
/// type (exact for fixed-size types; a count some order has for Lagrange
/// and Bezier cells: (p+1)(p+2)/2 or 7 for triangles, (p+1)^2 for
/// quadrilaterals, (p+1)(p+2)(p+3)/6 or 15 for tetrahedra, (p+1)^3 for
/// hexahedra, (p+1)^2(p+2)/2 or 21 for wedges, or that of the cell data's
/// HigherOrderDegrees where set); a Lagrange or Bezier wedge of triangle
/// order 1 (VTK 9.2 cannot evaluate it); a HigherOrderDegrees or RationalWeights
/// array too short, or with other than 3 resp. 1 components, where such
/// cells read it; a polyhedron whose face stream is missing, has fewer than
/// 4 faces, a face of fewer than 3 ids, runs past the faces array or names
/// a point not of the cell; fewer ids than a polydata vertex (1), line (2),
/// polygon or strip (3) needs; VTK_EMPTY_CELL, parametric, generic
/// higher-order and unknown types (EvaluatePosition cannot sample them); a
/// vtkStructuredGrid whose points are not one per node of its dimensions
/// (or missing). Images and rectilinear grids (implicit cells) pass.
/// MakeDataSetField runs it on every leaf before anything reads its cells.
FLOWVOLUMESFILTERS_EXPORT bool CheckFieldCells(vtkDataSet* ds, std::string& why);

/// The closed form of vtkAnalyticFlowSource carried by image (field-data
/// arrays "AnalyticFlow" and "AnalyticFlowGeometry") into params (a steady
/// flow's 16 values, zeros after them, or an unsteady flow's 24: see
/// flows::NumberOfParameters). False (and why) when it carries none, when
/// it is not finite or its length does not fit its flow type, when the image's
/// origin, spacing or direction differ from those it was sampled on or its
/// extent lies outside that whole extent (the image was moved: the closed
/// form would be evaluated at moved points), or when the image is flat.
FLOWVOLUMESFILTERS_EXPORT bool ReadAnalyticMarker(
  vtkImageData* image, double params[24], std::string& error);

} // namespace flowvolumes

#endif
