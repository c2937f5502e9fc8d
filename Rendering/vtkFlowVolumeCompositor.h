// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeCompositor
 * @brief The render targets and passes around vtkFlowVolumeMapper's smoke
 * draw: the copy of the opaque scene's depth, ExpTexture's exponential
 * table, and Exact mode's float accumulation target with its resolve pass.
 *
 * Per render: CopyDepth() blits (and so resolves, when multisampled) the
 * scene's depth into a texture of the same depth format, which the smoke
 * shaders read to clip the smoke per pixel. In Exact mode the smoke is drawn
 * between BeginAccumulation() and EndAccumulation() into a 32-bit float
 * target (g, the optical depth over tau, summed additively), and Resolve()
 * composites C (1 - exp(-tau g)) over the scene once. The targets are reallocated only
 * when the viewport's size (or the depth format) changes.
 */
#ifndef vtkFlowVolumeCompositor_h
#define vtkFlowVolumeCompositor_h

#include <vtkNew.h> // for vtkNew

#include <memory> // for std::unique_ptr

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkFlowVolumeCompositor
{
public:
  vtkFlowVolumeCompositor();
  ~vtkFlowVolumeCompositor();

  /// ExpTexture's table holds 1 - exp(-x) for x in [0, ExpTableMax].
  static constexpr float ExpTableMax = 16.0f;
  /// The number of entries of ExpTexture's table.
  static constexpr int ExpTableSize = 4096;

  /**
   * Copies the depth of the viewport (x0, y0, w, h) of the read framebuffer
   * into GetDepth(). False when the blit failed (a GL error).
   */
  bool CopyDepth(vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h);
  /// The scene's depth copied by CopyDepth() (w x h, nearest filtering).
  vtkTextureObject* GetDepth() { return this->ClipDepth ? this->ClipDepth : this->Depth; }
  /// The scene's depth copied by CopyDepth(), whatever SetClipDepth() says.
  vtkTextureObject* GetSceneDepth() { return this->Depth; }
  /// A depth texture GetDepth() returns instead of the scene's (nullptr: none, the default).
  void SetClipDepth(vtkTextureObject* depth) { this->ClipDepth = depth; }

  /// ExpTexture's 1D table of 1 - exp(-x), created on first use.
  vtkTextureObject* ReadyExpTable(vtkOpenGLRenderWindow* renWin);
  /// The table ReadyExpTable() created.
  vtkTextureObject* GetExpTable() { return this->ExpTable; }

  /**
   * Binds the w x h float accumulation target (cleared to 0), its viewport
   * and additive blending; EndAccumulation() restores the framebuffer
   * bindings.
   */
  void BeginAccumulation(vtkOpenGLRenderWindow* renWin, int w, int h);
  void EndAccumulation(vtkOpenGLRenderWindow* renWin);

  /**
   * Composites smokeColor (1 - exp(-tau g)) of the accumulated g (the
   * optical depth over tau) over the viewport (x0, y0, w, h). False (nothing changed) when the
   * resolve shader cannot be compiled.
   */
  bool Resolve(vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h,
    const double smokeColor[3], float tau);

  /// Frees the targets, the table and the resolve pass.
  void Release(vtkWindow* win);

private:
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkOpenGLFramebufferObject> DepthFBO;
  vtkTextureObject* ClipDepth = nullptr; // not owned
  int DepthFormat = -1;
  int DepthSize[2] = { 0, 0 };
  vtkNew<vtkTextureObject> ExpTable;
  vtkNew<vtkTextureObject> Accumulation;
  vtkNew<vtkOpenGLFramebufferObject> AccumulationFBO;
  int AccumulationSize[2] = { 0, 0 };
  std::unique_ptr<vtkOpenGLQuadHelper> ResolvePass;
};

#endif
