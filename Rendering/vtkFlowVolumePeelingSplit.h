// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumePeelingSplit
 * @brief The smoke inside VTK's dual depth peeling of volumes.
 *
 * With translucent geometry in the view, depth peeling and "depth peeling
 * for volumes" on, vtkOpenGLRenderer draws volumes only inside
 * vtkDualDepthPeelingPass: once before the peels (the volume outside the
 * translucent depth range: draw buffers 0 = back accumulation, 1 = front
 * accumulation, both premultiplied, starting empty) and once per peel. The
 * smoke is drawn in that first call only, split per pixel at the nearest
 * translucent depth: the smoke in front of it (its optical depth clipped
 * there, exactly) into the front buffer, the rest into the back buffer,
 * under every translucent layer. With one translucent layer on a ray (a
 * plane widget, a clip plane) that is the exact interleaving; smoke
 * between two translucent layers is drawn under both. The peel calls draw
 * nothing.
 */
#ifndef vtkFlowVolumePeelingSplit_h
#define vtkFlowVolumePeelingSplit_h

#include <vtkNew.h> // for vtkNew

#include <memory> // for std::unique_ptr

class vtkAbstractMapper;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderPass;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class vtkFlowVolumePeelingSplit
{
public:
  vtkFlowVolumePeelingSplit();
  ~vtkFlowVolumePeelingSplit();

  /// Where the volume is being drawn.
  enum Stage
  {
    NotPeeling,   ///< an ordinary render: draw as usual
    OutsidePeels, ///< the peeling's first volume call: draw split
    InsidePeels   ///< a peel or the final alpha-blending call: draw nothing
  };

  /// The stage, from the render passes VTK put in the volume's keys.
  Stage Detect(vtkAbstractMapper* mapper, vtkVolume* volume);

  /**
   * Fills GetFrontDepth() with the nearer of `opaque` and the nearest
   * translucent depth (w x h). False when the shader does not compile.
   */
  bool MakeFrontDepth(vtkOpenGLRenderWindow* renWin, int w, int h, vtkTextureObject* opaque);
  /// The depth MakeFrontDepth() made.
  vtkTextureObject* GetFrontDepth() { return this->FrontDepth; }

  /// Binds and clears layer 0 (front) or 1 (whole); EndLayer() rebinds the peeling's.
  void BeginLayer(vtkOpenGLRenderWindow* renWin, int layer, int w, int h);
  /// Restores the framebuffer bound before BeginLayer().
  void EndLayer(vtkOpenGLRenderWindow* renWin);

  /// Writes back and front parts into the peeling's draw buffers 0 and 1.
  bool Split(vtkOpenGLRenderWindow* renWin, int w, int h);

  /// Frees the textures, framebuffers and shaders.
  void Release(vtkWindow* win);

private:
  vtkOpenGLRenderPass* Pass = nullptr; // the dual depth peeling pass (not owned)
  vtkAbstractMapper* Mapper = nullptr;
  vtkVolume* Volume = nullptr;
  vtkNew<vtkTextureObject> FrontDepth;
  vtkNew<vtkOpenGLFramebufferObject> FrontDepthFBO;
  vtkNew<vtkTextureObject> Layers[2];
  vtkNew<vtkOpenGLFramebufferObject> LayerFBOs[2];
  int Size[2] = { 0, 0 };
  std::unique_ptr<vtkOpenGLQuadHelper> FrontDepthPass;
  std::unique_ptr<vtkOpenGLQuadHelper> SplitPass;
};

#endif
