// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeRepresentation.h"

#include <algorithm>
#include <cmath>

#include "vtkFlowVolumeLODVolume.h"
#include "vtkFlowVolumeMapper.h"

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPVLODVolume.h>
#include <vtkPVRenderView.h>
#include <vtkPVView.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProjectedTetrahedraMapper.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolumeRepresentationPreprocessor.h>

vtkStandardNewMacro(vtkFlowVolumeRepresentation);

namespace
{
const char* const MapperName = "Flow Volume";
}

//------------------------------------------------------------------------------
vtkFlowVolumeRepresentation::vtkFlowVolumeRepresentation()
  : FlowMapper(vtkFlowVolumeMapper::New())
{
  // A prop that draws the smoke without a colour array, as the superclasses
  // set up theirs (vtkVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation).
  vtkNew<vtkFlowVolumeLODVolume> actor;
  actor->SetProperty(this->Property);
  actor->SetMapper(this->DefaultMapper);
  actor->SetLODMapper(this->LODMapper);
  this->Actor = actor;
  this->FlowMapper->SetSmokeColor(1.0, 0.6, 0.2);
  this->FlowMapper->SetTau(1.0);
  this->AddVolumeMapper(MapperName, this->FlowMapper);
  this->Superclass::SetActiveVolumeMapper(MapperName);
}

//------------------------------------------------------------------------------
vtkFlowVolumeRepresentation::~vtkFlowVolumeRepresentation()
{
  this->FlowMapper->Delete();
}

