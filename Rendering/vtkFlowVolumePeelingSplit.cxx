// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumePeelingSplit.h"

#include "vtkFlowVolumeCompositor.h"
#include "vtkFlowVolumeFrontDepthFS.h"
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
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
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
  vtkInformation* info = volume->GetPropertyKeys();
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return NotPeeling;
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
  return NotPeeling;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumePeelingSplit::Draw(vtkOpenGLRenderWindow* renWin,
  vtkFlowVolumeCompositor& compositor, Stage stage, int w, int h,
  const std::function<void()>& drawSmoke)
{
  // Front: the smoke clipped at the nearest translucent depth; whole: all
  // of it; then front and the rest to the peeling's front and back buffers.
  // Unrecognised: an empty front, the whole smoke behind.
  const bool split = stage == OutsidePeels;
  if (!this->MakeFrontDepth(renWin, w, h, split ? compositor.GetSceneDepth() : nullptr))
  {
    return "cannot compile the depth peeling shaders.";
  }
  vtkOpenGLState* ostate = renWin->GetState();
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
  ostate->vtkglBlendEquation(static_cast<GLenum>(equation));
  return this->Split(renWin, w, h) ? std::string() : "cannot compile the depth peeling shaders.";
}

//------------------------------------------------------------------------------
void vtkFlowVolumePeelingSplit::WarnIfTranslucent(
  vtkObject* mapper, vtkRenderer* ren, vtkVolume* vol)
{
  bool translucent = false;
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* p = props->GetNextProp(it))
  {
    // Only 3D geometry matters (not text, not other volumes).
    translucent = translucent ||
      (p != vol && p->GetVisibility() && vtkProp3D::SafeDownCast(p) &&
        !vtkVolume::SafeDownCast(p) && p->HasTranslucentPolygonalGeometry());
  }
  if (translucent && !this->WarnedTranslucent)
  {
    vtkWarningWithObjectMacro(mapper,
      "The scene has translucent geometry: the smoke is composited after it, so translucent "
      "surfaces in front of the smoke appear behind it (turn on depth peeling and depth "
      "peeling for volumes to interleave them by depth).");
  }
  this->WarnedTranslucent = translucent;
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
  if (!this->FrontDepthPass)
  {
    this->FrontDepthPass.reset(
      new vtkOpenGLQuadHelper(renWin, nullptr, vtkFlowVolumeFrontDepthFS, ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->FrontDepthPass->Program);
  }
  vtkShaderProgram* program = this->FrontDepthPass->Program;
  if (!program)
  {
    return false;
  }
  // The peeling's inner depth texture is active: the pass names its unit.
  this->Pass->SetShaderParameters(program, this->Mapper, this->Volume, nullptr);
  ostate->PushFramebufferBindings();
  this->FrontDepthFBO->Bind();
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc funcSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglViewport(0, 0, w, h);
  opaque->Activate();
  program->SetUniformi("opaqueDepth", opaque->GetTextureUnit());
  this->FrontDepthPass->Render();
  opaque->Deactivate();
  ostate->PopFramebufferBindings();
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
  if (!this->SplitPass)
  {
    this->SplitPass.reset(new vtkOpenGLQuadHelper(renWin, nullptr, vtkFlowVolumeSplitFS, ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->SplitPass->Program);
  }
  vtkShaderProgram* program = this->SplitPass->Program;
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
void vtkFlowVolumePeelingSplit::Release(vtkWindow* win)
{
  this->FrontDepth->ReleaseGraphicsResources(win);
  this->FrontDepthFBO->ReleaseGraphicsResources(win);
  for (int k = 0; k < 2; ++k)
  {
    this->Layers[k]->ReleaseGraphicsResources(win);
    this->LayerFBOs[k]->ReleaseGraphicsResources(win);
  }
  for (auto* pass : { &this->FrontDepthPass, &this->SplitPass })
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
