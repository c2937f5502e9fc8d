// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzSettings.h
 * @brief Random vtkFlowVolumeFilter settings of a fuzz case, drawn in a fixed
 * order (time, work caps, refinement, seed, outputs, array selection, seed
 * source), and the random seed sources.
 */
#ifndef FlowVolumeFuzzSettings_h
#define FlowVolumeFuzzSettings_h

#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeFuzzRandom.h"

#include <vtkCellArray.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace fvfuzz
{

/// Bounds of any data object (leaves of a composite), NaN-safe: empty is
/// the unit box.
inline void Bounds(vtkDataObject* o, double b[6])
{
  double out[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  auto add = [&out](vtkDataSet* ds)
  {
    if (!ds || ds->GetNumberOfPoints() == 0)
    {
      return;
    }
    double lb[6];
    ds->GetBounds(lb);
    for (int k = 0; k < 3; ++k)
    {
      out[2 * k] = std::min(out[2 * k], lb[2 * k]);
      out[2 * k + 1] = std::max(out[2 * k + 1], lb[2 * k + 1]);
    }
  };
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(o))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      add(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
  }
  else
  {
    add(vtkDataSet::SafeDownCast(o));
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!(out[2 * k] <= out[2 * k + 1]))
    {
      out[2 * k] = 0.0;
      out[2 * k + 1] = 1.0;
    }
  }
  std::copy(out, out + 6, b);
}

/// A random point of the box (sometimes outside, or special).
inline void PointIn(Rng& r, const double b[6], double x[3], double outside = 0.0)
{
  for (int k = 0; k < 3; ++k)
  {
    const double w = b[2 * k + 1] - b[2 * k];
    x[k] = b[2 * k] + w * r.U(-outside, 1.0 + outside);
    if (!std::isfinite(x[k]))
    {
      x[k] = b[2 * k];
    }
  }
}

/// A random seed source: polygons, strips, lines, vertices, nothing, NaN
/// points, ids out of range.
inline vtkSmartPointer<vtkPolyData> MakeSeedSource(Rng& r, const double b[6])
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys, strips, lines, verts;
  double c[3];
  PointIn(r, b, c, 0.1);
  double diag = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double w = b[2 * k + 1] - b[2 * k];
    diag += w * w;
  }
  diag = std::sqrt(diag);
  const double rad = (std::isfinite(diag) && diag > 0 ? diag : 1.0) * r.U(0.01, 0.2);
  const int np = r.Range(0, 40);
  for (int i = 0; i < np; ++i)
  {
    pts->InsertNextPoint(
      c[0] + rad * r.U(-1, 1), c[1] + rad * r.U(-1, 1), c[2] + (r.P(0.5) ? 0.0 : rad * r.U(-1, 1)));
  }
  std::string d = "seed-source " + std::to_string(np) + "pts";
  if (np > 0 && r.P(0.08))
  {
    pts->SetPoint(r.I(np), r.Special(), c[1], c[2]);
    d += " special-pt";
  }
  const bool outOfRange = r.P(0.05);
  auto id = [&]() -> vtkIdType
  {
    if (outOfRange && r.P(0.2))
    {
      return r.P(0.5) ? -1 : np + r.I(1000);
    }
    return np > 0 ? r.I(np) : 0;
  };
  const int nc = r.Range(0, 6);
  for (int i = 0; i < nc; ++i)
  {
    const int kind = r.I(6);
    const int n = kind == 4 ? 1 : kind == 3 ? r.Range(1, 6) : r.Range(1, 12);
    std::vector<vtkIdType> ids(n);
    for (vtkIdType& x : ids)
    {
      x = id();
    }
    vtkCellArray* ca = kind < 2 ? polys.Get()
      : kind == 2               ? strips.Get()
      : kind == 3               ? lines.Get()
                                : verts.Get();
    if (kind == 5 && np >= 3)
    {
      // A proper convex polygon of the first points, on a circle.
      const int m = std::min(np, r.Range(3, 24));
      ids.resize(m);
      for (int j = 0; j < m; ++j)
      {
        const double a = 2 * M_PI * j / m;
        pts->SetPoint(j, c[0] + rad * std::cos(a), c[1] + rad * std::sin(a), c[2]);
        ids[j] = j;
      }
      ca = polys.Get();
    }
    ca->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  d += " " + std::to_string(polys->GetNumberOfCells()) + "polys " +
    std::to_string(strips->GetNumberOfCells()) + "strips " +
    std::to_string(lines->GetNumberOfCells()) + "lines " +
    std::to_string(verts->GetNumberOfCells()) + "verts" + (outOfRange ? " ids-out-of-range" : "");
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  pd->SetLines(lines);
  pd->SetVerts(verts);
  r.Say(d);
  return pd;
}

