// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzFields.h
 * @brief The random field of a fuzz case: one leaf data set with its arrays,
 * vtkAnalyticFlowSource (also moved), overlapping AMR, or a composite of
 * leaves (multiblock, partitioned dataset collection).
 */
#ifndef FlowVolumeFuzzFields_h
#define FlowVolumeFuzzFields_h

#include "vtkAnalyticFlowSource.h"

#include "FlowVolumeFuzzArrays.h"
#include "FlowVolumeFuzzCells.h"
#include "FlowVolumeFuzzGrids.h"
#include "FlowVolumeFuzzRandom.h"

#include <vtkAMRBox.h>
#include <vtkAMRUtilities.h>
#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkImageChangeInformation.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOverlappingAMR.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPointData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkUniformGrid.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <string>
#include <vector>

namespace fvfuzz
{

inline vtkSmartPointer<vtkDataObject> MakeAnalytic(Rng& r)
{
  vtkNew<vtkAnalyticFlowSource> src;
  const int d = r.Range(2, 12);
  src->SetDimensions(d, d, r.P(0.2) ? 1 : d);
  src->SetFlowType(r.I(6));
  std::string desc = "analytic type" + std::to_string(src->GetFlowType()) + " " + std::to_string(d);
  if (r.P(0.1))
  {
    src->SetModelBounds(r.U(-1, 1), r.U(-1, 1), r.U(-1, 1), r.U(-1, 1), r.U(-1, 1), r.U(-1, 1));
    desc += " random-bounds";
  }
  vtkSmartPointer<vtkDataObject> out;
  if (r.P(0.3))
  {
    vtkNew<vtkImageChangeInformation> ch;
    ch->SetInputConnection(src->GetOutputPort());
    ch->SetOriginTranslation(r.U(-1, 1), r.U(-1, 1), r.U(-1, 1));
    ch->SetSpacingScale(r.U(0.5, 2), r.U(0.5, 2), r.U(0.5, 2));
    ch->Update();
    out.TakeReference(ch->GetOutputDataObject(0)->NewInstance());
    out->ShallowCopy(ch->GetOutputDataObject(0));
    desc += " moved";
  }
  else
  {
    src->Update();
    out.TakeReference(src->GetOutputDataObject(0)->NewInstance());
    out->ShallowCopy(src->GetOutputDataObject(0));
  }
  r.Say(desc);
  return out;
}

/// Two-level overlapping AMR of uniform grids, ratio 2; blanked with
/// vtkAMRUtilities (REFINEDCELL ghosts) or not.
inline vtkSmartPointer<vtkOverlappingAMR> MakeAMR(Rng& r, const FieldFunction& f)
{
  auto amr = vtkSmartPointer<vtkOverlappingAMR>::New();
  const int blocks[2] = { 1, 1 };
  amr->Initialize(2, blocks);
  const double origin[3] = { 0, 0, 0 };
  amr->SetOrigin(origin);
  amr->SetGridDescription(VTK_XYZ_GRID);
  const int n0 = r.Range(3, 9);
  const double h0 = 1.0 / (n0 - 1);
  const double sp0[3] = { h0, h0, h0 }, sp1[3] = { h0 / 2, h0 / 2, h0 / 2 };
  // Level 1: cells [lo, hi) of level 0, refined.
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = r.I(n0 - 2);
    hi[k] = std::min(n0 - 1, lo[k] + r.Range(1, n0 - 1 - lo[k]));
  }
  const bool pointVectors = r.P(0.5);
  for (int level = 0; level < 2; ++level)
  {
    auto g = vtkSmartPointer<vtkUniformGrid>::New();
    double o[3];
    int dims[3];
    for (int k = 0; k < 3; ++k)
    {
      o[k] = level == 0 ? 0.0 : lo[k] * h0;
      dims[k] = level == 0 ? n0 : 2 * (hi[k] - lo[k]) + 1;
    }
    g->SetOrigin(o);
    g->SetSpacing(level == 0 ? sp0 : sp1);
    g->SetDimensions(dims);
    vtkAMRBox box(o, dims, level == 0 ? sp0 : sp1, origin, VTK_XYZ_GRID);
    amr->SetSpacing(level, level == 0 ? sp0 : sp1);
    amr->SetAMRBox(level, 0, box);
    // The fine level differs from the coarse one (offset), so taking the
    // wrong level is visible.
    FieldFunction lf = f;
    if (level == 1)
    {
      lf.B[0] += 0.5;
    }
    const std::vector<double> at = pointVectors ? PointCoords(g) : CellCentres(g);
    vtkNew<vtkDoubleArray> v;
    v->SetName("V");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(static_cast<vtkIdType>(at.size() / 3));
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    {
      double x[3];
      lf(r, &at[3 * i], x);
      v->SetTuple(i, x);
    }
    if (pointVectors)
    {
      g->GetPointData()->SetVectors(v);
    }
    else
    {
      g->GetCellData()->SetVectors(v);
    }
    amr->SetDataSet(level, 0, g);
  }
  amr->SetRefinementRatio(0, 2);
  const bool blank = r.P(0.7);
  if (blank)
  {
    vtkAMRUtilities::BlankCells(amr);
  }
  r.Say("amr n0=" + std::to_string(n0) + (pointVectors ? " point" : " cell") +
    (blank ? " blanked" : " unblanked"));
  return amr;
}

