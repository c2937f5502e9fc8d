// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMFlowVolumeVectorsDomain
 * @brief The arrays of the Flow Volume filter's Vectors property, whose
 * default is a velocity.
 *
 * A vtkSMArrayListDomain (XML: FlowVolumeVectorsDomain, with the same
 * attributes) whose default value prefers, among the arrays of the list,
 * one whose name says it is a velocity, then one whose name says nothing
 * either way, then the others (what a name says: vtkFlowVolumeVectorNames,
 * the rule the filter itself uses when no array is named). Among arrays of
 * the same kind it keeps vtkSMArrayListDomain's pick (the XML default if in
 * the list, else the active vectors, else the first) before the others,
 * then the list's order (point arrays first, by name). So a PLOT3D input
 * offering Momentum (its active vectors) and Velocity starts on Velocity,
 * and a surface with Normals and another 3-component array starts on the
 * other. ParaView's vtkSMArrayListDomain has no hint that prefers names.
 */
#ifndef vtkSMFlowVolumeVectorsDomain_h
#define vtkSMFlowVolumeVectorsDomain_h

#include "FlowVolumesParaViewServerManagerModule.h" // for export macro
#include "vtkSMArrayListDomain.h"

class FLOWVOLUMESPARAVIEWSERVERMANAGER_EXPORT vtkSMFlowVolumeVectorsDomain
  : public vtkSMArrayListDomain
{
public:
  static vtkSMFlowVolumeVectorsDomain* New();
  vtkTypeMacro(vtkSMFlowVolumeVectorsDomain, vtkSMArrayListDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * vtkSMArrayListDomain's default, replaced by an array of the list whose
   * name is of a preferred kind (see the class description). Returns 1 if
   * the property was set.
   */
  int SetDefaultValues(vtkSMProperty* prop, bool useUncheckedValues) override;

protected:
  vtkSMFlowVolumeVectorsDomain() = default;
  ~vtkSMFlowVolumeVectorsDomain() override = default;

private:
  vtkSMFlowVolumeVectorsDomain(const vtkSMFlowVolumeVectorsDomain&) = delete;
  void operator=(const vtkSMFlowVolumeVectorsDomain&) = delete;
};

#endif
