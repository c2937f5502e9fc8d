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
#include <vtkMath.h>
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
#include <cfloat>
#include <chrono>
#include <cmath>
#include <new>
#include <stdexcept>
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
  std::string GeometryKey; // what the buffers hold (mode, cell arrays, limits)
  double TauScale = 1.0;   // the largest density scale (the buffer holds the scales over it)
  double WarnedTau = 0.0;  // the effective tau last warned about as clamped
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
  this->ReleaseGeometry(win);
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
  in.UploadTime = vtkTimeStamp();
  in.UploadedInput = nullptr;
  in.GeometryKey.clear();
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

namespace
{
// Outward faces of a positive tet (0,1,2,3), in the order the shaders read them.
constexpr int FaceOf[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };

// The host allocations of one upload, counted against an optional limit:
// exceeding it throws std::bad_alloc, as a failed allocation does.
struct HostBudget
{
  vtkIdType Limit = 0; // 0: none
  vtkIdType Used = 0;
  vtkIdType Peak = 0;
  vtkIdType Request = 0; // the allocation under way (named when it fails)

  void Take(vtkIdType bytes)
  {
    this->Request = bytes;
    if (this->Limit > 0 && this->Used + bytes > this->Limit)
    {
      throw std::bad_alloc();
    }
  }
  void Taken(vtkIdType bytes)
  {
    this->Used += bytes;
    this->Peak = std::max(this->Peak, this->Used);
    this->Request = 0;
  }
  template <class T>
  void Reserve(std::vector<T>& v, vtkIdType n)
  {
    const vtkIdType bytes = n * static_cast<vtkIdType>(sizeof(T));
    this->Take(bytes);
    v.reserve(static_cast<std::size_t>(n));
    this->Taken(bytes);
  }
  void Bits(std::vector<bool>& v, vtkIdType n)
  {
    this->Take(n / 8 + 1);
    v.assign(static_cast<std::size_t>(n), false);
    this->Taken(n / 8 + 1);
  }
  template <class T>
  void Free(std::vector<T>& v)
  {
    this->Used -= static_cast<vtkIdType>(v.capacity() * sizeof(T));
    std::vector<T>().swap(v);
  }
};

// Point ids and types of the input's cells: straight from the connectivity
// of a vtkUnstructuredGrid, through a vtkIdList otherwise.
struct CellReader
{
  vtkUnstructuredGridBase* Input;
  vtkUnstructuredGrid* Grid;
  vtkNew<vtkIdList> List;
  explicit CellReader(vtkUnstructuredGridBase* input)
    : Input(input)
    , Grid(vtkUnstructuredGrid::SafeDownCast(input))
  {
  }
  int Type(vtkIdType c) { return this->Grid ? this->Grid->GetCellType(c) : this->Input->GetCellType(c); }
  void Points(vtkIdType c, vtkIdType& n, const vtkIdType*& ids)
  {
    if (this->Grid)
    {
      this->Grid->GetCellPoints(c, n, ids);
      return;
    }
    this->Input->GetCellPoints(c, this->List);
    n = this->List->GetNumberOfIds();
    ids = this->List->GetPointer(0);
  }
};

// What the validation pass found; Skip and BadPoints exist only when needed.
struct Validation
{
  vtkIdType Cells = 0, Points = 0;
  vtkIdType NotTet = 0, BadSize = 0, BadId = 0, BadPoint = 0, BadDensity = 0, BadStep = 0;
  vtkIdType NonFinitePoints = 0;
  std::vector<bool> BadPoints; // per point, when NonFinitePoints > 0
  std::vector<bool> Skip;      // per cell, when Invalid() > 0
  double Bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double DensityMax = 0.0;
  vtkIdType Invalid() const
  {
    return this->NotTet + this->BadSize + this->BadId + this->BadPoint + this->BadDensity +
      this->BadStep;
  }
};

// Why cell c cannot be drawn (a Validation counter), or nullptr.
vtkIdType* CellProblem(CellReader& r, vtkIdType c, vtkDataArray* density, vtkDataArray* step,
  Validation& v)
{
  if (r.Type(c) != VTK_TETRA)
  {
    return &v.NotTet;
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  r.Points(c, n, ids);
  if (n != 4)
  {
    return &v.BadSize;
  }
  for (int k = 0; k < 4; ++k)
  {
    if (ids[k] < 0 || ids[k] >= v.Points)
    {
      return &v.BadId;
    }
  }
  if (v.NonFinitePoints)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (v.BadPoints[static_cast<std::size_t>(ids[k])])
      {
        return &v.BadPoint;
      }
    }
  }
  if (density)
  {
    const double s = density->GetComponent(c, 0);
    if (!(s >= 0.0) || !std::isfinite(s))
    {
      return &v.BadDensity;
    }
    v.DensityMax = std::max(v.DensityMax, s);
  }
  if (step && !std::isfinite(step->GetComponent(c, 0)))
  {
    return &v.BadStep;
  }
  return nullptr;
}

