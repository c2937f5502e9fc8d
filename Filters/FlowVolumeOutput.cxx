// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeOutput.h"

#include "FlowVolumeCollectiveField.h" // for CollectiveCounters

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <vector>

namespace flowvolumes
{

static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "FlowVolumes needs 64-bit vtkIdType");

namespace
{

/// A VTK array that takes buf's memory (and frees it).
template <typename ArrayT, typename T>
vtkSmartPointer<ArrayT> Adopt(Buffer<T>& buf, const char* name, int components)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  const vtkIdType n = static_cast<vtkIdType>(buf.size());
  T* p = buf.release();
  if (p)
  {
    a->SetArray(
      reinterpret_cast<typename ArrayT::ValueType*>(p), n, 0, ArrayT::VTK_DATA_ARRAY_FREE);
  }
  return a;
}

/// A one-value 64-bit count named name in fd.
void AddCount(vtkFieldData* fd, const char* name, std::int64_t value)
{
  vtkNew<vtkTypeInt64Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

/// Offsets 0, 4, 8, ... of n tets.
template <typename ArrayT>
vtkSmartPointer<ArrayT> TetOffsets(vtkIdType nTets)
{
  auto offsets = vtkSmartPointer<ArrayT>::New();
  offsets->SetNumberOfValues(nTets + 1);
  auto* o = offsets->GetPointer(0);
  using T = typename ArrayT::ValueType;
  vtkSMPTools::For(0, nTets + 1,
    [o](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        o[i] = static_cast<T>(4 * i);
      }
    });
  return offsets;
}

} // namespace

//------------------------------------------------------------------------------
void WriteFlowVolume(BuilderOutput& out, const BuilderOptions& opt, vtkUnstructuredGrid* output)
{
  const vtkIdType nTets = out.GetNumberOfTets();
  vtkNew<vtkPoints> points;
  points->SetData(Adopt<vtkDoubleArray>(out.Points, "Points", 3));
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(Adopt<vtkDoubleArray>(out.PointTime, "Time", 1));
  pd->AddArray(Adopt<vtkIntArray>(out.PointStep, "StepIndex", 1));
  pd->AddArray(Adopt<vtkUnsignedCharArray>(out.PointState, "VertexState", 1));
  if (opt.ComputeSeedPoints)
  {
    pd->AddArray(Adopt<vtkDoubleArray>(out.SeedPoints, "SeedPoint", 3));
  }
  // 32-bit connectivity when the points fit (the usual case): 20 bytes less
  // per tet, and what OpenGL index buffers take.
  vtkNew<vtkCellArray> cells;
  if (opt.Use32BitIds)
  {
    cells->SetData(
      TetOffsets<vtkTypeInt32Array>(nTets), Adopt<vtkTypeInt32Array>(out.Connectivity32, "", 1));
  }
  else
  {
    cells->SetData(
      TetOffsets<vtkIdTypeArray>(nTets), Adopt<vtkIdTypeArray>(out.Connectivity, "", 1));
  }
  output->SetCells(VTK_TETRA, cells);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(Adopt<vtkIntArray>(out.CellStep, "StepIndex", 1));
  if (opt.ComputeVolume)
  {
    cd->AddArray(Adopt<vtkDoubleArray>(out.Volume, "Volume", 1));
  }
  if (opt.ComputeDensityScale)
  {
    cd->AddArray(Adopt<vtkDoubleArray>(out.DensityScale, "DensityScale", 1));
  }
}

//------------------------------------------------------------------------------
void KeepTets(BuilderOutput& out, std::int64_t first, std::int64_t last, bool use32)
{
  const std::int64_t np = out.GetNumberOfPoints();
  const std::int64_t nt = out.GetNumberOfTets();
  first = std::max<std::int64_t>(0, std::min(first, nt));
  last = std::max(first, std::min(last, nt));
  auto conn = [&](std::int64_t i) -> std::int64_t
  { return use32 ? out.Connectivity32[i] : out.Connectivity[i]; };
  std::vector<std::int64_t> map(np, -1);
  for (std::int64_t i = 4 * first; i < 4 * last; ++i)
  {
    map[conn(i)] = 0;
  }
  std::int64_t kept = 0;
  for (std::int64_t p = 0; p < np; ++p)
  {
    if (map[p] == 0)
    {
      map[p] = kept;
      for (int k = 0; k < 3; ++k)
      {
        out.Points[3 * kept + k] = out.Points[3 * p + k];
      }
      out.PointTime[kept] = out.PointTime[p];
      out.PointStep[kept] = out.PointStep[p];
      out.PointState[kept] = out.PointState[p];
      if (out.SeedPoints.size() > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          out.SeedPoints[3 * kept + k] = out.SeedPoints[3 * p + k];
        }
      }
      ++kept;
    }
  }
  out.Points.truncate(3 * kept);
  out.PointTime.truncate(kept);
  out.PointStep.truncate(kept);
  out.PointState.truncate(kept);
  out.SeedPoints.truncate(out.SeedPoints.size() > 0 ? 3 * kept : 0);
  for (std::int64_t t = first; t < last; ++t)
  {
    const std::int64_t d = t - first;
    for (int k = 0; k < 4; ++k)
    {
      if (use32)
      {
        out.Connectivity32[4 * d + k] =
          static_cast<std::int32_t>(map[out.Connectivity32[4 * t + k]]);
      }
      else
      {
        out.Connectivity[4 * d + k] = map[out.Connectivity[4 * t + k]];
      }
    }
    out.CellStep[d] = out.CellStep[t];
    if (out.Volume.size() > 0)
    {
      out.Volume[d] = out.Volume[t];
    }
    if (out.DensityScale.size() > 0)
    {
      out.DensityScale[d] = out.DensityScale[t];
    }
  }
  const std::size_t n = static_cast<std::size_t>(last - first);
  out.Connectivity32.truncate(use32 ? 4 * n : 0);
  out.Connectivity.truncate(use32 ? 0 : 4 * n);
  out.CellStep.truncate(n);
  out.Volume.truncate(out.Volume.size() > 0 ? n : 0);
  out.DensityScale.truncate(out.DensityScale.size() > 0 ? n : 0);
}

