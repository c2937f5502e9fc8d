// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeSeedPolyData.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <vector>

namespace flowvolumes
{

namespace
{

/// Whether a polygon or strip of pd refers to a point outside [0, points):
/// the first such cell and id.
bool BadPointId(vtkPolyData* pd, vtkIdType points, vtkIdType& cell, vtkIdType& id)
{
  cell = 0;
  for (vtkCellArray* ca : { pd->GetPolys(), pd->GetStrips() })
  {
    auto it = vtk::TakeSmartPointer(ca->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        if (ids[k] < 0 || ids[k] >= points)
        {
          id = ids[k];
          return true;
        }
      }
    }
  }
  return false;
}

} // namespace

//------------------------------------------------------------------------------
std::string ReadSeed(vtkPolyData* pd, SeedSurface& seed, std::int64_t& skipped)
{
  vtkPoints* pts = pd->GetPoints();
  const vtkIdType np = pts ? pts->GetNumberOfPoints() : 0;
  vtkIdType cell, bad;
  if (BadPointId(pd, np, cell, bad))
  {
    return "The seed source's cell " + std::to_string(cell) + " refers to point " +
      std::to_string(bad) + ", but it has " + std::to_string(np) + " points.";
  }
  seed.Points.resize(static_cast<std::size_t>(3 * np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    pts->GetPoint(i, &seed.Points[3 * i]);
  }
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> tris;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n < 3)
    {
      ++skipped;
      continue;
    }
    if (n == 3)
    {
      seed.Triangles.insert(seed.Triangles.end(), ids, ids + 3);
      continue;
    }
    polygon->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), pts);
    tris->Reset();
    if (polygon->Triangulate(tris) && tris->GetNumberOfIds() == 3 * (n - 2))
    {
      for (vtkIdType k = 0; k < tris->GetNumberOfIds(); ++k)
      {
        seed.Triangles.push_back(ids[tris->GetId(k)]);
      }
    }
    else
    {
      // Not a simple planar polygon: a fan keeps every point.
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[0], ids[k], ids[k + 1] });
      }
    }
  }
  auto st = vtk::TakeSmartPointer(pd->GetStrips()->NewIterator());
  for (st->GoToFirstCell(); !st->IsDoneWithTraversal(); st->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    st->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      if (k % 2 == 0)
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[k], ids[k + 1], ids[k + 2] });
      }
      else
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[k + 1], ids[k], ids[k + 2] });
      }
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void WriteSeed(const SeedSurface& seed, vtkPolyData* seedOutput)
{
  const std::int64_t np = static_cast<std::int64_t>(seed.Points.size() / 3);
  auto usable = [&](std::int64_t id)
  {
    return id >= 0 && id < np && std::isfinite(seed.Points[3 * id]) &&
      std::isfinite(seed.Points[3 * id + 1]) && std::isfinite(seed.Points[3 * id + 2]);
  };
  auto keep = [&](const std::int64_t* ids)
  {
    return usable(ids[0]) && usable(ids[1]) && usable(ids[2]) && ids[0] != ids[1] &&
      ids[1] != ids[2] && ids[2] != ids[0];
  };
  // The points of the kept triangles, in their order.
  std::vector<vtkIdType> map(static_cast<std::size_t>(np), -1);
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    if (keep(&seed.Triangles[t]))
    {
      map[seed.Triangles[t]] = map[seed.Triangles[t + 1]] = map[seed.Triangles[t + 2]] = 0;
    }
  }
  vtkNew<vtkPoints> sp;
  sp->SetDataTypeToDouble();
  for (std::int64_t i = 0; i < np; ++i)
  {
    if (map[i] == 0)
    {
      map[i] = sp->InsertNextPoint(&seed.Points[3 * i]);
    }
  }
  vtkNew<vtkCellArray> tris;
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    const std::int64_t* ids = &seed.Triangles[t];
    if (keep(ids))
    {
      const vtkIdType tri[3] = { map[ids[0]], map[ids[1]], map[ids[2]] };
      tris->InsertNextCell(3, tri);
    }
  }
  seedOutput->SetPoints(sp);
  seedOutput->SetPolys(tris);
}

} // namespace flowvolumes