// The one validation pass: every point (finite; bounds) and every cell
// (type, size, point ids in range, finite points, density and step values).
void Validate(vtkUnstructuredGridBase* input, vtkDataArray* density, vtkDataArray* step,
  Validation& v, HostBudget& budget)
{
  v.Points = input->GetNumberOfPoints();
  v.Cells = input->GetNumberOfCells();
  for (vtkIdType i = 0; i < v.Points; ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      if (v.NonFinitePoints++ == 0)
      {
        budget.Bits(v.BadPoints, v.Points);
      }
      v.BadPoints[static_cast<std::size_t>(i)] = true;
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      v.Bounds[2 * k] = std::min(v.Bounds[2 * k], x[k]);
      v.Bounds[2 * k + 1] = std::max(v.Bounds[2 * k + 1], x[k]);
    }
  }
  CellReader reader(input);
  for (vtkIdType c = 0; c < v.Cells; ++c)
  {
    if (vtkIdType* why = CellProblem(reader, c, density, step, v))
    {
      if (v.Invalid() == 0)
      {
        budget.Bits(v.Skip, v.Cells);
      }
      ++*why;
      v.Skip[static_cast<std::size_t>(c)] = true;
    }
  }
}

// "a of b cells are not drawn: ..." naming each cause found, or "".
std::string InvalidCellsMessage(const Validation& v, const char* densityName, const char* stepName)
{
  if (v.Invalid() == 0)
  {
    return std::string();
  }
  std::string causes;
  auto add = [&](vtkIdType n, const std::string& what) {
    if (n)
    {
      causes += (causes.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    }
  };
  add(v.NotTet, "not VTK_TETRA (only tetrahedra are drawn)");
  add(v.BadSize, "VTK_TETRA without exactly 4 point ids");
  add(v.BadId, "with a point id outside [0, " + std::to_string(v.Points) + ")");
  add(v.BadPoint, "using a point that is not finite (NaN or Inf; " +
      std::to_string(v.NonFinitePoints) + " such points)");
  add(v.BadDensity, std::string("with a negative or non-finite '") + densityName + "'");
  add(v.BadStep, std::string("with a non-finite '") + stepName + "'");
  return std::to_string(v.Invalid()) + " of " + std::to_string(v.Cells) +
    " cells are not drawn: " + causes + ".";
}

// The four vertices of each drawable tet, positively oriented (degenerate
// tets dropped), and for each its input cell when `cellOf` is wanted.
// `emit(v)` receives the oriented ids; returns the number of degenerate tets.
template <class Emit>
vtkIdType OrientedTets(vtkUnstructuredGridBase* input, const Validation& val, const double shift[3],
  std::vector<unsigned int>* cellOf, Emit&& emit)
{
  CellReader reader(input);
  vtkIdType degenerate = 0;
  for (vtkIdType c = 0; c < val.Cells; ++c)
  {
    if (!val.Skip.empty() && val.Skip[static_cast<std::size_t>(c)])
    {
      continue;
    }
    vtkIdType n = 0;
    const vtkIdType* cp = nullptr;
    reader.Points(c, n, cp);
    vtkIdType v[4] = { cp[0], cp[1], cp[2], cp[3] };
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      input->GetPoint(v[k], p[k]);
      for (int d = 0; d < 3; ++d)
      {
        p[k][d] -= shift[d];
      }
    }
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        e[k][d] = p[k + 1][d] - p[0][d];
      }
    }
    const double vol6 = e[2][0] * (e[0][1] * e[1][2] - e[0][2] * e[1][1]) +
      e[2][1] * (e[0][2] * e[1][0] - e[0][0] * e[1][2]) +
      e[2][2] * (e[0][0] * e[1][1] - e[0][1] * e[1][0]);
    double l2 = 0.0;
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        const double dx = p[b][0] - p[a][0], dy = p[b][1] - p[a][1], dz = p[b][2] - p[a][2];
        l2 = std::max(l2, dx * dx + dy * dy + dz * dz);
      }
    }
    if (!(std::abs(vol6) > 1e-12 * l2 * std::sqrt(l2)))
    {
      ++degenerate; // covers no pixel
      continue;
    }
    if (vol6 < 0.0)
    {
      std::swap(v[0], v[1]);
    }
    if (cellOf)
    {
      cellOf->push_back(static_cast<unsigned int>(c));
    }
    const unsigned int u[4] = { static_cast<unsigned int>(v[0]), static_cast<unsigned int>(v[1]),
      static_cast<unsigned int>(v[2]), static_cast<unsigned int>(v[3]) };
    emit(u);
  }
  return degenerate;
}

