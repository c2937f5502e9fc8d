// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeFaceTable.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <numeric>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/// The global point ids of face f of cell (type t) into g; false where the
/// face repeats a point (a collapsed face: never matched).
bool FaceIds(const MeshView& mesh, long long cell, const WalkCellType& t, int f, long long g[4])
{
  const int m = t.FaceSize[f];
  for (int k = 0; k < m; ++k)
  {
    g[k] = mesh.PointId(cell, t.Face[f][k]);
    for (int j = 0; j < k; ++j)
    {
      if (g[j] == g[k])
      {
        return false;
      }
    }
  }
  return true;
}

/// True when cell d has a face with exactly the m distinct points g.
bool HasFace(const MeshView& mesh, long long d, const long long g[4], int m)
{
  const WalkCellType* t = WalkType(mesh.Type(d));
  for (int f = 0; t && f < t->Faces; ++f)
  {
    if (t->FaceSize[f] != m)
    {
      continue;
    }
    bool all = true;
    for (int k = 0; k < m && all; ++k)
    {
      bool in = false;
      for (int j = 0; j < m && !in; ++j)
      {
        in = mesh.PointId(d, t->Face[f][j]) == g[k];
      }
      all = in;
    }
    if (all)
    {
      return true;
    }
  }
  return false;
}

void Centroid(const MeshView& mesh, long long cell, double c[3])
{
  const WalkCellType* t = WalkType(mesh.Type(cell));
  c[0] = c[1] = c[2] = 0.0;
  for (int k = 0; k < t->Points; ++k)
  {
    double p[3];
    mesh.Point(mesh.PointId(cell, k), p);
    c[0] += p[0];
    c[1] += p[1];
    c[2] += p[2];
  }
  c[0] /= t->Points;
  c[1] /= t->Points;
  c[2] /= t->Points;
}

/// True where cells a and b, sharing the face with points g (m of them, in
/// order round the face), lie on one side of its plane: a fold.
bool Folded(const MeshView& mesh, long long a, long long b, const long long g[4], int m)
{
  double p[4][3];
  for (int k = 0; k < m; ++k)
  {
    mesh.Point(g[k], p[k]);
  }
  double u[3], v[3], o[3];
  for (int i = 0; i < 3; ++i)
  {
    u[i] = m == 3 ? p[1][i] - p[0][i] : p[2][i] - p[0][i];
    v[i] = m == 3 ? p[2][i] - p[0][i] : p[3][i] - p[1][i];
    o[i] = m == 3 ? p[0][i] : 0.25 * (p[0][i] + p[1][i] + p[2][i] + p[3][i]);
  }
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  double ca[3], cb[3];
  Centroid(mesh, a, ca);
  Centroid(mesh, b, cb);
  double sa = 0.0, sb = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    sa += n[i] * (ca[i] - o[i]);
    sb += n[i] * (cb[i] - o[i]);
  }
  return (sa > 0.0 && sb > 0.0) || (sa < 0.0 && sb < 0.0);
}

} // namespace

void MeshView::Read(vtkUnstructuredGrid* ug)
{
  vtkCellArray* ca = ug->GetCells();
  if (ca->IsStorage64Bit())
  {
    this->O64 = ca->GetOffsetsArray64()->GetPointer(0);
    this->C64 = ca->GetConnectivityArray64()->GetPointer(0);
  }
  else
  {
    this->O32 = ca->GetOffsetsArray32()->GetPointer(0);
    this->C32 = ca->GetConnectivityArray32()->GetPointer(0);
  }
  this->Types = ug->GetCellTypesArray()->GetPointer(0);
  this->NumberOfCells = ug->GetNumberOfCells();
  this->NumberOfPoints = ug->GetNumberOfPoints();
  vtkDataArray* pts = ug->GetPoints()->GetData();
  if (auto* f = vtkAOSDataArrayTemplate<float>::FastDownCast(pts))
  {
    this->PF = f->GetPointer(0);
  }
  else if (auto* d = vtkAOSDataArrayTemplate<double>::FastDownCast(pts))
  {
    this->PD = d->GetPointer(0);
  }
  else
  {
    this->Copy.resize(3 * static_cast<std::size_t>(this->NumberOfPoints));
    for (vtkIdType i = 0; i < this->NumberOfPoints; ++i)
    {
      ug->GetPoint(i, this->Copy.data() + 3 * i);
    }
    this->PD = this->Copy.data();
  }
}

