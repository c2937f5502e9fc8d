// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeTranslucentProps
 * @brief The translucent geometry of a renderer, drawn again by
 * vtkFlowVolumeMapper outside VTK's depth peeling of volumes.
 *
 * Outside the dual depth peeling of volumes (depth peeling off: VTK's
 * order-independent translucency pass; or depth peeling on with "depth
 * peeling for volumes" off), VTK draws volumes after the translucent
 * geometry, and the depth buffer then holds the opaque depth only. To
 * composite the smoke with that geometry by depth, the mapper draws the
 * translucent props again into its own targets: once for their nearest
 * depth, once for their colour and coverage (see vtkFlowVolumePeelingSplit).
 *
 * The props are every visible prop of the renderer but volumes whose
 * HasTranslucentPolygonalGeometry() is true: actors, assemblies, ParaView's
 * LOD actors and widget representations (vtkProp, not vtkProp3D), which
 * VTK's translucent passes draw too, taken far to near by their bounding
 * boxes' centres along the view direction (props without bounds last).
 * Drawing them is what VTK's vtkTranslucentPass does
 * (RenderTranslucentPolygonalGeometry on each); for
 * the depth, vtkOpenGLActor::GLDepthMaskOverride() = 1 is set in the keys
 * the props render with (as vtkDualDepthPeelingPass sets it to -1) and put
 * back as it was after. A prop without keys gets an empty vtkInformation
 * first, as VTK's passes give it (they already have, by then, since they
 * drew it in the same frame); nothing else about the props changes (they
 * are not Modified()).
 */
#ifndef vtkFlowVolumeTranslucentProps_h
#define vtkFlowVolumeTranslucentProps_h

#include <vector> // for std::vector

class vtkInformation;
class vtkProp;
class vtkRenderer;
class vtkVolume;

class vtkFlowVolumeTranslucentProps
{
public:
  /**
   * Finds the props of `ren` to draw again (see the class description):
   * true when there is any. None while a hardware selector is active.
   */
  bool Collect(vtkRenderer* ren, vtkVolume* volume);

  /// The props Collect() found (valid until the props change).
  int GetNumberOfProps() const { return static_cast<int>(this->Props.size()); }

  /**
   * Draws the translucent geometry of the props Collect() found into the
   * bound framebuffer with the current GL state. `writeDepth`: with depth
   * writes on (the keys' GLDepthMaskOverride set to 1 meanwhile); otherwise
   * as VTK draws translucent geometry (depth writes off).
   */
  void Render(vtkRenderer* ren, bool writeDepth);

private:
  std::vector<vtkProp*> Props; // not owned; the renderer's
  // The keys the props (and the actors inside them) render with, and what
  // GLDepthMaskOverride was in each.
  struct Key
  {
    vtkInformation* Info;
    bool Had;
    int Value;
  };
  std::vector<Key> Keys;
  void CollectKeys();
};

#endif
