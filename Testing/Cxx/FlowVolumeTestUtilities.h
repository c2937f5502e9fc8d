// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeTestUtilities.h
 * @brief Shared checks of the FlowVolumes tests: mesh conformity, volumes,
 * error capture (fvtest::Messages of FlowVolumeTestMessages.h).
 */
#ifndef FlowVolumeTestUtilities_h
#define FlowVolumeTestUtilities_h

#include "FlowVolumeTestMessages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fvtest
{

#define FV_CHECK(cond, ...)                                                                        \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::printf("FAILED %s:%d: %s: ", __FILE__, __LINE__, #cond);                                \
      std::printf(__VA_ARGS__);                                                                    \
      std::printf("\n");                                                                           \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (0)

/// Largest distance between the points of a and b (HUGE_VAL when their
/// point or cell counts differ, or they are empty).
inline double MaxDistance(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells() || a->GetNumberOfPoints() == 0)
  {
    return HUGE_VAL;
  }
  double d = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    d = std::max(d, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return d;
}

inline double Count(vtkUnstructuredGrid* ug, const char* name)
{
  vtkDataArray* a = ug->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : -1.0;
}

inline double SignedVolume(vtkPoints* pts, const vtkIdType* ids)
{
  double p[4][3];
  for (int i = 0; i < 4; ++i)
  {
    pts->GetPoint(ids[i], p[i]);
  }
  double a[3], b[3], c[3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = p[1][k] - p[0][k];
    b[k] = p[2][k] - p[0][k];
    c[k] = p[3][k] - p[0][k];
  }
  return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0])) /
    6.0;
}

/// Sum of tet volumes per layer (cell StepIndex), from the geometry.
inline std::vector<double> LayerVolumes(vtkUnstructuredGrid* ug)
{
  std::vector<double> v;
  vtkDataArray* layer = ug->GetCellData()->GetArray("StepIndex");
  vtkCellArray* cells = ug->GetCells();
  const vtkIdType* ids;
  vtkIdType n;
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    cells->GetCellAtId(c, n, ids);
    const int l = static_cast<int>(layer->GetComponent(c, 0));
    if (l >= static_cast<int>(v.size()))
    {
      v.resize(l + 1, 0.0);
    }
    v[l] += SignedVolume(ug->GetPoints(), ids);
  }
  return v;
}

/// A triangular face of a tet: its three point ids, sorted.
using TetFace = std::array<vtkIdType, 3>;

/**
 * The triangular faces of the tets of ug, each with the number of tets that
 * hold it, and the number of tets of non-positive volume. Returns an empty
 * string, or what failed: a cell that is not a VTK_TETRA, a tet twice.
 */
inline std::string CountTetFaces(
  vtkUnstructuredGrid* ug, std::map<TetFace, int>& faces, int& nonPositive)
{
  std::set<std::array<vtkIdType, 4>> tets;
  vtkCellArray* cells = ug->GetCells();
  const vtkIdType* ids;
  vtkIdType n;
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    if (ug->GetCellType(c) != VTK_TETRA)
    {
      return "a cell is not a VTK_TETRA";
    }
    cells->GetCellAtId(c, n, ids);
    std::array<vtkIdType, 4> t = { ids[0], ids[1], ids[2], ids[3] };
    std::sort(t.begin(), t.end());
    if (!tets.insert(t).second)
    {
      return "a tet appears twice";
    }
    if (SignedVolume(ug->GetPoints(), ids) <= 0.0)
    {
      ++nonPositive;
    }
    static const int fi[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
    for (const auto& f : fi)
    {
      faces[{ t[f[0]], t[f[1]], t[f[2]] }]++;
    }
  }
  return std::string();
}

/**
 * The boundary of S0 (the rim of the seed, in seed coordinates): the edges
 * of the boundary faces on S0 that only one such face holds. The segments
 * lie in a uniform grid of cells of the longest seed edge, so a point is
 * tested against the few segments near it.
 */
