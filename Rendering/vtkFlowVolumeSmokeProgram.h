// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeSmokeProgram
 * @brief The smoke shaders of vtkFlowVolumeMapper for one render: the
 * variant of the composite mode, its matrices, uniforms and textures.
 *
 * The three variants (see vtkFlowVolumeMapper's CompositeMode):
 *  - LINEAR_ALPHA: vtkFlowVolumeTetVS/GS/FS, the geometry shader finds the
 *    thick vertex of each tet per view;
 *  - EXP_TEXTURE: vtkFlowVolumeFaceVS/FS, back faces with precomputed
 *    planes, alpha from the exponential table;
 *  - EXACT: vtkFlowVolumeJumpVS/FS, only the faces where tau jumps, their
 *    signed distances summed into the float target.
 * Growing smoke (FV_GROWTH) clips each tet at the growth time: the
 * segment per fragment in LINEAR_ALPHA and EXP_TEXTURE; in EXACT the jump
 * faces in geometry (vtkFlowVolumeFrontVS + vtkFlowVolumeJumpGS instead of
 * vtkFlowVolumeJumpVS), plus a second program (vtkFlowVolumeFrontVS/GS
 * with the jump fragment shader, DrawFronts()) for the fronts inside the
 * tets.
 * Only the samplers a variant uses are declared (FV_CELL_DATA with
 * Compressible or Puffs, FV_EXP_TABLE in ExpTexture): two samplers of
 * different types on one texture unit make draws invalid. Per render:
 * SetView(), Ready(), SetUniforms(), ActivateTextures(), the draw,
 * DeactivateTextures().
 */
#ifndef vtkFlowVolumeSmokeProgram_h
#define vtkFlowVolumeSmokeProgram_h

#include <vtkNew.h> // for vtkNew

#include <string> // for std::string

class vtkFlowVolumeCompositor;
class vtkFlowVolumeMapper;
class vtkFlowVolumeMeshBuffers;
class vtkMatrix4x4;
class vtkOpenGLCamera;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkShaderProgram;
class vtkVolume;

class vtkFlowVolumeSmokeProgram
{
public:
  vtkFlowVolumeSmokeProgram();
  ~vtkFlowVolumeSmokeProgram();

  /**
   * The matrices of this render: the camera's of `ren`, and the volume's
   * model matrix after the upload's `shift` (the points are uploaded
   * relative to it).
   */
  void SetView(vtkRenderer* ren, vtkOpenGLCamera* cam, vtkVolume* vol, const double shift[3]);

  /// Whether the model matrix (SetView()) mirrors, flipping the winding.
  bool IsMirrored() const { return this->Mirrored; }

  /**
   * Compiles (or takes from the shader cache) and binds the variant of the
   * mapper's settings, and sets the vertex array of `mesh` up for it.
   * nullptr when it cannot be compiled.
   */
  vtkShaderProgram* Ready(
    vtkOpenGLRenderWindow* renWin, vtkFlowVolumeMapper* mapper, vtkFlowVolumeMeshBuffers& mesh);

  /**
   * The uniforms of the program Ready() bound: the mapper's settings, tau
   * (the effective one; 1 in Exact mode, where the resolve pass applies
   * it), the viewport's size (w x h) and the view (SetView()).
   */
  void SetUniforms(vtkFlowVolumeMapper* mapper, vtkOpenGLCamera* cam, float tau, int w, int h);

  /**
   * Exact mode with growth, between the jump faces' draw and the end of the
   * accumulation: draws the growth fronts with their own program (the
   * uniforms and textures of SetUniforms() and ActivateTextures()), then
   * makes the program Ready() bound current again for this object (the
   * caller binds it before its next draw). False when it cannot compile.
   */
  bool DrawFronts(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeMapper* mapper, vtkOpenGLCamera* cam,
    vtkFlowVolumeMeshBuffers& mesh, vtkFlowVolumeCompositor& compositor, int w, int h);

  ///@{
  /**
   * Binds the textures the variant reads (face planes or jump faces' tets,
   * the scene's depth, the cell values, the exponential table) to texture
   * units and names them in the uniforms; releases them after the draw.
   */
  void ActivateTextures(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeMapper* mapper,
    vtkFlowVolumeMeshBuffers& mesh, vtkFlowVolumeCompositor& compositor);
  void DeactivateTextures(vtkFlowVolumeMapper* mapper, vtkFlowVolumeMeshBuffers& mesh,
    vtkFlowVolumeCompositor& compositor);
  ///@}

private:
  static std::string Defines(vtkFlowVolumeMapper* mapper);
  static std::string GrowthGeometryShader(const char* source, const std::string& defines);
  void SetModelUniforms(vtkFlowVolumeMapper* mapper, vtkOpenGLCamera* cam);

  vtkShaderProgram* Program = nullptr; // the one Ready() bound
  // VTK's key matrices are transposed for the shaders; products of
  // transposes are taken in reverse order.
  vtkMatrix4x4* ViewToDisplay = nullptr; // the camera's
  vtkNew<vtkMatrix4x4> Model;            // model (with the upload shift) to world, not transposed
  vtkNew<vtkMatrix4x4> ModelToWorld;
  vtkNew<vtkMatrix4x4> ModelToView;
  vtkNew<vtkMatrix4x4> ModelToDisplay;
  vtkNew<vtkMatrix4x4> DisplayToView;
  vtkNew<vtkMatrix4x4> DisplayToModel;
  vtkNew<vtkMatrix4x4> ViewToModel; // LinearAlpha's growth clip
  bool Mirrored = false;
};

#endif
