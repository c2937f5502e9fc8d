// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeTetMesh.h"

#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridBase.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <utility>

namespace
{
using Validation = vtkFlowVolumeTetMesh::Validation;

// Outward faces of a positive tet (0,1,2,3), in the order the shaders read them.
constexpr int FaceOf[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };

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
  int Type(vtkIdType c)
  {
    return this->Grid ? this->Grid->GetCellType(c) : this->Input->GetCellType(c);
  }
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

// Why cell c cannot be drawn (a Validation counter), or nullptr.
vtkIdType* CellProblem(CellReader& r, vtkIdType c, vtkDataArray* density, vtkDataArray* step,
  vtkDataArray* time, Validation& v)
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
    v.MaximumDensityScale = std::max(v.MaximumDensityScale, s);
  }
  if (step && !std::isfinite(step->GetComponent(c, 0)))
  {
    return &v.BadStep;
  }
  for (int k = 0; time && k < 4; ++k)
  {
    if (!std::isfinite(time->GetComponent(ids[k], 0)))
    {
      return &v.BadTime;
    }
  }
  return nullptr;
}

// The one validation pass: every point (finite; bounds) and every cell
// (type, size, point ids in range, finite points, density and step values).
void ValidateInput(vtkUnstructuredGridBase* input, vtkDataArray* density, vtkDataArray* step,
  vtkDataArray* time, Validation& v, vtkFlowVolumeHostBudget& budget)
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
    if (vtkIdType* why = CellProblem(reader, c, density, step, time, v))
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

}

