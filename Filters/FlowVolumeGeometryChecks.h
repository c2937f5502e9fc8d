// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeGeometryChecks.h
 * @brief The geometry checks of a leaf dataset: a flow volume needs a 3D
 * field (images: finite, invertible geometry of more than one point per
 * axis; rectilinear grids: enough finite, strictly increasing coordinates;
 * point sets: some 3D cell and finite points not all in one plane). Private
 * to the module.
 */
#ifndef FlowVolumeGeometryChecks_h
#define FlowVolumeGeometryChecks_h

#include <string>

class vtkDataSet;
class vtkImageData;

namespace flowvolumes
{
namespace datasetfield
{

/// Image data: 3D, finite, invertible geometry; else false and why. flat:
/// the problem is a missing thickness (a composite skips such a block).
bool CheckImage(vtkImageData* img, std::string& why, bool& flat);

/// ds (image, rectilinear grid or point set) is 3D with a finite geometry;
/// else false, why, and flat as CheckImage.
bool CheckGeometry(vtkDataSet* ds, std::string& why, bool& flat);

/// The error for a field without thickness (flat), why being the cause.
std::string NoThickness(const std::string& why);

} // namespace datasetfield
} // namespace flowvolumes

#endif