/// The length of the diagonal of the box b (1 when that is not finite or
/// not positive).
inline double Diagonal(const double b[6])
{
  double diag = 0;
  for (int k = 0; k < 3; ++k)
  {
    diag += (b[2 * k + 1] - b[2 * k]) * (b[2 * k + 1] - b[2 * k]);
  }
  diag = std::sqrt(diag);
  if (!std::isfinite(diag) || diag <= 0)
  {
    diag = 1.0;
  }
  return diag;
}

/// normal, or (with probability p) a special value, said in d by name.
inline double Pick(Rng& r, std::string& d, double normal, double p, const char* name)
{
  double v = normal;
  if (r.P(p))
  {
    v = r.Special();
    d += std::string(" ") + name + "=" + Num(v);
  }
  return v;
}

/// TimeStep, NumberOfSteps, the integrator and its sub-steps, tolerances and
/// step-size bounds.
inline void ConfigureTime(Rng& r, vtkFlowVolumeFilter* fv, double diag, std::string& d)
{
  double dt = r.LogU(1e-3, 0.3) * diag;
  if (r.P(0.05))
  {
    dt = r.P(0.5) ? r.LogU(1e-300, 1e-20) : r.LogU(1e20, 1e300);
    d += " dt=" + Num(dt);
  }
  fv->SetTimeStep(Pick(r, d, dt, 0.04, "dt"));
  int steps = r.Range(1, 5);
  if (r.P(0.03))
  {
    steps = r.Range(-2, 0);
  }
  fv->SetNumberOfSteps(steps);
  d += " steps" + std::to_string(steps);
  fv->SetIntegrator(r.I(2));
  d += fv->GetIntegrator() ? " DP5" : " RK4";
  fv->SetNumberOfSubSteps(r.Range(1, 8));
  fv->SetAbsoluteTolerance(Pick(r, d, r.LogU(1e-10, 1e-2), 0.04, "atol"));
  fv->SetRelativeTolerance(Pick(r, d, r.LogU(1e-10, 1e-2), 0.04, "rtol"));
  if (r.P(0.1))
  {
    fv->SetMinimumStepSize(Pick(r, d, dt * r.LogU(1e-6, 1), 0.3, "hmin"));
  }
  if (r.P(0.1))
  {
    fv->SetMaximumStepSize(Pick(r, d, dt * r.LogU(1e-3, 2), 0.3, "hmax"));
  }
}

/// The work guard: small sub-step and vertex caps (a rare case lifts them,
/// to catch slow paths).
inline void ConfigureWorkCaps(Rng& r, vtkFlowVolumeFilter* fv, std::string& d)
{
  int subs = r.Range(1, 300);
  vtkIdType verts = r.Range(3, 400);
  if (r.P(0.01))
  {
    subs = 100000; // the defaults: a slow case shows as a hang
    verts = 20000;
    d += " big-caps";
  }
  fv->SetMaximumNumberOfSubSteps(subs);
  fv->SetMaximumNumberOfVertices(verts);
  d += " subs" + std::to_string(subs) + " verts" + std::to_string(verts);
}

/// Refinement on or off; when on, its edge length, angle and midpoint method.
inline void ConfigureRefinement(Rng& r, vtkFlowVolumeFilter* fv, double diag, std::string& d)
{
  fv->SetRefinement(r.P(0.7));
  if (fv->GetRefinement())
  {
    const int em = r.I(5);
    fv->SetMaximumEdgeLength(em == 0 ? 0.0
        : em == 1                    ? -1.0
                                     : Pick(r, d, diag * r.LogU(1e-3, 1), 0.1, "edge"));
    fv->SetMaximumAngle(Pick(r, d, r.U(0, 60), 0.04, "angle"));
    fv->SetMidpointMethod(r.I(2));
    d += fv->GetMidpointMethod() ? " refine-readvect" : " refine";
  }
}