// One face of one tet, for pairing faces by sorting: its sorted point ids,
// and tet * 4 + face with, in the top bit, whether sorting the face's
// outward winding took an odd permutation (two tets whose windings have the
// same parity have the same outward normal: a fold). 16 bytes.
struct FaceRef
{
  std::array<unsigned int, 3> Key;
  unsigned int TetFace;
  unsigned int Tet() const { return (this->TetFace & 0x7fffffffU) >> 2; }
  int Face() const { return static_cast<int>(this->TetFace & 3U); }
  bool Odd() const { return (this->TetFace >> 31) != 0; }
};

void AddFaces(std::vector<FaceRef>& refs, const unsigned int v[4])
{
  const unsigned int tet = static_cast<unsigned int>(refs.size() / 4);
  for (int f = 0; f < 4; ++f)
  {
    FaceRef r;
    r.Key = { v[FaceOf[f][0]], v[FaceOf[f][1]], v[FaceOf[f][2]] };
    // Sorting three values: an odd number of swaps is an odd permutation.
    bool odd = false;
    auto order = [&](unsigned int& a, unsigned int& b) {
      if (b < a)
      {
        std::swap(a, b);
        odd = !odd;
      }
    };
    order(r.Key[0], r.Key[1]);
    order(r.Key[1], r.Key[2]);
    order(r.Key[0], r.Key[1]);
    r.TetFace = (tet << 2 | static_cast<unsigned int>(f)) | (odd ? 0x80000000U : 0U);
    refs.push_back(r);
  }
}
}

