// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeTranslucentProps.h"

#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkOpenGLActor.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <algorithm>
#include <utility>

//------------------------------------------------------------------------------
bool vtkFlowVolumeTranslucentProps::Collect(vtkRenderer* ren, vtkVolume* volume)
{
  this->Props.clear();
  if (ren->GetSelector())
  {
    return false; // a selection render draws no translucency
  }
  // Far to near along the view direction (bounding-box centres): VTK's
  // peeling composites separate layers sorted; props without bounds last.
  std::vector<std::pair<double, vtkProp*>> found;
  vtkCamera* cam = ren->GetActiveCamera();
  double eye[3], dir[3];
  cam->GetPosition(eye);
  cam->GetDirectionOfProjection(dir);
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* p = props->GetNextProp(it))
  {
    if (p == volume || vtkVolume::SafeDownCast(p) || !p->GetVisibility() ||
      !p->HasTranslucentPolygonalGeometry())
    {
      continue;
    }
    double distance = -VTK_DOUBLE_MAX;
    const double* b = p->GetBounds();
    if (b && b[0] <= b[1])
    {
      distance = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        distance += ((b[2 * k] + b[2 * k + 1]) / 2 - eye[k]) * dir[k];
      }
    }
    found.emplace_back(distance, p);
  }
  std::stable_sort(found.begin(), found.end(),
    [](const std::pair<double, vtkProp*>& a, const std::pair<double, vtkProp*>& b)
    { return a.first > b.first; });
  for (const auto& f : found)
  {
    this->Props.push_back(f.second);
  }
  return !this->Props.empty();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTranslucentProps::CollectKeys()
{
  // The keys each prop renders with: its own (assemblies, LOD actors and
  // most widget representations hand them to the actors inside), and those
  // of the actors inside it that have their own.
  this->Keys.clear();
  auto add = [this](vtkInformation* info)
  {
    if (info &&
      std::none_of(
        this->Keys.begin(), this->Keys.end(), [info](const Key& k) { return k.Info == info; }))
    {
      const bool had = info->Has(vtkOpenGLActor::GLDepthMaskOverride()) != 0;
      this->Keys.push_back(
        { info, had, had ? info->Get(vtkOpenGLActor::GLDepthMaskOverride()) : 0 });
    }
  };
  vtkNew<vtkPropCollection> actors;
  for (vtkProp* p : this->Props)
  {
    if (!p->GetPropertyKeys())
    {
      // VTK's translucent passes give every prop keys the same way.
      vtkNew<vtkInformation> info;
      p->SetPropertyKeys(info);
    }
    add(p->GetPropertyKeys());
    actors->RemoveAllItems();
    p->GetActors(actors);
    actors->InitTraversal();
    while (vtkProp* a = actors->GetNextProp())
    {
      add(a->GetPropertyKeys());
    }
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTranslucentProps::Render(vtkRenderer* ren, bool writeDepth)
{
  if (writeDepth)
  {
    this->CollectKeys();
    for (const Key& k : this->Keys)
    {
      k.Info->Set(vtkOpenGLActor::GLDepthMaskOverride(), 1);
    }
  }
  for (vtkProp* p : this->Props)
  {
    p->RenderTranslucentPolygonalGeometry(ren);
  }
  if (writeDepth)
  {
    for (const Key& k : this->Keys)
    {
      if (k.Had)
      {
        k.Info->Set(vtkOpenGLActor::GLDepthMaskOverride(), k.Value);
      }
      else
      {
        k.Info->Remove(vtkOpenGLActor::GLDepthMaskOverride());
      }
    }
    this->Keys.clear();
  }
}
