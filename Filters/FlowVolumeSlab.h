// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeSlab.h
 * @brief Fields without thickness: what the error says about them, and the
 * filter's SlabThickness, which makes a 3D field of a planar one.
 *
 * A planar field is one whose points all lie in one plane (whatever its
 * orientation): an image or rectilinear grid of one point along one axis,
 * or a point set (polydata, structured or unstructured grid) of 2D cells
 * whose points lie within 1e-5 of (its size + the distance of its centre
 * from the origin) of the plane of its cells (their area-weighted normal).
 *
 * MakeSlab extrudes every leaf of a planar field by thickness h along the
 * plane's normal n, centred on the plane: images and rectilinear grids stay
 * so (two points along the flat axis, at -h/2 and +h/2; an image's flat
 * axis turned to n), point sets become unstructured grids (each point
 * projected onto the plane, then one copy on either side; triangles become
 * wedges, quadrilaterals and pixels hexahedra, other 2D cells are
 * triangulated first; lines and vertices are left out). The vectors lose
 * their normal component, v - (v.n) n, and are the same on both sides, so
 * the field inside the slab is the planar field at the projection onto the
 * plane (trilinear or wedge interpolation of values constant across the
 * slab is the planar interpolation), the flow stays in the slab, and
 * outside the slab is outside the field. Private to the module.
 */
#ifndef FlowVolumeSlab_h
#define FlowVolumeSlab_h

#include "FlowVolumeDataSetField.h" // for ArraySelector

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkDataObject;

namespace flowvolumes
{

/// What SlabThickness did (written to the output's field data when used).
struct SlabInfo
{
  bool Used = false;              ///< the field was made a slab
  double Thickness = 0;           ///< h
  double Normal[3] = { 0, 0, 0 }; ///< n (unit)
  double Center[3] = { 0, 0, 0 }; ///< a point of the plane
  /// SlabThickness > 0 on a 3D field: the warning that it is ignored.
  std::string Ignored;
};

/// The slab of input (see the file's description) for thickness > 0, in
/// out, with what was done in info; the vectors are those select picks on
/// each leaf of input, under the same name, the active vectors of out's
/// leaves (pick them with SlabSelector). A 3D input: out is null and
/// info.Ignored says so. Returns an error ("" none): a field neither 3D nor
/// planar (a curved surface), a composite mixing 3D and planar leaves or
/// leaves of different planes, an AMR composite, only lines or vertices.
std::string MakeSlab(vtkDataObject* input, const ArraySelector& select, double thickness,
  vtkSmartPointer<vtkDataObject>& out, SlabInfo& info);

/// The selector of MakeSlab's output: each leaf's active vectors.
ArraySelector SlabSelector();

/// For the error about a field without thickness: what to do instead
/// (SlabThickness for a planar field; surface streamlines or LIC for a
/// curved surface); "" when input has thickness.
std::string FlatFieldAdvice(vtkDataObject* input);

/// The field data of a slab run: "SlabThickness", "SlabNormal",
/// "SlabCenter" (nothing when info is not Used).
void WriteSlab(const SlabInfo& info, vtkDataObject* output);

/// The warning for a seed that sticks out of a thin field: when
/// seedVerticesOutside > 0 and the seed (points, x y z each) is wider than
/// the field's thickness (the slab's when used, else its bounds' thinnest
/// extent), how thin the field is and what to do; "" otherwise.
std::string ThinFieldWarning(const double bounds[6], const std::vector<double>& seedPoints,
  std::int64_t seedVerticesOutside, const SlabInfo& slab);

} // namespace flowvolumes

#endif
