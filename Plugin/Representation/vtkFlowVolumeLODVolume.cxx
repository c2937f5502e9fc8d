// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeLODVolume.h"

#include "vtkFlowVolumeMapper.h"

#include <vtkLODProp3D.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkFlowVolumeLODVolume);

//------------------------------------------------------------------------------
bool vtkFlowVolumeLODVolume::IsSmoke()
{
  const int id = this->LODProp->GetSelectedLODID();
  return id >= 0 && vtkFlowVolumeMapper::SafeDownCast(this->LODProp->GetLODMapper(id));
}

//------------------------------------------------------------------------------
int vtkFlowVolumeLODVolume::RenderOpaqueGeometry(vtkViewport* viewport)
{
  if (!this->IsSmoke())
  {
    return this->Superclass::RenderOpaqueGeometry(viewport);
  }
  const int drawn = this->LODProp->RenderOpaqueGeometry(viewport);
  this->EstimatedRenderTime = this->LODProp->GetEstimatedRenderTime();
  return drawn;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeLODVolume::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  if (!this->IsSmoke())
  {
    return this->Superclass::RenderTranslucentPolygonalGeometry(viewport);
  }
  const int drawn = this->LODProp->RenderTranslucentPolygonalGeometry(viewport);
  this->EstimatedRenderTime = this->LODProp->GetEstimatedRenderTime();
  return drawn;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeLODVolume::RenderVolumetricGeometry(vtkViewport* viewport)
{
  if (!this->IsSmoke())
  {
    return this->Superclass::RenderVolumetricGeometry(viewport);
  }
  const int drawn = this->LODProp->RenderVolumetricGeometry(viewport);
  this->EstimatedRenderTime = this->LODProp->GetEstimatedRenderTime();
  return drawn;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeLODVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IsSmoke: " << (this->IsSmoke() ? "yes" : "no") << "\n";
}
