// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeSmokeProgram.h"

#include "vtkFlowVolumeCompositor.h"
#include "vtkFlowVolumeFaceFS.h"
#include "vtkFlowVolumeFaceVS.h"
#include "vtkFlowVolumeFrontGS.h"
#include "vtkFlowVolumeFrontVS.h"
#include "vtkFlowVolumeGrowthClip.h"
#include "vtkFlowVolumeGrowthCut.h"
#include "vtkFlowVolumeJumpFS.h"
#include "vtkFlowVolumeJumpGS.h"
#include "vtkFlowVolumeJumpVS.h"
#include "vtkFlowVolumeMapper.h"
#include "vtkFlowVolumeMeshBuffers.h"
#include "vtkFlowVolumeRayInTet.h"
#include "vtkFlowVolumeTau.h"
#include "vtkFlowVolumeTetFS.h"
#include "vtkFlowVolumeTetGS.h"
#include "vtkFlowVolumeTetVS.h"

#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

//------------------------------------------------------------------------------
vtkFlowVolumeSmokeProgram::vtkFlowVolumeSmokeProgram() = default;

//------------------------------------------------------------------------------
vtkFlowVolumeSmokeProgram::~vtkFlowVolumeSmokeProgram() = default;

//------------------------------------------------------------------------------
void vtkFlowVolumeSmokeProgram::SetView(
  vtkRenderer* ren, vtkOpenGLCamera* cam, vtkVolume* vol, const double shift[3])
{
  // Fresh matrices each render (Invert leaves a singular matrix's output as it was).
  for (vtkMatrix4x4* m :
    { this->Model.GetPointer(), this->ModelToWorld.GetPointer(), this->ModelToView.GetPointer(),
      this->ModelToDisplay.GetPointer(), this->DisplayToView.GetPointer(),
      this->DisplayToModel.GetPointer(), this->ViewToModel.GetPointer() })
  {
    m->Identity();
  }
  vtkMatrix4x4 *worldToView, *worldToDisplay;
  vtkMatrix3x3* normals;
  cam->GetKeyMatrices(ren, worldToView, normals, this->ViewToDisplay, worldToDisplay);
  {
    vtkNew<vtkMatrix4x4> shiftMatrix;
    for (int k = 0; k < 3; ++k)
    {
      shiftMatrix->SetElement(k, 3, shift[k]);
    }
    vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), shiftMatrix, this->Model);
  }
  vtkMatrix4x4::Transpose(this->Model, this->ModelToWorld);
  vtkMatrix4x4::Multiply4x4(this->ModelToWorld, worldToView, this->ModelToView);
  vtkMatrix4x4::Multiply4x4(this->ModelToView, this->ViewToDisplay, this->ModelToDisplay);
  vtkMatrix4x4::Invert(this->ViewToDisplay, this->DisplayToView);
  vtkMatrix4x4::Invert(this->ModelToDisplay, this->DisplayToModel);
  vtkMatrix4x4::Invert(this->ModelToView, this->ViewToModel);
  this->Mirrored = this->Model->Determinant() < 0.0;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeSmokeProgram::Defines(vtkFlowVolumeMapper* mapper)
{
  std::string defines;
  if (mapper->GetCompressible() || mapper->GetPuffs())
  {
    defines += "#define FV_CELL_DATA\n";
  }
  if (mapper->GetCompositeMode() == vtkFlowVolumeMapper::EXP_TEXTURE)
  {
    defines += "#define FV_EXP_TABLE\n";
  }
  if (mapper->GetGrowth())
  {
    defines += "#define FV_GROWTH\n";
  }
  if (mapper->GetGrowth() && mapper->GetCompositeMode() != vtkFlowVolumeMapper::EXACT)
  {
    defines += "#define FV_TIME_PLANES\n";
  }
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeSmokeProgram::GrowthGeometryShader(
  const char* source, const std::string& defines)
{
  std::string code = source;
  vtkShaderProgram::Substitute(code, "//FV::Defines", defines);
  vtkShaderProgram::Substitute(code, "//FV::Tau", vtkFlowVolumeTau);
  vtkShaderProgram::Substitute(code, "//FV::GrowthCut", vtkFlowVolumeGrowthCut);
  return code;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeSmokeProgram::DrawFronts(vtkOpenGLRenderWindow* renWin,
  vtkFlowVolumeMapper* mapper, vtkOpenGLCamera* cam, vtkFlowVolumeMeshBuffers& mesh,
  vtkFlowVolumeCompositor& compositor, int w, int h)
{
  // The growth fronts of Exact mode: their own program (one tet per
  // primitive, the front cut in the geometry shader), the jump faces'
  // fragment shader, into the same accumulation.
  const std::string gsCode = GrowthGeometryShader(vtkFlowVolumeFrontGS, Defines(mapper));
  vtkShaderProgram* main = this->Program;
  vtkShaderProgram* front = renWin->GetShaderCache()->ReadyShaderProgram(
    vtkFlowVolumeFrontVS, vtkFlowVolumeJumpFS, gsCode.c_str());
  if (!front)
  {
    return false;
  }
  mesh.BindFrontVertices(front);
  this->Program = front;
  this->SetUniforms(mapper, cam, 1.0f, w, h);
  const float origin[2] = { 0.0f, 0.0f };
  front->SetUniform2f("viewportOrigin", origin);
  this->ActivateTextures(renWin, mapper, mesh, compositor);
  mesh.DrawFronts();
  this->DeactivateTextures(mapper, mesh, compositor);
  this->Program = main;
  return true;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkFlowVolumeSmokeProgram::Ready(
  vtkOpenGLRenderWindow* renWin, vtkFlowVolumeMapper* mapper, vtkFlowVolumeMeshBuffers& mesh)
{
  const int mode = mapper->GetCompositeMode();
  const std::string defines = Defines(mapper);
  vtkShaderProgram* prog = nullptr;
  if (mode == vtkFlowVolumeMapper::LINEAR_ALPHA)
  {
    // Per-view thick vertex: the geometry-shader path.
    std::string gsCode = vtkFlowVolumeTetGS, fsCode = vtkFlowVolumeTetFS;
    vtkShaderProgram::Substitute(gsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(gsCode, "//FV::Tau", vtkFlowVolumeTau);
    vtkShaderProgram::Substitute(gsCode, "//FV::RayInTet", vtkFlowVolumeRayInTet);
    vtkShaderProgram::Substitute(fsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(fsCode, "//FV::RayInTet", vtkFlowVolumeRayInTet);
    vtkShaderProgram::Substitute(fsCode, "//FV::GrowthClip", vtkFlowVolumeGrowthClip);
    prog = renWin->GetShaderCache()->ReadyShaderProgram(
      vtkFlowVolumeTetVS, fsCode.c_str(), gsCode.c_str());
  }
  else if (mode == vtkFlowVolumeMapper::EXACT)
  {
    // Only the faces where tau jumps: the optical depth is a signed sum of
    // their distances along the ray (see vtkFlowVolumeJumpVS.glsl).
    // With growth, the faces are clipped at the growth time in a geometry
    // shader (vtkFlowVolumeJumpGS does the vertex shader's work).
    std::string vsCode = vtkFlowVolumeJumpVS, gsCode;
    vtkShaderProgram::Substitute(vsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(vsCode, "//FV::Tau", vtkFlowVolumeTau);
    if (mapper->GetGrowth())
    {
      vsCode = vtkFlowVolumeFrontVS;
      gsCode = GrowthGeometryShader(vtkFlowVolumeJumpGS, defines);
    }
    prog = renWin->GetShaderCache()->ReadyShaderProgram(
      vsCode.c_str(), vtkFlowVolumeJumpFS, gsCode.c_str());
  }
  else
  {
    // Back faces with precomputed planes: no geometry shader.
    std::string fsCode = vtkFlowVolumeFaceFS;
    vtkShaderProgram::Substitute(fsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(fsCode, "//FV::Tau", vtkFlowVolumeTau);
    vtkShaderProgram::Substitute(fsCode, "//FV::GrowthClip", vtkFlowVolumeGrowthClip);
    prog = renWin->GetShaderCache()->ReadyShaderProgram(vtkFlowVolumeFaceVS, fsCode.c_str(), "");
  }
  mesh.BindVertices(mode, prog);
  this->Program = prog;
  return prog;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeSmokeProgram::SetUniforms(
  vtkFlowVolumeMapper* mapper, vtkOpenGLCamera* cam, float tau, int w, int h)
{
  vtkShaderProgram* prog = this->Program;
  const int mode = mapper->GetCompositeMode();
  const double period = mapper->GetPuffPeriod();
  const double phase0 = mapper->GetPuffPhase();
  // Exact mode accumulates the geometric sum of the density scales times
  // the distances; tau multiplies it once, in the resolve pass.
  prog->SetUniformf("tau", mode == vtkFlowVolumeMapper::EXACT ? 1.0f : tau);
  prog->SetUniformi("compressible", mapper->GetCompressible() ? 1 : 0);
  prog->SetUniformi("puffs", mapper->GetPuffs() ? 1 : 0);
  prog->SetUniformf("puffPeriod", static_cast<float>(period));
  prog->SetUniformf("puffDuty", static_cast<float>(mapper->GetPuffDutyCycle()));
  // The phase modulo the period, in double: a large phase (a long
  // animation) keeps its fraction in the float uniform.
  const double phase = phase0 - period * std::floor(phase0 / period);
  prog->SetUniformf("puffPhase", static_cast<float>(std::isfinite(phase) ? phase : 0.0));
  prog->SetUniformi("parallelProjection", cam->GetParallelProjection() ? 1 : 0);
  prog->SetUniformi("mode", mode);
  prog->SetUniform3f("smokeColor", mapper->GetSmokeColor());
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
  prog->SetUniform2f("viewportSize", size);
  if (mapper->GetGrowth())
  {
    // +-Inf and values beyond the float range: everything or nothing drawn.
    const double g = std::min(static_cast<double>(FLT_MAX),
      std::max(-static_cast<double>(FLT_MAX), mapper->GetGrowthTime()));
    prog->SetUniformf("growthTime", static_cast<float>(g));
  }
  if (mode == vtkFlowVolumeMapper::LINEAR_ALPHA)
  {
    prog->SetUniformMatrix("VCMC", this->ViewToModel);
    prog->SetUniformMatrix("MCVC", this->ModelToView);
    prog->SetUniformMatrix("VCDC", this->ViewToDisplay);
    prog->SetUniformMatrix("DCVC", this->DisplayToView);
    return;
  }
  this->SetModelUniforms(mapper, cam);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeSmokeProgram::SetModelUniforms(vtkFlowVolumeMapper* mapper, vtkOpenGLCamera* cam)
{
  // The per-pixel ray of ExpTexture and Exact, in (shifted) model coordinates.
  vtkShaderProgram* prog = this->Program;
  prog->SetUniformMatrix("MCDC", this->ModelToDisplay);
  prog->SetUniformMatrix("DCMC", this->DisplayToModel);
  prog->SetUniformMatrix("MCWC", this->ModelToWorld);
  // Eye and view direction in (shifted) model coordinates.
  vtkNew<vtkMatrix4x4> worldToModel;
  vtkMatrix4x4::Invert(this->Model, worldToModel);
  const double* eye = cam->GetPosition();
  const double e4[4] = { eye[0], eye[1], eye[2], 1.0 };
  double emc[4];
  worldToModel->MultiplyPoint(e4, emc);
  const float eyeMC[3] = { static_cast<float>(emc[0] / emc[3]), static_cast<float>(emc[1] / emc[3]),
    static_cast<float>(emc[2] / emc[3]) };
  const double* dop = cam->GetDirectionOfProjection();
  const double d4[4] = { dop[0], dop[1], dop[2], 0.0 };
  double dmc[4];
  worldToModel->MultiplyPoint(d4, dmc);
  const double dl = std::sqrt(dmc[0] * dmc[0] + dmc[1] * dmc[1] + dmc[2] * dmc[2]);
  const float dirMC[3] = { static_cast<float>(dmc[0] / dl), static_cast<float>(dmc[1] / dl),
    static_cast<float>(dmc[2] / dl) };
  // Near plane distance in model units (the model matrix may scale).
  const double* range = cam->GetClippingRange();
  prog->SetUniformf("nearMC", static_cast<float>(range[0] / dl));
  prog->SetUniform3f("eyeMC", eyeMC);
  prog->SetUniform3f("viewDirMC", dirMC);
  if (mapper->GetCompositeMode() == vtkFlowVolumeMapper::EXACT)
  {
    prog->SetUniformi("mirrored", this->Mirrored ? 1 : 0);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeSmokeProgram::ActivateTextures(vtkOpenGLRenderWindow* renWin,
  vtkFlowVolumeMapper* mapper, vtkFlowVolumeMeshBuffers& mesh, vtkFlowVolumeCompositor& compositor)
{
  // In this order: the texture units are handed out as they are activated.
  vtkShaderProgram* prog = this->Program;
  const int mode = mapper->GetCompositeMode();
  if (mode == vtkFlowVolumeMapper::EXACT)
  {
    mesh.GetJumpTetTexture()->Activate();
    prog->SetUniformi("faceTets", mesh.GetJumpTetTexture()->GetTextureUnit());
  }
  else if (mode == vtkFlowVolumeMapper::EXP_TEXTURE)
  {
    mesh.GetPlaneTexture()->Activate();
    prog->SetUniformi("planes", mesh.GetPlaneTexture()->GetTextureUnit());
  }
  vtkTextureObject* depth = compositor.GetDepth();
  depth->Activate();
  prog->SetUniformi("opaqueDepth", depth->GetTextureUnit());
  if (mapper->GetCompressible() || mapper->GetPuffs())
  {
    mesh.GetCellTexture()->Activate();
    prog->SetUniformi("cellData", mesh.GetCellTexture()->GetTextureUnit());
  }
  if (mapper->GetGrowth() && mode != vtkFlowVolumeMapper::EXACT)
  {
    mesh.GetTimePlaneTexture()->Activate();
    prog->SetUniformi("timePlanes", mesh.GetTimePlaneTexture()->GetTextureUnit());
  }
  if (mode == vtkFlowVolumeMapper::EXP_TEXTURE)
  {
    vtkTextureObject* table = compositor.ReadyExpTable(renWin);
    table->Activate();
    prog->SetUniformi("expTable", table->GetTextureUnit());
    prog->SetUniformf("expTableMax", vtkFlowVolumeCompositor::ExpTableMax);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeSmokeProgram::DeactivateTextures(
  vtkFlowVolumeMapper* mapper, vtkFlowVolumeMeshBuffers& mesh, vtkFlowVolumeCompositor& compositor)
{
  const int mode = mapper->GetCompositeMode();
  compositor.GetDepth()->Deactivate();
  if (mapper->GetCompressible() || mapper->GetPuffs())
  {
    mesh.GetCellTexture()->Deactivate();
  }
  if (mapper->GetGrowth() && mode != vtkFlowVolumeMapper::EXACT)
  {
    mesh.GetTimePlaneTexture()->Deactivate();
  }
  if (mode == vtkFlowVolumeMapper::EXACT)
  {
    mesh.GetJumpTetTexture()->Deactivate();
  }
  else if (mode != vtkFlowVolumeMapper::LINEAR_ALPHA)
  {
    mesh.GetPlaneTexture()->Deactivate();
  }
  if (mode == vtkFlowVolumeMapper::EXP_TEXTURE)
  {
    compositor.GetExpTable()->Deactivate();
  }
}