bool FaceTable::Build(const MeshView& mesh, std::string& why, bool keepRows)
{
  const long long n = mesh.Cells(), np = mesh.Points();
  if (n >= INT_MAX || 8 * n >= INT_MAX)
  {
    why = "too many cells for the face table";
    return false;
  }
  // The cells of each point (compressed rows).
  std::vector<int> start(static_cast<std::size_t>(np) + 1, 0);
  for (long long c = 0; c < n; ++c)
  {
    const WalkCellType* t = WalkType(mesh.Type(c));
    for (int k = 0; k < t->Points; ++k)
    {
      ++start[mesh.PointId(c, k) + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> incident(static_cast<std::size_t>(start[np]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (long long c = 0; c < n; ++c)
    {
      const WalkCellType* t = WalkType(mesh.Type(c));
      for (int k = 0; k < t->Points; ++k)
      {
        incident[fill[mesh.PointId(c, k)]++] = static_cast<int>(c);
      }
    }
  }
  this->Neighbours.assign(6 * static_cast<std::size_t>(n), -1);
  std::atomic<int> bad(0); // 1: a face of more than two cells; 2: a fold
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        const WalkCellType* t = WalkType(mesh.Type(c));
        for (int f = 0; f < t->Faces; ++f)
        {
          long long g[4];
          const int m = t->FaceSize[f];
          if (!FaceIds(mesh, c, *t, f, g))
          {
            continue;
          }
          // The cells of the face's first three points (rows in cell
          // order): their common cells other than c.
          const int* r[3];
          const int* e[3];
          for (int q = 0; q < 3; ++q)
          {
            r[q] = incident.data() + start[g[q]];
            e[q] = incident.data() + start[g[q] + 1];
          }
          int found = -1;
          while (r[0] < e[0] && r[1] < e[1] && r[2] < e[2])
          {
            const int d = *r[0];
            if (*r[1] != d || *r[2] != d)
            {
              const int low = std::min(std::min(*r[0], *r[1]), *r[2]);
              for (int q = 0; q < 3; ++q)
              {
                r[q] += *r[q] == low ? 1 : 0;
              }
              continue;
            }
            for (int q = 0; q < 3; ++q)
            {
              ++r[q];
            }
            if (d == c || d == found ||
              ((m == 4 || mesh.Type(d) != VTK_TETRA) && !HasFace(mesh, d, g, m)))
            {
              continue;
            }
            if (found >= 0)
            {
              bad |= 1;
              break;
            }
            found = d;
          }
          this->Neighbours[6 * c + f] = found;
          if (found > c && Folded(mesh, c, found, g, m))
          {
            bad |= 2;
          }
        }
      }
    });
  if (bad & 1)
  {
    why = "a face is shared by more than two cells";
    return false;
  }
  if (bad & 2)
  {
    why = "the cells fold over (two cells on one side of the face they share)";
    return false;
  }
  if (keepRows)
  {
    this->Start = std::move(start);
    this->Incident = std::move(incident);
  }
  return this->FindParts(mesh, why);
}

bool FaceTable::FindParts(const MeshView& mesh, std::string& why)
{
  const long long n = mesh.Cells();
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&parent](int a)
  {
    while (parent[a] != a)
    {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  };
  for (long long c = 0; c < n; ++c)
  {
    for (int f = 0; f < 6; ++f)
    {
      const int d = this->Neighbours[6 * c + f];
      if (d >= 0)
      {
        const int a = root(static_cast<int>(c)), b = root(d);
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  int parts = 0;
  for (long long c = 0; c < n; ++c)
  {
    const int r = root(static_cast<int>(c));
    label[c] = r == c ? parts++ : label[r];
    if (parts > MaxParts)
    {
      why = "more than " + std::to_string(MaxParts) + " parts that share no face";
      return false;
    }
  }
  if (parts == 1)
  {
    return true;
  }
  this->PartBoxes.assign(6 * static_cast<std::size_t>(parts), 0.0);
  for (int p = 0; p < parts; ++p)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->PartBoxes[6 * p + 2 * a] = HUGE_VAL;
      this->PartBoxes[6 * p + 2 * a + 1] = -HUGE_VAL;
    }
  }
  for (long long c = 0; c < n; ++c)
  {
    double* b = this->PartBoxes.data() + 6 * label[c];
    const WalkCellType* t = WalkType(mesh.Type(c));
    for (int k = 0; k < t->Points; ++k)
    {
      double p[3];
      mesh.Point(mesh.PointId(c, k), p);
      for (int a = 0; a < 3; ++a)
      {
        b[2 * a] = std::min(b[2 * a], p[a]);
        b[2 * a + 1] = std::max(b[2 * a + 1], p[a]);
      }
    }
  }
  for (int p = 0; p < parts; ++p)
  {
    double* b = this->PartBoxes.data() + 6 * p;
    const double e = 1e-9 *
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4]));
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] -= e;
      b[2 * a + 1] += e;
    }
  }
  this->Overlapping.assign(static_cast<std::size_t>(parts), {});
  for (int p = 0; p < parts; ++p)
  {
    for (int q = 0; q < parts; ++q)
    {
      const double *a = this->PartBoxes.data() + 6 * p, *b = this->PartBoxes.data() + 6 * q;
      if (q != p && a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] &&
        b[4] <= a[5])
      {
        this->Overlapping[p].push_back(q);
      }
    }
  }
  this->Part = std::move(label);
  return true;
}

bool FaceTable::InOtherPart(long long cell, const double x[3]) const
{
  for (const int q : this->Overlapping[this->Part[cell]])
  {
    const double* b = this->PartBoxes.data() + 6 * q;
    if (x[0] >= b[0] && x[0] <= b[1] && x[1] >= b[2] && x[1] <= b[3] && x[2] >= b[4] &&
      x[2] <= b[5])
    {
      return true;
    }
  }
  return false;
}

std::size_t FaceTable::Bytes() const
{
  std::size_t bytes =
    (this->Neighbours.size() + this->Part.size() + this->Start.size() + this->Incident.size()) *
      sizeof(int) +
    this->PartBoxes.size() * sizeof(double);
  for (const auto& o : this->Overlapping)
  {
    bytes += o.size() * sizeof(int);
  }
  return bytes;
}

} // namespace datasetfield
} // namespace flowvolumes
