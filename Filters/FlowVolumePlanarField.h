// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumePlanarField.h
 * @brief Whether a field is 3D, planar (all points in one plane, whatever
 * its orientation) or neither (a curved surface, lines), and its plane.
 *
 * An image or rectilinear grid is planar when exactly one axis has one
 * point (its normal: the cross product of the other two axes' directions);
 * a point set (polydata, structured or unstructured grid) when its cells
 * are at most 2D, some are 2D, and every point lies within 1e-5 of (its
 * size + the distance of its centre from the origin) of the plane through
 * its mean point normal to its 2D cells' area-weighted normal. A composite
 * is planar when every non-empty leaf is, in one plane. Used by
 * SlabThickness (FlowVolumeSlab.h) and by the error about a field without
 * thickness. Private to the module.
 */
#ifndef FlowVolumePlanarField_h
#define FlowVolumePlanarField_h

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkInformation.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkDataObject;

namespace flowvolumes
{
namespace planar
{

/// The plane of a leaf: planar (normal N, point C), 3D, or neither (Why;
/// Curved: 2D cells off one plane).
struct Plane
{
  bool Planar = false;
  bool ThreeD = false;
  bool Curved = false;
  double N[3] = { 0, 0, 0 };
  double C[3] = { 0, 0, 0 };
  double Tolerance = 0; ///< distance from the plane still in it
  std::string Why;
};

/// The plane of one leaf.
Plane PlaneOf(vtkDataSet* ds);

/// The planes of input's leaves, agreed: the common plane (Planar), 3D
/// (ThreeD: every leaf is), or why neither (Why, Curved).
Plane CommonPlane(vtkDataObject* input);

/// "(x, y, z)" for messages.
std::string Vec(const double v[3]);

/// Calls f(ds, index, name) on every leaf with points and cells.
template <typename F>
void ForEachLeaf(vtkDataObject* input, F&& f)
{
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    int index = 0;
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (ds && ds->GetNumberOfPoints() > 0 && ds->GetNumberOfCells() > 0)
      {
        const char* name =
          it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME())
          ? it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME())
          : nullptr;
        f(ds, index, name);
      }
      ++index;
    }
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    if (ds->GetNumberOfPoints() > 0 && ds->GetNumberOfCells() > 0)
    {
      f(ds, 0, nullptr);
    }
  }
}

} // namespace planar
} // namespace flowvolumes

#endif
