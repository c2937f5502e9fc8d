// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeVectorChoice.h
 * @brief Which vectors the filter follows when none was named, and what it
 * says about a chosen array whose name is not a velocity's.
 *
 * The filter's default selection (SetInputArrayToProcess never called with
 * an array name, or called with an empty one: the constructor's "active
 * vectors, points then cells")
 * takes, among the 3-component numeric point and cell arrays of the input
 * (the union over a composite's leaves), the first by: what the name says
 * (vtkFlowVolumeVectorNames: a velocity, then a neutral name, then another
 * quantity), then the active vectors (points, then cells: today's pick)
 * before any other array, then point before cell data, then array order.
 * So an input whose active vectors are named as a velocity, or whose active
 * vectors have a neutral name and no array is named as a velocity, is
 * followed exactly as before. A selection by name (or by another attribute
 * or association) is followed as given.
 *
 * Either way, when the array followed is named as something else than a
 * velocity (a momentum, normals, ...), a warning names it, what its name
 * says, and the array named as a velocity if the input has one. Private to
 * the module.
 */
#ifndef FlowVolumeVectorChoice_h
#define FlowVolumeVectorChoice_h

#include <string>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkInformation;

namespace flowvolumes
{

struct VectorChoice
{
  /// The filter chooses (its selection is the constructor's default).
  bool Default = false;
  /// Default: the array chosen and its association
  /// (vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS); "" when the input
  /// has no 3-component array (the usual error follows).
  std::string Name;
  int Association = -1;
};

/// The choice for input given the filter's input array information (its
/// array to process 0).
VectorChoice ChooseVectors(vtkDataObject* input, vtkInformation* arrayInformation);

/// The array choice (Default, with a Name) names on a leaf ds, and its
/// association; nullptr when ds lacks it or choice is not Default.
vtkDataArray* SelectChosenVectors(vtkDataSet* ds, const VectorChoice& choice, int& association);

/// The warning about the array followed (its name; arrayInformation as
/// above) when its name says it is not a velocity: what it is, how it was
/// chosen, and the 3-component array of input named as a velocity if any;
/// "" when the name says nothing against it.
std::string VectorNameWarning(
  vtkDataObject* input, vtkInformation* arrayInformation, const std::string& followed);

} // namespace flowvolumes

#endif
