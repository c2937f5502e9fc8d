// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeMeshBuffers
 * @brief vtkFlowVolumeMapper's geometry on the GPU: the buffers, texture
 * buffers and vertex arrays of one upload, filled from a
 * vtkFlowVolumeTetMesh, and the draw call of each composite mode.
 *
 * What each mode draws (see vtkFlowVolumeMapper):
 *  - LINEAR_ALPHA: the points and 4 vertex ids per tet, drawn as
 *    GL_LINES_ADJACENCY (the geometry shader finds the thick vertex);
 *  - EXP_TEXTURE: the points, 12 face indices per tet (its 4 outward faces,
 *    gl_PrimitiveID / 4 = tet) and 4 face planes per tet (a texture buffer);
 *  - EXACT: only the faces where tau can jump, 3 vertices each, and per face
 *    its two tets (a texture buffer; see vtkFlowVolumeJumpVS.glsl).
 * With cell data (Compressible or Puffs), a texture buffer of 2 values per
 * tet (density scale, layer index). With growing smoke: LINEAR_ALPHA and
 * EXP_TEXTURE, a texture buffer of one time plane per tet (the linear
 * |Time| of the tet: gradient, offset); EXACT, the |Time| of each jump-face
 * vertex (attribute vertexTime), and the points with their |Time| and 4
 * vertex ids per tet, drawn as GL_LINES_ADJACENCY by the growth-front
 * program (DrawFronts()). The host buffers are freed through the
 * mesh's budget as soon as they are uploaded, in the order that keeps the
 * peak at vtkFlowVolumeMapper::EstimateHostBytes.
 */
#ifndef vtkFlowVolumeMeshBuffers_h
#define vtkFlowVolumeMeshBuffers_h

#include <vtkNew.h>  // for vtkNew
#include <vtkType.h> // for vtkIdType

#include <cstddef> // for std::size_t
#include <string>  // for std::string

class vtkFlowVolumeTetMesh;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class vtkFlowVolumeMeshBuffers
{
public:
  vtkFlowVolumeMeshBuffers();
  ~vtkFlowVolumeMeshBuffers();

  ///@{
  /**
   * Uploads the mesh's tets (after vtkFlowVolumeTetMesh::Orient): points
   * and vertex ids, and with `facesAndPlanes` (ExpTexture) the face indices
   * and planes instead of the ids (UploadTets); the jump faces (Exact,
   * UploadJumpFaces; `everyFace` when tau varies per tet); the per-tet cell
   * values (UploadCellValues). On failure `error` holds the message and
   * false is returned. Host allocations may throw std::bad_alloc.
   */
  bool UploadTets(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, bool facesAndPlanes,
    std::string& error);
  bool UploadJumpFaces(
    vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, bool everyFace, std::string& error);
  bool UploadCellValues(
    vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, std::string& error);
  bool UploadTimePlanes(
    vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, std::string& error);
  ///@}

  /**
   * Everything `mode` (a vtkFlowVolumeMapper::CompositeModes) draws, in the
   * order that keeps the host peak at the estimate: the tets or the jump
   * faces, with `cellData` the cell values, with `growth` the time planes
   * (and in Exact mode the tets for the fronts).
   */
  bool UploadMesh(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, int mode,
    bool cellData, bool growth, std::string& error);

  /// Frees everything uploaded (also the vertex arrays' programs).
  void Release(vtkWindow* win);

  /// Forgets the programs the vertex arrays were set up for (after an upload).
  void ForgetPrograms();

  /**
   * Sets the vertex array of `mode` (a vtkFlowVolumeMapper::CompositeModes)
   * up as the vertexMC attribute of `program`, once per program.
   */
  void BindVertices(int mode, vtkShaderProgram* program);
  /// The same for the growth-front program (Exact mode with growth).
  void BindFrontVertices(vtkShaderProgram* program);

  /// Draws the uploaded geometry of `mode` with the bound program.
  void Draw(int mode);
  /// Draws every tet once (lines_adjacency) for the growth-front program.
  void DrawFronts();

  /// Tets uploaded (0 after Release).
  vtkIdType GetNumberOfTets() const { return this->Tets; }

  ///@{
  /// The texture buffers: face planes (ExpTexture), the tets of each jump
  /// face (Exact), the cell values (with cell data).
  vtkTextureObject* GetPlaneTexture() { return this->PlaneTexture; }
  vtkTextureObject* GetJumpTetTexture() { return this->JumpTetTexture; }
  vtkTextureObject* GetCellTexture() { return this->CellTexture; }
  vtkTextureObject* GetTimePlaneTexture() { return this->TimePlaneTexture; }
  ///@}

private:
  bool Upload(vtkOpenGLBufferObject* buffer, const void* data, std::size_t bytes, int type,
    std::string& error);

  vtkNew<vtkOpenGLVertexArrayObject> TetVAO; // LinearAlpha
  vtkNew<vtkOpenGLBufferObject> Points;
  vtkNew<vtkOpenGLBufferObject> Indices;     // 4 per tet (lines_adjacency, LinearAlpha)
  vtkNew<vtkOpenGLBufferObject> FaceIndices; // 12 per tet (outward faces, ExpTexture)
  vtkNew<vtkOpenGLBufferObject> PlaneBuffer; // 4 planes per tet
  vtkNew<vtkTextureObject> PlaneTexture;
  vtkNew<vtkOpenGLVertexArrayObject> FaceVAO; // ExpTexture
  // Exact mode: the faces where tau can jump (3 vertices each) and their tets.
  vtkNew<vtkOpenGLBufferObject> JumpVertices;
  vtkNew<vtkOpenGLBufferObject> JumpTetBuffer;
  vtkNew<vtkTextureObject> JumpTetTexture;
  vtkNew<vtkOpenGLVertexArrayObject> JumpVAO;
  vtkNew<vtkOpenGLBufferObject> CellBuffer;
  vtkNew<vtkTextureObject> CellTexture;
  vtkNew<vtkOpenGLBufferObject> TimePlaneBuffer; // growth: 1 time plane per tet
  vtkNew<vtkTextureObject> TimePlaneTexture;
  vtkNew<vtkOpenGLBufferObject> JumpTimes;  // growth, Exact: |Time| per jump vertex
  vtkNew<vtkOpenGLBufferObject> PointTimes; // growth, Exact: |Time| per point
  bool Growth = false;                      // what the last UploadMesh() was for
  // The programs the vertex arrays were set up for.
  vtkShaderProgram* TetProgram = nullptr;
  vtkShaderProgram* FaceProgram = nullptr;
  vtkShaderProgram* JumpProgram = nullptr;
  vtkShaderProgram* FrontProgram = nullptr;
  vtkIdType Tets = 0;
  vtkIdType JumpFaces = 0;
};

#endif
