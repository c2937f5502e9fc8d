// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeLODVolume
 * @brief ParaView's LOD volume, drawing the smoke whether or not a colour
 * array is chosen.
 *
 * vtkPVLODVolume draws nothing when its unstructured-grid volume mapper
 * finds no scalars under the representation's colour array (ParaView's
 * guard against volume mappers that crash without one). vtkFlowVolumeMapper
 * reads no scalars: the smoke has one colour. With this prop the Flow Volume
 * representation draws with "Solid Color" (no colour array, so no colour
 * legend), as with any array chosen. Other mappers keep ParaView's guard.
 *
 * @sa vtkFlowVolumeRepresentation vtkFlowVolumeMapper
 */
#ifndef vtkFlowVolumeLODVolume_h
#define vtkFlowVolumeLODVolume_h

#include "FlowVolumesParaViewRepresentationModule.h" // for export macro
#include "vtkPVLODVolume.h"

class FLOWVOLUMESPARAVIEWREPRESENTATION_EXPORT vtkFlowVolumeLODVolume : public vtkPVLODVolume
{
public:
  static vtkFlowVolumeLODVolume* New();
  vtkTypeMacro(vtkFlowVolumeLODVolume, vtkPVLODVolume);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * As vtkPVLODVolume, except that a selected vtkFlowVolumeMapper renders
   * without a scalar array.
   */
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  int RenderVolumetricGeometry(vtkViewport* viewport) override;
  ///@}

  /// True when the selected level of detail is drawn by vtkFlowVolumeMapper.
  bool IsSmoke();

protected:
  vtkFlowVolumeLODVolume() = default;
  ~vtkFlowVolumeLODVolume() override = default;

private:
  vtkFlowVolumeLODVolume(const vtkFlowVolumeLODVolume&) = delete;
  void operator=(const vtkFlowVolumeLODVolume&) = delete;
};

#endif