/// The seed disk in the box b: centre, radius, normal, sides, alignment
/// with the flow and clamping to the bounds.
inline void ConfigureSeed(
  Rng& r, vtkFlowVolumeFilter* fv, const double b[6], double diag, std::string& d)
{
  double c[3];
  PointIn(r, b, c, r.P(0.1) ? 0.5 : 0.0);
  if (r.P(0.04))
  {
    c[r.I(3)] = r.Special();
    d += " centre=" + Num(c[0]) + "," + Num(c[1]) + "," + Num(c[2]);
  }
  fv->SetSeedCenter(c);
  fv->SetSeedRadius(Pick(r, d, diag * r.LogU(1e-3, 0.3), 0.04, "radius"));
  double n[3] = { r.U(-1, 1), r.U(-1, 1), r.U(-1, 1) };
  if (r.P(0.05))
  {
    const int nm = r.I(3);
    if (nm == 0)
    {
      n[0] = n[1] = n[2] = 0.0;
    }
    else if (nm == 1)
    {
      n[0] = n[1] = 1e200;
      n[2] = 0;
    }
    else
    {
      n[r.I(3)] = r.Special();
    }
    d += " normal=" + Num(n[0]) + "," + Num(n[1]) + "," + Num(n[2]);
  }
  fv->SetSeedNormal(n);
  int sides = r.Range(3, 40);
  if (r.P(0.05))
  {
    static const int s[] = { 2, 0, -5, 200, 100000, 2000000000 };
    sides = s[r.I(6)];
  }
  fv->SetNumberOfSides(sides);
  d += " sides" + std::to_string(sides);
  fv->SetAlignSeedWithFlow(r.P(0.7));
  fv->SetClampSeedToBounds(r.P(0.3));
}

/// The optional outputs, the threads and UseAnalyticField.
inline void ConfigureOutputs(Rng& r, vtkFlowVolumeFilter* fv, std::string& d)
{
  fv->SetComputeDensityScale(r.P(0.7));
  fv->SetComputeVolume(r.P(0.7));
  fv->SetComputeSeedPoints(r.P(0.5));
  fv->SetNumberOfThreads(r.P(0.8) ? 1 : 2);
  if (r.P(0.05))
  {
    fv->SetUseAnalyticField(1);
    d += " analytic";
  }
}

/// The input array to process: the default or a chosen (or missing) one.
inline void ConfigureArraySelection(Rng& r, vtkFlowVolumeFilter* fv, std::string& d)
{
  const int sel = r.I(20);
  if (sel == 1)
  {
    fv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
    d += " sel=point:V";
  }
  else if (sel == 2)
  {
    fv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "V");
    d += " sel=cell:V";
  }
  else if (sel == 3)
  {
    fv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nothere");
    d += " sel=missing";
  }
  else if (sel == 4)
  {
    fv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_NONE, "V");
    d += " sel=none:V";
  }
  else if (sel == 5)
  {
    fv->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
    d += " sel=point-attr";
  }
}

/// Sometimes a seed source in the box b instead of the disk (or a missing one).
inline void ConfigureSeedSource(Rng& r, vtkFlowVolumeFilter* fv, const double b[6])
{
  if (r.P(0.25))
  {
    fv->SetSeedTypeToSource();
    if (r.P(0.9))
    {
      fv->SetSourceData(MakeSeedSource(r, b));
    }
    else
    {
      r.Say("source-missing");
    }
  }
}

/// Random filter settings, with a work guard: few steps, small vertex and
/// sub-step caps (a rare case lifts them, to catch slow paths).
inline void Configure(Rng& r, vtkFlowVolumeFilter* fv, vtkDataObject* field)
{
  double b[6];
  Bounds(field, b);
  const double diag = Diagonal(b);
  std::string d = "|";
  ConfigureTime(r, fv, diag, d);
  ConfigureWorkCaps(r, fv, d);
  ConfigureRefinement(r, fv, diag, d);
  ConfigureSeed(r, fv, b, diag, d);
  ConfigureOutputs(r, fv, d);
  ConfigureArraySelection(r, fv, d);
  r.Say(d);
  ConfigureSeedSource(r, fv, b);
}

} // namespace fvfuzz

#endif
