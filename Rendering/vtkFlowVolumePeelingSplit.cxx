// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumePeelingSplit.h"

#include "vtkFlowVolumeCompositor.h"
#include "vtkFlowVolumeCopyDepthFS.h"
#include "vtkFlowVolumeFrontDepthFS.h"
#include "vtkFlowVolumeInterleaveFS.h"
#include "vtkFlowVolumeSplitFS.h"

#include <vtkAbstractMapper.h>
#include <vtkCallbackCommand.h>
#include <vtkDualDepthPeelingPass.h>
#include <vtkInformation.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderPass.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <string>

//------------------------------------------------------------------------------
vtkFlowVolumePeelingSplit::vtkFlowVolumePeelingSplit()
{
  this->FrameCounter->SetClientData(this);
  this->FrameCounter->SetCallback(
    [](vtkObject*, unsigned long event, void* self, void*)
    {
      auto* split = static_cast<vtkFlowVolumePeelingSplit*>(self);
      if (event == vtkCommand::DeleteEvent)
      {
        split->Observed = nullptr;
      }
      else
      {
        ++split->Frame;
      }
    });
}

//------------------------------------------------------------------------------
vtkFlowVolumePeelingSplit::~vtkFlowVolumePeelingSplit()
{
  this->Observe(nullptr);
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::Observe(vtkRenderer* ren)
{
  if (this->Observed == ren)
  {
    return;
  }
  if (this->Observed)
  {
    this->Observed->RemoveObserver(this->FrameCounter);
  }
  this->Observed = ren;
  if (ren)
  {
    ren->AddObserver(vtkCommand::StartEvent, this->FrameCounter);
    ren->AddObserver(vtkCommand::DeleteEvent, this->FrameCounter);
  }
}

//------------------------------------------------------------------------------
vtkFlowVolumePeelingSplit::Stage vtkFlowVolumePeelingSplit::Classify(const std::string& fs)
{
  const bool inner = fs.find("innerDepthTex") != std::string::npos;
  const bool lastFront = fs.find("lastFrontColorTex") != std::string::npos;
  const bool range = fs.find("depthRange") != std::string::npos;
  if (inner && !lastFront)
  {
    return OutsidePeels;
  }
  if (inner && lastFront)
  {
    return InsidePeels; // a peel
  }
  if (range)
  {
    return InsidePeels; // the final alpha blending
  }
  return Unrecognised;
}

//------------------------------------------------------------------------------
vtkFlowVolumePeelingSplit::Stage vtkFlowVolumePeelingSplit::Detect(
  vtkAbstractMapper* mapper, vtkRenderer* ren, vtkVolume* volume)
{
  this->Pass = nullptr;
  // Outside the peeling of volumes, VTK has drawn the translucent geometry
  // already.
  auto outside = [&]()
  { return this->Translucent.Collect(ren, volume) ? AfterTranslucent : NotPeeling; };
  vtkInformation* info = volume->GetPropertyKeys();
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return outside();
  }
  const int n = info->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < n; ++i)
  {
    auto* pass =
      vtkDualDepthPeelingPass::SafeDownCast(info->Get(vtkOpenGLRenderPass::RenderPasses(), i));
    if (!pass)
    {
      continue;
    }
    // The pass does not publish its stage; the shader code it would give a
    // volume mapper names it.
    std::string vs, gs, fs = "//VTK::DepthPeeling::Dec\n";
    pass->PreReplaceShaderValues(vs, gs, fs, mapper, volume);
    this->Pass = pass;
    this->Mapper = mapper;
    this->Volume = volume;
    const Stage stage = Classify(fs);
    if (stage != Unrecognised)
    {
      return stage;
    }
    if (!this->WarnedUnrecognised)
    {
      this->WarnedUnrecognised = true;
      vtkWarningWithObjectMacro(mapper,
        "Depth peeling for volumes: the stage of vtkDualDepthPeelingPass cannot be recognised "
        "from its shader code (a VTK other than 9.2?); the smoke is drawn once per frame "
        "under every translucent layer instead of interleaved with them.");
    }
    this->Observe(ren);
    if (this->DrawnFrame == this->Frame)
    {
      return InsidePeels;
    }
    this->DrawnFrame = this->Frame;
    return Unrecognised;
  }
  return outside();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumePeelingSplit::Draw(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren,
  vtkFlowVolumeCompositor& compositor, Stage stage, int x0, int y0, int w, int h,
  const std::function<void()>& drawSmoke)
{
  // Front: the smoke clipped at the nearest translucent depth; whole: all
  // of it; then front and the rest to the peeling's front and back buffers,
  // or (after the translucent geometry) composited with it into the frame.
  // Unrecognised: an empty front, the whole smoke behind.
  const std::string noShader = "cannot compile the translucent-geometry shaders.";
  const bool after = stage == AfterTranslucent;
  const bool split = stage == OutsidePeels || after;
  vtkTextureObject* opaque = compositor.GetSceneDepth();
  // The targets are the viewport's size at (0, 0): no scissor.
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  if (!(after ? this->MakeTranslucentDepth(renWin, ren, w, h, opaque)
              : this->MakeFrontDepth(renWin, w, h, split ? opaque : nullptr)))
  {
    return noShader;
  }
  GLint equation = GL_FUNC_ADD;
  glGetIntegerv(GL_BLEND_EQUATION_RGB, &equation);
  ostate->vtkglBlendEquation(GL_FUNC_ADD);
  for (int layer = 0; layer < 2; ++layer)
  {
    compositor.SetClipDepth(layer == 0 ? this->FrontDepth.GetPointer() : nullptr);
    this->BeginLayer(renWin, layer, w, h);
    if (layer == 1 || split)
    {
      drawSmoke();
    }
    this->EndLayer(renWin);
  }
  compositor.SetClipDepth(nullptr);
  bool done = true;
  if (after)
  {
    this->MakeTranslucentColor(renWin, ren, w, h, opaque);
    done = this->Interleave(renWin, x0, y0, w, h);
  }
  else
  {
    done = this->Split(renWin, w, h);
  }
  ostate->vtkglBlendEquation(static_cast<GLenum>(equation));
  return done ? std::string() : noShader;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumePeelingSplit::MakeFrontDepth(
  vtkOpenGLRenderWindow* renWin, int w, int h, vtkTextureObject* opaque)
{
  vtkOpenGLState* ostate = renWin->GetState();
  if (this->Size[0] != w || this->Size[1] != h)
  {
    this->FrontDepth->SetContext(renWin);
    this->FrontDepth->AllocateDepth(w, h, vtkTextureObject::Float32);
    this->FrontDepth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->FrontDepth->SetMagnificationFilter(vtkTextureObject::Nearest);
    for (int k = 0; k < 2; ++k)
    {
      this->Layers[k]->SetContext(renWin);
      this->Layers[k]->Allocate2D(w, h, 4, VTK_FLOAT);
      this->Layers[k]->SetMinificationFilter(vtkTextureObject::Nearest);
      this->Layers[k]->SetMagnificationFilter(vtkTextureObject::Nearest);
    }
    ostate->PushFramebufferBindings();
    this->FrontDepthFBO->SetContext(renWin);
    this->FrontDepthFBO->Bind();
    this->FrontDepthFBO->AddDepthAttachment(this->FrontDepth);
    this->FrontDepthFBO->DeactivateDrawBuffers();
    for (int k = 0; k < 2; ++k)
    {
      this->LayerFBOs[k]->SetContext(renWin);
      this->LayerFBOs[k]->Bind();
      this->LayerFBOs[k]->AddColorAttachment(0U, this->Layers[k]);
      this->LayerFBOs[k]->ActivateDrawBuffer(0U);
    }
    ostate->PopFramebufferBindings();
    this->Size[0] = w;
    this->Size[1] = h;
  }
  if (!opaque)
  {
    return true; // the textures only (no split)
  }
  vtkShaderProgram* program = ReadyPass(renWin, this->FrontDepthPass, vtkFlowVolumeFrontDepthFS);
  if (!program)
  {
    return false;
  }
  // The peeling's inner depth texture is active: the pass names its unit.
  this->Pass->SetShaderParameters(program, this->Mapper, this->Volume, nullptr);
  this->DrawFrontDepth(renWin, *this->FrontDepthPass, program, opaque, w, h, nullptr);
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::BeginLayer(vtkOpenGLRenderWindow* renWin, int layer, int w, int h)
{
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->LayerFBOs[layer]->Bind();
  this->LayerFBOs[layer]->ActivateDrawBuffer(0U);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::EndLayer(vtkOpenGLRenderWindow* renWin)
{
  renWin->GetState()->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
bool vtkFlowVolumePeelingSplit::Split(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  vtkShaderProgram* program = ReadyPass(renWin, this->SplitPass, vtkFlowVolumeSplitFS);
  if (!program)
  {
    return false;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  // The peeling's buffers start empty here: written, not blended.
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglViewport(0, 0, w, h);
  this->Layers[0]->Activate();
  this->Layers[1]->Activate();
  program->SetUniformi("frontLayer", this->Layers[0]->GetTextureUnit());
  program->SetUniformi("wholeLayer", this->Layers[1]->GetTextureUnit());
  this->SplitPass->Render();
  this->Layers[1]->Deactivate();
  this->Layers[0]->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkFlowVolumePeelingSplit::ReadyPass(
  vtkOpenGLRenderWindow* renWin, std::unique_ptr<vtkOpenGLQuadHelper>& pass, const char* fs)
{
  if (!pass)
  {
    pass.reset(new vtkOpenGLQuadHelper(renWin, nullptr, fs, ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(pass->Program);
  }
  return pass->Program;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumePeelingSplit::MakeTranslucentDepth(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, int w, int h, vtkTextureObject* opaque)
{
  // The opaque depth, then the translucent props' with depth writes on:
  // min(opaque, nearest translucent) per pixel.
  this->MakeFrontDepth(renWin, w, h, nullptr);
  vtkShaderProgram* program = ReadyPass(renWin, this->CopyDepthPass, vtkFlowVolumeCopyDepthFS);
  if (!program)
  {
    return false;
  }
  this->DrawFrontDepth(renWin, *this->CopyDepthPass, program, opaque, w, h,
    [&]()
    {
      renWin->GetState()->vtkglDepthFunc(GL_LEQUAL);
      this->Translucent.Render(ren, true);
    });
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::DrawFrontDepth(vtkOpenGLRenderWindow* renWin,
  vtkOpenGLQuadHelper& pass, vtkShaderProgram* program, vtkTextureObject* opaque, int w, int h,
  const std::function<void()>& then)
{
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->FrontDepthFBO->Bind();
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc funcSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglColorMask colorSaver(ostate);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  ostate->vtkglViewport(0, 0, w, h);
  opaque->Activate();
  program->SetUniformi("opaqueDepth", opaque->GetTextureUnit());
  pass.Render();
  opaque->Deactivate();
  if (then)
  {
    then();
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::MakeTranslucentColor(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, int w, int h, vtkTextureObject* opaque)
{
  // T over nothing, premultiplied (colour SRC_ALPHA, ONE_MINUS_SRC_ALPHA;
  // alpha ONE, ONE_MINUS_SRC_ALPHA), depth-tested against the opaque depth
  // and not writing it, as VTK draws translucent geometry.
  vtkOpenGLState* ostate = renWin->GetState();
  if (this->TranslucentColor->GetWidth() != static_cast<unsigned int>(w) ||
    this->TranslucentColor->GetHeight() != static_cast<unsigned int>(h) ||
    !this->TranslucentColor->GetHandle())
  {
    this->TranslucentColor->SetContext(renWin);
    this->TranslucentColor->Allocate2D(w, h, 4, VTK_FLOAT);
    this->TranslucentColor->SetMinificationFilter(vtkTextureObject::Nearest);
    this->TranslucentColor->SetMagnificationFilter(vtkTextureObject::Nearest);
  }
  ostate->PushFramebufferBindings();
  this->TranslucentFBO->SetContext(renWin);
  this->TranslucentFBO->Bind();
  this->TranslucentFBO->AddColorAttachment(0U, this->TranslucentColor);
  this->TranslucentFBO->AddDepthAttachment(opaque);
  this->TranslucentFBO->ActivateDrawBuffer(0U);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc funcSaver(ostate);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglColorMask colorSaver(ostate);
  vtkOpenGLState::ScopedglClearColor clearSaver(ostate);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->Translucent.Render(ren, false);
  this->TranslucentFBO->RemoveDepthAttachment();
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
bool vtkFlowVolumePeelingSplit::Interleave(
  vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h)
{
  vtkShaderProgram* program = ReadyPass(renWin, this->InterleavePass, vtkFlowVolumeInterleaveFS);
  if (!program)
  {
    return false;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ostate->vtkglViewport(x0, y0, w, h);
  vtkTextureObject* textures[3] = { this->Layers[0], this->Layers[1], this->TranslucentColor };
  const char* names[3] = { "frontLayer", "wholeLayer", "translucentLayer" };
  for (int k = 0; k < 3; ++k)
  {
    textures[k]->Activate();
    program->SetUniformi(names[k], textures[k]->GetTextureUnit());
  }
  this->InterleavePass->Render();
  for (int k = 2; k >= 0; --k)
  {
    textures[k]->Deactivate();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::Release(vtkWindow* win)
{
  this->FrontDepth->ReleaseGraphicsResources(win);
  this->FrontDepthFBO->ReleaseGraphicsResources(win);
  for (int k = 0; k < 2; ++k)
  {
    this->Layers[k]->ReleaseGraphicsResources(win);
    this->LayerFBOs[k]->ReleaseGraphicsResources(win);
  }
  this->TranslucentColor->ReleaseGraphicsResources(win);
  this->TranslucentFBO->ReleaseGraphicsResources(win);
  for (auto* pass :
    { &this->FrontDepthPass, &this->SplitPass, &this->CopyDepthPass, &this->InterleavePass })
  {
    if (*pass)
    {
      (*pass)->ReleaseGraphicsResources(win);
      pass->reset();
    }
  }
  this->Size[0] = this->Size[1] = 0;
  this->Pass = nullptr;
  this->Observe(nullptr);
}
