// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeMapper.h"

#include "vtkFlowVolumeCompositor.h"
#include "vtkFlowVolumeInputChecks.h"
#include "vtkFlowVolumeMeshBuffers.h"
#include "vtkFlowVolumePeelingSplit.h"
#include "vtkFlowVolumeSmokeProgram.h"
#include "vtkFlowVolumeTetMesh.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLError.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkFlowVolumeMapper);

//------------------------------------------------------------------------------
// The GPU side (geometry, render targets) and what the last upload was for.
struct vtkFlowVolumeMapper::Internals
{
  vtkFlowVolumeMeshBuffers Buffers;   // the uploaded geometry
  vtkFlowVolumeCompositor Compositor; // depth copy, exp table, accumulation, resolve
  vtkFlowVolumeSmokeProgram Smoke;    // the shaders, their uniforms and textures
  vtkFlowVolumePeelingSplit Peeling;  // inside VTK's dual depth peeling of volumes
  vtkTimeStamp UploadTime;
  vtkDataObject* UploadedInput = nullptr;
  std::string GeometryKey;          // what the buffers hold (mode, cell arrays, limits)
  double MaximumDensityScale = 1.0; // the buffer holds the density scales over it
  double WarnedTau = 0.0;           // the effective tau last warned about as clamped
  bool Valid = false;
  std::string LastError;
  double Shift[3] = { 0, 0, 0 };
  vtkOpenGLRenderWindow* Context = nullptr;
};

//------------------------------------------------------------------------------
vtkFlowVolumeMapper::vtkFlowVolumeMapper()
  : Internal(new Internals)
{
  this->SetDensityArrayName("DensityScale");
  this->SetStepArrayName("StepIndex");
  this->SetTimeArrayName("Time");
}

