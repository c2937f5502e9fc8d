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
 *
 * The pass does not publish its stage: it is read from the shader code the
 * pass gives a volume mapper (VTK 9.2's wording, see Classify()). Code that
 * is not recognised (another VTK version) falls back to drawing the whole
 * smoke once per frame, in the first volume call, into the back buffer
 * (under every translucent layer), with one warning naming the cause; the
 * peel calls of that frame draw nothing.
 */
#ifndef vtkFlowVolumePeelingSplit_h
#define vtkFlowVolumePeelingSplit_h

#include "FlowVolumesRenderingModule.h" // for export macro

#include <vtkNew.h> // for vtkNew

#include <functional> // for std::function
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string

class vtkAbstractMapper;
class vtkCallbackCommand;
class vtkFlowVolumeCompositor;
class vtkObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderPass;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class FLOWVOLUMESRENDERING_EXPORT vtkFlowVolumePeelingSplit
{
public:
  vtkFlowVolumePeelingSplit();
  ~vtkFlowVolumePeelingSplit();

  /// Where the volume is being drawn.
  enum Stage
  {
    NotPeeling,   ///< an ordinary render: draw as usual
    OutsidePeels, ///< the peeling's first volume call: draw split
    InsidePeels,  ///< a peel or the final alpha-blending call: draw nothing
    Unrecognised  ///< the pass's code is not VTK 9.2's: draw whole, behind (once a frame)
  };

  /**
   * The stage a volume call of the dual depth peeling pass is in, from the
   * fragment code the pass substitutes for "//VTK::DepthPeeling::Dec"
   * (VTK 9.2: the first volume call declares innerDepthTex and no
   * lastFrontColorTex, a peel both, the final blending neither).
   */
  static Stage Classify(const std::string& fragmentCode);

  /**
   * The stage of this call, from the render passes VTK put in the volume's
   * keys. Unrecognised is returned for the first call of each frame of
   * `ren` only (InsidePeels for the others), with one warning on `mapper`.
   */
  Stage Detect(vtkAbstractMapper* mapper, vtkRenderer* ren, vtkVolume* volume);

  /**
   * Draws the smoke inside the peeling (stage OutsidePeels or Unrecognised):
   * `drawSmoke` draws it into the bound framebuffer at (0, 0, w, h), clipped
   * where `compositor`'s clip depth says. Returns an error text, empty when
   * drawn.
   */
  std::string Draw(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeCompositor& compositor, Stage stage,
    int w, int h, const std::function<void()>& drawSmoke);

  /**
   * Outside the peeling, the smoke is composited after translucent
   * geometry: warns once (on `mapper`) while `ren` shows any.
   */
  void WarnIfTranslucent(vtkObject* mapper, vtkRenderer* ren, vtkVolume* volume);

  /// Frees the textures, framebuffers and shaders; stops counting frames.
  void Release(vtkWindow* win);

private:
  /**
   * Fills GetFrontDepth() with the nearer of `opaque` and the nearest
   * translucent depth (w x h); with `opaque` null, only allocates the
   * textures. False when the shader does not compile.
   */
  bool MakeFrontDepth(vtkOpenGLRenderWindow* renWin, int w, int h, vtkTextureObject* opaque);
  /// Binds and clears layer 0 (front) or 1 (whole); EndLayer() rebinds the peeling's.
  void BeginLayer(vtkOpenGLRenderWindow* renWin, int layer, int w, int h);
  /// Restores the framebuffer bound before BeginLayer().
  void EndLayer(vtkOpenGLRenderWindow* renWin);

  /// Writes back and front parts into the peeling's draw buffers 0 and 1.
  bool Split(vtkOpenGLRenderWindow* renWin, int w, int h);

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
  bool WarnedTranslucent = false;
  bool WarnedUnrecognised = false;
  // Frames of the observed renderer (its StartEvent), for Unrecognised.
  vtkNew<vtkCallbackCommand> FrameCounter;
  vtkRenderer* Observed = nullptr; // not owned; cleared by its DeleteEvent
  unsigned long Frame = 0;
  unsigned long DrawnFrame = ~0UL;
  void Observe(vtkRenderer* ren);
};

#endif
