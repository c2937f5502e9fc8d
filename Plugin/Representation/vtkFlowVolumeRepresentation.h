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
 * re-executing any filter. Growing smoke (GrowSmoke) follows it the same
 * way: the mapper's growth time is (GrowthStart + GrowthSpeed x time),
 * times the data's largest |Time| in the default units.
 *
 * A failed update draws nothing. When the pipeline upstream fails (a filter's
 * RequestData returns 0), VTK's executive does not run this representation's
 * RequestData, and vtkPVDataRepresentation still clears its NeedsUpdate flag:
 * the volume representation would keep delivering the last good data, so the
 * old smoke would stay on screen (true of ParaView's own representations
 * too). Update() therefore checks the executive's answer and, on a failure,
 * replaces the prepared data by an empty grid, on every rank that failed (a
 * parallel filter fails on all ranks alike). The error stays in the output
 * messages; the next successful update draws the new smoke.
 *
 * Interaction draws smoke: ParaView's LOD (a decimated surface above the
 * LOD threshold while the camera moves) is never used; the mapper's
 * SuspendWhileInteracting is the way to skip the smoke while interacting.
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
  void SetCompositeMode(int mode);
  void SetCompressible(int on);
  void SetPuffs(int on);
  void SetPuffPeriod(double period);
  void SetPuffDutyCycle(double duty);
  void SetSuspendWhileInteracting(int on);
  ///@}

  ///@{
  /**
   * The smoke's differential opacity per unit length. 0 (the default):
   * automatic, SeedOpticalDepth across the seed: SeedOpticalDepth divided
   * by the field-data value "SeedDiameter" the filter writes (for other
   * grids, a tenth of the bounding-box diagonal), so the smoke is visible
   * whatever the data's units. Negative, NaN or infinite is refused.
   */
  void SetTau(double tau);
  vtkGetMacro(Tau, double);
  ///@}

  ///@{
  /**
   * With Tau 0: the optical depth across the seed's diameter (> 0; a ray
   * through that much smoke keeps exp(-depth) of the light behind it).
   * Default: 2.
   */
  void SetSeedOpticalDepth(double depth);
  vtkGetMacro(SeedOpticalDepth, double);
  ///@}

  /// The tau given to the mapper at the next render (Tau, or automatic).
  double GetEffectiveTau();

  ///@{
  /**
   * Puff phase (layers) at time 0, and how many layers it advances per unit
   * of the view's time. Defaults: 0 and 0 (still puffs; the ParaView
   * proxy's PuffSpeed default is 10).
   */
  void SetPuffPhase(double phase);
  vtkGetMacro(PuffPhase, double);
  void SetPuffSpeed(double speed);
  vtkGetMacro(PuffSpeed, double);
  ///@}

  ///@{
  /**
   * Growing smoke: the smoke shows the part of the flow volume released at
   * most G = GrowthStart + GrowthSpeed x (view time) before (the point array
   * "Time", absolute). GrowthUnits 0 (FRACTION, the default): G is a
   * fraction of the largest |Time| of the rendered data, so ParaView's
   * default animation (time 0 .. 1) grows the whole flow volume from the
   * seed; 1 (TIME): G is in the Time array's units. Defaults: off, start 0,
   * speed 1, FRACTION. A non-finite start or speed, and other units, are
   * refused with an error (the value stays). Changing the view time only
   * changes a uniform: no filter runs, no geometry is uploaded.
   */
  enum GrowthUnitsType
  {
    FRACTION = 0,
    TIME = 1
  };
  void SetGrowSmoke(int on);
  void SetGrowthStart(double start);
  vtkGetMacro(GrowthStart, double);
  void SetGrowthSpeed(double speed);
  vtkGetMacro(GrowthSpeed, double);
  void SetGrowthUnits(int units);
  vtkGetMacro(GrowthUnits, int);
  ///@}

  /// The growth time given to the mapper at the next render (see GrowSmoke).
  double GetEffectiveGrowthTime();

  /// The mapper that draws the smoke (owned by this representation).
  vtkFlowVolumeMapper* GetFlowVolumeMapper();

  using Superclass::Update;
  /**
   * Updates the pipeline as vtkAlgorithm::Update() does; when that fails
   * (the input's pipeline, or this representation, returned failure), the
   * data to render becomes an empty grid, so a failed run draws nothing
   * instead of the last good result.
   */
  void Update() override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkFlowVolumeRepresentation();
  ~vtkFlowVolumeRepresentation() override;

  void UpdateMapperParameters() override;

  /// The prepared data becomes an empty grid with uninitialized bounds.
  void ShowNothing();

  vtkFlowVolumeMapper* FlowMapper;
  double Tau = 0.0;
  double SeedOpticalDepth = 2.0;
  double PuffPhase = 0.0;
  double PuffSpeed = 0.0;
  bool PhaseOverflowWarned = false;
  double GrowthStart = 0.0;
  double GrowthSpeed = 1.0;
  int GrowthUnits = FRACTION;

private:
  vtkFlowVolumeRepresentation(const vtkFlowVolumeRepresentation&) = delete;
  void operator=(const vtkFlowVolumeRepresentation&) = delete;
};

#endif