struct SeedRim
{
  std::vector<std::array<double, 6>> Segments; ///< a, b of each rim segment
  double Scale = 0.0;                          ///< the longest edge of S0
  double Cell = 1.0;                           ///< the grid's cell size
  std::map<std::array<long long, 3>, std::vector<std::size_t>> Grid;
  std::map<vtkIdType, bool> Memo; ///< Contains, by point id
  vtkDataArray* Seed = nullptr;   ///< the SeedPoint array

  /// The grid cell of coordinate k of p.
  long long CellOf(const double* p, int k) const
  {
    return static_cast<long long>(std::floor(p[k] / this->Cell));
  }

  /**
   * The rim of the faces (with their tet counts) on the seed points seed, by
   * StepIndex step. Returns an empty string, or "a face is shared by more
   * than two tets".
   */
  std::string Build(const std::map<TetFace, int>& faces, vtkDataArray* step, vtkDataArray* seed)
  {
    this->Seed = seed;
    // S0 faces and the boundary edges of S0.
    std::map<std::array<vtkIdType, 2>, int> s0Edges;
    for (const auto& kv : faces)
    {
      if (kv.second > 2)
      {
        return "a face is shared by more than two tets";
      }
      const TetFace& f = kv.first;
      if (kv.second == 1 && step->GetComponent(f[0], 0) == 0 && step->GetComponent(f[1], 0) == 0 &&
        step->GetComponent(f[2], 0) == 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          std::array<vtkIdType, 2> e = { f[k], f[(k + 1) % 3] };
          std::sort(e.begin(), e.end());
          s0Edges[e]++;
        }
      }
    }
    double scale = 0.0;
    for (const auto& kv : s0Edges)
    {
      double a[3], b[3];
      seed->GetTuple(kv.first[0], a);
      seed->GetTuple(kv.first[1], b);
      scale = std::max(scale,
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2])));
      if (kv.second == 1)
      {
        this->Segments.push_back({ a[0], a[1], a[2], b[0], b[1], b[2] });
      }
    }
    this->Scale = scale;
    this->Cell = scale > 0.0 ? scale : 1.0;
    for (std::size_t r = 0; r < this->Segments.size(); ++r)
    {
      const double* a = this->Segments[r].data();
      const double* b = this->Segments[r].data() + 3;
      long long lo[3], hi[3];
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(this->CellOf(a, k), this->CellOf(b, k));
        hi[k] = std::max(this->CellOf(a, k), this->CellOf(b, k));
      }
      for (long long i = lo[0]; i <= hi[0]; ++i)
        for (long long j = lo[1]; j <= hi[1]; ++j)
          for (long long k = lo[2]; k <= hi[2]; ++k)
            this->Grid[{ i, j, k }].push_back(r);
    }
    return std::string();
  }

  /// Whether seed point p lies on segment s (to 1e-9 of the scale).
  bool OnSegment(const double p[3], const std::array<double, 6>& s) const
  {
    double d[3], w[3];
    for (int k = 0; k < 3; ++k)
    {
      d[k] = s[3 + k] - s[k];
      w[k] = p[k] - s[k];
    }
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double t = dd > 0 ? (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / dd : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    double e2 = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double e = w[k] - t * d[k];
      e2 += e * e;
    }
    return e2 <= 1e-18 * this->Scale * this->Scale;
  }

  /// Whether the seed point of point id lies on the rim.
  bool Contains(vtkIdType id)
  {
    auto memo = this->Memo.find(id);
    if (memo != this->Memo.end())
    {
      return memo->second;
    }
    double p[3];
    this->Seed->GetTuple(id, p);
    bool found = false;
    for (long long di = -1; di <= 1 && !found; ++di)
      for (long long dj = -1; dj <= 1 && !found; ++dj)
        for (long long dk = -1; dk <= 1 && !found; ++dk)
        {
          auto g = this->Grid.find(
            { this->CellOf(p, 0) + di, this->CellOf(p, 1) + dj, this->CellOf(p, 2) + dk });
          if (g == this->Grid.end())
          {
            continue;
          }
          for (std::size_t r : g->second)
          {
            if (this->OnSegment(p, this->Segments[r]))
            {
              found = true;
              break;
            }
          }
        }
    this->Memo[id] = found;
    return found;
  }
};

