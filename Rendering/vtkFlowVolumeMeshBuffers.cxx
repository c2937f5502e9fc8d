// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeMeshBuffers.h"

#include "vtkFlowVolumeMapper.h"
#include "vtkFlowVolumeTetMesh.h"

#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <vector>

namespace
{
// Sets `buffer` up as the vertexMC attribute of `vao` for `prog`, once per
// program (`bound` remembers the program the VAO was set up for).
void BindVertexArray(vtkOpenGLVertexArrayObject* vao, vtkOpenGLBufferObject* buffer,
  vtkShaderProgram* prog, vtkShaderProgram*& bound, vtkOpenGLBufferObject* times = nullptr)
{
  if (!prog || bound == prog)
  {
    return;
  }
  vao->Bind();
  vao->ReleaseGraphicsResources();
  vao->Bind();
  vao->AddAttributeArray(prog, buffer, "vertexMC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
  if (times)
  {
    vao->AddAttributeArray(prog, times, "vertexTime", 0, sizeof(float), VTK_FLOAT, 1, false);
  }
  bound = prog;
}
}

//------------------------------------------------------------------------------
vtkFlowVolumeMeshBuffers::vtkFlowVolumeMeshBuffers() = default;

//------------------------------------------------------------------------------
vtkFlowVolumeMeshBuffers::~vtkFlowVolumeMeshBuffers() = default;

//------------------------------------------------------------------------------
void vtkFlowVolumeMeshBuffers::Release(vtkWindow* win)
{
  this->TetVAO->ReleaseGraphicsResources();
  this->Points->ReleaseGraphicsResources();
  this->Indices->ReleaseGraphicsResources();
  this->FaceIndices->ReleaseGraphicsResources();
  this->PlaneBuffer->ReleaseGraphicsResources();
  this->PlaneTexture->ReleaseGraphicsResources(win);
  this->FaceVAO->ReleaseGraphicsResources();
  this->JumpVertices->ReleaseGraphicsResources();
  this->JumpTetBuffer->ReleaseGraphicsResources();
  this->JumpTetTexture->ReleaseGraphicsResources(win);
  this->JumpVAO->ReleaseGraphicsResources();
  this->JumpFaces = 0;
  this->CellBuffer->ReleaseGraphicsResources();
  this->CellTexture->ReleaseGraphicsResources(win);
  this->TimePlaneBuffer->ReleaseGraphicsResources();
  this->TimePlaneTexture->ReleaseGraphicsResources(win);
  this->JumpTimes->ReleaseGraphicsResources();
  this->PointTimes->ReleaseGraphicsResources();
  this->Growth = false;
  this->ForgetPrograms();
  this->Tets = 0;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMeshBuffers::ForgetPrograms()
{
  this->TetProgram = nullptr;
  this->FaceProgram = nullptr;
  this->JumpProgram = nullptr;
  this->FrontProgram = nullptr;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMeshBuffers::Upload(
  vtkOpenGLBufferObject* buffer, const void* data, std::size_t bytes, int type, std::string& error)
{
  while (glGetError() != GL_NO_ERROR)
  {
  }
  const bool ok = buffer->Upload(
    static_cast<const char*>(data), bytes, static_cast<vtkOpenGLBufferObject::ObjectType>(type));
  if (!ok || glGetError() == GL_OUT_OF_MEMORY)
  {
    error = "the GPU could not take a buffer of " + std::to_string(bytes) + " bytes for " +
      std::to_string(this->Tets) + " tetrahedra (out of GPU memory?); nothing is drawn.";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMeshBuffers::UploadTets(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh,
  bool facesAndPlanes, std::string& error)
{
  this->Tets = mesh.GetNumberOfTets();
  vtkFlowVolumeHostBudget& budget = mesh.GetBudget();
  {
    std::vector<float> pts;
    mesh.ShiftedPoints(pts);
    if (!this->Upload(this->Points, pts.data(), pts.size() * sizeof(float),
          vtkOpenGLBufferObject::ArrayBuffer, error))
    {
      return false;
    }
    budget.Free(pts);
  }
  if (!facesAndPlanes)
  {
    const std::vector<unsigned int>& ids = mesh.GetTetVertices();
    return this->Upload(this->Indices, ids.data(), ids.size() * sizeof(unsigned int),
      vtkOpenGLBufferObject::ElementArrayBuffer, error);
  }
  // ExpTexture: per tet its four outward faces and their planes, in the
  // order the fragment shader reads them (gl_PrimitiveID / 4 = tet).
  {
    std::vector<unsigned int> faces;
    mesh.FaceIndices(faces);
    if (!this->Upload(this->FaceIndices, faces.data(), faces.size() * sizeof(unsigned int),
          vtkOpenGLBufferObject::ElementArrayBuffer, error))
    {
      return false;
    }
    budget.Free(faces);
  }
  std::vector<float> planes;
  mesh.FacePlanes(planes);
  if (!this->Upload(this->PlaneBuffer, planes.data(), planes.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer, error))
  {
    return false;
  }
  this->PlaneTexture->SetContext(renWin);
  this->PlaneTexture->CreateTextureBuffer(
    static_cast<unsigned int>(4 * this->Tets), 4, VTK_FLOAT, this->PlaneBuffer);
  budget.Free(planes); // before the time planes (growth)
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMeshBuffers::UploadJumpFaces(
  vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, bool everyFace, std::string& error)
{
  this->Tets = mesh.GetNumberOfTets();
  std::vector<float> jv, jt, times;
  this->JumpFaces = mesh.JumpFaces(everyFace, jv, jt, this->Growth ? &times : nullptr);
  if (!this->Upload(this->JumpVertices, jv.data(), jv.size() * sizeof(float),
        vtkOpenGLBufferObject::ArrayBuffer, error))
  {
    return false;
  }
  mesh.GetBudget().Free(jv);
  if (this->Growth)
  {
    if (!this->Upload(this->JumpTimes, times.data(), times.size() * sizeof(float),
          vtkOpenGLBufferObject::ArrayBuffer, error))
    {
      return false;
    }
    mesh.GetBudget().Free(times);
  }
  if (!this->Upload(this->JumpTetBuffer, jt.data(), jt.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer, error))
  {
    return false;
  }
  this->JumpTetTexture->SetContext(renWin);
  this->JumpTetTexture->CreateTextureBuffer(
    static_cast<unsigned int>(jt.size() / 2), 2, VTK_FLOAT, this->JumpTetBuffer);
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMeshBuffers::UploadCellValues(
  vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, std::string& error)
{
  std::vector<float> cd;
  mesh.CellValues(cd);
  if (!this->Upload(this->CellBuffer, cd.data(), cd.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer, error))
  {
    return false;
  }
  this->CellTexture->SetContext(renWin);
  this->CellTexture->CreateTextureBuffer(
    static_cast<unsigned int>(mesh.GetNumberOfCellValues()), 2, VTK_FLOAT, this->CellBuffer);
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMeshBuffers::UploadTimePlanes(
  vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh, std::string& error)
{
  std::vector<float> planes;
  mesh.TimePlanes(planes);
  if (!this->Upload(this->TimePlaneBuffer, planes.data(), planes.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer, error))
  {
    return false;
  }
  mesh.GetBudget().Free(planes);
  this->TimePlaneTexture->SetContext(renWin);
  this->TimePlaneTexture->CreateTextureBuffer(
    static_cast<unsigned int>(this->Tets), 4, VTK_FLOAT, this->TimePlaneBuffer);
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMeshBuffers::UploadMesh(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh,
  int mode, bool cellData, bool growth, std::string& error)
{
  this->Growth = growth;
  bool ok = true;
  if (mode == vtkFlowVolumeMapper::EXACT)
  {
    // With growth the vertices' times, and the tets: the fronts are drawn
    // per tet.
    ok = this->UploadJumpFaces(renWin, mesh, cellData, error) &&
      (!growth || this->UploadTets(renWin, mesh, false, error));
    if (ok && growth)
    {
      std::vector<float> times;
      mesh.PointTimes(times);
      ok = this->Upload(this->PointTimes, times.data(), times.size() * sizeof(float),
        vtkOpenGLBufferObject::ArrayBuffer, error);
      mesh.GetBudget().Free(times);
    }
  }
  else
  {
    ok = this->UploadTets(renWin, mesh, mode != vtkFlowVolumeMapper::LINEAR_ALPHA, error) &&
      (!growth || this->UploadTimePlanes(renWin, mesh, error));
  }
  return ok && (!cellData || this->UploadCellValues(renWin, mesh, error));
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMeshBuffers::BindFrontVertices(vtkShaderProgram* program)
{
  BindVertexArray(this->TetVAO, this->Points, program, this->FrontProgram, this->PointTimes);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMeshBuffers::DrawFronts()
{
  this->TetVAO->Bind();
  this->Indices->Bind();
  glDrawElements(
    GL_LINES_ADJACENCY, static_cast<GLsizei>(4 * this->Tets), GL_UNSIGNED_INT, nullptr);
  this->Indices->Release();
  this->TetVAO->Release();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMeshBuffers::BindVertices(int mode, vtkShaderProgram* program)
{
  if (mode == vtkFlowVolumeMapper::LINEAR_ALPHA)
  {
    BindVertexArray(this->TetVAO, this->Points, program, this->TetProgram);
  }
  else if (mode == vtkFlowVolumeMapper::EXACT)
  {
    BindVertexArray(this->JumpVAO, this->JumpVertices, program, this->JumpProgram,
      this->Growth ? this->JumpTimes.GetPointer() : nullptr);
  }
  else
  {
    BindVertexArray(this->FaceVAO, this->Points, program, this->FaceProgram);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMeshBuffers::Draw(int mode)
{
  if (mode == vtkFlowVolumeMapper::LINEAR_ALPHA)
  {
    this->TetVAO->Bind();
    this->Indices->Bind();
    glDrawElements(
      GL_LINES_ADJACENCY, static_cast<GLsizei>(4 * this->Tets), GL_UNSIGNED_INT, nullptr);
    this->Indices->Release();
    this->TetVAO->Release();
  }
  else if (mode == vtkFlowVolumeMapper::EXACT)
  {
    this->JumpVAO->Bind();
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(3 * this->JumpFaces));
    this->JumpVAO->Release();
  }
  else
  {
    this->FaceVAO->Bind();
    this->FaceIndices->Bind();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(12 * this->Tets), GL_UNSIGNED_INT, nullptr);
    this->FaceIndices->Release();
    this->FaceVAO->Release();
  }
}
