// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeCompositor.h"

#include "vtkFlowVolumeResolveFS.h"

#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <cmath>
#include <vector>

//------------------------------------------------------------------------------
vtkFlowVolumeCompositor::vtkFlowVolumeCompositor() = default;

//------------------------------------------------------------------------------
vtkFlowVolumeCompositor::~vtkFlowVolumeCompositor() = default;

//------------------------------------------------------------------------------
void vtkFlowVolumeCompositor::Release(vtkWindow* win)
{
  this->Depth->ReleaseGraphicsResources(win);
  this->Accumulation->ReleaseGraphicsResources(win);
  this->ExpTable->ReleaseGraphicsResources(win);
  this->AccumulationFBO->ReleaseGraphicsResources(win);
  this->DepthFBO->ReleaseGraphicsResources(win);
  this->DepthFormat = -1;
  if (this->ResolvePass)
  {
    this->ResolvePass->ReleaseGraphicsResources(win);
    this->ResolvePass.reset();
  }
  this->DepthSize[0] = this->DepthSize[1] = 0;
  this->AccumulationSize[0] = this->AccumulationSize[1] = 0;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeCompositor::CopyDepth(vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h)
{
  vtkOpenGLState* ostate = renWin->GetState();
  GLint readFB = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFB);
  const GLenum attachment = readFB ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint type = GL_NONE, bits = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  const int format = type == GL_FLOAT
    ? vtkTextureObject::Float32
    : (bits >= 32 ? vtkTextureObject::Fixed32
                  : (bits >= 24 ? vtkTextureObject::Fixed24 : vtkTextureObject::Fixed16));
  this->Depth->SetContext(renWin);
  if (this->DepthSize[0] != w || this->DepthSize[1] != h || this->DepthFormat != format)
  {
    this->Depth->AllocateDepth(w, h, format);
    this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    this->DepthSize[0] = w;
    this->DepthSize[1] = h;
    this->DepthFormat = format;
    ostate->PushFramebufferBindings();
    this->DepthFBO->SetContext(renWin);
    this->DepthFBO->Bind();
    this->DepthFBO->AddDepthAttachment(this->Depth);
    this->DepthFBO->DeactivateDrawBuffers();
    ostate->PopFramebufferBindings();
  }
  while (glGetError() != GL_NO_ERROR)
  {
  }
  ostate->PushDrawFramebufferBinding();
  this->DepthFBO->Bind(GL_DRAW_FRAMEBUFFER);
  glBlitFramebuffer(x0, y0, x0 + w, y0 + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  ostate->PopDrawFramebufferBinding();
  return glGetError() == GL_NO_ERROR;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkFlowVolumeCompositor::ReadyExpTable(vtkOpenGLRenderWindow* renWin)
{
  if (!this->ExpTable->GetHandle())
  {
    std::vector<float> table(ExpTableSize);
    for (int i = 0; i < ExpTableSize; ++i)
    {
      table[i] = static_cast<float>(1.0 - std::exp(-double(ExpTableMax) * i / (ExpTableSize - 1)));
    }
    this->ExpTable->SetContext(renWin);
    this->ExpTable->Create1DFromRaw(ExpTableSize, 1, VTK_FLOAT, table.data());
    this->ExpTable->SetMinificationFilter(vtkTextureObject::Linear);
    this->ExpTable->SetMagnificationFilter(vtkTextureObject::Linear);
    this->ExpTable->SetWrapS(vtkTextureObject::ClampToEdge);
  }
  return this->ExpTable;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeCompositor::BeginAccumulation(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  // Optical depth, additively, in a 32-bit float target.
  this->Accumulation->SetContext(renWin);
  if (this->AccumulationSize[0] != w || this->AccumulationSize[1] != h)
  {
    this->Accumulation->Allocate2D(w, h, 1, VTK_FLOAT);
    this->Accumulation->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Accumulation->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->AccumulationSize[0] = w;
    this->AccumulationSize[1] = h;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->AccumulationFBO->SetContext(renWin);
  this->AccumulationFBO->Bind();
  this->AccumulationFBO->AddColorAttachment(0U, this->Accumulation);
  this->AccumulationFBO->ActivateDrawBuffer(0U);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeCompositor::EndAccumulation(vtkOpenGLRenderWindow* renWin)
{
  renWin->GetState()->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeCompositor::Resolve(vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h,
  const double smokeColor[3], float tau)
{
  if (!this->ResolvePass)
  {
    this->ResolvePass.reset(new vtkOpenGLQuadHelper(renWin, nullptr, vtkFlowVolumeResolveFS, ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->ResolvePass->Program);
  }
  vtkShaderProgram* program = this->ResolvePass->Program;
  if (!program)
  {
    return false;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglViewport(x0, y0, w, h);
  ostate->vtkglBlendFuncSeparate(
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->Accumulation->Activate();
  program->SetUniformi("opticalDepth", this->Accumulation->GetTextureUnit());
  program->SetUniform3f("smokeColor", smokeColor);
  program->SetUniformf("tau", tau);
  this->ResolvePass->Render();
  this->Accumulation->Deactivate();
  return true;
}
