// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeTestUtilities.h
 * @brief Shared checks of the FlowVolumes tests: mesh conformity, volumes,
 * error capture (Observer: fvtest::Messages of FlowVolumeTestMessages.h).
 */
#ifndef FlowVolumeTestUtilities_h
#define FlowVolumeTestUtilities_h

#include "FlowVolumeTestMessages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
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

/// The tests' name for the shared error and warning observer.
using Observer = Messages;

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
  using Face = std::array<vtkIdType, 3>;
  std::map<Face, int> faces;
  std::set<std::array<vtkIdType, 4>> tets;
  vtkCellArray* cells = ug->GetCells();
  const vtkIdType* ids;
  vtkIdType n;
  int nonPositive = 0;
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
  if (requirePositive && nonPositive)
  {
    return std::to_string(nonPositive) + " tets with non-positive volume";
  }
  // S0 faces and the boundary edges of S0.
  std::map<std::array<vtkIdType, 2>, int> s0Edges;
  for (const auto& kv : faces)
  {
    if (kv.second > 2)
    {
      return "a face is shared by more than two tets";
    }
    const Face& f = kv.first;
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
  std::vector<std::array<double, 6>> rim; // boundary segments of S0 (seed coordinates)
  double scale = 0.0;
  for (const auto& kv : s0Edges)
  {
    double a[3], b[3];
    seed->GetTuple(kv.first[0], a);
    seed->GetTuple(kv.first[1], b);
    scale = std::max(scale, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
                              (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])));
    if (kv.second == 1)
    {
      rim.push_back({ a[0], a[1], a[2], b[0], b[1], b[2] });
    }
  }
  // The rim segments in a uniform grid of cells of the longest seed edge, so
  // a point is tested against the few segments near it.
  const double cell = scale > 0.0 ? scale : 1.0;
  auto cellOf = [cell](const double* p, int k) {
    return static_cast<long long>(std::floor(p[k] / cell));
  };
  std::map<std::array<long long, 3>, std::vector<std::size_t>> grid;
  for (std::size_t r = 0; r < rim.size(); ++r)
  {
    const double* a = rim[r].data();
    const double* b = rim[r].data() + 3;
    long long lo[3], hi[3];
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(cellOf(a, k), cellOf(b, k));
      hi[k] = std::max(cellOf(a, k), cellOf(b, k));
    }
    for (long long i = lo[0]; i <= hi[0]; ++i)
      for (long long j = lo[1]; j <= hi[1]; ++j)
        for (long long k = lo[2]; k <= hi[2]; ++k)
          grid[{ i, j, k }].push_back(r);
  }
  std::map<vtkIdType, bool> onRimMemo;
  auto onRim = [&](vtkIdType id) {
    auto memo = onRimMemo.find(id);
    if (memo != onRimMemo.end())
    {
      return memo->second;
    }
    double p[3];
    seed->GetTuple(id, p);
    bool found = false;
    for (long long di = -1; di <= 1 && !found; ++di)
      for (long long dj = -1; dj <= 1 && !found; ++dj)
        for (long long dk = -1; dk <= 1 && !found; ++dk)
        {
          auto g = grid.find({ cellOf(p, 0) + di, cellOf(p, 1) + dj, cellOf(p, 2) + dk });
          if (g == grid.end())
          {
            continue;
          }
          for (std::size_t r : g->second)
          {
            const auto& s = rim[r];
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
            if (e2 <= 1e-18 * scale * scale)
            {
              found = true;
              break;
            }
          }
        }
    onRimMemo[id] = found;
    return found;
  };
  // Last step of each trajectory, keyed by its pre-image.
  std::map<std::array<double, 3>, double> lastOf;
  for (vtkIdType i = 0; i < ug->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> key;
    seed->GetTuple(i, key.data());
    double& m = lastOf.emplace(key, -1.0).first->second;
    m = std::max(m, step->GetComponent(i, 0));
  }
  auto isLast = [&](vtkIdType id) {
    std::array<double, 3> key;
    seed->GetTuple(id, key.data());
    return step->GetComponent(id, 0) == lastOf[key] && state->GetComponent(id, 0) != 0;
  };
  int bad = 0;
  for (const auto& kv : faces)
  {
    if (kv.second != 1)
    {
      continue;
    }
    const Face& f = kv.first;
    const double s[3] = { step->GetComponent(f[0], 0), step->GetComponent(f[1], 0),
      step->GetComponent(f[2], 0) };
    if ((s[0] == 0 && s[1] == 0 && s[2] == 0) ||
      (s[0] == lastStep && s[1] == lastStep && s[2] == lastStep))
    {
      continue;
    }
    if (onRim(f[0]) && onRim(f[1]) && onRim(f[2]))
    {
      continue;
    }
    // Where the front ends: every point is the last of its trajectory (on
    // S_N, or where it stopped). Trajectories are told apart by SeedPoint.
    bool terminal = true;
    for (int k = 0; k < 3; ++k)
    {
      terminal = terminal && (s[k] == lastStep || isLast(f[k]));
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

} // namespace fvtest

#endif