/**
 * The last step of each trajectory of ug, trajectories told apart by their
 * pre-image (SeedPoint): IsLast says whether a point is the last, flagged
 * point of its trajectory (where it stopped).
 */
struct TrajectoryEnds
{
  std::map<std::array<double, 3>, double> LastOf; ///< by pre-image
  vtkDataArray* Step = nullptr;                   ///< StepIndex
  vtkDataArray* Seed = nullptr;                   ///< SeedPoint
  vtkDataArray* State = nullptr;                  ///< VertexState

  /// The last steps of the points of ug with these arrays.
  TrajectoryEnds(
    vtkUnstructuredGrid* ug, vtkDataArray* step, vtkDataArray* seed, vtkDataArray* state)
    : Step(step)
    , Seed(seed)
    , State(state)
  {
    for (vtkIdType i = 0; i < ug->GetNumberOfPoints(); ++i)
    {
      std::array<double, 3> key;
      seed->GetTuple(i, key.data());
      double& m = this->LastOf.emplace(key, -1.0).first->second;
      m = std::max(m, step->GetComponent(i, 0));
    }
  }

  /// Whether point id is the last of its trajectory and flagged.
  bool IsLast(vtkIdType id)
  {
    std::array<double, 3> key;
    this->Seed->GetTuple(id, key.data());
    return this->Step->GetComponent(id, 0) == this->LastOf[key] &&
      this->State->GetComponent(id, 0) != 0;
  }
};

/**
 * Conformity of a flow volume: every triangular face is shared by at most
 * two tets, no tet repeats, every face of one tet lies on S0 (all points
 * StepIndex 0), on S_N (all StepIndex N), on a side wall (all points have
 * a SeedPoint on the boundary of S0) or where the front stopped (each point
 * on S_N or the last, flagged point of its trajectory). With requirePositive, every tet has a
 * positive volume. Returns an empty string when all holds, else what failed.
 * Needs the point arrays StepIndex, SeedPoint and VertexState.
 */
inline std::string CheckConformity(vtkUnstructuredGrid* ug, int lastStep, bool requirePositive)
{
  vtkDataArray* step = ug->GetPointData()->GetArray("StepIndex");
  vtkDataArray* seed = ug->GetPointData()->GetArray("SeedPoint");
  vtkDataArray* state = ug->GetPointData()->GetArray("VertexState");
  if (!step || !seed || !state)
  {
    return "StepIndex, SeedPoint or VertexState missing";
  }
  if (ug->GetNumberOfCells() == 0)
  {
    return "no cells";
  }
  std::map<TetFace, int> faces;
  int nonPositive = 0;
  const std::string tetError = CountTetFaces(ug, faces, nonPositive);
  if (!tetError.empty())
  {
    return tetError;
  }
  if (requirePositive && nonPositive)
  {
    return std::to_string(nonPositive) + " tets with non-positive volume";
  }
  SeedRim rim;
  const std::string rimError = rim.Build(faces, step, seed);
  if (!rimError.empty())
  {
    return rimError;
  }
  TrajectoryEnds ends(ug, step, seed, state);
  int bad = 0;
  for (const auto& kv : faces)
  {
    if (kv.second != 1)
    {
      continue;
    }
    const TetFace& f = kv.first;
    const double s[3] = { step->GetComponent(f[0], 0), step->GetComponent(f[1], 0),
      step->GetComponent(f[2], 0) };
    if ((s[0] == 0 && s[1] == 0 && s[2] == 0) ||
      (s[0] == lastStep && s[1] == lastStep && s[2] == lastStep))
    {
      continue;
    }
    if (rim.Contains(f[0]) && rim.Contains(f[1]) && rim.Contains(f[2]))
    {
      continue;
    }
    // Where the front ends: every point is the last of its trajectory (on
    // S_N, or where it stopped). Trajectories are told apart by SeedPoint.
    bool terminal = true;
    for (int k = 0; k < 3; ++k)
    {
      terminal = terminal && (s[k] == lastStep || ends.IsLast(f[k]));
    }
    if (terminal)
    {
      continue;
    }
    ++bad;
  }
  if (bad)
  {
    return std::to_string(bad) + " boundary faces lie neither on S0, S_N nor a side wall";
  }
  return std::string();
}