// What one upload holds on the host (see UploadGeometry).
struct vtkFlowVolumeMapper::UploadState
{
  HostBudget Budget;
  vtkDataArray* Density = nullptr; // used when Compressible
  vtkDataArray* Step = nullptr;    // used when Puffs
  std::vector<FaceRef> Refs;       // Exact: 4 faces per tet
  std::vector<unsigned int> Ids;   // other modes: 4 vertices per tet
  std::vector<unsigned int> CellOf; // with cell data: the input cell of each tet
};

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
void vtkFlowVolumeMapper::ReleaseGeometry(vtkWindow* win)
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
  in.BoundProgram = nullptr;
  in.CellDataUploaded = false;
  in.Valid = false;
  in.Tets = 0;
  this->NumberOfUploadedTets = 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkFlowVolumeMapper::EstimateHostBytes(
  vtkIdType points, vtkIdType tets, int mode, bool cellData)
{
  // The peak of the buffers Upload holds at once (see UploadGeometry), with
  // the worst case of 4 jump faces per tet in Exact mode.
  const vtkIdType cd = cellData ? 4 * tets : 0; // cell of each tet
  const vtkIdType data = cellData ? 8 * tets : 0;
  if (mode == EXACT)
  {
    return cd + std::max<vtkIdType>(64 * tets + 4 * 44 * tets, data);
  }
  const vtkIdType ids = 16 * tets;
  if (mode == EXP_TEXTURE)
  {
    return cd + ids + std::max({ 12 * points, 48 * tets, 64 * tets, data });
  }
  return cd + ids + std::max(12 * points, data);
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UploadBuffer(
  vtkOpenGLBufferObject* buffer, const void* data, std::size_t bytes, int type)
{
  while (glGetError() != GL_NO_ERROR)
  {
  }
  const bool ok = buffer->Upload(static_cast<const char*>(data), bytes,
    static_cast<vtkOpenGLBufferObject::ObjectType>(type));
  if (!ok || glGetError() == GL_OUT_OF_MEMORY)
  {
    this->Report("the GPU could not take a buffer of " + std::to_string(bytes) + " bytes for " +
        std::to_string(this->Internal->Tets) + " tetrahedra (out of GPU memory?); nothing is drawn.",
      true);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UploadGeometry(
  vtkOpenGLRenderWindow* renWin, vtkUnstructuredGridBase* input, UploadState& s)
{
  Internals& in = *this->Internal;
  HostBudget& budget = s.Budget;
  vtkDataArray* density = s.Density;
  vtkDataArray* step = s.Step;
  const bool needCellData = this->Compressible || this->Puffs;
  const auto t0 = std::chrono::steady_clock::now();
  Validation val;
  Validate(input, density, step, val, budget);
  const auto t1 = std::chrono::steady_clock::now();
  this->LastValidationSeconds = std::chrono::duration<double>(t1 - t0).count();
  const std::string invalid = InvalidCellsMessage(val, this->DensityArrayName ? this->DensityArrayName : "",
    this->StepArrayName ? this->StepArrayName : "");
  for (int k = 0; k < 3; ++k)
  {
    in.Shift[k] = val.Bounds[2 * k] <= val.Bounds[2 * k + 1]
      ? 0.5 * (val.Bounds[2 * k] + val.Bounds[2 * k + 1])
      : 0.0;
    if (0.5 * (val.Bounds[2 * k + 1] - val.Bounds[2 * k]) > static_cast<double>(FLT_MAX))
    {
      this->Report("the points span more than the float range along axis " + std::to_string(k) +
          " (from " + std::to_string(val.Bounds[2 * k]) + " to " +
          std::to_string(val.Bounds[2 * k + 1]) + "); nothing is drawn.",
        true);
      return false;
    }
  }
  in.TauScale = density && val.DensityMax > 0.0 ? val.DensityMax : 1.0;

  // Drawable tets, oriented. Exact mode keeps only their faces (paired by
  // sorting); the other modes keep their vertex ids.
  const vtkIdType candidates = val.Cells - val.Invalid();
  std::vector<unsigned int>& cellOf = s.CellOf;
  std::vector<unsigned int>& ids = s.Ids;
  std::vector<FaceRef>& refs = s.Refs;
  if (needCellData)
  {
    budget.Reserve(cellOf, candidates);
  }
  const bool exact = this->CompositeMode == EXACT;
  vtkIdType degenerate = 0;
  if (exact)
  {
    budget.Reserve(refs, 4 * candidates);
    degenerate = OrientedTets(input, val, in.Shift, needCellData ? &cellOf : nullptr,
      [&](const unsigned int v[4]) { AddFaces(refs, v); });
    in.Tets = static_cast<vtkIdType>(refs.size() / 4);
  }
  else
  {
    budget.Reserve(ids, 4 * candidates);
    degenerate = OrientedTets(input, val, in.Shift, needCellData ? &cellOf : nullptr,
      [&](const unsigned int v[4]) { ids.insert(ids.end(), v, v + 4); });
    in.Tets = static_cast<vtkIdType>(ids.size() / 4);
  }
  if (in.Tets == 0)
  {
    std::string msg = "nothing to draw: ";
    if (!invalid.empty())
    {
      msg += invalid + (degenerate ? " The other " + std::to_string(degenerate) +
                             " tetrahedra are degenerate (zero volume)."
                                   : std::string());
    }
    else
    {
      msg += "all " + std::to_string(degenerate) + " tetrahedra are degenerate (zero volume).";
    }
    this->Report(msg, !invalid.empty());
    return false;
  }
  if (!invalid.empty())
  {
    this->Report(invalid + " The other " + std::to_string(in.Tets) + " are drawn.", false);
  }
  ++this->NumberOfUploads;
  const bool ok =
    exact ? this->UploadFaces(renWin, input, s, needCellData) : this->UploadTets(renWin, input, s);
  if (!ok || (needCellData && !this->UploadCellData(renWin, s)))
  {
    return false;
  }
  this->LastHostPeakBytes = budget.Peak;
  this->LastPreparationSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UploadTets(
  vtkOpenGLRenderWindow* renWin, vtkUnstructuredGridBase* input, UploadState& s)
{
  Internals& in = *this->Internal;
  HostBudget& budget = s.Budget;
  const std::vector<unsigned int>& ids = s.Ids;
  const vtkIdType nPts = input->GetNumberOfPoints();
  {
    std::vector<float> pts;
    budget.Reserve(pts, 3 * nPts);
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      double x[3];
      input->GetPoint(i, x);
      for (int k = 0; k < 3; ++k)
      {
        pts.push_back(static_cast<float>(x[k] - in.Shift[k]));
      }
    }
    if (!this->UploadBuffer(in.Points, pts.data(), pts.size() * sizeof(float),
          vtkOpenGLBufferObject::ArrayBuffer))
    {
      return false;
    }
    budget.Free(pts);
  }
  if (this->CompositeMode == LINEAR_ALPHA)
  {
    return this->UploadBuffer(in.Indices, ids.data(), ids.size() * sizeof(unsigned int),
      vtkOpenGLBufferObject::ElementArrayBuffer);
  }
  // ExpTexture: per tet its four outward faces and their planes, in the
  // order the fragment shader reads them (gl_PrimitiveID / 4 = tet).
  {
    std::vector<unsigned int> faces;
    budget.Reserve(faces, 3 * static_cast<vtkIdType>(ids.size()));
    for (std::size_t t = 0; t < ids.size(); t += 4)
    {
      for (const auto& f : FaceOf)
      {
        for (int k = 0; k < 3; ++k)
        {
          faces.push_back(ids[t + f[k]]);
        }
      }
    }
    if (!this->UploadBuffer(in.FaceIndices, faces.data(), faces.size() * sizeof(unsigned int),
          vtkOpenGLBufferObject::ElementArrayBuffer))
    {
      return false;
    }
    budget.Free(faces);
  }
  std::vector<float> planes;
  budget.Reserve(planes, 4 * static_cast<vtkIdType>(ids.size()));
  for (std::size_t t = 0; t < ids.size(); t += 4)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      input->GetPoint(ids[t + k], p[k]);
      for (int d = 0; d < 3; ++d)
      {
        p[k][d] -= in.Shift[d];
      }
    }
    for (const auto& f : FaceOf)
    {
      double u[3], w[3];
      for (int d = 0; d < 3; ++d)
      {
        u[d] = p[f[1]][d] - p[f[0]][d];
        w[d] = p[f[2]][d] - p[f[0]][d];
      }
      double m[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0] };
      const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      for (int d = 0; d < 3; ++d)
      {
        m[d] /= len;
        planes.push_back(static_cast<float>(m[d]));
      }
      planes.push_back(static_cast<float>(m[0] * p[f[0]][0] + m[1] * p[f[0]][1] + m[2] * p[f[0]][2]));
    }
  }
  if (!this->UploadBuffer(in.PlaneBuffer, planes.data(), planes.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer))
  {
    return false;
  }
  in.PlaneTexture->SetContext(renWin);
  in.PlaneTexture->CreateTextureBuffer(
    static_cast<unsigned int>(4 * in.Tets), 4, VTK_FLOAT, in.PlaneBuffer);
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UploadFaces(
  vtkOpenGLRenderWindow* renWin, vtkUnstructuredGridBase* input, UploadState& s, bool everyFace)
{
  Internals& in = *this->Internal;
  HostBudget& budget = s.Budget;
  std::vector<FaceRef>& refs = s.Refs;
  // Faces of the tet mesh, paired by sorting: a face of one tet is on the
  // boundary, a face of two is interior. With uniform tau only the boundary
  // (and folds) can change the optical depth (see vtkFlowVolumeJumpVS.glsl).
  std::sort(refs.begin(), refs.end(), [](const FaceRef& a, const FaceRef& b) {
    return a.Key != b.Key ? a.Key < b.Key
                          : (a.TetFace & 0x7fffffffU) < (b.TetFace & 0x7fffffffU);
  });
  // Is the second tet across the face (the usual case) or on the same side
  // (a fold: an inverted tet)? Decided combinatorially: the two tets'
  // outward windings have the same parity. (A geometric side test is
  // ill-conditioned on slivers, and a wrong answer costs 2 tau t.)
  auto forEachJump = [&](auto&& use) {
    for (std::size_t i = 0; i < refs.size();)
    {
      std::size_t j = i + 1;
      while (j < refs.size() && refs[j].Key == refs[i].Key)
      {
        ++j;
      }
      const bool boundary = j - i == 1;
      const bool fold = !boundary && refs[i].Odd() == refs[i + 1].Odd();
      if (boundary || fold || everyFace)
      {
        use(refs[i], boundary ? nullptr : &refs[i + 1], fold);
      }
      i = j;
    }
  };
  vtkIdType jumps = 0;
  forEachJump([&](const FaceRef&, const FaceRef*, bool) { ++jumps; });
  std::vector<float> jv, jt;
  budget.Reserve(jv, 9 * std::max<vtkIdType>(jumps, 1));
  budget.Reserve(jt, 2 * std::max<vtkIdType>(jumps, 1));
  forEachJump([&](const FaceRef& r, const FaceRef* r1, bool fold) {
    // The face wound outward from its first tet: the sorted key, swapped
    // back when the winding was an odd permutation of it.
    unsigned int w[3] = { r.Key[0], r.Key[1], r.Key[2] };
    if (r.Odd())
    {
      std::swap(w[1], w[2]);
    }
    for (unsigned int id : w)
    {
      double q[3];
      input->GetPoint(id, q);
      for (int d = 0; d < 3; ++d)
      {
        jv.push_back(static_cast<float>(q[d] - in.Shift[d]));
      }
    }
    jt.push_back(static_cast<float>(r.Tet()));
    jt.push_back(r1 ? static_cast<float>(r1->Tet() + 1) * (fold ? -1.0f : 1.0f) : 0.0f);
  });
  budget.Free(refs);
  in.JumpFaces = jumps;
  if (jumps == 0)
  {
    jv.assign(9, 0.0f);
    jt.assign(2, 0.0f);
  }
  if (!this->UploadBuffer(in.JumpVertices, jv.data(), jv.size() * sizeof(float),
        vtkOpenGLBufferObject::ArrayBuffer))
  {
    return false;
  }
  budget.Free(jv);
  if (!this->UploadBuffer(in.JumpTetBuffer, jt.data(), jt.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer))
  {
    return false;
  }
  in.JumpTetTexture->SetContext(renWin);
  in.JumpTetTexture->CreateTextureBuffer(
    static_cast<unsigned int>(jt.size() / 2), 2, VTK_FLOAT, in.JumpTetBuffer);
  return true;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::UploadCellData(vtkOpenGLRenderWindow* renWin, UploadState& s)
{
  Internals& in = *this->Internal;
  HostBudget& budget = s.Budget;
  vtkDataArray* density = s.Density;
  vtkDataArray* step = s.Step;
  const std::vector<unsigned int>& cellOf = s.CellOf;
  // Per tet: the density scale over the largest (tau is scaled by that
  // instead, so nothing in the shaders exceeds 1) and the layer index.
  std::vector<float> cd;
  budget.Reserve(cd, 2 * static_cast<vtkIdType>(cellOf.size()));
  for (unsigned int c : cellOf)
  {
    cd.push_back(density ? static_cast<float>(density->GetComponent(c, 0) / in.TauScale) : 1.0f);
    cd.push_back(step ? static_cast<float>(step->GetComponent(c, 0)) : 0.0f);
  }
  if (!this->UploadBuffer(in.CellBuffer, cd.data(), cd.size() * sizeof(float),
        vtkOpenGLBufferObject::TextureBuffer))
  {
    return false;
  }
  in.CellTexture->SetContext(renWin);
  in.CellTexture->CreateTextureBuffer(
    static_cast<unsigned int>(cellOf.size()), 2, VTK_FLOAT, in.CellBuffer);
  in.CellDataUploaded = true;
  return true;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkFlowVolumeMapper::CellArray(
  vtkUnstructuredGridBase* input, bool used, const char* name, const char* property, const char* fallback)
{
  if (!used)
  {
    return nullptr;
  }
  vtkDataArray* a = name ? input->GetCellData()->GetArray(name) : nullptr;
  const std::string what = std::string(property) + ": the cell array '" + (name ? name : "") + "'";
  if (!a)
  {
    this->Report(what + " is missing; " + fallback + ".", false);
    return nullptr;
  }
  if (a->GetNumberOfTuples() < input->GetNumberOfCells())
  {
    this->Report(what + " has " + std::to_string(a->GetNumberOfTuples()) + " values for " +
        std::to_string(input->GetNumberOfCells()) + " cells: ignored; " + fallback + ".",
      false);
    return nullptr;
  }
  return a;
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeMapper::PrepareAndUpload(vtkOpenGLRenderWindow* renWin, vtkUnstructuredGridBase* input)
{
  const vtkIdType nCells = input->GetNumberOfCells();
  const vtkIdType nPts = input->GetNumberOfPoints();
  if (nCells == 0 || nPts == 0)
  {
    return false; // nothing to draw, nothing to say
  }
  auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
  if (grid && (!grid->GetCellTypesArray() || grid->GetCellTypesArray()->GetNumberOfValues() < nCells))
  {
    this->Report("the grid's cell types array is shorter than its " + std::to_string(nCells) +
        " cells; nothing is drawn.",
      true);
    return false;
  }
  if (nPts > 0xffffffffLL)
  {
    this->Report(std::to_string(nPts) + " points are too many for 32-bit indices; nothing is drawn.", true);
    return false;
  }
  // Buffer limits: 4 plane texels per tet, up to 4 jump faces per tet, 4
  // faces per tet numbered in 31 bits.
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  vtkIdType limit = static_cast<vtkIdType>(maxTexels);
  if (this->MaximumTextureBufferTexels > 0)
  {
    limit = limit > 0 ? std::min(limit, this->MaximumTextureBufferTexels)
                      : this->MaximumTextureBufferTexels;
  }
  const vtkIdType need = 4 * nCells;
  if ((limit > 0 && need > limit) || need > 0x7fffffffLL)
  {
    this->Report(std::to_string(nCells) + " tetrahedra need " + std::to_string(need) +
        " texels of texture buffer, more than the limit of " + std::to_string(limit) +
        " (GL_MAX_TEXTURE_BUFFER_SIZE, or MaximumTextureBufferTexels); nothing is drawn. "
        "Split the flow volume (fewer steps per piece) or run it in parallel.",
      true);
    return false;
  }
  UploadState s;
  s.Budget.Limit = this->MaximumHostBytes;
  s.Density = this->CellArray(input, this->Compressible, this->DensityArrayName, "Compressible",
    "a scale of 1 is used");
  s.Step = this->CellArray(
    input, this->Puffs, this->StepArrayName, "Puffs", "every tet is in layer 0");
  try
  {
    return this->UploadGeometry(renWin, input, s);
  }
  catch (const std::exception& e) // std::bad_alloc, std::length_error
  {
    const vtkIdType estimate = EstimateHostBytes(
      nPts, nCells, this->CompositeMode, this->Compressible || this->Puffs);
    this->Report(std::string("out of host memory preparing ") + std::to_string(nCells) +
        " cells for the GPU (" + e.what() + "): an allocation of " +
        std::to_string(s.Budget.Request) + " bytes failed with " + std::to_string(s.Budget.Used) +
        " held; the upload needs up to " + std::to_string(estimate) + " bytes (" +
        std::to_string(estimate / nCells) + " per cell) besides the input" +
        (this->MaximumHostBytes > 0
            ? ", more than MaximumHostBytes (" + std::to_string(this->MaximumHostBytes) + ")"
            : std::string()) +
        "; nothing is drawn.",
      true);
    return false;
  }
}

//------------------------------------------------------------------------------
double vtkFlowVolumeMapper::EffectiveTau()
{
  // tau times the largest density scale (the shaders see the scales over
  // it), clamped to the largest float: fully opaque wherever there is smoke.
  Internals& in = *this->Internal;
  const double tau = this->Tau * in.TauScale;
  if (tau <= static_cast<double>(FLT_MAX))
  {
    return tau;
  }
  if (in.WarnedTau != tau)
  {
    in.WarnedTau = tau;
    vtkWarningMacro(<< "Tau (" << this->Tau << ")"
                    << (in.TauScale != 1.0 ? " times the largest density scale" : "")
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
  auto report = [this](const std::string& msg, bool error) { this->Report(msg, error); };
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
  if (!(this->Tau >= 0.0)) // SetTau refuses NaN and negative values; a subclass may not
  {
    report("Tau must be >= 0 (it is " + std::to_string(this->Tau) + "); nothing is drawn.", false);
    return;
  }
  if (this->Puffs && !(this->PuffPeriod > 0.0))
  {
    report("PuffPeriod must be positive; nothing is drawn.", false);
    return;
  }

  // Upload when the data, or what the buffers must hold, changed. The old
  // buffers go first: nothing stale is drawn, and their memory is free for
  // the new ones.
  vtkUnstructuredGridBase* input = this->GetInput();
  const bool needCellData = this->Compressible || this->Puffs;
  const std::string key = std::string(this->Compressible ? "C" : "") +
    (this->DensityArrayName ? this->DensityArrayName : "") + "|" + (this->Puffs ? "P" : "") +
    (this->StepArrayName ? this->StepArrayName : "") + "|" + std::to_string(this->CompositeMode) +
    "|" + std::to_string(this->MaximumHostBytes) + "|" +
    std::to_string(this->MaximumTextureBufferTexels);
  if (!input)
  {
    this->ReleaseGeometry(renWin);
    in.UploadedInput = nullptr;
    return;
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
      this->NumberOfUploadedTets = in.Tets;
      in.FaceProgram = nullptr;
      in.BoundProgram = nullptr;
      in.JumpProgram = nullptr;
    }
    else
    {
      this->ReleaseGeometry(renWin);
    }
  }
  if (!in.Valid || in.Tets == 0 || this->Tau == 0.0)
  {
    return;
  }
  const float tau = static_cast<float>(this->EffectiveTau());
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

  // Exact mode accumulates the geometric sum of the density scales times
  // the distances; tau multiplies it once, in the resolve pass.
  prog->SetUniformf("tau", exact ? 1.0f : tau);
  prog->SetUniformi("compressible", this->Compressible ? 1 : 0);
  prog->SetUniformi("puffs", this->Puffs ? 1 : 0);
  prog->SetUniformf("puffPeriod", static_cast<float>(this->PuffPeriod));
  prog->SetUniformf("puffDuty", static_cast<float>(this->PuffDutyCycle));
  // The phase modulo the period, in double: a large phase (a long
  // animation) keeps its fraction in the float uniform.
  const double phase = this->PuffPhase - this->PuffPeriod * std::floor(this->PuffPhase / this->PuffPeriod);
  prog->SetUniformf("puffPhase", static_cast<float>(std::isfinite(phase) ? phase : 0.0));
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
    in.Resolve->Program->SetUniformf("tau", tau);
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
double* vtkFlowVolumeMapper::GetBounds()
{
  double* b = this->Superclass::GetBounds();
  vtkUnstructuredGridBase* input = this->GetInput();
  if (!b || !input || (std::isfinite(b[0]) && std::isfinite(b[1]) && std::isfinite(b[2]) &&
                        std::isfinite(b[3]) && std::isfinite(b[4]) && std::isfinite(b[5])))
  {
    return b;
  }
  double r[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      for (int k = 0; k < 3; ++k)
      {
        r[2 * k] = std::min(r[2 * k], x[k]);
        r[2 * k + 1] = std::max(r[2 * k + 1], x[k]);
      }
    }
  }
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
  os << indent << "MaximumHostBytes: " << this->MaximumHostBytes << "\n";
  os << indent << "LastValidationSeconds: " << this->LastValidationSeconds << "\n";
  os << indent << "LastPreparationSeconds: " << this->LastPreparationSeconds << "\n";
  os << indent << "LastHostPeakBytes: " << this->LastHostPeakBytes << "\n";
  os << indent << "SuspendWhileInteracting: " << (this->SuspendWhileInteracting ? "On" : "Off")
     << "\n";
}
