// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMFlowVolumeSeedRadiusDomain
 * @brief The Flow Volume filter's Seed Radius domain: a share of the
 * input's largest extent, or nothing while the input's bounds are unknown.
 *
 * A vtkSMBoundsDomain (XML: FlowVolumeSeedRadiusDomain, with the same
 * attributes, used with mode="scaled_extent") whose default value is left
 * alone while the input has no bounds yet. ParaView's own bounds domain
 * then takes the extent of the uninitialized bounds (1, -1): with a scale
 * factor of 0.05 a radius of -0.1, which the filter refuses. That is what
 * pvpython gives for `FlowVolume(Input=source)` before the source has run.
 * Left alone, the property keeps its XML default 0, which the filter takes
 * as "automatic": the same share of the field's largest extent, computed
 * when it runs (vtkFlowVolumeFilter::SeedRadius).
 */
#ifndef vtkSMFlowVolumeSeedRadiusDomain_h
#define vtkSMFlowVolumeSeedRadiusDomain_h

#include "FlowVolumesParaViewServerManagerModule.h" // for export macro
#include "vtkSMBoundsDomain.h"

class FLOWVOLUMESPARAVIEWSERVERMANAGER_EXPORT vtkSMFlowVolumeSeedRadiusDomain
  : public vtkSMBoundsDomain
{
public:
  static vtkSMFlowVolumeSeedRadiusDomain* New();
  vtkTypeMacro(vtkSMFlowVolumeSeedRadiusDomain, vtkSMBoundsDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * vtkSMBoundsDomain's default when the input's bounds are known; else
   * nothing is set (returns 0) and the property keeps its value.
   */
  int SetDefaultValues(vtkSMProperty* prop, bool useUncheckedValues) override;

protected:
  vtkSMFlowVolumeSeedRadiusDomain() = default;
  ~vtkSMFlowVolumeSeedRadiusDomain() override = default;

private:
  vtkSMFlowVolumeSeedRadiusDomain(const vtkSMFlowVolumeSeedRadiusDomain&) = delete;
  void operator=(const vtkSMFlowVolumeSeedRadiusDomain&) = delete;
};

#endif