/**
 * Conformity of a flow volume whose folded prisms were left out
 * (DropFoldedPrisms), against the same run with them kept: kept conforms
 * (CheckConformity, inverted tets allowed); dropped has the same points, a
 * subset of kept's tets, all of positive volume, no face held by more than
 * two, and every boundary face that kept does not have is a face of a tet
 * left out (it borders the hole of a folded prism). Returns an empty string
 * when all holds, else what failed.
 */
inline std::string CheckConformityWithFolds(
  vtkUnstructuredGrid* dropped, vtkUnstructuredGrid* kept, int lastStep)
{
  std::string e = CheckConformity(kept, lastStep, false);
  if (!e.empty())
  {
    return "with the folded prisms: " + e;
  }
  if (dropped->GetNumberOfPoints() != kept->GetNumberOfPoints())
  {
    return "the points differ";
  }
  for (vtkIdType i = 0; i < dropped->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    dropped->GetPoint(i, p);
    kept->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return "point " + std::to_string(i) + " differs";
    }
  }
  auto tetsOf = [](vtkUnstructuredGrid* ug)
  {
    std::set<std::array<vtkIdType, 4>> tets;
    const vtkIdType* ids;
    vtkIdType n;
    for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
    {
      ug->GetCells()->GetCellAtId(c, n, ids);
      std::array<vtkIdType, 4> t = { ids[0], ids[1], ids[2], ids[3] };
      std::sort(t.begin(), t.end());
      tets.insert(t);
    }
    return tets;
  };
  const auto some = tetsOf(dropped), all = tetsOf(kept);
  std::set<TetFace> holes;
  for (const auto& t : all)
  {
    if (!some.count(t))
    {
      static const int fi[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
      for (const auto& f : fi)
      {
        holes.insert({ t[f[0]], t[f[1]], t[f[2]] });
      }
    }
  }
  for (const auto& t : some)
  {
    if (!all.count(t))
    {
      return "a tet that the mesh with the folded prisms does not have";
    }
  }
  std::map<TetFace, int> faces, keptFaces;
  int nonPositive = 0, keptNonPositive = 0;
  e = CountTetFaces(dropped, faces, nonPositive);
  if (e.empty())
  {
    e = CountTetFaces(kept, keptFaces, keptNonPositive);
  }
  if (!e.empty())
  {
    return e;
  }
  if (nonPositive)
  {
    return std::to_string(nonPositive) + " tets with non-positive volume";
  }
  int bad = 0;
  for (const auto& kv : faces)
  {
    if (kv.second > 2)
    {
      return "a face is shared by more than two tets";
    }
    if (kv.second == 1 && keptFaces[kv.first] != 1 && !holes.count(kv.first))
    {
      ++bad;
    }
  }
  return bad ? std::to_string(bad) + " new boundary faces border no tet left out" : std::string();
}

/**
 * Conformity of the output of a vtkFlowVolumeFilter fv that is up to date:
 * CheckConformity, or, where folded prisms were left out (the field-data
 * count FoldedTets), CheckConformityWithFolds against a run with
 * DropFoldedPrisms off (fv is updated again, with and then without it: its
 * output ends as it was). A template so that this header needs no filter.
 */
template <typename Filter>
std::string CheckFilterConformity(Filter* fv, int lastStep, bool requirePositive)
{
  vtkUnstructuredGrid* out = fv->GetOutput();
  if (!(Count(out, "FoldedTets") > 0))
  {
    return CheckConformity(out, lastStep, requirePositive);
  }
  auto dropped = vtkSmartPointer<vtkUnstructuredGrid>::New();
  dropped->DeepCopy(out);
  const auto drop = fv->GetDropFoldedPrisms();
  fv->SetDropFoldedPrisms(0);
  fv->Update();
  auto kept = vtkSmartPointer<vtkUnstructuredGrid>::New();
  kept->DeepCopy(fv->GetOutput());
  fv->SetDropFoldedPrisms(drop);
  fv->Update();
  return CheckConformityWithFolds(dropped, kept, lastStep);
}

} // namespace fvtest

#endif