//------------------------------------------------------------------------------
vtkFlowVolumeTetMesh::vtkFlowVolumeTetMesh(
  vtkUnstructuredGridBase* input, vtkDataArray* density, vtkDataArray* step, vtkIdType hostLimit)
  : Input(input)
  , Density(density)
  , Step(step)
{
  this->Budget.Limit = hostLimit;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::Validate()
{
  ValidateInput(this->Input, this->Density, this->Step, this->Time, this->Checked, this->Budget);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeTetMesh::InvalidCellsMessage(
  const char* densityName, const char* stepName) const
{
  const Validation& v = this->Checked;
  if (v.Invalid() == 0)
  {
    return std::string();
  }
  std::string causes;
  auto add = [&](vtkIdType n, const std::string& what)
  {
    if (n)
    {
      causes += (causes.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    }
  };
  add(v.NotTet, "not VTK_TETRA (only tetrahedra are drawn)");
  add(v.BadSize, "VTK_TETRA without exactly 4 point ids");
  add(v.BadId, "with a point id outside [0, " + std::to_string(v.Points) + ")");
  add(v.BadPoint,
    "using a point that is not finite (NaN or Inf; " + std::to_string(v.NonFinitePoints) +
      " such points)");
  add(v.BadDensity, std::string("with a negative or non-finite '") + densityName + "'");
  add(v.BadStep, std::string("with a non-finite '") + stepName + "'");
  add(v.BadTime, "using a point whose release time (growth) is not finite");
  return std::to_string(v.Invalid()) + " of " + std::to_string(v.Cells) +
    " cells are not drawn: " + causes + ".";
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeTetMesh::CenterPoints()
{
  const Validation& val = this->Checked;
  for (int k = 0; k < 3; ++k)
  {
    this->Shift[k] = val.Bounds[2 * k] <= val.Bounds[2 * k + 1]
      ? 0.5 * (val.Bounds[2 * k] + val.Bounds[2 * k + 1])
      : 0.0;
    if (0.5 * (val.Bounds[2 * k + 1] - val.Bounds[2 * k]) > static_cast<double>(FLT_MAX))
    {
      return "the points span more than the float range along axis " + std::to_string(k) +
        " (from " + std::to_string(val.Bounds[2 * k]) + " to " +
        std::to_string(val.Bounds[2 * k + 1]) + "); nothing is drawn.";
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
double vtkFlowVolumeTetMesh::GetMaximumDensityScale() const
{
  return this->Density && this->Checked.MaximumDensityScale > 0.0
    ? this->Checked.MaximumDensityScale
    : 1.0;
}

//------------------------------------------------------------------------------
vtkIdType vtkFlowVolumeTetMesh::Orient(bool faces, bool cells, bool vertices)
{
  const Validation& val = this->Checked;
  const vtkIdType candidates = val.Cells - val.Invalid();
  std::vector<unsigned int>* cellOf = cells ? &this->CellOf : nullptr;
  if (cells)
  {
    this->Budget.Reserve(this->CellOf, candidates);
  }
  vtkIdType degenerate = 0;
  if (faces)
  {
    this->Budget.Reserve(this->Faces, 4 * candidates);
    if (vertices)
    {
      this->Budget.Reserve(this->Vertices, 4 * candidates);
    }
    degenerate = OrientedTets(this->Input, val, this->Shift, cellOf,
      [&](const unsigned int v[4])
      {
        this->AddFaces(v);
        if (vertices)
        {
          this->Vertices.insert(this->Vertices.end(), v, v + 4);
        }
      });
    this->Tets = static_cast<vtkIdType>(this->Faces.size() / 4);
  }
  else
  {
    std::vector<unsigned int>& ids = this->Vertices;
    this->Budget.Reserve(ids, 4 * candidates);
    degenerate = OrientedTets(this->Input, val, this->Shift, cellOf,
      [&](const unsigned int v[4]) { ids.insert(ids.end(), v, v + 4); });
    this->Tets = static_cast<vtkIdType>(ids.size() / 4);
  }
  return degenerate;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::AddFaces(const unsigned int v[4])
{
  const unsigned int tet = static_cast<unsigned int>(this->Faces.size() / 4);
  for (int f = 0; f < 4; ++f)
  {
    FaceRef r;
    r.Key = { v[FaceOf[f][0]], v[FaceOf[f][1]], v[FaceOf[f][2]] };
    // Sorting three values: an odd number of swaps is an odd permutation.
    bool odd = false;
    auto order = [&](unsigned int& a, unsigned int& b)
    {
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
    this->Faces.push_back(r);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::ShiftedPoints(std::vector<float>& pts)
{
  const vtkIdType nPts = this->Input->GetNumberOfPoints();
  this->Budget.Reserve(pts, 3 * nPts);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    double x[3];
    this->Input->GetPoint(i, x);
    for (int k = 0; k < 3; ++k)
    {
      pts.push_back(static_cast<float>(x[k] - this->Shift[k]));
    }
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::FaceIndices(std::vector<unsigned int>& faces)
{
  const std::vector<unsigned int>& ids = this->Vertices;
  this->Budget.Reserve(faces, 3 * static_cast<vtkIdType>(ids.size()));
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
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::FacePlanes(std::vector<float>& planes)
{
  const std::vector<unsigned int>& ids = this->Vertices;
  this->Budget.Reserve(planes, 4 * static_cast<vtkIdType>(ids.size()));
  for (std::size_t t = 0; t < ids.size(); t += 4)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      this->Input->GetPoint(ids[t + k], p[k]);
      for (int d = 0; d < 3; ++d)
      {
        p[k][d] -= this->Shift[d];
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
      planes.push_back(
        static_cast<float>(m[0] * p[f[0]][0] + m[1] * p[f[0]][1] + m[2] * p[f[0]][2]));
    }
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkFlowVolumeTetMesh::JumpFaces(
  bool everyFace, std::vector<float>& jv, std::vector<float>& jt, std::vector<float>* times)
{
  std::vector<FaceRef>& refs = this->Faces;
  // Faces of the tet mesh, paired by sorting: a face of one tet is on the
  // boundary, a face of two is interior. With uniform tau only the boundary
  // (and folds) can change the optical depth (see vtkFlowVolumeJumpVS.glsl).
  std::sort(refs.begin(), refs.end(),
    [](const FaceRef& a, const FaceRef& b) {
      return a.Key != b.Key ? a.Key < b.Key : (a.TetFace & 0x7fffffffU) < (b.TetFace & 0x7fffffffU);
    });
  // Is the second tet across the face (the usual case) or on the same side
  // (a fold: an inverted tet)? Decided combinatorially: the two tets'
  // outward windings have the same parity. (A geometric side test is
  // ill-conditioned on slivers, and a wrong answer costs 2 tau t.)
  auto forEachJump = [&](auto&& use)
  {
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
  this->Budget.Reserve(jv, 9 * std::max<vtkIdType>(jumps, 1));
  this->Budget.Reserve(jt, 2 * std::max<vtkIdType>(jumps, 1));
  if (times)
  {
    this->Budget.Reserve(*times, 3 * std::max<vtkIdType>(jumps, 1));
  }
  forEachJump(
    [&](const FaceRef& r, const FaceRef* r1, bool fold)
    {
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
        this->Input->GetPoint(id, q);
        for (int d = 0; d < 3; ++d)
        {
          jv.push_back(static_cast<float>(q[d] - this->Shift[d]));
        }
        if (times)
        {
          times->push_back(static_cast<float>(this->TimeOf(id)));
        }
      }
      jt.push_back(static_cast<float>(r.Tet()));
      jt.push_back(r1 ? static_cast<float>(r1->Tet() + 1) * (fold ? -1.0f : 1.0f) : 0.0f);
    });
  this->Budget.Free(refs);
  if (jumps == 0)
  {
    jv.assign(9, 0.0f);
    jt.assign(2, 0.0f);
    if (times)
    {
      times->assign(3, 0.0f);
    }
  }
  return jumps;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::CellValues(std::vector<float>& cd)
{
  // Per tet: the density scale over the largest (tau is scaled by that
  // instead, so nothing in the shaders exceeds 1) and the layer index.
  const double maximumScale = this->GetMaximumDensityScale();
  this->Budget.Reserve(cd, 2 * static_cast<vtkIdType>(this->CellOf.size()));
  for (unsigned int c : this->CellOf)
  {
    cd.push_back(
      this->Density ? static_cast<float>(this->Density->GetComponent(c, 0) / maximumScale) : 1.0f);
    cd.push_back(this->Step ? static_cast<float>(this->Step->GetComponent(c, 0)) : 0.0f);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::PointTimes(std::vector<float>& times)
{
  const vtkIdType nPts = this->Input->GetNumberOfPoints();
  this->Budget.Reserve(times, nPts);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    times.push_back(static_cast<float>(this->TimeOf(i)));
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeTetMesh::TimePlanes(std::vector<float>& planes)
{
  const std::vector<unsigned int>& ids = this->Vertices;
  this->Budget.Reserve(planes, static_cast<vtkIdType>(ids.size()));
  for (std::size_t t = 0; t < ids.size(); t += 4)
  {
    double p[4][3], T[4];
    for (int k = 0; k < 4; ++k)
    {
      this->Input->GetPoint(ids[t + k], p[k]);
      for (int d = 0; d < 3; ++d)
      {
        p[k][d] -= this->Shift[d];
      }
      T[k] = this->TimeOf(ids[t + k]);
    }
    // g solves (p_k - p_0) . g = T_k - T_0 (k = 1..3), by Cramer's rule:
    // g = sum_k (T_k - T_0) (e_k+1 x e_k+2) / (e_1 . (e_2 x e_3)).
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        e[k][d] = p[k + 1][d] - p[0][d];
      }
    }
    double g[3] = { 0.0, 0.0, 0.0 };
    const auto cross = [&](int a, int b, int d)
    { return e[a][(d + 1) % 3] * e[b][(d + 2) % 3] - e[a][(d + 2) % 3] * e[b][(d + 1) % 3]; };
    double det = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      det += e[0][d] * cross(1, 2, d);
    }
    for (int d = 0; d < 3; ++d)
    {
      g[d] = ((T[1] - T[0]) * cross(1, 2, d) + (T[2] - T[0]) * cross(2, 0, d) +
               (T[3] - T[0]) * cross(0, 1, d)) /
        det; // Orient() dropped the degenerate tets: det != 0
    }
    for (int d = 0; d < 3; ++d)
    {
      planes.push_back(static_cast<float>(g[d]));
    }
    planes.push_back(static_cast<float>(T[0] - (g[0] * p[0][0] + g[1] * p[0][1] + g[2] * p[0][2])));
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkFlowVolumeTetMesh::EstimateHostBytes(
  vtkIdType points, vtkIdType tets, bool exact, bool expTexture, bool cellData, bool growth)
{
  // The peak of the buffers an upload holds at once (in the order
  // vtkFlowVolumeMeshBuffers fills and frees them), with the worst case of
  // 4 jump faces per tet in Exact mode. Growth adds the time planes (16 per
  // tet; Exact: the vertex ids, 16 per tet, the jump vertices' times, 12
  // per face, and the points and their times, 16 per point).
  const vtkIdType cd = cellData ? 4 * tets : 0; // cell of each tet
  const vtkIdType data = cellData ? 8 * tets : 0;
  const vtkIdType planes = growth ? 16 * tets : 0;
  if (exact)
  {
    const vtkIdType ids = growth ? 16 * tets : 0;
    return cd + ids +
      std::max({ 64 * tets + 4 * (44 + (growth ? 12 : 0)) * tets, data, growth ? 16 * points : 0 });
  }
  const vtkIdType ids = 16 * tets;
  if (expTexture)
  {
    return cd + ids + std::max({ 12 * points, 48 * tets, 64 * tets, data, planes });
  }
  return cd + ids + std::max({ 12 * points, data, planes });
}
