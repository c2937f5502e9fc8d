// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeMapper.h"

#include "vtkFlowVolumeFaceFS.h"
#include "vtkFlowVolumeFaceVS.h"
#include "vtkFlowVolumeJumpFS.h"
#include "vtkFlowVolumeJumpVS.h"
#include "vtkFlowVolumeResolveFS.h"
#include "vtkFlowVolumeRayInTet.h"
#include "vtkFlowVolumeTau.h"
#include "vtkFlowVolumeTetFS.h"
#include "vtkFlowVolumeTetGS.h"
#include "vtkFlowVolumeTetVS.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLError.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkPoints.h>
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkFlowVolumeMapper);

//------------------------------------------------------------------------------
struct vtkFlowVolumeMapper::Internals
{
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkNew<vtkOpenGLBufferObject> Points;
  vtkNew<vtkOpenGLBufferObject> Indices;      // 4 per tet (lines_adjacency, LinearAlpha)
  vtkNew<vtkOpenGLBufferObject> FaceIndices;  // 12 per tet (outward faces, fast path)
  vtkNew<vtkOpenGLBufferObject> PlaneBuffer;  // 4 planes per tet
  vtkNew<vtkTextureObject> PlaneTexture;
  vtkNew<vtkOpenGLVertexArrayObject> FaceVAO;
  vtkShaderProgram* FaceProgram = nullptr;
  // Exact mode: the faces where tau can jump (3 vertices each) and their tets.
  vtkNew<vtkOpenGLBufferObject> JumpVertices;
  vtkNew<vtkOpenGLBufferObject> JumpTetBuffer;
  vtkNew<vtkTextureObject> JumpTetTexture;
  vtkNew<vtkOpenGLVertexArrayObject> JumpVAO;
  vtkShaderProgram* JumpProgram = nullptr;
  vtkIdType JumpFaces = 0;
  vtkNew<vtkOpenGLBufferObject> CellBuffer;
  vtkNew<vtkTextureObject> CellTexture;
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkTextureObject> Accumulation;
  vtkNew<vtkTextureObject> ExpTable;
  vtkNew<vtkOpenGLFramebufferObject> FBO;
  vtkNew<vtkOpenGLFramebufferObject> DepthFBO;
  int DepthFormat = -1;
  bool WarnedTranslucent = false;
  std::unique_ptr<vtkOpenGLQuadHelper> Resolve;
  vtkShaderProgram* BoundProgram = nullptr; // program the VAO was set up for
  vtkTimeStamp UploadTime;
  vtkDataObject* UploadedInput = nullptr;
  bool CellDataUploaded = false;
  std::string CellDataKey; // what the cell buffer holds
  bool Valid = false;
  std::string LastError;
  double Shift[3] = { 0, 0, 0 };
  vtkIdType Tets = 0;
  int DepthSize[2] = { 0, 0 };
  int AccumulationSize[2] = { 0, 0 };
  vtkOpenGLRenderWindow* Context = nullptr;
};