inline vtkSmartPointer<vtkDataSet> MakeLeaf(Rng& r, const FieldFunction& f)
{
  vtkSmartPointer<vtkDataSet> ds;
  const int k = r.I(11);
  if (k < 3)
  {
    ds = MakeImage(r);
  }
  else if (k < 4)
  {
    ds = MakeRectilinear(r);
  }
  else if (k < 5)
  {
    ds = MakeStructured(r);
  }
  else if (k < 9)
  {
    ds = MakeUnstructured(r);
  }
  else
  {
    ds = MakePolyDataField(r);
  }
  AddArrays(r, ds, f);
  if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
  {
    MaybeShortenCoordinates(r, rg);
  }
  return ds;
}

/// A composite of leaves: multiblock (nested, empty and null blocks) or a
/// partitioned dataset collection.
inline vtkSmartPointer<vtkDataObject> MakeComposite(Rng& r, const FieldFunction& f, int depth)
{
  if (r.P(0.5))
  {
    auto pdc = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
    const int n = r.Range(0, 3);
    r.Say("pdc" + std::to_string(n) + "[");
    for (int i = 0; i < n; ++i)
    {
      vtkNew<vtkPartitionedDataSet> pds;
      const int np = r.Range(0, 2);
      for (int j = 0; j < np; ++j)
      {
        if (r.P(0.15))
        {
          pds->SetPartition(j, vtkSmartPointer<vtkUnstructuredGrid>::New());
          r.Say("empty");
        }
        else
        {
          pds->SetPartition(j, MakeLeaf(r, f));
        }
      }
      pdc->SetPartitionedDataSet(i, pds);
    }
    r.Say("]");
    return pdc;
  }
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  const int n = r.Range(0, 4);
  mb->SetNumberOfBlocks(n);
  r.Say("mb" + std::to_string(n) + "[");
  for (int i = 0; i < n; ++i)
  {
    const int k = r.I(10);
    if (k == 0)
    {
      r.Say("null");
    }
    else if (k == 1)
    {
      mb->SetBlock(i, vtkSmartPointer<vtkImageData>::New());
      r.Say("empty");
    }
    else if (k == 2 && depth < 2)
    {
      mb->SetBlock(i, MakeComposite(r, f, depth + 1));
    }
    else
    {
      mb->SetBlock(i, MakeLeaf(r, f));
    }
  }
  r.Say("]");
  return mb;
}

/// The random field of a case.
inline vtkSmartPointer<vtkDataObject> MakeField(Rng& r)
{
  FieldFunction f;
  f.Draw(r);
  const int k = r.I(20);
  if (k < 2)
  {
    return MakeAnalytic(r);
  }
  if (k < 4)
  {
    return MakeAMR(r, f);
  }
  if (k < 7)
  {
    return MakeComposite(r, f, 0);
  }
  return MakeLeaf(r, f);
}

} // namespace fvfuzz

#endif
