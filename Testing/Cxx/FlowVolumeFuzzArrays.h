// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzArrays.h
 * @brief Random vector arrays of every type on a fuzz data set, decoy arrays and
 * ghost arrays (FlowVolumeFuzzInputs.h).
 */
#ifndef FlowVolumeFuzzArrays_h
#define FlowVolumeFuzzArrays_h

#include "FlowVolumeFuzzRandom.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSOADataArrayTemplate.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace fvfuzz
{

/// An array of `n` tuples of `comps` components, of a random type (AOS or
/// SOA), named `name`; tuple i of the vector part is f(points[i]).
inline vtkSmartPointer<vtkDataArray> VectorArray(
  Rng& r, const std::vector<double>& at, const FieldFunction& f, const char* name)
{
  static const int comps[] = { 1, 2, 4, 9 };
  const int nc = r.P(0.9) ? 3 : comps[r.I(4)];
  const vtkIdType n = static_cast<vtkIdType>(at.size() / 3);
  vtkSmartPointer<vtkDataArray> a;
  bool integral = false;
  std::string d;
  const int kind = r.I(16);
  switch (kind)
  {
    case 0:
    case 1:
    case 2:
      a.TakeReference(vtkDataArray::CreateDataArray(VTK_DOUBLE));
      d = "double";
      break;
    case 3:
    case 4:
    case 5:
      a.TakeReference(vtkDataArray::CreateDataArray(VTK_FLOAT));
      d = "float";
      break;
    case 6:
      a = vtkSmartPointer<vtkSOADataArrayTemplate<double>>::New();
      d = "soa-double";
      break;
    case 7:
      a = vtkSmartPointer<vtkSOADataArrayTemplate<float>>::New();
      d = "soa-float";
      break;
    case 8:
      a = vtkSmartPointer<vtkSOADataArrayTemplate<int>>::New();
      d = "soa-int";
      integral = true;
      break;
    default:
    {
      static const int types[] = { VTK_INT, VTK_SHORT, VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR,
        VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG };
      static const char* names[] = { "int", "short", "char", "schar", "uchar", "int64", "uint64" };
      const int t = r.I(7);
      a.TakeReference(vtkDataArray::CreateDataArray(types[t]));
      d = names[t];
      integral = true;
    }
  }
  a->SetName(name);
  a->SetNumberOfComponents(nc);
  a->SetNumberOfTuples(n);
  const bool unsignedType =
    a->GetDataType() == VTK_UNSIGNED_CHAR || a->GetDataType() == VTK_UNSIGNED_LONG_LONG;
  const double lo = a->GetDataTypeMin(), hi = a->GetDataTypeMax();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3];
    f(r, &at[3 * i], v);
    for (int k = 0; k < nc; ++k)
    {
      double x = v[k % 3];
      if (integral)
      {
        // Integers hold no NaN: scale, clamp into the type (no UB conversion).
        x = std::isfinite(x) ? std::round(x * 10.0) : 0.0;
        x = std::min(std::max(x, unsignedType ? 0.0 : std::max(lo, -1e15)), std::min(hi, 1e15));
      }
      a->SetComponent(i, k, x);
    }
  }
  r.Say(d + "x" + std::to_string(nc));
  return a;
}

/// Point coordinates of `ds` (flat), and cell centres (mean of the points).
inline std::vector<double> PointCoords(vtkDataSet* ds)
{
  std::vector<double> p(3 * ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    ds->GetPoint(i, &p[3 * i]);
  }
  return p;
}

inline std::vector<double> CellCentres(vtkDataSet* ds)
{
  std::vector<double> c(3 * ds->GetNumberOfCells(), 0.0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < ds->GetNumberOfCells(); ++i)
  {
    ds->GetCellPoints(i, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    for (vtkIdType j = 0; j < n; ++j)
    {
      const vtkIdType id = ids->GetId(j);
      if (id < 0 || id >= ds->GetNumberOfPoints())
      {
        continue; // garbage connectivity
      }
      double x[3];
      ds->GetPoint(id, x);
      for (int k = 0; k < 3; ++k)
      {
        c[3 * i + k] += x[k] / static_cast<double>(n);
      }
    }
  }
  return c;
}

/// Vectors (point or cell, active or not), sometimes extra arrays, ghosts.
inline void AddArrays(Rng& r, vtkDataSet* ds, const FieldFunction& f)
{
  const int where = r.I(40);
  if (where == 0)
  {
    r.Say("no-vectors");
  }
  else
  {
    const bool cell = where <= 12;
    const std::vector<double> at = cell ? CellCentres(ds) : PointCoords(ds);
    r.Say(cell ? "cell:" : "point:");
    auto a = VectorArray(r, at, f, "V");
    vtkDataSetAttributes* dsa = cell ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
                                     : static_cast<vtkDataSetAttributes*>(ds->GetPointData());
    if (r.P(0.05) && a->GetNumberOfTuples() > 1)
    {
      a->SetNumberOfTuples(a->GetNumberOfTuples() - 1); // one tuple short
      r.Say("short-array");
    }
    dsa->AddArray(a);
    if (r.P(0.9))
    {
      dsa->SetActiveVectors("V");
    }
  }
  if (r.P(0.15))
  {
    // Decoy arrays: a scalar and a vector of another name.
    vtkNew<vtkFloatArray> s;
    s->SetName("S");
    s->SetNumberOfTuples(ds->GetNumberOfPoints());
    s->Fill(r.Special());
    ds->GetPointData()->AddArray(s);
    r.Say("decoy");
  }
  if (r.P(0.15) && ds->GetNumberOfCells() > 0)
  {
    vtkNew<vtkUnsignedCharArray> g;
    g->SetName(vtkDataSetAttributes::GhostArrayName());
    g->SetNumberOfTuples(ds->GetNumberOfCells());
    static const unsigned char flags[] = { vtkDataSetAttributes::DUPLICATECELL,
      vtkDataSetAttributes::HIDDENCELL, vtkDataSetAttributes::REFINEDCELL,
      vtkDataSetAttributes::HIGHCONNECTIVITYCELL, vtkDataSetAttributes::EXTERIORCELL };
    const double frac = r.U(0, 1);
    for (vtkIdType i = 0; i < ds->GetNumberOfCells(); ++i)
    {
      g->SetValue(i, r.P(frac) ? flags[r.I(5)] : 0);
    }
    ds->GetCellData()->AddArray(g);
    r.Say("cell-ghosts" + Num(frac));
  }
  if (r.P(0.1) && ds->GetNumberOfPoints() > 0)
  {
    vtkNew<vtkUnsignedCharArray> g;
    g->SetName(vtkDataSetAttributes::GhostArrayName());
    g->SetNumberOfTuples(ds->GetNumberOfPoints());
    const double frac = r.U(0, 1);
    for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
    {
      g->SetValue(i,
        r.P(frac)
          ? (r.P(0.5) ? vtkDataSetAttributes::HIDDENPOINT : vtkDataSetAttributes::DUPLICATEPOINT)
          : 0);
    }
    ds->GetPointData()->AddArray(g);
    r.Say("point-ghosts" + Num(frac));
  }
}

} // namespace fvfuzz

#endif