namespace
{
constexpr float ExpTableMax = 16.0f;
constexpr int ExpTableSize = 4096;

// Sets `buffer` up as the vertexMC attribute of `vao` for `prog`, once per
// program (`bound` remembers the program the VAO was set up for).
void BindVertices(vtkOpenGLVertexArrayObject* vao, vtkOpenGLBufferObject* buffer,
  vtkShaderProgram* prog, vtkShaderProgram*& bound)
{
  if (!prog || bound == prog)
  {
    return;
  }
  vao->Bind();
  vao->ReleaseGraphicsResources();
  vao->Bind();
  vao->AddAttributeArray(prog, buffer, "vertexMC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
  bound = prog;
}
}

//------------------------------------------------------------------------------
vtkFlowVolumeMapper::vtkFlowVolumeMapper()
  : Internal(new Internals)
{
  this->SetDensityArrayName("DensityScale");
  this->SetStepArrayName("StepIndex");
}

//------------------------------------------------------------------------------
vtkFlowVolumeMapper::~vtkFlowVolumeMapper()
{
  this->SetDensityArrayName(nullptr);
  this->SetStepArrayName(nullptr);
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
  in.VAO->ReleaseGraphicsResources();
  in.Points->ReleaseGraphicsResources();
  in.Indices->ReleaseGraphicsResources();
  in.FaceIndices->ReleaseGraphicsResources();
  in.PlaneBuffer->ReleaseGraphicsResources();
  in.PlaneTexture->ReleaseGraphicsResources(win);
  in.FaceVAO->ReleaseGraphicsResources();
  in.FaceProgram = nullptr;
  in.JumpVertices->ReleaseGraphicsResources();
  in.JumpTetBuffer->ReleaseGraphicsResources();
  in.JumpTetTexture->ReleaseGraphicsResources(win);
  in.JumpVAO->ReleaseGraphicsResources();
  in.JumpProgram = nullptr;
  in.JumpFaces = 0;
  in.CellBuffer->ReleaseGraphicsResources();
  in.CellTexture->ReleaseGraphicsResources(win);
  in.Depth->ReleaseGraphicsResources(win);
  in.Accumulation->ReleaseGraphicsResources(win);
  in.ExpTable->ReleaseGraphicsResources(win);
  in.FBO->ReleaseGraphicsResources(win);
  in.DepthFBO->ReleaseGraphicsResources(win);
  in.DepthFormat = -1;
  if (in.Resolve)
  {
    in.Resolve->ReleaseGraphicsResources(win);
    in.Resolve.reset();
  }
  in.BoundProgram = nullptr;
  in.UploadTime = vtkTimeStamp();
  in.UploadedInput = nullptr;
  in.CellDataUploaded = false;
  in.Valid = false;
  in.Tets = 0;
  in.DepthSize[0] = in.DepthSize[1] = 0;
  in.AccumulationSize[0] = in.AccumulationSize[1] = 0;
  in.Context = nullptr;
  this->NumberOfUploadedTets = 0;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::CopyDepth(vtkOpenGLRenderWindow* renWin, int x0, int y0, int w, int h)
{
  Internals& in = *this->Internal;
  vtkOpenGLState* ostate = renWin->GetState();
  GLint readFB = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFB);
  const GLenum attachment = readFB ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint type = GL_NONE, bits = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  const int format = type == GL_FLOAT ? vtkTextureObject::Float32
                                      : (bits >= 32 ? vtkTextureObject::Fixed32
                                                    : (bits >= 24 ? vtkTextureObject::Fixed24
                                                                  : vtkTextureObject::Fixed16));
  in.Depth->SetContext(renWin);
  if (in.DepthSize[0] != w || in.DepthSize[1] != h || in.DepthFormat != format)
  {
    in.Depth->AllocateDepth(w, h, format);
    in.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    in.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    in.DepthSize[0] = w;
    in.DepthSize[1] = h;
    in.DepthFormat = format;
    ostate->PushFramebufferBindings();
    in.DepthFBO->SetContext(renWin);
    in.DepthFBO->Bind();
    in.DepthFBO->AddDepthAttachment(in.Depth);
    in.DepthFBO->DeactivateDrawBuffers();
    ostate->PopFramebufferBindings();
  }
  while (glGetError() != GL_NO_ERROR)
  {
  }
  ostate->PushDrawFramebufferBinding();
  in.DepthFBO->Bind(GL_DRAW_FRAMEBUFFER);
  glBlitFramebuffer(x0, y0, x0 + w, y0 + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  ostate->PopDrawFramebufferBinding();
  if (glGetError() != GL_NO_ERROR)
  {
    const std::string msg = "cannot read the scene's depth buffer; nothing is drawn.";
    if (msg != in.LastError)
    {
      in.LastError = msg;
      vtkErrorMacro(<< msg);
    }
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& in = *this->Internal;
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  auto* cam = vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera());
  auto report = [&](const std::string& msg, bool error) {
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
  };
  if (!renWin || !cam)
  {
    report("vtkFlowVolumeMapper needs an OpenGL render window.", true);
    return;
  }
  if (in.Context && in.Context != renWin)
  {
    this->ReleaseGraphicsResources(in.Context);
  }
  in.Context = renWin;
  if (!(this->Tau >= 0.0) || !std::isfinite(this->Tau))
  {
    report("Tau must be a finite value >= 0 (it is " + std::to_string(this->Tau) +
        "); nothing is drawn.",
      false);
    return;
  }
  if (this->Puffs && !(this->PuffPeriod > 0.0))
  {
    report("PuffPeriod must be positive; nothing is drawn.", false);
    return;
  }

  // Upload when the data (or what the cell buffer must hold) changed.
  vtkUnstructuredGridBase* input = this->GetInput();
  const bool needCellData = this->Compressible || this->Puffs;
  const std::string cellKey = std::string(this->Compressible ? "C" : "") +
    (this->DensityArrayName ? this->DensityArrayName : "") + "|" + (this->Puffs ? "P" : "") +
    (this->StepArrayName ? this->StepArrayName : "");
  if (!input)
  {
    in.Valid = false;
    this->NumberOfUploadedTets = 0;
    return;
  }
  if (in.UploadedInput != input || input->GetMTime() > in.UploadTime ||
    (needCellData && (!in.CellDataUploaded || in.CellDataKey != cellKey)))
  {
    in.Valid = false;
    in.Tets = 0;
    this->NumberOfUploadedTets = 0;
    in.UploadedInput = input;
    in.UploadTime.Modified();
    const vtkIdType nCells = input->GetNumberOfCells();
    const vtkIdType nPts = input->GetNumberOfPoints();
    if (nCells == 0 || nPts == 0)
    {
      return; // nothing to draw, nothing to say
    }
    vtkIdType other = 0;
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      other += input->GetCellType(c) != VTK_TETRA;
    }
    if (other)
    {
      report("vtkFlowVolumeMapper draws tetrahedra only: " + std::to_string(other) + " of " +
          std::to_string(nCells) + " cells are not VTK_TETRA; nothing is drawn.",
        true);
      return;
    }
    if (nPts > 0xffffffffLL)
    {
      report("too many points for 32-bit indices; nothing is drawn.", true);
      return;
    }
    // Buffer limits: 4 plane texels per tet, up to 4 jump faces per tet, 4
    // indices per tet in 32 bits.
    {
      GLint maxTexels = 0;
      glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
      vtkIdType limit = static_cast<vtkIdType>(maxTexels);
      if (this->MaximumTextureBufferTexels > 0)
      {
        limit = limit > 0 ? std::min(limit, this->MaximumTextureBufferTexels)
                          : this->MaximumTextureBufferTexels;
      }
      const vtkIdType need = 4 * nCells;
      if ((limit > 0 && need > limit) || need > 0xffffffffLL)
      {
        report(std::to_string(nCells) + " tetrahedra need " + std::to_string(need) +
            " texels of texture buffer, more than the limit of " + std::to_string(limit) +
            " (GL_MAX_TEXTURE_BUFFER_SIZE, or MaximumTextureBufferTexels); nothing is drawn. "
            "Split the flow volume (fewer steps per piece) or run it in parallel.",
          true);
        return;
      }
    }
    // Bounds (for the float shift) and a finiteness check of every point:
    // vtkPoints' own bounds skip NaN.
    double b[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      double x[3];
      input->GetPoint(i, x);
      for (int k = 0; k < 3; ++k)
      {
        if (!std::isfinite(x[k]))
        {
          report("point " + std::to_string(i) +
              " is not finite (NaN or Inf); nothing is drawn.",
            true);
          return;
        }
        b[2 * k] = std::min(b[2 * k], x[k]);
        b[2 * k + 1] = std::max(b[2 * k + 1], x[k]);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      in.Shift[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
    }
    std::vector<float> pts(static_cast<std::size_t>(3 * nPts));
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      double x[3];
      input->GetPoint(i, x);
      for (int k = 0; k < 3; ++k)
      {
        pts[3 * i + k] = static_cast<float>(x[k] - in.Shift[k]);
      }
    }
    // Non-degenerate tets, positively oriented; per tet its four outward
    // faces (fast path), its four vertices (LinearAlpha) and its face planes.
    std::vector<unsigned int> ids, faces;
    std::vector<float> planes;
    std::vector<vtkIdType> cellOf;
    ids.reserve(static_cast<std::size_t>(4 * nCells));
    faces.reserve(static_cast<std::size_t>(12 * nCells));
    planes.reserve(static_cast<std::size_t>(16 * nCells));
    cellOf.reserve(static_cast<std::size_t>(nCells));
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      input->GetCellPoints(c, cell);
      vtkIdType v[4] = { cell->GetId(0), cell->GetId(1), cell->GetId(2), cell->GetId(3) };
      double p[4][3];
      for (int k = 0; k < 4; ++k)
      {
        input->GetPoint(v[k], p[k]);
        for (int d = 0; d < 3; ++d)
        {
          p[k][d] -= in.Shift[d];
        }
      }
      auto sub = [](const double* a, const double* b, double* r) {
        r[0] = a[0] - b[0];
        r[1] = a[1] - b[1];
        r[2] = a[2] - b[2];
      };
      double e1[3], e2[3], e3[3];
      sub(p[1], p[0], e1);
      sub(p[2], p[0], e2);
      sub(p[3], p[0], e3);
      double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0] };
      const double vol6 = n[0] * e3[0] + n[1] * e3[1] + n[2] * e3[2];
      double l2 = 0.0;
      for (int a = 0; a < 4; ++a)
      {
        for (int b = a + 1; b < 4; ++b)
        {
          double e[3];
          sub(p[b], p[a], e);
          l2 = std::max(l2, e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        }
      }
      if (!(std::abs(vol6) > 1e-12 * l2 * std::sqrt(l2)))
      {
        continue; // degenerate: covers no pixel
      }
      if (vol6 < 0.0)
      {
        std::swap(v[0], v[1]);
        for (int d = 0; d < 3; ++d)
        {
          std::swap(p[0][d], p[1][d]);
        }
      }
      cellOf.push_back(c);
      for (int k = 0; k < 4; ++k)
      {
        ids.push_back(static_cast<unsigned int>(v[k]));
      }
      // Outward faces of a positive tet (0,1,2,3), and their planes, in the
      // order the fragment shader reads them (gl_PrimitiveID / 4 = tet).
      static const int F[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
      for (const auto& f : F)
      {
        double u[3], w[3];
        sub(p[f[1]], p[f[0]], u);
        sub(p[f[2]], p[f[0]], w);
        double m[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
          u[0] * w[1] - u[1] * w[0] };
        const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
        for (int d = 0; d < 3; ++d)
        {
          m[d] /= len;
        }
        planes.push_back(static_cast<float>(m[0]));
        planes.push_back(static_cast<float>(m[1]));
        planes.push_back(static_cast<float>(m[2]));
        planes.push_back(static_cast<float>(m[0] * p[f[0]][0] + m[1] * p[f[0]][1] + m[2] * p[f[0]][2]));
        for (int k = 0; k < 3; ++k)
        {
          faces.push_back(static_cast<unsigned int>(v[f[k]]));
        }
      }
    }
    const vtkIdType kept = static_cast<vtkIdType>(cellOf.size());
    ++this->NumberOfUploads;
    if (!in.Points->Upload(pts, vtkOpenGLBufferObject::ArrayBuffer) ||
      !in.Indices->Upload(ids, vtkOpenGLBufferObject::ElementArrayBuffer) ||
      !in.FaceIndices->Upload(faces, vtkOpenGLBufferObject::ElementArrayBuffer) ||
      !in.PlaneBuffer->Upload(planes, vtkOpenGLBufferObject::TextureBuffer))
    {
      report("the GPU could not take the " + std::to_string(kept) +
          " tetrahedra (buffer upload failed: out of GPU memory?); nothing is drawn.",
        true);
      return;
    }
    in.PlaneTexture->SetContext(renWin);
    in.PlaneTexture->CreateTextureBuffer(
      static_cast<unsigned int>(4 * std::max<vtkIdType>(kept, 1)), 4, VTK_FLOAT, in.PlaneBuffer);
    in.FaceProgram = nullptr;
    in.BoundProgram = nullptr;

    // Faces of the tet mesh, paired by sorting: a face of one tet is on the
    // boundary, a face of two is interior. With uniform tau only the
    // boundary can change the optical depth (see vtkFlowVolumeJumpVS.glsl).
    {
      static const int F[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
      struct Ref
      {
        std::array<unsigned int, 3> Key;
        unsigned int Tet;
        unsigned char Face;
      };
      std::vector<Ref> refs(static_cast<std::size_t>(4 * kept));
      for (vtkIdType k = 0; k < kept; ++k)
      {
        for (int f = 0; f < 4; ++f)
        {
          Ref& r = refs[4 * k + f];
          for (int j = 0; j < 3; ++j)
          {
            r.Key[j] = ids[4 * k + F[f][j]];
          }
          std::sort(r.Key.begin(), r.Key.end());
          r.Tet = static_cast<unsigned int>(k);
          r.Face = static_cast<unsigned char>(f);
        }
      }
      std::sort(refs.begin(), refs.end(), [](const Ref& a, const Ref& b) {
        return a.Key != b.Key ? a.Key < b.Key : a.Tet < b.Tet;
      });
      std::vector<float> jv, jt;
      for (std::size_t i = 0; i < refs.size();)
      {
        std::size_t j = i + 1;
        while (j < refs.size() && refs[j].Key == refs[i].Key)
        {
          ++j;
        }
        const bool boundary = j - i == 1;
        const Ref& r = refs[i];
        // Is the second tet across the face (the usual case) or on the same
        // side (a fold: an inverted tet)? Decided combinatorially, from the
        // two tets' own outward orderings of the face: the same cyclic order
        // means the same outward normal. (A geometric side test is
        // ill-conditioned on slivers, and a wrong answer costs 2 tau t.)
        bool fold = false;
        if (!boundary)
        {
          const Ref& r1 = refs[i + 1];
          const unsigned int* f0 = &ids[4 * r.Tet];
          const unsigned int* f1 = &ids[4 * r1.Tet];
          const unsigned int a0 = f0[F[r.Face][0]], b0 = f0[F[r.Face][1]], c0 = f0[F[r.Face][2]];
          const unsigned int a1 = f1[F[r1.Face][0]], b1 = f1[F[r1.Face][1]];
          fold = (a1 == a0 && b1 == b0) || (a1 == b0 && b1 == c0) || (a1 == c0 && b1 == a0);
        }
        // Faces that can carry a jump: the boundary, folds (tau0 + tau1
        // there), and, when tau varies per tet, every face.
        if (boundary || fold || needCellData)
        {
          double q[3][3];
          for (int m = 0; m < 3; ++m)
          {
            input->GetPoint(ids[4 * r.Tet + F[r.Face][m]], q[m]);
            for (int d = 0; d < 3; ++d)
            {
              q[m][d] -= in.Shift[d];
              jv.push_back(static_cast<float>(q[m][d]));
            }
          }
          const float second =
            boundary ? 0.0f : static_cast<float>(refs[i + 1].Tet + 1) * (fold ? -1.0f : 1.0f);
          jt.push_back(static_cast<float>(r.Tet));
          jt.push_back(second);
        }
        i = j;
      }
      in.JumpFaces = static_cast<vtkIdType>(jt.size() / 2);
      if (in.JumpFaces == 0)
      {
        jv.assign(9, 0.0f);
        jt.assign(2, 0.0f);
      }
      in.JumpVertices->Upload(jv, vtkOpenGLBufferObject::ArrayBuffer);
      in.JumpTetBuffer->Upload(jt, vtkOpenGLBufferObject::TextureBuffer);
      in.JumpTetTexture->SetContext(renWin);
      in.JumpTetTexture->CreateTextureBuffer(
        static_cast<unsigned int>(jt.size() / 2), 2, VTK_FLOAT, in.JumpTetBuffer);
      in.JumpProgram = nullptr;
    }
    in.CellDataUploaded = false;
    if (needCellData)
    {
      vtkDataArray* density = this->Compressible && this->DensityArrayName
        ? input->GetCellData()->GetArray(this->DensityArrayName)
        : nullptr;
      vtkDataArray* step = this->Puffs && this->StepArrayName
        ? input->GetCellData()->GetArray(this->StepArrayName)
        : nullptr;
      if (this->Compressible && !density)
      {
        report(std::string("Compressible: no cell array '") +
            (this->DensityArrayName ? this->DensityArrayName : "") + "'; a scale of 1 is used.",
          false);
      }
      if (this->Puffs && !step)
      {
        report(std::string("Puffs: no cell array '") +
            (this->StepArrayName ? this->StepArrayName : "") + "'; every tet is in layer 0.",
          false);
      }
      std::vector<float> cd(static_cast<std::size_t>(2 * std::max<vtkIdType>(kept, 1)));
      for (vtkIdType k = 0; k < kept; ++k)
      {
        const vtkIdType c = cellOf[k];
        double s = density ? density->GetComponent(c, 0) : 1.0;
        s = std::isfinite(s) && s > 0.0 ? s : 0.0;
        const double n = step ? step->GetComponent(c, 0) : 0.0;
        cd[2 * k] = static_cast<float>(s);
        cd[2 * k + 1] = static_cast<float>(std::isfinite(n) ? n : 0.0);
      }
      in.CellBuffer->Upload(cd, vtkOpenGLBufferObject::TextureBuffer);
      in.CellTexture->SetContext(renWin);
      in.CellTexture->CreateTextureBuffer(
        static_cast<unsigned int>(std::max<vtkIdType>(kept, 1)), 2, VTK_FLOAT, in.CellBuffer);
      in.CellDataUploaded = true;
      in.CellDataKey = cellKey;
    }
    in.Tets = kept;
    in.Valid = true;
    in.LastError.clear();
    this->NumberOfUploadedTets = kept;
  }
  if (!in.Valid || in.Tets == 0 || this->Tau == 0.0)
  {
    return;
  }
  if (this->SuspendWhileInteracting && renWin->GetDesiredUpdateRate() > 1.0)
  {
    return; // interactive render: no smoke until the next still render
  }

  // Translucent surfaces cannot be interleaved with the smoke: it is
  // composited after them. Say so once.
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
    if (translucent && !in.WarnedTranslucent)
    {
      vtkWarningMacro("The scene has translucent geometry: the smoke is composited after it, "
                      "so translucent surfaces in front of the smoke appear behind it.");
    }
    in.WarnedTranslucent = translucent;
  }

  vtkOpenGLState* ostate = renWin->GetState();
  int w, h, x0, y0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (w <= 0 || h <= 0)
  {
    return;
  }

  // The opaque scene's depth, read per pixel to clip the smoke. The scene's
  // framebuffer may be multisampled: blit (resolve) its depth into a texture
  // of the same depth format.
  if (!this->CopyDepth(renWin, x0, y0, w, h))
  {
    return;
  }

  // Matrices. VTK's key matrices are transposed for the shaders; products
  // of transposes are taken in reverse order.
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* norms;
  cam->GetKeyMatrices(ren, wcvc, norms, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> mcwcRaw; // model (with the upload shift) to world, not transposed
  {
    vtkNew<vtkMatrix4x4> shift;
    for (int k = 0; k < 3; ++k)
    {
      shift->SetElement(k, 3, in.Shift[k]);
    }
    vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), shift, mcwcRaw);
  }
  vtkNew<vtkMatrix4x4> mcwc;
  vtkMatrix4x4::Transpose(mcwcRaw, mcwc);
  vtkNew<vtkMatrix4x4> mcvc, mcdc, dcvc, dcmc;
  vtkMatrix4x4::Multiply4x4(mcwc, wcvc, mcvc);
  vtkMatrix4x4::Multiply4x4(mcvc, vcdc, mcdc);
  vtkMatrix4x4::Invert(vcdc, dcvc);
  vtkMatrix4x4::Invert(mcdc, dcmc);

