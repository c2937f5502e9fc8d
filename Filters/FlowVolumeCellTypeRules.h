// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCellTypeRules.h
 * @brief What each VTK cell type needs of a cell for the field to sample
 * it: its point count (fixed, least, or one some order of a Lagrange or
 * Bezier cell has) and the attribute arrays its cells read. Private to the
 * module (used by the connectivity checks, FlowVolumeCellChecks).
 */
#ifndef FlowVolumeCellTypeRules_h
#define FlowVolumeCellTypeRules_h

#include <vtkType.h>

#include <string>

class vtkDataArray;
class vtkDataSet;

namespace flowvolumes
{
namespace datasetfield
{

/// The VTKCellType name of type (vtkCellTypes::GetClassNameFromTypeId of
/// VTK 9.2 is off by one from VTK_LAGRANGE_QUADRILATERAL on).
const char* TypeName(int type);

/// "cell c (type n, NAME)", for messages.
std::string CellName(vtkIdType c, int type);

/**
 * What a cell's type needs of its point count and of the attribute arrays
 * its cells read: the HigherOrderDegrees (cell data; 3 components, one
 * tuple per cell, whole degrees >= 1) and RationalWeights (point data; 1
 * component, one tuple per point) that VTK reads without a check. Built
 * once per dataset; read-only after (Fits is called from many threads).
 */
class TypeRules
{
public:
  /// The rules of ds's cells (its point count and attribute arrays).
  explicit TypeRules(vtkDataSet* ds);

  /// A cell c of type with n points can be sampled; else why (when asked).
  bool Fits(vtkIdType c, int type, vtkIdType n, std::string* why) const;

  /// The dataset's point count: point ids must be below it.
  vtkIdType GetNumberOfPoints() const { return this->NumberOfPoints; }

  /// Set *why to text where why is given; false.
  static bool Say(std::string* why, const std::string& text);

private:
  vtkDataArray* Degrees = nullptr;
  std::string DegreesProblem; // non-empty: Degrees cannot be read
  vtkIdType NumberOfPoints = 0;
  std::string WeightsProblem; // non-empty: RationalWeights cannot be read
};

} // namespace datasetfield
} // namespace flowvolumes

#endif
