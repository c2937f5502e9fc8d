// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumePeelingSplit
 * @brief The smoke split at the nearest translucent depth, so that it is
 * composited with translucent geometry by depth: inside VTK's dual depth
 * peeling of volumes, and outside it.
 *
 * Inside the peeling (translucent geometry in the view, depth peeling and
 * "depth peeling for volumes" on: ParaView's default), vtkOpenGLRenderer
 * draws volumes only inside vtkDualDepthPeelingPass: once before the peels
 * (the volume outside the translucent depth range: draw buffers 0 = back
 * accumulation, 1 = front accumulation, both premultiplied, starting empty)
 * and once per peel. The smoke is drawn in that first call only, split per
 * pixel at the nearest translucent depth (the pass's inner depths): the
 * smoke in front of it (its optical depth clipped there, exactly) into the
 * front buffer, the rest into the back buffer, under every translucent
 * layer. The peel calls draw nothing.
 *
 * Outside it (depth peeling off: VTK's order-independent translucency
 * pass; or depth peeling on and "depth peeling for volumes" off), VTK draws
 * volumes after the translucent geometry: the frame holds T over B (T the
 * translucent layers, B the opaque scene) and the depth buffer the opaque
 * depth only. When the renderer shows translucent props
 * (vtkFlowVolumeTranslucentProps), they are drawn again into the split's
 * own targets: their nearest depth (depth writes on, over the opaque depth:
 * the split depth, min(opaque, nearest translucent)), then, after the smoke,
 * their colour and coverage T over nothing (VTK's blending for translucent
 * geometry, depth-tested against the opaque depth). The smoke, drawn in
 * front of the split depth (F) and whole (W = F over the rest R) into float
 * layers, is composited into the frame as F over (T over (R over B)),
 * without reading the frame or dividing by 1 - T.a (see
 * glsl/vtkFlowVolumeInterleaveFS.glsl).
 *
 * With one translucent layer on a ray (a plane widget, a clip plane) both
 * are the exact interleaving; smoke between two translucent layers is drawn
 * under both. Outside the peeling, with two or more translucent layers
 * overlapping on a pixel, T is the props' layers blended far to near in the
 * order of their bounding boxes' centres, which is VTK's peeled result for
 * layers in that order but not VTK's order-independent (weighted average)
 * one: there the result differs by (W.a - F.a) times the difference of the
 * two T colours (smoke behind the nearest layer only).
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

#include "vtkFlowVolumeTranslucentProps.h" // for vtkFlowVolumeTranslucentProps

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
class vtkShaderProgram;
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
    NotPeeling,      ///< an ordinary render, no translucent props: draw as usual
    OutsidePeels,    ///< the peeling's first volume call: draw split
    InsidePeels,     ///< a peel or the final alpha-blending call: draw nothing
    Unrecognised,    ///< the pass's code is not VTK 9.2's: draw whole, behind (once a frame)
    AfterTranslucent ///< no peeling of volumes, translucent props drawn: draw split, interleave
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
   * Outside the peeling: AfterTranslucent when `ren` shows translucent
   * props (and no hardware selector is active), NotPeeling otherwise.
   */
  Stage Detect(vtkAbstractMapper* mapper, vtkRenderer* ren, vtkVolume* volume);

  /**
   * Draws the smoke split (stage OutsidePeels, Unrecognised or
   * AfterTranslucent): `drawSmoke` draws it into the bound framebuffer at
   * (0, 0, w, h), clipped where `compositor`'s clip depth says (its scene
   * depth must hold the opaque depth of the viewport). Inside the peeling
   * the result goes to the peeling's buffers (the viewport is the
   * renderer's size at (0, 0)); AfterTranslucent composites it into the
   * bound framebuffer's viewport (x0, y0, w, h). Returns an error text,
   * empty when drawn.
   */
  std::string Draw(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren,
    vtkFlowVolumeCompositor& compositor, Stage stage, int x0, int y0, int w, int h,
    const std::function<void()>& drawSmoke);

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

  /**
   * AfterTranslucent: fills GetFrontDepth() with the opaque depth, then
   * draws the translucent props' depth into it. False when the shader does
   * not compile.
   */
  bool MakeTranslucentDepth(
    vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, int w, int h, vtkTextureObject* opaque);
  /// AfterTranslucent: the translucent props' T over nothing, depth-tested against `opaque`.
  void MakeTranslucentColor(
    vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, int w, int h, vtkTextureObject* opaque);
  /// AfterTranslucent: the layers composited into the frame at (x0, y0, w, h).
  bool Interleave(vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h);
  /// Binds a quad pass's program (created on first use); nullptr when it does not compile.
  /**
   * Into FrontDepth (w x h, colour and blending off, depth always written):
   * the full-screen `pass` (its `program` ready, reading `opaque` as
   * "opaqueDepth"), then `then` (optional) in the same state.
   */
  void DrawFrontDepth(vtkOpenGLRenderWindow* renWin, vtkOpenGLQuadHelper& pass,
    vtkShaderProgram* program, vtkTextureObject* opaque, int w, int h,
    const std::function<void()>& then);
  static vtkShaderProgram* ReadyPass(
    vtkOpenGLRenderWindow* renWin, std::unique_ptr<vtkOpenGLQuadHelper>& pass, const char* fs);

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
  // Outside the peeling: the translucent props, their colour target, the
  // passes copying the opaque depth and compositing.
  vtkFlowVolumeTranslucentProps Translucent;
  vtkNew<vtkTextureObject> TranslucentColor;
  vtkNew<vtkOpenGLFramebufferObject> TranslucentFBO;
  std::unique_ptr<vtkOpenGLQuadHelper> CopyDepthPass;
  std::unique_ptr<vtkOpenGLQuadHelper> InterleavePass;
  bool WarnedUnrecognised = false;
  // Frames of the observed renderer (its StartEvent), for Unrecognised.
  vtkNew<vtkCallbackCommand> FrameCounter;
  vtkRenderer* Observed = nullptr; // not owned; cleared by its DeleteEvent
  unsigned long Frame = 0;
  unsigned long DrawnFrame = ~0UL;
  void Observe(vtkRenderer* ren);
};

#endif