  // Shader variants: only the samplers a scene uses are declared (two
  // samplers of different types on one texture unit make draws invalid).
  const bool linearAlpha = this->CompositeMode == LINEAR_ALPHA;
  std::string defines;
  if (needCellData)
  {
    defines += "#define FV_CELL_DATA\n";
  }
  if (this->CompositeMode == EXP_TEXTURE)
  {
    defines += "#define FV_EXP_TABLE\n";
  }
  vtkShaderProgram* prog = nullptr;
  vtkOpenGLVertexArrayObject* vao = nullptr;
  if (linearAlpha)
  {
    // Per-view thick vertex: the geometry-shader path.
    std::string gsCode = vtkFlowVolumeTetGS, fsCode = vtkFlowVolumeTetFS;
    vtkShaderProgram::Substitute(gsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(gsCode, "//FV::Tau", vtkFlowVolumeTau);
    vtkShaderProgram::Substitute(gsCode, "//FV::RayInTet", vtkFlowVolumeRayInTet);
    vtkShaderProgram::Substitute(fsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(fsCode, "//FV::RayInTet", vtkFlowVolumeRayInTet);
    prog = renWin->GetShaderCache()->ReadyShaderProgram(
      vtkFlowVolumeTetVS, fsCode.c_str(), gsCode.c_str());
    vao = in.VAO;
    BindVertices(in.VAO, in.Points, prog, in.BoundProgram);
  }
  else if (this->CompositeMode == EXACT)
  {
    // Only the faces where tau jumps: the optical depth is a signed sum of
    // their distances along the ray (see vtkFlowVolumeJumpVS.glsl).
    std::string vsCode = vtkFlowVolumeJumpVS;
    vtkShaderProgram::Substitute(vsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(vsCode, "//FV::Tau", vtkFlowVolumeTau);
    prog = renWin->GetShaderCache()->ReadyShaderProgram(vsCode.c_str(), vtkFlowVolumeJumpFS, "");
    vao = in.JumpVAO;
    BindVertices(in.JumpVAO, in.JumpVertices, prog, in.JumpProgram);
  }
  else
  {
    // Back faces with precomputed planes: no geometry shader.
    std::string fsCode = vtkFlowVolumeFaceFS;
    vtkShaderProgram::Substitute(fsCode, "//FV::Defines", defines);
    vtkShaderProgram::Substitute(fsCode, "//FV::Tau", vtkFlowVolumeTau);
    prog = renWin->GetShaderCache()->ReadyShaderProgram(vtkFlowVolumeFaceVS, fsCode.c_str(), "");
    vao = in.FaceVAO;
    BindVertices(in.FaceVAO, in.Points, prog, in.FaceProgram);
  }
  if (!prog)
  {
    report("cannot compile the smoke shaders.", true);
    return;
  }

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
  const bool exact = this->CompositeMode == EXACT;
  if (linearAlpha || exact)
  {
    ostate->vtkglDisable(GL_CULL_FACE);
  }
  else
  {
    // Keep the back faces (a mirroring model matrix flips the winding).
    ostate->vtkglEnable(GL_CULL_FACE);
    ostate->vtkglCullFace(mcwcRaw->Determinant() < 0.0 ? GL_BACK : GL_FRONT);
  }

  prog->SetUniformf("tau", static_cast<float>(this->Tau));
  prog->SetUniformi("compressible", this->Compressible ? 1 : 0);
  prog->SetUniformi("puffs", this->Puffs ? 1 : 0);
  prog->SetUniformf("puffPeriod", static_cast<float>(this->PuffPeriod));
  prog->SetUniformf("puffDuty", static_cast<float>(this->PuffDutyCycle));
  prog->SetUniformf("puffPhase", static_cast<float>(this->PuffPhase));
  prog->SetUniformi("parallelProjection", cam->GetParallelProjection() ? 1 : 0);
  prog->SetUniformi("mode", this->CompositeMode);
  prog->SetUniform3f("smokeColor", this->SmokeColor);
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
  prog->SetUniform2f("viewportSize", size);
  if (linearAlpha)
  {
    prog->SetUniformMatrix("MCVC", mcvc);
    prog->SetUniformMatrix("VCDC", vcdc);
    prog->SetUniformMatrix("DCVC", dcvc);
  }
  else
  {
    prog->SetUniformMatrix("MCDC", mcdc);
    prog->SetUniformMatrix("DCMC", dcmc);
    prog->SetUniformMatrix("MCWC", mcwc);
    // Eye and view direction in (shifted) model coordinates.
    vtkNew<vtkMatrix4x4> wcmc;
    vtkMatrix4x4::Invert(mcwcRaw, wcmc);
    const double* eye = cam->GetPosition();
    const double e4[4] = { eye[0], eye[1], eye[2], 1.0 };
    double emc[4];
    wcmc->MultiplyPoint(e4, emc);
    const float eyeMC[3] = { static_cast<float>(emc[0] / emc[3]),
      static_cast<float>(emc[1] / emc[3]), static_cast<float>(emc[2] / emc[3]) };
    const double* dop = cam->GetDirectionOfProjection();
    const double d4[4] = { dop[0], dop[1], dop[2], 0.0 };
    double dmc[4];
    wcmc->MultiplyPoint(d4, dmc);
    const double dl = std::sqrt(dmc[0] * dmc[0] + dmc[1] * dmc[1] + dmc[2] * dmc[2]);
    const float dirMC[3] = { static_cast<float>(dmc[0] / dl), static_cast<float>(dmc[1] / dl),
      static_cast<float>(dmc[2] / dl) };
    // Near plane distance in model units (the model matrix may scale).
    const double* range = cam->GetClippingRange();
    prog->SetUniformf("nearMC", static_cast<float>(range[0] / dl));
    prog->SetUniform3f("eyeMC", eyeMC);
    prog->SetUniform3f("viewDirMC", dirMC);
    if (exact)
    {
      prog->SetUniformi("mirrored", mcwcRaw->Determinant() < 0.0 ? 1 : 0);
      in.JumpTetTexture->Activate();
      prog->SetUniformi("faceTets", in.JumpTetTexture->GetTextureUnit());
    }
    else
    {
      in.PlaneTexture->Activate();
      prog->SetUniformi("planes", in.PlaneTexture->GetTextureUnit());
    }
  }
  in.Depth->Activate();
  prog->SetUniformi("opaqueDepth", in.Depth->GetTextureUnit());
  if (needCellData)
  {
    in.CellTexture->Activate();
    prog->SetUniformi("cellData", in.CellTexture->GetTextureUnit());
  }
  if (this->CompositeMode == EXP_TEXTURE)
  {
    if (!in.ExpTable->GetHandle())
    {
      std::vector<float> table(ExpTableSize);
      for (int i = 0; i < ExpTableSize; ++i)
      {
        table[i] = static_cast<float>(1.0 - std::exp(-double(ExpTableMax) * i / (ExpTableSize - 1)));
      }
      in.ExpTable->SetContext(renWin);
      in.ExpTable->Create1DFromRaw(ExpTableSize, 1, VTK_FLOAT, table.data());
      in.ExpTable->SetMinificationFilter(vtkTextureObject::Linear);
      in.ExpTable->SetMagnificationFilter(vtkTextureObject::Linear);
      in.ExpTable->SetWrapS(vtkTextureObject::ClampToEdge);
    }
    in.ExpTable->Activate();
    prog->SetUniformi("expTable", in.ExpTable->GetTextureUnit());
    prog->SetUniformf("expTableMax", ExpTableMax);
  }

  auto draw = [&]() {
    vao->Bind();
    if (linearAlpha)
    {
      in.Indices->Bind();
      glDrawElements(GL_LINES_ADJACENCY, static_cast<GLsizei>(4 * in.Tets), GL_UNSIGNED_INT, nullptr);
      in.Indices->Release();
    }
    else if (exact)
    {
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(3 * in.JumpFaces));
    }
    else
    {
      in.FaceIndices->Bind();
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(12 * in.Tets), GL_UNSIGNED_INT, nullptr);
      in.FaceIndices->Release();
    }
    vao->Release();
  };
  auto releaseTextures = [&]() {
    in.Depth->Deactivate();
    if (needCellData)
    {
      in.CellTexture->Deactivate();
    }
    if (exact)
    {
      in.JumpTetTexture->Deactivate();
    }
    else if (!linearAlpha)
    {
      in.PlaneTexture->Deactivate();
    }
    if (this->CompositeMode == EXP_TEXTURE)
    {
      in.ExpTable->Deactivate();
    }
  };

  if (exact)
  {
    // Optical depth, additively, in a 32-bit float target.
    in.Accumulation->SetContext(renWin);
    if (in.AccumulationSize[0] != w || in.AccumulationSize[1] != h)
    {
      in.Accumulation->Allocate2D(w, h, 1, VTK_FLOAT);
      in.Accumulation->SetMinificationFilter(vtkTextureObject::Nearest);
      in.Accumulation->SetMagnificationFilter(vtkTextureObject::Nearest);
      in.AccumulationSize[0] = w;
      in.AccumulationSize[1] = h;
    }
    const float origin[2] = { 0.0f, 0.0f };
    prog->SetUniform2f("viewportOrigin", origin);
    ostate->PushFramebufferBindings();
    in.FBO->SetContext(renWin);
    in.FBO->Bind();
    in.FBO->AddColorAttachment(0U, in.Accumulation);
    in.FBO->ActivateDrawBuffer(0U);
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    draw();
    ostate->PopFramebufferBindings();
    releaseTextures();

    // Resolve once: C (1 - exp(-D)) over the scene.
    if (!in.Resolve)
    {
      in.Resolve.reset(new vtkOpenGLQuadHelper(renWin, nullptr, vtkFlowVolumeResolveFS, ""));
    }
    else
    {
      renWin->GetShaderCache()->ReadyShaderProgram(in.Resolve->Program);
    }
    if (!in.Resolve->Program)
    {
      report("cannot compile the resolve shader.", true);
      ostate->vtkglCullFace(cullMode);
      return;
    }
    ostate->vtkglDisable(GL_CULL_FACE);
    ostate->vtkglViewport(x0, y0, w, h);
    ostate->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    in.Accumulation->Activate();
    in.Resolve->Program->SetUniformi("opticalDepth", in.Accumulation->GetTextureUnit());
    in.Resolve->Program->SetUniform3f("smokeColor", this->SmokeColor);
    in.Resolve->Render();
    in.Accumulation->Deactivate();
  }
  else
  {
    // Straight into the 8-bit frame, as the paper's hardware did.
    const float origin[2] = { static_cast<float>(x0), static_cast<float>(y0) };
    prog->SetUniform2f("viewportOrigin", origin);
    ostate->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    draw();
    releaseTextures();
  }
  ostate->vtkglCullFace(cullMode);
  vtkOpenGLCheckErrorMacro("failed after vtkFlowVolumeMapper::Render");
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
  os << indent << "DensityArrayName: " << (this->DensityArrayName ? this->DensityArrayName : "(none)")
     << "\n";
  os << indent << "Puffs: " << (this->Puffs ? "On" : "Off") << "\n";
  os << indent << "PuffPeriod: " << this->PuffPeriod << "\n";
  os << indent << "PuffDutyCycle: " << this->PuffDutyCycle << "\n";
  os << indent << "PuffPhase: " << this->PuffPhase << "\n";
  os << indent << "StepArrayName: " << (this->StepArrayName ? this->StepArrayName : "(none)") << "\n";
  os << indent << "NumberOfUploadedTets: " << this->NumberOfUploadedTets << "\n";
  os << indent << "NumberOfUploads: " << this->NumberOfUploads << "\n";
  os << indent << "MaximumTextureBufferTexels: " << this->MaximumTextureBufferTexels << "\n";
  os << indent << "SuspendWhileInteracting: " << (this->SuspendWhileInteracting ? "On" : "Off")
     << "\n";
}