//------------------------------------------------------------------------------
bool Fits32BitIds(const BuilderOptions& opt, std::int64_t seedPoints, bool both)
{
  const RefinementOptions& ro = opt.Refinement;
  const double nv0 = static_cast<double>(seedPoints);
  const double cap =
    ro.Enabled ? std::max(nv0, static_cast<double>(ro.MaximumNumberOfVertices)) : nv0;
  const double runs = both ? 2.0 : 1.0;
  const double points = runs * (nv0 + 4.0 * nv0 + cap * (opt.NumberOfSteps + 1.0));
  return 4.0 * 8.0 * points < 2147483647.0;
}

//------------------------------------------------------------------------------
void WriteScales(const AutomaticScales& scales, double seedExtent, vtkUnstructuredGrid* output)
{
  vtkFieldData* fd = output->GetFieldData();
  WriteValue(fd, "TimeStepUsed", scales.TimeStep);
  AddCount(fd, "NumberOfStepsUsed", scales.NumberOfSteps);
  WriteValue(fd, "ProbeSpeed", scales.Speed);
  WriteValue(fd, "SeedDiameter", seedExtent);
}

//------------------------------------------------------------------------------
void WriteValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

//------------------------------------------------------------------------------
void WriteCounts(const BuilderCounters& counters, std::int64_t skippedSeedCells,
  const CollectiveCounters* collective, const double seedNormal[3], vtkUnstructuredGrid* output)
{
  const BuilderCounters& n = counters;
  vtkFieldData* fd = output->GetFieldData();
  AddCount(fd, "VelocityEvaluations", n.Integration.Evaluations);
  AddCount(fd, "AcceptedSubSteps", n.Integration.Steps);
  AddCount(fd, "RejectedSubSteps", n.Integration.Rejected);
  AddCount(fd, "ForcedMinimumSubSteps", n.Integration.ForcedMinimum);
  AddCount(fd, "BoundaryRetries", n.Integration.BoundaryRetries);
  AddCount(fd, "StabilityLimitedSubSteps", n.Integration.StabilityLimited);
  AddCount(fd, "Splits", n.Splits);
  AddCount(fd, "SplitsRefusedByCap", n.SplitsRefusedByCap);
  AddCount(fd, "FrozenVertices", n.FrozenVertices());
  AddCount(fd, "VerticesLeftDomain", n.VerticesLeftDomain);
  AddCount(fd, "VerticesInvalidVelocity", n.VerticesInvalidVelocity);
  AddCount(fd, "VerticesStalled", n.VerticesStalled);
  AddCount(fd, "DroppedTets", n.DroppedTets);
  AddCount(fd, "InvertedTets", n.InvertedTets);
  if (n.FoldedPrisms > 0)
  {
    // Only where prisms folded, so that outputs without folds keep their
    // arrays as before.
    AddCount(fd, "FoldedPrisms", n.FoldedPrisms);
    AddCount(fd, "FoldedTets", n.FoldedTets);
    vtkNew<vtkDoubleArray> folded;
    folded->SetName("FoldedVolume");
    folded->InsertNextValue(n.FoldedVolume);
    fd->AddArray(folded);
  }
  AddCount(fd, "DegenerateSeedTriangles", n.DegenerateSeedTriangles + skippedSeedCells);
  AddCount(fd, "SeedVerticesOutside", n.SeedVerticesOutside);
  AddCount(fd, "SeedTrianglesOutside", n.SeedTrianglesOutside);
  AddCount(fd, "TetBudgetReachedAtStep", n.TetBudgetReachedAtStep);
  if (collective)
  {
    const CollectiveCounters& c = *collective;
    AddCount(fd, "CollectiveExchanges", c.Exchanges);
    AddCount(fd, "CollectiveReductions", c.Reductions);
    AddCount(fd, "CollectivePoints", c.Points);
    AddCount(fd, "CollectiveFirstTry", c.FirstTry);
    AddCount(fd, "LocalSamples", c.LocalSamples);
    AddCount(fd, "CollectiveBytes", c.Bytes);
  }
  if (seedNormal)
  {
    vtkNew<vtkDoubleArray> sn;
    sn->SetName("SeedNormal");
    sn->SetNumberOfComponents(3);
    sn->InsertNextTuple(seedNormal);
    fd->AddArray(sn);
  }
  if (output->GetNumberOfCells() == 0)
  {
    // No tetrahedron (the builder warned why): no stray points either; the
    // counts stay, they say what happened.
    vtkNew<vtkFieldData> counts;
    counts->ShallowCopy(fd);
    output->Initialize();
    output->GetFieldData()->ShallowCopy(counts);
  }
}

} // namespace flowvolumes
