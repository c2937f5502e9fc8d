// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCellChecks.h"

#include "FlowVolumeCellTypeRules.h"
#include "FlowVolumeDataSetField.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSMPTools.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <atomic>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
// Connectivity checks. VTK trusts a dataset's cells: a point id out of range,
// a point count that does not fit the cell's type or a malformed polyhedron
// would be read out of bounds by the locator and the cells. One pass, when
// the field is built, refuses them (the first bad cell, named).

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/// The offsets and connectivity of a vtkCellArray, read in place.
template <typename T>
struct CellSpan
{
  const T* Offsets = nullptr;
  const T* Conn = nullptr;
  vtkIdType Size = 0; // connectivity length
};

/// Cell c of span (numbered first + c in the dataset) is well formed: its
/// offsets within the connectivity, its ids in [0, points), its type's
/// rules (type < 0: any count >= least).
template <typename T>
bool CellOk(const CellSpan<T>& s, vtkIdType c, vtkIdType first, int type, vtkIdType least,
  const TypeRules& rules, std::string* why)
{
  const vtkIdType b = static_cast<vtkIdType>(s.Offsets[c]);
  const vtkIdType e = static_cast<vtkIdType>(s.Offsets[c + 1]);
  if (!(b >= 0 && b <= e && e <= s.Size))
  {
    return TypeRules::Say(why,
      "has offsets [" + std::to_string(b) + ", " + std::to_string(e) +
        ") outside the connectivity of " + std::to_string(s.Size) + " ids");
  }
  const vtkIdType np = rules.GetNumberOfPoints();
  for (vtkIdType k = b; k < e; ++k)
  {
    const vtkIdType id = static_cast<vtkIdType>(s.Conn[k]);
    if (id < 0 || id >= np)
    {
      return TypeRules::Say(why,
        "has point id " + std::to_string(id) + ", out of range [0, " + std::to_string(np) + ")");
    }
  }
  if (type < 0)
  {
    return e - b >= least ||
      TypeRules::Say(why,
        "has " + std::to_string(e - b) + " points; it needs at least " + std::to_string(least));
  }
  return rules.Fits(first + c, type, e - b, why);
}

/// The first bad cell of cells (numbered from first), with its types
/// (nullptr: every cell is of type -1 and needs least points), in parallel;
/// -1 when none.
template <typename T>
vtkIdType FirstBadCell(const CellSpan<T>& s, vtkIdType n, vtkIdType first,
  const unsigned char* types, vtkIdType least, const TypeRules& rules)
{
  std::atomic<vtkIdType> bad(n);
  vtkSMPTools::For(0, n, 4096,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end && c < bad.load(std::memory_order_relaxed); ++c)
      {
        const int type = types ? types[first + c] : -1;
        if (!CellOk(s, c, first, type, least, rules, nullptr))
        {
          vtkIdType seen = bad.load();
          while (c < seen && !bad.compare_exchange_weak(seen, c))
          {
          }
          return;
        }
      }
    });
  return bad.load() < n ? bad.load() : -1;
}

/// The cells of ca (numbered from first) are well formed; else why.
bool CheckCellArray(vtkCellArray* ca, vtkIdType first, const unsigned char* types, vtkIdType least,
  const char* what, const TypeRules& rules, std::string& why)
{
  const vtkIdType n = ca ? ca->GetNumberOfCells() : 0;
  if (n == 0)
  {
    return true;
  }
  auto check = [&](auto span)
  {
    const vtkIdType c = FirstBadCell(span, n, first, types, least, rules);
    if (c < 0)
    {
      return true;
    }
    std::string cause;
    CellOk(span, c, first, types ? types[first + c] : -1, least, rules, &cause);
    why = types ? CellName(first + c, types[first + c]) + " " + cause
                : "cell " + std::to_string(first + c) + " (" + what + ") " + cause;
    return false;
  };
  if (ca->IsStorage64Bit())
  {
    CellSpan<vtkTypeInt64> s{ ca->GetOffsetsArray64()->GetPointer(0),
      ca->GetConnectivityArray64()->GetPointer(0),
      ca->GetConnectivityArray64()->GetNumberOfValues() };
    return check(s);
  }
  CellSpan<vtkTypeInt32> s{ ca->GetOffsetsArray32()->GetPointer(0),
    ca->GetConnectivityArray32()->GetPointer(0),
    ca->GetConnectivityArray32()->GetNumberOfValues() };
  return check(s);
}