//------------------------------------------------------------------------------
vtkFlowVolumeMapper::~vtkFlowVolumeMapper()
{
  this->SetDensityArrayName(nullptr);
  this->SetStepArrayName(nullptr);
  this->SetTimeArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::IsSupported(vtkRenderWindow* rw)
{
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(rw);
  if (!renWin)
  {
    return false;
  }
  renWin->Initialize();
  renWin->MakeCurrent();
  if (!renWin->SupportsOpenGL())
  {
    return false;
  }
  // Geometry shaders, texture buffers, float render targets: OpenGL 3.2 core.
  return glewIsSupported("GL_VERSION_3_2") != 0 ||
    (GLEW_ARB_geometry_shader4 && GLEW_ARB_texture_buffer_object && GLEW_ARB_texture_float);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  Internals& in = *this->Internal;
  this->ReleaseGeometry(win);
  in.Compositor.Release(win);
  in.Peeling.Release(win);
  in.UploadTime = vtkTimeStamp();
  in.UploadedInput = nullptr;
  in.GeometryKey.clear();
  in.Context = nullptr;
  this->NumberOfUploadedTets = 0;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::ReleaseGeometry(vtkWindow* win)
{
  Internals& in = *this->Internal;
  in.Buffers.Release(win);
  in.Valid = false;
  this->NumberOfUploadedTets = 0;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::Report(const std::string& msg, bool error)
{
  Internals& in = *this->Internal;
  if (msg != in.LastError)
  {
    in.LastError = msg;
    if (error)
    {
      vtkErrorMacro(<< msg);
    }
    else
    {
      vtkWarningMacro(<< msg);
    }
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkFlowVolumeMapper::EstimateHostBytes(
  vtkIdType points, vtkIdType tets, int mode, bool cellData, bool growth)
{
  return vtkFlowVolumeTetMesh::EstimateHostBytes(
    points, tets, mode == EXACT, mode == EXP_TEXTURE, cellData, growth);
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UploadGeometry(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh)
{
  Internals& in = *this->Internal;
  const bool needCellData = this->Compressible || this->Puffs;
  const auto t0 = std::chrono::steady_clock::now();
  mesh.Validate();
  const auto t1 = std::chrono::steady_clock::now();
  this->LastValidationSeconds = std::chrono::duration<double>(t1 - t0).count();
  const std::string invalid =
    mesh.InvalidCellsMessage(this->DensityArrayName ? this->DensityArrayName : "",
      this->StepArrayName ? this->StepArrayName : "");
  const std::string span = mesh.CenterPoints();
  if (!span.empty())
  {
    this->Report(span, true);
    return false;
  }
  std::copy(mesh.GetShift(), mesh.GetShift() + 3, in.Shift);
  in.MaximumDensityScale = mesh.GetMaximumDensityScale();

  // Drawable tets, oriented. Exact mode keeps only their faces (paired by
  // sorting); the other modes keep their vertex ids.
  const bool exact = this->CompositeMode == EXACT;
  const vtkIdType degenerate = mesh.Orient(exact, needCellData, this->Growth != 0);
  const vtkIdType tets = mesh.GetNumberOfTets();
  if (tets == 0)
  {
    this->Report(vtkFlowVolumeInputChecks::NothingToDraw(invalid, degenerate), !invalid.empty());
    return false;
  }
  if (!invalid.empty())
  {
    this->Report(invalid + " The other " + std::to_string(tets) + " are drawn.", false);
  }
  ++this->NumberOfUploads;
  std::string error;
  if (!in.Buffers.UploadMesh(
        renWin, mesh, this->CompositeMode, needCellData, this->Growth != 0, error))
  {
    this->Report(error, true);
    return false;
  }
  this->LastHostPeakBytes = mesh.GetBudget().Peak;
  this->LastPreparationSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return true;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkFlowVolumeMapper::InputArray(vtkUnstructuredGridBase* input, bool used,
  bool points, const char* name, const char* property, const char* fallback)
{
  if (!used)
  {
    return nullptr;
  }
  std::string problem;
  vtkDataArray* a =
    vtkFlowVolumeInputChecks::InputArray(input, points, name, property, fallback, problem);
  if (!problem.empty())
  {
    this->Report(problem, false);
  }
  return a;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::FitsLimits(vtkUnstructuredGridBase* input)
{
  const vtkIdType nCells = input->GetNumberOfCells();
  const vtkIdType nPts = input->GetNumberOfPoints();
  if (nCells == 0 || nPts == 0)
  {
    return false; // nothing to draw, nothing to say
  }
  std::string problem = vtkFlowVolumeInputChecks::IndexProblem(input);
  if (problem.empty())
  {
    // Buffer limits: the context's, lowered by MaximumTextureBufferTexels.
    GLint maxTexels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    vtkIdType limit = static_cast<vtkIdType>(maxTexels);
    if (this->MaximumTextureBufferTexels > 0)
    {
      limit = limit > 0 ? std::min(limit, this->MaximumTextureBufferTexels)
                        : this->MaximumTextureBufferTexels;
    }
    problem = vtkFlowVolumeInputChecks::TexelProblem(nCells, limit);
  }
  if (!problem.empty())
  {
    this->Report(problem, true);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::PrepareAndUpload(
  vtkOpenGLRenderWindow* renWin, vtkUnstructuredGridBase* input)
{
  if (!this->FitsLimits(input))
  {
    return false;
  }
  vtkDataArray* density = this->InputArray(input, this->Compressible, false, this->DensityArrayName,
    "Compressible", "a scale of 1 is used");
  vtkDataArray* step = this->InputArray(
    input, this->Puffs, false, this->StepArrayName, "Puffs", "every tet is in layer 0");
  vtkFlowVolumeTetMesh mesh(input, density, step, this->MaximumHostBytes);
  mesh.SetTime(this->InputArray(
    input, this->Growth, true, this->TimeArrayName, "Growth", "every vertex is at time 0"));
  try
  {
    return this->UploadGeometry(renWin, mesh);
  }
  catch (const std::exception& e) // std::bad_alloc, std::length_error
  {
    const vtkIdType nCells = input->GetNumberOfCells();
    const vtkIdType estimate = EstimateHostBytes(input->GetNumberOfPoints(), nCells,
      this->CompositeMode, this->Compressible || this->Puffs, this->Growth != 0);
    this->Report(vtkFlowVolumeInputChecks::OutOfHostMemory(
                   nCells, e.what(), mesh.GetBudget(), estimate, this->MaximumHostBytes),
      true);
    return false;
  }
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UpdateUpload(vtkOpenGLRenderWindow* renWin)
{
  // Upload when the data, or what the buffers must hold, changed. The old
  // buffers go first: nothing stale is drawn, and their memory is free for
  // the new ones.
  Internals& in = *this->Internal;
  vtkUnstructuredGridBase* input = this->GetInput();
  const std::string key = std::string(this->Compressible ? "C" : "") +
    (this->DensityArrayName ? this->DensityArrayName : "") + "|" + (this->Puffs ? "P" : "") +
    (this->StepArrayName ? this->StepArrayName : "") + "|" + (this->Growth ? "G" : "") +
    (this->TimeArrayName ? this->TimeArrayName : "") + "|" + std::to_string(this->CompositeMode) +
    "|" + std::to_string(this->MaximumHostBytes) + "|" +
    std::to_string(this->MaximumTextureBufferTexels);
  if (!input)
  {
    this->ReleaseGeometry(renWin);
    in.UploadedInput = nullptr;
    return false;
  }
  if (in.UploadedInput != input || input->GetMTime() > in.UploadTime || in.GeometryKey != key)
  {
    this->ReleaseGeometry(renWin);
    in.UploadedInput = input;
    in.UploadTime.Modified();
    in.GeometryKey = key;
    // A new upload reports its own problems, even one an earlier input had
    // (an empty input in between must not silence them).
    in.LastError.clear();
    if (this->PrepareAndUpload(renWin, input))
    {
      in.Valid = true;
      this->NumberOfUploadedTets = in.Buffers.GetNumberOfTets();
      in.Buffers.ForgetPrograms();
    }
    else
    {
      this->ReleaseGeometry(renWin);
    }
  }
  return in.Valid && in.Buffers.GetNumberOfTets() != 0;
}

//------------------------------------------------------------------------------
double vtkFlowVolumeMapper::EffectiveTau()
{
  // tau times the largest density scale (the shaders see the scales over
  // it), clamped to the largest float: fully opaque wherever there is smoke.
  Internals& in = *this->Internal;
  const double tau = this->Tau * in.MaximumDensityScale;
  if (tau <= static_cast<double>(FLT_MAX))
  {
    return tau;
  }
  if (in.WarnedTau != tau)
  {
    in.WarnedTau = tau;
    vtkWarningMacro(<< "Tau (" << this->Tau << ")"
                    << (in.MaximumDensityScale != 1.0 ? " times the largest density scale" : "")
                    << " exceeds the largest float, " << FLT_MAX
                    << ": clamped to it (the smoke is opaque wherever it is thicker than about "
                    << 100.0 / FLT_MAX << " units).");
  }
  return static_cast<double>(FLT_MAX);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  auto* cam = vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera());
  if (!renWin || !cam)
  {
    this->Report("vtkFlowVolumeMapper needs an OpenGL render window.", true);
    return;
  }
  if (in.Context && in.Context != renWin)
  {
    this->ReleaseGraphicsResources(in.Context);
  }
  in.Context = renWin;
  if (!this->CheckDrawSettings() || !this->UpdateUpload(renWin) || this->Tau == 0.0)
  {
    return;
  }
  const float tau = static_cast<float>(this->EffectiveTau());
  if (this->SuspendWhileInteracting && renWin->GetDesiredUpdateRate() > 1.0)
  {
    return; // interactive render: no smoke until the next still render
  }
  const vtkFlowVolumePeelingSplit::Stage stage = in.Peeling.Detect(this, ren, vol);
  if (stage == vtkFlowVolumePeelingSplit::InsidePeels)
  {
    return; // drawn once, in the peeling's first volume call
  }
  // Split at the nearest translucent depth, inside the peeling or after
  // the translucent geometry.
  const bool split = stage != vtkFlowVolumePeelingSplit::NotPeeling;
  int w, h, x0, y0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (split && stage != vtkFlowVolumePeelingSplit::AfterTranslucent)
  {
    x0 = y0 = 0; // the peeling's targets are the renderer's size
  }
  if (w <= 0 || h <= 0)
  {
    return;
  }
  // The opaque scene's depth, read per pixel to clip the smoke.
  if (!in.Compositor.CopyDepth(renWin, x0, y0, w, h))
  {
    this->Report("cannot read the scene's depth buffer; nothing is drawn.", true);
    return;
  }
  in.Smoke.SetView(ren, cam, vol, in.Shift);
  vtkShaderProgram* prog = in.Smoke.Ready(renWin, this, in.Buffers);
  if (!prog)
  {
    this->Report("cannot compile the smoke shaders.", true);
    return;
  }
  if (!split)
  {
    this->DrawSmoke(renWin, cam, prog, x0, y0, w, h, tau);
    return;
  }
  const std::string error = in.Peeling.Draw(renWin, ren, in.Compositor, stage, x0, y0, w, h,
    [&]()
    {
      renWin->GetShaderCache()->ReadyShaderProgram(prog);
      this->DrawSmoke(renWin, cam, prog, 0, 0, w, h, tau);
    });
  if (!error.empty())
  {
    this->Report(error, true);
  }
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::CheckDrawSettings()
{
  if (!(this->Tau >= 0.0)) // SetTau refuses NaN and negative values; a subclass may not
  {
    this->Report(
      "Tau must be >= 0 (it is " + std::to_string(this->Tau) + "); nothing is drawn.", false);
    return false;
  }
  if (this->Puffs && !(this->PuffPeriod > 0.0))
  {
    this->Report("PuffPeriod must be positive; nothing is drawn.", false);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::DrawSmoke(vtkOpenGLRenderWindow* renWin, vtkOpenGLCamera* cam,
  vtkShaderProgram* prog, int x0, int y0, int w, int h, float tau)
{
  // Blending, no depth test or depth writes, culling per mode: all restored
  // on return.
  Internals& in = *this->Internal;
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
  vtkOpenGLState::ScopedglBlendFuncSeparate funcSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  GLint cullMode = GL_BACK;
  glGetIntegerv(GL_CULL_FACE_MODE, &cullMode);
  if (this->CompositeMode == LINEAR_ALPHA || this->CompositeMode == EXACT)
  {
    ostate->vtkglDisable(GL_CULL_FACE);
  }
  else
  {
    // Keep the back faces (a mirroring model matrix flips the winding).
    ostate->vtkglEnable(GL_CULL_FACE);
    ostate->vtkglCullFace(in.Smoke.IsMirrored() ? GL_BACK : GL_FRONT);
  }
  in.Smoke.SetUniforms(this, cam, tau, w, h);
  in.Smoke.ActivateTextures(renWin, this, in.Buffers, in.Compositor);
  bool drawn = true;
  if (this->CompositeMode == EXACT)
  {
    drawn = this->DrawExact(renWin, cam, prog, x0, y0, w, h, tau);
  }
  else
  {
    this->DrawDirect(renWin, prog, x0, y0);
  }
  ostate->vtkglCullFace(cullMode);
  if (drawn)
  {
    vtkOpenGLCheckErrorMacro("failed after vtkFlowVolumeMapper::Render");
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::DrawDirect(
  vtkOpenGLRenderWindow* renWin, vtkShaderProgram* prog, int x0, int y0)
{
  // Straight into the 8-bit frame, as the paper's hardware did.
  Internals& in = *this->Internal;
  const float origin[2] = { static_cast<float>(x0), static_cast<float>(y0) };
  prog->SetUniform2f("viewportOrigin", origin);
  renWin->GetState()->vtkglBlendFuncSeparate(
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  in.Buffers.Draw(this->CompositeMode);
  in.Smoke.DeactivateTextures(this, in.Buffers, in.Compositor);
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::DrawExact(vtkOpenGLRenderWindow* renWin, vtkOpenGLCamera* cam,
  vtkShaderProgram* prog, int x0, int y0, int w, int h, float tau)
{
  // Optical depth, additively, in a 32-bit float target; resolved once as
  // C (1 - exp(-tau D)) over the scene.
  Internals& in = *this->Internal;
  const float origin[2] = { 0.0f, 0.0f };
  prog->SetUniform2f("viewportOrigin", origin);
  in.Compositor.BeginAccumulation(renWin, w, h);
  in.Buffers.Draw(EXACT);
  in.Smoke.DeactivateTextures(this, in.Buffers, in.Compositor);
  const bool fronts = !this->Growth ||
    in.Smoke.DrawFronts(renWin, this, cam, in.Buffers, in.Compositor, w, h); // growth fronts
  in.Compositor.EndAccumulation(renWin);
  if (!fronts)
  {
    this->Report("cannot compile the growth-front shaders.", true);
    return false;
  }
  if (!in.Compositor.Resolve(renWin, x0, y0, w, h, this->SmokeColor, tau))
  {
    this->Report("cannot compile the resolve shader.", true);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
double* vtkFlowVolumeMapper::GetBounds()
{
  double* b = this->Superclass::GetBounds();
  vtkUnstructuredGridBase* input = this->GetInput();
  if (!b || !input ||
    (std::isfinite(b[0]) && std::isfinite(b[1]) && std::isfinite(b[2]) && std::isfinite(b[3]) &&
      std::isfinite(b[4]) && std::isfinite(b[5])))
  {
    return b;
  }
  double r[6];
  vtkFlowVolumeInputChecks::FiniteBounds(input, r);
  std::copy(r, r + 6, this->Bounds);
  if (r[0] > r[1])
  {
    vtkMath::UninitializeBounds(this->Bounds);
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::Refuse(const char* name, double value, const char* rule)
{
  vtkErrorMacro(<< name << " " << value << " refused: " << rule << "; it stays as it was.");
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetCompositeMode(int mode)
{
  if (mode != LINEAR_ALPHA && mode != EXP_TEXTURE && mode != EXACT)
  {
    this->Refuse("CompositeMode", mode, "it must be 0 (LinearAlpha), 1 (ExpTexture) or 2 (Exact)");
    return;
  }
  if (this->CompositeMode != mode)
  {
    this->CompositeMode = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetTau(double tau)
{
  if (std::isnan(tau) && this->Refuse("Tau", tau, "it must be a number >= 0"))
  {
    return;
  }
  if (tau < 0.0)
  {
    vtkWarningMacro(<< "Tau " << tau << " is negative: clamped to 0 (no smoke).");
    tau = 0.0;
  }
  if (this->Tau != tau)
  {
    this->Tau = tau; // +Inf and values above the float range: clamped when drawn
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetSmokeColor(double r, double g, double b)
{
  double c[3] = { r, g, b };
  for (double& v : c)
  {
    if (std::isnan(v) && this->Refuse("SmokeColor component", v, "it must be in [0, 1]"))
    {
      return;
    }
    if (v < 0.0 || v > 1.0)
    {
      vtkWarningMacro(<< "SmokeColor component " << v << " is outside [0, 1]: clamped.");
      v = std::min(1.0, std::max(0.0, v));
    }
  }
  if (c[0] != this->SmokeColor[0] || c[1] != this->SmokeColor[1] || c[2] != this->SmokeColor[2])
  {
    std::copy(c, c + 3, this->SmokeColor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetPuffPeriod(double period)
{
  if (!(period >= FLT_MIN && period <= FLT_MAX) &&
    this->Refuse("PuffPeriod", period,
      "it must be between the smallest and the largest normal float (1.2e-38 .. 3.4e38)"))
  {
    return;
  }
  if (this->PuffPeriod != period)
  {
    this->PuffPeriod = period;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetPuffDutyCycle(double duty)
{
  if (std::isnan(duty) && this->Refuse("PuffDutyCycle", duty, "it must be in [0, 1]"))
  {
    return;
  }
  if (!(duty >= 0.0 && duty <= 1.0))
  {
    vtkWarningMacro("PuffDutyCycle " << duty << " is outside [0, 1]: clamped.");
    duty = std::min(1.0, std::max(0.0, duty));
  }
  if (this->PuffDutyCycle != duty)
  {
    this->PuffDutyCycle = duty;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetPuffPhase(double phase)
{
  if (!std::isfinite(phase) && this->Refuse("PuffPhase", phase, "it must be finite"))
  {
    return;
  }
  if (this->PuffPhase != phase)
  {
    this->PuffPhase = phase;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::SetGrowthTime(double time)
{
  if (std::isnan(time) && this->Refuse("GrowthTime", time, "it must be a number"))
  {
    return;
  }
  if (this->GrowthTime != time)
  {
    this->GrowthTime = time; // beyond the float range: clamped when drawn
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "LinearAlpha", "ExpTexture", "Exact" };
  os << indent << "CompositeMode: " << modes[this->CompositeMode] << "\n";
  os << indent << "SmokeColor: " << this->SmokeColor[0] << " " << this->SmokeColor[1] << " "
     << this->SmokeColor[2] << "\n";
  os << indent << "Tau: " << this->Tau << "\n";
  os << indent << "Compressible: " << (this->Compressible ? "On" : "Off") << "\n";
  os << indent
     << "DensityArrayName: " << (this->DensityArrayName ? this->DensityArrayName : "(none)")
     << "\n";
  os << indent << "Puffs: " << (this->Puffs ? "On" : "Off") << "\n";
  os << indent << "PuffPeriod: " << this->PuffPeriod << "\n";
  os << indent << "PuffDutyCycle: " << this->PuffDutyCycle << "\n";
  os << indent << "PuffPhase: " << this->PuffPhase << "\n";
  os << indent << "StepArrayName: " << (this->StepArrayName ? this->StepArrayName : "(none)")
     << "\n";
  os << indent << "Growth: " << (this->Growth ? "On" : "Off") << "\n";
  os << indent << "GrowthTime: " << this->GrowthTime << "\n";
  os << indent << "TimeArrayName: " << (this->TimeArrayName ? this->TimeArrayName : "(none)")
     << "\n";
  os << indent << "NumberOfUploadedTets: " << this->NumberOfUploadedTets << "\n";
  os << indent << "NumberOfUploads: " << this->NumberOfUploads << "\n";
  os << indent << "MaximumTextureBufferTexels: " << this->MaximumTextureBufferTexels << "\n";
  os << indent << "MaximumHostBytes: " << this->MaximumHostBytes << "\n";
  os << indent << "LastValidationSeconds: " << this->LastValidationSeconds << "\n";
  os << indent << "LastPreparationSeconds: " << this->LastPreparationSeconds << "\n";
  os << indent << "LastHostPeakBytes: " << this->LastHostPeakBytes << "\n";
  os << indent << "SuspendWhileInteracting: " << (this->SuspendWhileInteracting ? "On" : "Off")
     << "\n";
}
