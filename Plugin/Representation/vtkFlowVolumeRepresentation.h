// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeRepresentation
 * @brief ParaView's "Flow Volume" representation: an unstructured-grid volume
 * representation whose mapper is always vtkFlowVolumeMapper.
 *
 * ParaView chooses unstructured-grid volume mappers by name in C++, so this
 * subclass registers vtkFlowVolumeMapper and keeps it active whatever mapper
 * the proxy asks for. The smoke properties are forwarded to the mapper. With
 * a non-zero PuffSpeed the puff phase follows the view's (animation) time:
 * phase = PuffPhase + PuffSpeed x time, set at each render without
 * re-executing any filter.
 *
 * @sa vtkFlowVolumeMapper vtkUnstructuredGridVolumeRepresentation
 */
#ifndef vtkFlowVolumeRepresentation_h
#define vtkFlowVolumeRepresentation_h

#include "FlowVolumesParaViewRepresentationModule.h" // for export macro
#include "vtkUnstructuredGridVolumeRepresentation.h"

class vtkFlowVolumeMapper;

class FLOWVOLUMESPARAVIEWREPRESENTATION_EXPORT vtkFlowVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkFlowVolumeRepresentation* New();
  vtkTypeMacro(vtkFlowVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Always keeps vtkFlowVolumeMapper active (ParaView's XML default asks
   * for "Projected tetra").
   */
  void SetActiveVolumeMapper(const char*) override;

  ///@{
  /**
   * Forwarded to vtkFlowVolumeMapper (see there for meanings and defaults).
   */
  void SetSmokeColor(double r, double g, double b);
  void SetTau(double tau);
  void SetCompositeMode(int mode);
  void SetCompressible(int on);
  void SetPuffs(int on);
  void SetPuffPeriod(double period);
  void SetPuffDutyCycle(double duty);
  void SetSuspendWhileInteracting(int on);
  ///@}

  ///@{
  /**
   * Puff phase (layers) at time 0, and how many layers it advances per unit
   * of the view's time. Defaults: 0 and 0 (still puffs).
   */
  void SetPuffPhase(double phase);
  vtkGetMacro(PuffPhase, double);
  void SetPuffSpeed(double speed);
  vtkGetMacro(PuffSpeed, double);
  ///@}

  vtkFlowVolumeMapper* GetFlowVolumeMapper();

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkFlowVolumeRepresentation();
  ~vtkFlowVolumeRepresentation() override;

  void UpdateMapperParameters() override;

  vtkFlowVolumeMapper* FlowMapper;
  double PuffPhase = 0.0;
  double PuffSpeed = 0.0;
  bool PhaseOverflowWarned = false;

private:
  vtkFlowVolumeRepresentation(const vtkFlowVolumeRepresentation&) = delete;
  void operator=(const vtkFlowVolumeRepresentation&) = delete;
};

#endif