/// The face stream of polyhedron c: at least 4 faces of at least 3 ids,
/// within the faces array, every id one of the cell's points.
bool PolyhedronOk(vtkUnstructuredGrid* ug, vtkIdType c, vtkIdList* ids, std::string& why)
{
  vtkIdTypeArray* faces = ug->GetFaces();
  vtkIdTypeArray* locs = ug->GetFaceLocations();
  const vtkIdType size = faces ? faces->GetNumberOfValues() : 0;
  const vtkIdType loc = locs && c < locs->GetNumberOfValues() ? locs->GetValue(c) : -1;
  if (loc < 0 || loc >= size)
  {
    why = "has no face stream (a polyhedron needs its faces)";
    return false;
  }
  const vtkIdType* f = faces->GetPointer(0);
  const vtkIdType nf = f[loc];
  if (nf < 4)
  {
    why = "has " + std::to_string(nf) + " faces; a polyhedron needs at least 4";
    return false;
  }
  ug->GetCellPoints(c, ids);
  std::vector<vtkIdType> own(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
  std::sort(own.begin(), own.end());
  vtkIdType p = loc + 1;
  for (vtkIdType k = 0; k < nf; ++k)
  {
    const vtkIdType m = p < size ? f[p] : -1;
    if (m < 3 || m > size - p - 1)
    {
      why = "has face " + std::to_string(k) + " of " +
        (m < 0 ? std::string("no size") : std::to_string(m) + " ids") +
        (m >= 0 && m < 3 ? " (3 are needed)" : " past the end of the faces array");
      return false;
    }
    for (vtkIdType j = p + 1; j <= p + m; ++j)
    {
      if (!std::binary_search(own.begin(), own.end(), f[j]))
      {
        why = "has face " + std::to_string(k) + " with point id " + std::to_string(f[j]) +
          ", not one of the cell's points";
        return false;
      }
    }
    p += m + 1;
  }
  return true;
}

bool CheckUnstructured(vtkUnstructuredGrid* ug, const TypeRules& rules, std::string& why)
{
  const vtkIdType n = ug->GetNumberOfCells();
  vtkUnsignedCharArray* types = ug->GetCellTypesArray();
  if (!types || types->GetNumberOfValues() < n)
  {
    why = "the unstructured grid has " + std::to_string(types ? types->GetNumberOfValues() : 0) +
      " cell types for " + std::to_string(n) + " cells";
    return false;
  }
  if (!CheckCellArray(ug->GetCells(), 0, types->GetPointer(0), 0, "", rules, why))
  {
    return false;
  }
  vtkUnsignedCharArray* distinct = ug->GetDistinctCellTypesArray();
  bool polyhedra = false;
  for (vtkIdType k = 0; distinct && k < distinct->GetNumberOfValues(); ++k)
  {
    polyhedra = polyhedra || distinct->GetValue(k) == VTK_POLYHEDRON;
  }
  if (polyhedra)
  {
    vtkNew<vtkIdList> ids;
    const unsigned char* t = types->GetPointer(0);
    for (vtkIdType c = 0; c < n; ++c)
    {
      std::string cause;
      if (t[c] == VTK_POLYHEDRON && !PolyhedronOk(ug, c, ids, cause))
      {
        why = CellName(c, VTK_POLYHEDRON) + " " + cause;
        return false;
      }
    }
  }
  return true;
}

bool CheckPolyData(vtkPolyData* pd, const TypeRules& rules, std::string& why)
{
  struct Part
  {
    vtkCellArray* Cells;
    vtkIdType Least;
    const char* What;
  };
  const Part parts[4] = { { pd->GetVerts(), 1, "a vertex" }, { pd->GetLines(), 2, "a line" },
    { pd->GetPolys(), 3, "a polygon" }, { pd->GetStrips(), 3, "a triangle strip" } };
  vtkIdType first = 0;
  for (const Part& p : parts)
  {
    if (!CheckCellArray(p.Cells, first, nullptr, p.Least, p.What, rules, why))
    {
      return false;
    }
    first += p.Cells ? p.Cells->GetNumberOfCells() : 0;
  }
  return true;
}

/// Any other point set (mapped grids): serially, through the generic API.
bool CheckOtherCells(vtkDataSet* ds, const TypeRules& rules, std::string& why)
{
  vtkNew<vtkIdList> ids;
  const vtkIdType np = ds->GetNumberOfPoints();
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    const int type = ds->GetCellType(c);
    ds->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      if (ids->GetId(k) < 0 || ids->GetId(k) >= np)
      {
        why = CellName(c, type) + " has point id " + std::to_string(ids->GetId(k)) +
          ", out of range [0, " + std::to_string(np) + ")";
        return false;
      }
    }
    std::string cause;
    if (!rules.Fits(c, type, ids->GetNumberOfIds(), &cause))
    {
      why = CellName(c, type) + " " + cause;
      return false;
    }
  }
  return true;
}

} // namespace

/// A structured grid has one point per node of its dimensions.
bool CheckStructuredPoints(vtkStructuredGrid* sg, std::string& why)
{
  int dims[3];
  sg->GetDimensions(dims);
  const long long nodes =
    static_cast<long long>(std::max(dims[0], 0)) * std::max(dims[1], 0) * std::max(dims[2], 0);
  const long long have = sg->GetPoints() ? sg->GetPoints()->GetNumberOfPoints() : -1;
  if (nodes > 0 && have != nodes)
  {
    why = "structured grid of dimensions " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " has " +
      (have < 0 ? std::string("no points array") : std::to_string(have) + " points") + " for " +
      std::to_string(nodes) + " nodes";
    return false;
  }
  return true;
}

} // namespace datasetfield

bool CheckFieldCells(vtkDataSet* ds, std::string& why)
{
  if (!ds || vtkImageData::SafeDownCast(ds) || vtkRectilinearGrid::SafeDownCast(ds))
  {
    return true; // implicit cells
  }
  if (auto* sg = vtkStructuredGrid::SafeDownCast(ds))
  {
    return datasetfield::CheckStructuredPoints(sg, why);
  }
  const datasetfield::TypeRules rules(ds);
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(ds))
  {
    return datasetfield::CheckUnstructured(ug, rules, why);
  }
  if (auto* pd = vtkPolyData::SafeDownCast(ds))
  {
    return datasetfield::CheckPolyData(pd, rules, why);
  }
  return datasetfield::CheckOtherCells(ds, rules, why);
}

} // namespace flowvolumes