//------------------------------------------------------------------------------
vtkFlowVolumeMapper* vtkFlowVolumeRepresentation::GetFlowVolumeMapper()
{
  return this->FlowMapper;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetActiveVolumeMapper(const char*)
{
  this->Superclass::SetActiveVolumeMapper(MapperName);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  this->Actor->SetMapper(this->FlowMapper);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::Update()
{
  const int port = this->GetNumberOfOutputPorts() > 0 ? 0 : -1;
  const int ok = this->GetExecutive()->Update(port);
  if (!ok)
  {
    // RequestData did not run: what was prepared is the last good data.
    this->ShowNothing();
    // The executive says "updated" (UpdateDataEvent) only after RequestData.
    // The representation proxy waits for it before it forwards the next
    // MarkModified: without it no later change would update this
    // representation again.
    this->InvokeEvent(vtkCommand::UpdateDataEvent);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::ShowNothing()
{
  vtkMath::UninitializeBounds(this->DataBounds);
  this->Preprocessor->RemoveAllInputs();
  vtkNew<vtkUnstructuredGrid> empty;
  this->Preprocessor->SetInputData(0, empty);
  this->Preprocessor->Update();
}

#define FV_FORWARD(name, type)                                                                     \
  void vtkFlowVolumeRepresentation::Set##name(type value)                                          \
  {                                                                                                \
    this->FlowMapper->Set##name(value);                                                            \
    this->Modified();                                                                              \
  }
FV_FORWARD(CompositeMode, int)
FV_FORWARD(Compressible, int)
FV_FORWARD(Puffs, int)
FV_FORWARD(PuffPeriod, double)
FV_FORWARD(PuffDutyCycle, double)
FV_FORWARD(SuspendWhileInteracting, int)
#undef FV_FORWARD

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetGrowSmoke(int on)
{
  this->FlowMapper->SetGrowth(on);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetTau(double tau)
{
  if (!(tau >= 0.0) || std::isinf(tau))
  {
    vtkErrorMacro("Tau " << tau
                         << " refused: it must be 0 (automatic) or a finite positive "
                            "value; it stays as it was.");
    return;
  }
  this->Tau = tau;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetSeedOpticalDepth(double depth)
{
  if (!(depth > 0.0) || std::isinf(depth))
  {
    vtkErrorMacro("SeedOpticalDepth " << depth
                                      << " refused: it must be finite and above 0; it stays as "
                                         "it was.");
    return;
  }
  this->SeedOpticalDepth = depth;
  this->Modified();
}

//------------------------------------------------------------------------------
double vtkFlowVolumeRepresentation::GetEffectiveTau()
{
  if (this->Tau > 0.0)
  {
    return this->Tau;
  }
  // The seed's size as the filter wrote it; for other grids a tenth of their
  // bounding box.
  double length = 0.0;
  if (auto* ds = vtkDataSet::SafeDownCast(this->GetRenderedDataObject(0)))
  {
    auto* diameter =
      vtkDataArray::SafeDownCast(ds->GetFieldData()->GetAbstractArray("SeedDiameter"));
    if (diameter && diameter->GetNumberOfTuples() > 0)
    {
      length = diameter->GetTuple1(0);
    }
    if (!(length > 0.0) || !std::isfinite(length))
    {
      length = 0.1 * ds->GetLength();
    }
  }
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return 1.0;
  }
  return this->SeedOpticalDepth / length;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetSmokeColor(double r, double g, double b)
{
  this->FlowMapper->SetSmokeColor(r, g, b);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetPuffPhase(double phase)
{
  if (!std::isfinite(phase))
  {
    vtkErrorMacro("PuffPhase " << phase << " refused: it must be finite; it stays as it was.");
    return;
  }
  this->PuffPhase = phase;
  this->FlowMapper->SetPuffPhase(phase);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetPuffSpeed(double speed)
{
  if (!std::isfinite(speed))
  {
    vtkErrorMacro("PuffSpeed " << speed << " refused: it must be finite; it stays as it was.");
    return;
  }
  this->PuffSpeed = speed;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetGrowthStart(double start)
{
  if (!std::isfinite(start))
  {
    vtkErrorMacro("GrowthStart " << start << " refused: it must be finite; it stays as it was.");
    return;
  }
  this->GrowthStart = start;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetGrowthSpeed(double speed)
{
  if (!std::isfinite(speed))
  {
    vtkErrorMacro("GrowthSpeed " << speed << " refused: it must be finite; it stays as it was.");
    return;
  }
  this->GrowthSpeed = speed;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::SetGrowthUnits(int units)
{
  if (units != FRACTION && units != TIME)
  {
    vtkErrorMacro("GrowthUnits " << units
                                 << " refused: it must be 0 (fraction of the largest Time) or 1 "
                                    "(Time units); it stays as it was.");
    return;
  }
  this->GrowthUnits = units;
  this->Modified();
}

//------------------------------------------------------------------------------
double vtkFlowVolumeRepresentation::GetEffectiveGrowthTime()
{
  double t = 0.0;
  if (auto* view = vtkPVView::SafeDownCast(this->GetView()))
  {
    t = view->GetViewTime();
  }
  double g = this->GrowthStart + this->GrowthSpeed * t;
  if (this->GrowthUnits == FRACTION)
  {
    // The largest |Time| of the rendered data (of this rank's part).
    double largest = 0.0;
    auto* ds = vtkDataSet::SafeDownCast(this->GetRenderedDataObject(0));
    const char* name = this->FlowMapper->GetTimeArrayName();
    if (vtkDataArray* time = ds && name ? ds->GetPointData()->GetArray(name) : nullptr)
    {
      const double* r = time->GetRange(0);
      largest = std::max(std::abs(r[0]), std::abs(r[1]));
    }
    g *= std::isfinite(largest) ? largest : 0.0;
  }
  return g;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    const double tau = this->GetEffectiveTau();
    if (std::isfinite(tau))
    {
      this->FlowMapper->SetTau(tau);
    }
    // The smoke grows with the animation: only a uniform changes.
    const double g = this->GetEffectiveGrowthTime();
    if (!std::isnan(g))
    {
      this->FlowMapper->SetGrowthTime(g);
    }
    // The puffs blow with the animation: only a uniform changes.
    double t = 0.0;
    if (auto* view = vtkPVView::SafeDownCast(this->GetView()))
    {
      t = view->GetViewTime();
    }
    const double phase = this->PuffPhase + this->PuffSpeed * t;
    if (std::isfinite(phase))
    {
      this->FlowMapper->SetPuffPhase(phase);
    }
    else if (!this->PhaseOverflowWarned)
    {
      vtkWarningMacro("PuffPhase + PuffSpeed x time ("
        << this->PuffPhase << " + " << this->PuffSpeed << " x " << t
        << ") is not finite: the puffs stand still.");
      this->PhaseOverflowWarned = true;
    }
  }
  const int result = this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // Above the LOD threshold, while the camera moves, the superclass draws
    // its LOD geometry (a decimated surface coloured by its scalars) instead
    // of the volume: garbage in place of smoke. The smoke stays the smoke
    // (vtkFlowVolumeMapper's SuspendWhileInteracting suspends it instead).
    this->Actor->SetEnableLOD(0);
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // The smoke writes no depth, so parallel compositing must blend, not
    // z-test (z-compositing dropped it: a black image on 2 ranks). Blending
    // is what ordered compositing does; one smoke colour composites in any
    // order (the paper's eq. 2), so the data stays where it is: the ranks
    // are ordered by this representation's local bounds, nothing is moved.
    // (Configuration 0 made ParaView 5.11's kd-tree assert; letting it
    // redistribute the data fails in Debian's build.)
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 1);
    double b[6] = { 0, -1, 0, -1, 0, -1 };
    if (auto* ds = vtkDataSet::SafeDownCast(this->GetRenderedDataObject(0)))
    {
      ds->GetBounds(b);
    }
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION, b);
  }
  return result;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tau: " << this->Tau << (this->Tau > 0.0 ? "" : " (automatic)") << "\n";
  os << indent << "SeedOpticalDepth: " << this->SeedOpticalDepth << "\n";
  os << indent << "PuffPhase: " << this->PuffPhase << "\n";
  os << indent << "PuffSpeed: " << this->PuffSpeed << "\n";
  os << indent << "PhaseOverflowWarned: " << (this->PhaseOverflowWarned ? "yes" : "no") << "\n";
  os << indent << "GrowthStart: " << this->GrowthStart << "\n";
  os << indent << "GrowthSpeed: " << this->GrowthSpeed << "\n";
  os << indent
     << "GrowthUnits: " << (this->GrowthUnits == FRACTION ? "Fraction Of Largest Time" : "Time")
     << "\n";
  os << indent << "FlowMapper:\n";
  this->FlowMapper->PrintSelf(os, indent.GetNextIndent());
}
