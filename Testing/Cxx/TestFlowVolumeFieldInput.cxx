// SPDX-License-Identifier: BSD-3-Clause
// Field input that used to crash or answer wrongly, one class each, every
// answer compared with a closed form or an independent computation:
//  - cells with more than 64 points (Lagrange hexahedra of order 4);
//  - quadratic tetrahedra: exact for a linear field, and timed against
//    linear tetrahedra (they used to take the slow search on every sample);
//  - overlapping AMR and overlapping multiblocks (finest level, canonical);
//  - flat fields (2D images, degenerate geometry, surfaces, lines);
//  - rectilinear grids with bad coordinates;
//  - vtkAnalyticFlowSource's bad properties and its marker after a transform;
//  - malformed cells (ids out of range, counts that do not fit the type,
//    Lagrange/Bezier counts and degrees, polyhedron face streams, polydata,
//    structured grids, types that cannot be sampled): refused, named;
//  - cells VTK 9.2 aborts on, cannot sample in threads or samples slowly
//    (wedges of order 1, polyhedra, Bezier tetrahedra, convex point sets).
// TestFlowVolumeFieldInput --time-cells [n]: the cost of the cell check on
// n^3 hexahedra against building the locator (not run by CTest).
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"
#include "FlowVolumeDataSetField.h"
#include <random>
#include <thread>

#include <vtkBezierTetra.h>
#include <vtkGenericCell.h>

#include <vtkAMRBox.h>
#include <vtkCellArray.h>
#include <vtkHigherOrderHexahedron.h>
#include <vtkMatrix3x3.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkOverlappingAMR.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkRegularPolygonSource.h>
#include <vtkUniformGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkCellData.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageChangeInformation.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkCompositeDataSet.h>
#include <vtkInformation.h>
#include <vtkIdTypeArray.h>
#include <vtkStructuredGrid.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define FV_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FV_ASAN 1
#endif
#endif
#ifndef FV_ASAN
#define FV_ASAN 0
#endif

namespace
{
const double A[9] = { 0.1, -0.8, 0.0, 0.9, 0.05, 0.2, 0.0, -0.1, 0.1 };

void LinearAt(const double x[3], double u[3])
{
  for (int r = 0; r < 3; ++r)
  {
    u[r] = A[3 * r] * x[0] + A[3 * r + 1] * x[1] + A[3 * r + 2] * x[2];
  }
}

void AddLinear(vtkDataSet* ds, const std::function<void(const double*, double*)>& flow = LinearAt)
{
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double x[3], u[3];
    ds->GetPoint(i, x);
    flow(x, u);
    v->SetTuple(i, u);
  }
  ds->GetPointData()->SetVectors(v);
}

/// The image of TestFlowVolumeDataSets: [-2, 2]^3, 9 points per axis.
vtkSmartPointer<vtkImageData> Box()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 9, 9);
  image->SetOrigin(-2, -2, -2);
  image->SetSpacing(0.5, 0.5, 0.5);
  AddLinear(image);
  return image;
}

struct Result
{
  vtkSmartPointer<vtkUnstructuredGrid> Out;
  int Errors = 0;
  int Warnings = 0;
  std::string Text;
  double Seconds = 0.0;
};

Result Run(vtkDataObject* field, const std::function<void(vtkFlowVolumeFilter*)>& setup = nullptr)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Observer> obs;
  obs->Watch(fv);
  obs->Watch(fv->GetExecutive());
  fv->SetInputData(field);
  fv->SetSeedCenter(0.5, 0.1, 0.0);
  fv->SetSeedRadius(0.25);
  fv->SetNumberOfSides(8);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(12);
  fv->SetAbsoluteTolerance(1e-12);
  fv->SetRelativeTolerance(1e-12);
  fv->SetMaximumEdgeLength(0.3);
  fv->ComputeSeedPointsOn();
  if (setup)
  {
    setup(fv);
  }
  const auto t0 = std::chrono::steady_clock::now();
  fv->Update();
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.Out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  r.Out->ShallowCopy(fv->GetOutput());
  r.Errors = obs->Errors;
  r.Warnings = obs->Warnings;
  r.Text = obs->All;
  return r;
}

double MaxDistance(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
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

/// The linear tetrahedra of Box() promoted to quadratic tetrahedra (edge
/// midpoints shared between cells).
vtkSmartPointer<vtkUnstructuredGrid> QuadraticTets(vtkUnstructuredGrid* tets)
{
  vtkNew<vtkPoints> pts;
  pts->DeepCopy(tets->GetPoints());
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> mid;
  auto midpoint = [&](vtkIdType a, vtkIdType b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = mid.find(key);
    if (it != mid.end())
    {
      return it->second;
    }
    double p[3], q[3];
    pts->GetPoint(a, p);
    pts->GetPoint(b, q);
    const vtkIdType id = pts->InsertNextPoint(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]));
    mid[key] = id;
    return id;
  };
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(pts);
  out->Allocate(tets->GetNumberOfCells());
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    tets->GetCellPoints(c, ids);
    vtkIdType q[10];
    for (int k = 0; k < 4; ++k)
    {
      q[k] = ids->GetId(k);
    }
    for (int e = 0; e < 6; ++e)
    {
      q[4 + e] = midpoint(ids->GetId(edges[e][0]), ids->GetId(edges[e][1]));
    }
    out->InsertNextCell(VTK_QUADRATIC_TETRA, 10, q);
  }
  AddLinear(out);
  return out;
}


using Flow = std::function<void(const double x[3], double v[3])>;

/// Largest difference between the field of ds and flow at n random points
/// of [-1.9, 1.9]^3 (HUGE_VAL if a point is not inside).
double ProbeError(vtkDataObject* ds, const Flow& flow = LinearAt, int n = 2000)
{
  flowvolumes::DataSetFieldInfo info;
  std::string error;
  auto f = flowvolumes::MakeDataSetField(ds, [](vtkDataSet* d, int& a) {
    a = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    return d->GetPointData()->GetArray("Velocity"); }, info, error);
  if (!f) { std::printf("probe: %s\n", error.c_str()); return HUGE_VAL; }
  auto cache = f->NewCache();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  double worst = 0;
  for (int i = 0; i < n; ++i)
  {
    double x[3] = { u(rng), u(rng), u(rng) }, v[3], e[3];
    if (f->Sample(x, v, *cache) != flowvolumes::SampleStatus::Ok) { return HUGE_VAL; }
    flow(x, e);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(v, e)));
  }
  return worst;
}

int TestQuadraticTets(vtkUnstructuredGrid* reference)
{
  vtkNew<vtkDataSetTriangleFilter> tri;
  tri->SetInputData(Box());
  tri->Update();
  auto quad = QuadraticTets(tri->GetOutput());
  const double probe = ProbeError(quad);
  std::printf("quadratic tets: sampling error %.3g\n", probe);
  FV_CHECK(probe < 1e-12, "quadratic tets: sampling error %g", probe);
  Result linear = Run(tri->GetOutput());
  Result quadratic = Run(quad);
  const double d = MaxDistance(quadratic.Out, reference);
  std::printf("quadratic tets: %lld tets, max distance to the image result %.3g; %.3f s "
              "(linear tets %.3f s, ratio %.2f)\n",
    static_cast<long long>(quadratic.Out->GetNumberOfCells()), d, quadratic.Seconds,
    linear.Seconds, quadratic.Seconds / linear.Seconds);
  FV_CHECK(quadratic.Errors == 0 && d < 1e-8, "quadratic tets: distance %g, %s", d,
    quadratic.Text.c_str());
  return EXIT_SUCCESS;
}

/// 2 x 2 x 2 Lagrange hexahedra of order 4 (125 points each) over [-2, 2]^3.
vtkSmartPointer<vtkUnstructuredGrid> LagrangeHexes(const Flow& flow)
{
  const int order[3] = { 4, 4, 4 };
  vtkNew<vtkPoints> pts;
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(pts);
  std::vector<vtkIdType> ids(125);
  for (int c = 0; c < 8; ++c)
  {
    const double o[3] = { -2.0 + 2.0 * (c % 2), -2.0 + 2.0 * ((c / 2) % 2), -2.0 + 2.0 * (c / 4) };
    for (int k = 0; k <= 4; ++k)
    {
      for (int j = 0; j <= 4; ++j)
      {
        for (int i = 0; i <= 4; ++i)
        {
          ids[vtkHigherOrderHexahedron::PointIndexFromIJK(i, j, k, order)] =
            pts->InsertNextPoint(o[0] + 0.5 * i, o[1] + 0.5 * j, o[2] + 0.5 * k);
        }
      }
    }
    ug->InsertNextCell(VTK_LAGRANGE_HEXAHEDRON, 125, ids.data());
  }
  AddLinear(ug, flow);
  return ug;
}

int TestLagrange(vtkUnstructuredGrid* reference)
{
  // A cubic field: Lagrange interpolation of order 4 reproduces it.
  const Flow cubic = [](const double x[3], double v[3]) {
    v[0] = x[1] * x[1] * x[2];
    v[1] = x[0] * x[0] * x[0] - x[2];
    v[2] = x[0] * x[1] + 0.5;
  };
  auto hexes = LagrangeHexes(cubic);
  const double e = ProbeError(hexes, cubic);
  std::printf("Lagrange hexahedra of order 4 (%d points each): sampling error %.3g\n",
    hexes->GetMaxCellSize(), e);
  FV_CHECK(e < 1e-10, "Lagrange: sampling error %g", e);
  // A flow volume through them equals the image data's (linear field).
  auto linear = LagrangeHexes(LinearAt);
  Result r = Run(linear);
  const double d = MaxDistance(r.Out, reference);
  std::printf("Lagrange hexahedra: max distance to the image result %.3g\n", d);
  FV_CHECK(r.Errors == 0 && d < 1e-8, "Lagrange: distance %g, %s", d, r.Text.c_str());
  return EXIT_SUCCESS;
}

/// A uniform grid with u_x = ux(x), 0, 0 at its points.
vtkSmartPointer<vtkUniformGrid> Level(const int lo[3], const int hi[3], double h,
  const std::function<double(double)>& ux)
{
  auto g = vtkSmartPointer<vtkUniformGrid>::New();
  g->SetOrigin(0, 0, 0);
  g->SetSpacing(h, h, h);
  g->SetExtent(lo[0], hi[0] + 1, lo[1], hi[1] + 1, lo[2], hi[2] + 1);
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(g->GetNumberOfPoints());
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
  {
    double x[3];
    g->GetPoint(i, x);
    v->SetTuple3(i, ux(x[0]), 0.0, 0.0);
  }
  g->GetPointData()->SetVectors(v);
  return g;
}

/// Two levels over [0, 1]^3: level 0 (h 1/8) says u_x = 1 everywhere; level
/// 1 (h 1/16) covers x >= 0.5 with u_x = 1.5 - x (equal at x = 0.5). The
/// coarse cells under level 1 carry flag. A seed at x = 0.3 moving along x:
/// x(t) = 0.3 + t up to t = 0.2, then 1.5 - e^-(t - 0.2).
int TestAMR(unsigned char flag)
{
  vtkNew<vtkOverlappingAMR> amr;
  const int blocks[2] = { 1, 1 };
  amr->Initialize(2, blocks);
  const double origin[3] = { 0, 0, 0 }, h0[3] = { 0.125, 0.125, 0.125 },
               h1[3] = { 0.0625, 0.0625, 0.0625 };
  amr->SetOrigin(origin);
  amr->SetGridDescription(VTK_XYZ_GRID);
  amr->SetSpacing(0, h0);
  amr->SetSpacing(1, h1);
  const int lo0[3] = { 0, 0, 0 }, hi0[3] = { 7, 7, 7 }, lo1[3] = { 8, 0, 0 }, hi1[3] = { 15, 15, 15 };
  amr->SetAMRBox(0, 0, vtkAMRBox(lo0, hi0));
  amr->SetAMRBox(1, 0, vtkAMRBox(lo1, hi1));
  auto coarse = Level(lo0, hi0, 0.125, [](double) { return 1.0; });
  auto fine = Level(lo1, hi1, 0.0625, [](double x) { return 1.5 - x; });
  if (flag)
  {
    vtkNew<vtkUnsignedCharArray> ghost;
    ghost->SetName(vtkDataSetAttributes::GhostArrayName());
    ghost->SetNumberOfTuples(coarse->GetNumberOfCells());
    for (vtkIdType c = 0; c < coarse->GetNumberOfCells(); ++c)
    {
      ghost->SetValue(c, c % 8 >= 4 ? flag : 0); // x >= 0.5
    }
    coarse->GetCellData()->AddArray(ghost);
  }
  amr->SetDataSet(0, 0, coarse);
  amr->SetDataSet(1, 0, fine);
  Result r = Run(amr, [](vtkFlowVolumeFilter* f) {
    f->SetSeedCenter(0.3, 0.5, 0.5);
    f->SetSeedRadius(0.1);
    f->SetTimeStep(0.1);
    f->SetNumberOfSteps(6);
    f->AlignSeedWithFlowOff();
    f->SetSeedNormal(1, 0, 0);
    f->SetMaximumEdgeLength(1.0);
  });
  double worst = r.Out->GetNumberOfPoints() ? 0.0 : HUGE_VAL;
  vtkDataArray* time = r.Out->GetPointData()->GetArray("Time");
  for (vtkIdType i = 0; time && i < r.Out->GetNumberOfPoints(); ++i)
  {
    const double t = time->GetComponent(i, 0);
    const double expected = t <= 0.2 ? 0.3 + t : 1.5 - std::exp(-(t - 0.2));
    double x[3];
    r.Out->GetPoint(i, x);
    worst = std::max(worst, std::abs(x[0] - expected));
  }
  std::printf("AMR (coarse cells under the fine level flagged %d): %lld tets, worst x error %.3g "
              "(the coarse level alone would be %.3g off)\n",
    flag, static_cast<long long>(r.Out->GetNumberOfCells()), worst,
    0.9 - (1.5 - std::exp(-0.4)));
  FV_CHECK(r.Errors == 0 && worst < 1e-6, "AMR flag %d: x error %g, %s", flag, worst,
    r.Text.c_str());
  return EXIT_SUCCESS;
}

/// An image block of [x0, x0 + 0.5] x [0, 1]^2, spacing 0.125, u = (ux, 0, 0).
vtkSmartPointer<vtkImageData> Slab(double x0, double ux)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(5, 9, 9);
  img->SetOrigin(x0, 0, 0);
  img->SetSpacing(0.125, 0.125, 0.125);
  AddLinear(img, [ux](const double*, double* v) {
    v[0] = ux;
    v[1] = v[2] = 0.0;
  });
  return img;
}

/// Overlapping blocks: the answer is the first block's, whatever the hint;
/// disagreeing overlaps are counted, agreeing and touching ones are not.
int TestOverlaps()
{
  auto select = [](vtkDataSet* d, int& a) {
    a = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    return d->GetPointData()->GetArray("Velocity");
  };
  struct Case
  {
    double X1, U1;
    long long Pairs, Disagreeing;
  } cases[] = { { 0.25, 2.0, 1, 1 }, { 0.25, 1.0, 1, 0 }, { 0.5, 2.0, 0, 0 } };
  for (const Case& k : cases)
  {
    vtkNew<vtkMultiBlockDataSet> mb;
    mb->SetNumberOfBlocks(2);
    mb->SetBlock(0, Slab(0.0, 1.0));
    mb->SetBlock(1, Slab(k.X1, k.U1));
    flowvolumes::DataSetFieldInfo info;
    std::string error;
    auto f = flowvolumes::MakeDataSetField(mb, select, info, error);
    FV_CHECK(f, "overlap: %s", error.c_str());
    std::printf("blocks [0, 0.5] and [%g, %g], u_x 1 and %g: %lld overlapping pairs, %lld "
                "disagreeing\n",
      k.X1, k.X1 + 0.5, k.U1, info.OverlappingBlockPairs, info.DisagreeingBlockPairs);
    FV_CHECK(info.OverlappingBlockPairs == k.Pairs && info.DisagreeingBlockPairs == k.Disagreeing,
      "overlap counts %lld %lld", info.OverlappingBlockPairs, info.DisagreeingBlockPairs);
    // A point only block 1 holds, then one both hold with block 1 as hint
    // and as last block: block 0 answers (traversal order).
    auto cache = f->NewCache();
    const double only1[3] = { k.X1 + 0.45, 0.5, 0.5 }, both[3] = { 0.45, 0.5, 0.5 };
    double v[3];
    FV_CHECK(f->Sample(only1, v, *cache) == flowvolumes::SampleStatus::Ok && v[0] == k.U1,
      "block 1 alone: %g", v[0]);
    FV_CHECK(f->Sample(both, v, *cache) == flowvolumes::SampleStatus::Ok && v[0] == 1.0,
      "overlap with block 1 as hint: u_x %g, not block 0's", v[0]);
  }
  return EXIT_SUCCESS;
}

/// Flat fields: an error saying the field has no thickness.
int TestFlat(vtkImageData* box)
{
  std::vector<std::pair<std::string, vtkSmartPointer<vtkDataObject>>> cases;
  {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(9, 9, 1);
    img->SetOrigin(-2, -2, 0);
    img->SetSpacing(0.5, 0.5, 0.5);
    AddLinear(img);
    cases.emplace_back("2D image", img);
  }
  {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->DeepCopy(box);
    img->SetSpacing(0.5, 0.5, 0.0);
    cases.emplace_back("image with spacing 0 along z", img);
  }
  {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->DeepCopy(box);
    vtkNew<vtkMatrix3x3> d;
    d->SetElement(2, 2, 0.0);
    d->SetElement(2, 0, 1.0); // columns 0 and 2 equal
    img->SetDirectionMatrix(d);
    cases.emplace_back("image with a singular direction matrix", img);
  }
  {
    vtkNew<vtkRegularPolygonSource> poly;
    poly->SetNumberOfSides(200);
    poly->SetRadius(1.5);
    poly->Update();
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->DeepCopy(poly->GetOutput());
    AddLinear(pd);
    cases.emplace_back("polydata of one 200-sided polygon", pd);
  }
  {
    // Polylines of 101 points (as vtkStreamTracer makes).
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    for (int l = 0; l < 5; ++l)
    {
      lines->InsertNextCell(101);
      for (int i = 0; i <= 100; ++i)
      {
        lines->InsertCellPoint(pts->InsertNextPoint(-2 + 0.04 * i, 0.3 * l, std::sin(0.1 * i + l)));
      }
    }
    pd->SetPoints(pts);
    pd->SetLines(lines);
    AddLinear(pd);
    cases.emplace_back("polydata of 101-point polylines", pd);
  }
  {
    // Tetrahedra squashed onto the plane x + y + z = 0.
    vtkNew<vtkDataSetTriangleFilter> tri;
    tri->SetInputData(box);
    tri->Update();
    auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
    ug->DeepCopy(tri->GetOutput());
    vtkNew<vtkPoints> pts;
    for (vtkIdType i = 0; i < ug->GetNumberOfPoints(); ++i)
    {
      double p[3];
      ug->GetPoint(i, p);
      const double s = (p[0] + p[1] + p[2]) / 3.0;
      pts->InsertNextPoint(p[0] - s, p[1] - s, p[2] - s);
    }
    ug->SetPoints(pts);
    AddLinear(ug);
    cases.emplace_back("tetrahedra in a tilted plane", ug);
  }
  for (const auto& c : cases)
  {
    Result r = Run(c.second);
    std::printf("%s: %d errors: %s", c.first.c_str(), r.Errors, r.Text.c_str());
    FV_CHECK(r.Errors > 0 && r.Text.find("no thickness") != std::string::npos &&
        r.Text.find("3D field") != std::string::npos && r.Out->GetNumberOfCells() == 0,
      "%s: %s", c.first.c_str(), r.Text.c_str());
  }
  // In a multiblock a flat block is skipped: the volume block answers.
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetNumberOfBlocks(2);
  mb->SetBlock(0, cases[3].second);
  mb->SetBlock(1, box);
  Result r = Run(mb);
  Result ref = Run(box);
  const double d = MaxDistance(r.Out, ref.Out);
  std::printf("multiblock of a polygon and a volume: distance to the volume alone %.3g\n", d);
  FV_CHECK(r.Errors == 0 && d == 0.0, "flat block beside a volume: %g, %s", d, r.Text.c_str());
  return EXIT_SUCCESS;
}

/// Rectilinear grids with bad coordinates: an error naming them.
int TestRectilinear()
{
  struct Case
  {
    const char* Name;
    std::vector<double> X;
    const char* Says;
  } cases[] = { { "x coordinates shorter than the dimensions", { 0.0, 0.5, 1.0 }, "coordinates for" },
    { "x coordinates not increasing", { 0.0, 0.5, 0.4, 1.0 }, "increase" },
    { "a NaN x coordinate", { 0.0, std::numeric_limits<double>::quiet_NaN(), 0.7, 1.0 },
      "not finite" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkRectilinearGrid> rg;
    vtkNew<vtkDoubleArray> xc, yc;
    for (double x : c.X)
    {
      xc->InsertNextValue(x);
    }
    for (int i = 0; i < 4; ++i)
    {
      yc->InsertNextValue(i / 3.0);
    }
    rg->SetDimensions(4, 4, 4);
    rg->SetXCoordinates(xc);
    rg->SetYCoordinates(yc);
    rg->SetZCoordinates(yc);
    vtkNew<vtkDoubleArray> v;
    v->SetName("Velocity");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(64);
    v->Fill(0.5);
    rg->GetPointData()->SetVectors(v);
    Result r = Run(rg, [](vtkFlowVolumeFilter* f) {
      f->SetSeedCenter(0.5, 0.5, 0.5);
      f->SetSeedRadius(0.1);
    });
    std::printf("rectilinear, %s: %s", c.Name, r.Text.c_str());
    FV_CHECK(r.Errors > 0 && r.Text.find(c.Says) != std::string::npos &&
        r.Out->GetNumberOfCells() == 0,
      "rectilinear, %s: %s", c.Name, r.Text.c_str());
  }
  return EXIT_SUCCESS;
}

/// vtkAnalyticFlowSource: bad properties give an error naming them and an
/// empty output; the analytic marker does not outlive a move of the image.
int TestSource()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case
  {
    const char* Name;
    std::function<void(vtkAnalyticFlowSource*)> Set;
    const char* Says;
  } cases[] = {
    { "ModelBounds xmin >= xmax", [](vtkAnalyticFlowSource* s) { s->SetModelBounds(1, 0, 0, 1, 0, 1); },
      "ModelBounds" },
    { "NaN Omega", [nan](vtkAnalyticFlowSource* s) { s->SetOmega(nan); }, "Omega" },
    { "NaN Matrix", [nan](vtkAnalyticFlowSource* s) { s->SetMatrix(1, 0, 0, 0, nan, 0, 0, 0, 1); },
      "Matrix" },
    { "NaN TornadoTime", [nan](vtkAnalyticFlowSource* s) { s->SetTornadoTime(nan); }, "TornadoTime" },
    { "NaN UniformVector", [nan](vtkAnalyticFlowSource* s) { s->SetUniformVector(nan, 0, 0); },
      "UniformVector" },
    { "NaN ModelBounds", [nan](vtkAnalyticFlowSource* s) { s->SetModelBounds(0, nan, 0, 1, 0, 1); },
      "ModelBounds" },
    { "Dimensions overflowing vtkIdType",
      [](vtkAnalyticFlowSource* s) { s->SetDimensions(2000000000, 2000000000, 2000000000); },
      "Dimensions" },
#if !FV_ASAN
    // 2000^3 points: 256 GB, an allocation failure (not run under ASan,
    // whose allocator aborts on it by default).
    { "Dimensions 2000^3", [](vtkAnalyticFlowSource* s) { s->SetDimensions(2000, 2000, 2000); },
      "Dimensions" },
#endif
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkAnalyticFlowSource> src;
    vtkNew<fvtest::Observer> obs;
    obs->Watch(src);
    obs->Watch(src->GetExecutive());
    c.Set(src);
    src->Update();
    vtkImageData* out = src->GetOutput();
    std::printf("source, %s: %d errors, %lld points: %s", c.Name, obs->Errors,
      static_cast<long long>(out->GetNumberOfPoints()), obs->All.c_str());
    FV_CHECK(obs->Errors > 0 && obs->All.find(c.Says) != std::string::npos &&
        out->GetNumberOfPoints() == 0,
      "source, %s: %s", c.Name, obs->All.c_str());
  }
  // UseAnalyticField: the source itself, then the same image moved.
  vtkNew<vtkAnalyticFlowSource> rot;
  rot->SetFlowTypeToRotation();
  rot->SetModelBounds(-1, 1, -1, 1, -1, 1);
  rot->SetDimensions(9, 9, 9);
  vtkNew<vtkImageChangeInformation> move;
  move->SetInputConnection(rot->GetOutputPort());
  move->SetOriginTranslation(0.5, 0.0, 0.0);
  for (int moved = 0; moved < 2; ++moved)
  {
    vtkAlgorithm* upstream = moved ? static_cast<vtkAlgorithm*>(move) : rot;
    upstream->Update();
    Result r = Run(upstream->GetOutputDataObject(0), [](vtkFlowVolumeFilter* f) {
      f->UseAnalyticFieldOn();
      f->SetSeedCenter(0.5, 0.0, 0.0);
      f->SetSeedRadius(0.1);
    });
    std::printf("UseAnalyticField, %s image: %d errors, %lld tets: %s", moved ? "moved" : "original",
      r.Errors, static_cast<long long>(r.Out->GetNumberOfCells()), r.Text.c_str());
    if (moved)
    {
      FV_CHECK(r.Errors > 0 && r.Text.find("origin") != std::string::npos &&
          r.Out->GetNumberOfCells() == 0,
        "moved image: %s", r.Text.c_str());
    }
    else
    {
      FV_CHECK(r.Errors == 0 && r.Out->GetNumberOfCells() > 0, "original: %s", r.Text.c_str());
    }
  }
  return EXIT_SUCCESS;
}

//------------------------------------------------------------------------------
// Malformed cells in the field: one validation pass refuses them, naming the
// block, the cell, its type and the cause (they used to crash the locator).

/// n points of a unit cube's corners and interior (all finite, 3D spread),
/// with point vectors.
vtkSmartPointer<vtkPoints> CubePoints(int n)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    // The 8 corners first, then points along the diagonal.
    const double t = i < 8 ? 0.0 : (i - 7.0) / (n - 6.0);
    pts->InsertNextPoint(i < 8 ? (i & 1) : t, i < 8 ? ((i >> 1) & 1) : t * t, i < 8 ? ((i >> 2) & 1) : 1.0 - t);
  }
  return pts;
}

/// A grid of n points with point vectors and, per cell, a type and its ids.
vtkSmartPointer<vtkUnstructuredGrid> Grid(int n, const std::vector<std::pair<int, std::vector<vtkIdType>>>& cells)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(CubePoints(n));
  for (const auto& c : cells)
  {
    ug->InsertNextCell(c.first, static_cast<vtkIdType>(c.second.size()), c.second.data());
  }
  AddLinear(ug);
  return ug;
}

/// 0, 1, ..., n - 1.
std::vector<vtkIdType> Iota(int n, vtkIdType first = 0)
{
  std::vector<vtkIdType> ids(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    ids[static_cast<std::size_t>(i)] = first + i;
  }
  return ids;
}

/// The error of building the field of ds ("" when it is accepted).
std::string FieldError(vtkDataObject* ds)
{
  flowvolumes::DataSetFieldInfo info;
  std::string error;
  auto f = flowvolumes::MakeDataSetField(
    ds,
    [](vtkDataSet* d, int& association) {
      association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      return d->GetPointData()->GetVectors();
    },
    info, error);
  return f ? std::string() : error;
}

/// A unit cube as a polyhedron (8 points, 6 faces).
vtkSmartPointer<vtkUnstructuredGrid> CubePolyhedron()
{
  const vtkIdType faces[] = { 0, 2, 6, 4, 1, 3, 7, 5, 0, 1, 5, 4, 2, 3, 7, 6, 0, 1, 3, 2, 4, 5, 7, 6 };
  std::vector<vtkIdType> stream = { 6 };
  for (int f = 0; f < 6; ++f)
  {
    stream.push_back(4);
    stream.insert(stream.end(), faces + 4 * f, faces + 4 * f + 4);
  }
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(CubePoints(8));
  const std::vector<vtkIdType> ids = Iota(8);
  ug->InsertNextCell(VTK_POLYHEDRON, 8, ids.data(), 6, stream.data() + 1);
  AddLinear(ug);
  return ug;
}

struct BadCase
{
  const char* Name;
  std::function<vtkSmartPointer<vtkDataObject>()> Make;
  const char* Says; // "" : accepted
};

int TestBadCells()
{
  using Cells = std::vector<std::pair<int, std::vector<vtkIdType>>>;
  auto ug = [](int n, Cells cells) {
    return [n, cells]() -> vtkSmartPointer<vtkDataObject> { return Grid(n, cells); };
  };
  auto withDegrees = [](int n, int type, double d0, double d1, double d2, int tuples) {
    return [=]() -> vtkSmartPointer<vtkDataObject> {
      auto g = Grid(n, { { type, Iota(n) } });
      vtkNew<vtkDoubleArray> deg;
      deg->SetName("HigherOrderDegrees");
      deg->SetNumberOfComponents(3);
      if (tuples > 0)
      {
        deg->InsertNextTuple3(d0, d1, d2);
      }
      g->GetCellData()->SetHigherOrderDegrees(deg);
      return g;
    };
  };
  auto polyhedron = [](std::function<void(vtkUnstructuredGrid*)> spoil) {
    return [spoil]() -> vtkSmartPointer<vtkDataObject> {
      auto g = CubePolyhedron();
      spoil(g);
      return g;
    };
  };
  const BadCase cases[] = {
    { "tetra with id 1000000", ug(4, { { VTK_TETRA, { 0, 1, 2, 1000000 } } }),
      "the field's cell 0 (type 10, VTK_TETRA) has point id 1000000, out of range [0, 4)" },
    { "second tetra with id -1", ug(5, { { VTK_TETRA, { 0, 1, 2, 4 } }, { VTK_TETRA, { 0, 1, -1, 4 } } }),
      "the field's cell 1 (type 10, VTK_TETRA) has point id -1, out of range [0, 5)" },
    { "tetra of 3 ids", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_TETRA, { 0, 1, 2 } } }),
      "cell 1 (type 10, VTK_TETRA) has 3 points; its type needs 4" },
    { "hexahedron of 9 ids", ug(9, { { VTK_HEXAHEDRON, Iota(9) } }),
      "cell 0 (type 12, VTK_HEXAHEDRON) has 9 points; its type needs 8" },
    { "quadratic tetra of 11 ids", ug(11, { { VTK_QUADRATIC_TETRA, Iota(11) } }),
      "(type 24, VTK_QUADRATIC_TETRA) has 11 points; its type needs 10" },
    { "Lagrange quadrilateral of 5 points (not a square)",
      ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_LAGRANGE_QUADRILATERAL, Iota(5) } }),
      "cell 1 (type 70, VTK_LAGRANGE_QUADRILATERAL) has 5 points, a count no order of its type has" },
    { "Lagrange hexahedron of 26 points", ug(26, { { VTK_LAGRANGE_HEXAHEDRON, Iota(26) } }),
      "(type 72, VTK_LAGRANGE_HEXAHEDRON) has 26 points, a count no order of its type has" },
    { "Lagrange tetrahedron of 11 points", ug(11, { { VTK_LAGRANGE_TETRAHEDRON, Iota(11) } }),
      "(type 71, VTK_LAGRANGE_TETRAHEDRON) has 11 points, a count no order of its type has" },
    { "Lagrange wedge of 19 points", ug(19, { { VTK_LAGRANGE_WEDGE, Iota(19) } }),
      "(type 73, VTK_LAGRANGE_WEDGE) has 19 points, a count no order of its type has" },
    { "Bezier triangle of 8 points", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_BEZIER_TRIANGLE, Iota(8) } }),
      "(type 76, VTK_BEZIER_TRIANGLE) has 8 points, a count no order of its type has" },
    { "Lagrange curve of 1 point", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_LAGRANGE_CURVE, { 0 } } }),
      "(type 68, VTK_LAGRANGE_CURVE) has 1 points; its type needs at least 2" },
    { "Lagrange hexahedron of 12 points, degrees (2, 2, 2)",
      withDegrees(12, VTK_LAGRANGE_HEXAHEDRON, 2, 2, 2, 3),
      "has 12 points, a count no order of its type has with its HigherOrderDegrees" },
    { "Lagrange hexahedron, HigherOrderDegrees without tuples",
      withDegrees(12, VTK_LAGRANGE_HEXAHEDRON, 1, 2, 1, 0),
      "the cell data's HigherOrderDegrees array has 3 components and 0 tuples for 1 cells" },
    { "Lagrange hexahedron, degree 0", withDegrees(12, VTK_LAGRANGE_HEXAHEDRON, 0, 5, 1, 3),
      "the degrees must be whole numbers from 1" },
    { "Bezier hexahedron, short RationalWeights",
      [] {
        auto g = Grid(8, { { VTK_BEZIER_HEXAHEDRON, Iota(8) } });
        vtkNew<vtkDoubleArray> w;
        w->SetNumberOfTuples(3);
        w->FillValue(1.0);
        g->GetPointData()->SetRationalWeights(w);
        return vtkSmartPointer<vtkDataObject>(g);
      },
      "is a Bezier cell and the point data's RationalWeights array has 1 components and 3 "
      "tuples for 8 points" },
    { "quadratic polygon of 7 ids", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_QUADRATIC_POLYGON, Iota(7) } }),
      "has 7 points; a quadratic polygon needs an even count" },
    { "convex point set of 3 ids", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_CONVEX_POINT_SET, { 0, 1, 2 } } }),
      "(type 41, VTK_CONVEX_POINT_SET) has 3 points; its type needs at least 4" },
    // An empty cell (a blanked cell of an explicit structured grid) holds no
    // point: accepted beside the hexahedron.
    { "empty cell", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_EMPTY_CELL, {} } }), "" },
    { "parametric cell type", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_PARAMETRIC_HEX_REGION, Iota(8) } }),
      "(type 56, a parametric cell) has a type the field cannot sample" },
    { "unknown cell type 200", ug(8, { { VTK_HEXAHEDRON, Iota(8) }, { 200, Iota(8) } }),
      "cell 1 (type 200, unknown) has a type the field cannot sample" },
    { "offsets past the connectivity",
      [] {
        auto g = Grid(8, { { VTK_HEXAHEDRON, Iota(8) } });
        vtkNew<vtkIdTypeArray> off, conn;
        off->InsertNextValue(0);
        off->InsertNextValue(4);
        off->InsertNextValue(9);
        for (vtkIdType i = 0; i < 8; ++i)
        {
          conn->InsertNextValue(i);
        }
        vtkNew<vtkCellArray> ca;
        ca->SetData(off, conn);
        vtkNew<vtkUnsignedCharArray> types;
        types->InsertNextValue(VTK_TETRA);
        types->InsertNextValue(VTK_TETRA);
        g->SetCells(types, ca);
        return vtkSmartPointer<vtkDataObject>(g);
      },
      "cell 1 (type 10, VTK_TETRA) has offsets [4, 9) outside the connectivity of 8 ids" },
    { "polyhedron without a face stream",
      polyhedron([](vtkUnstructuredGrid* g) { g->GetFaceLocations()->SetValue(0, -1); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has no face stream" },
    { "polyhedron of 3 faces", polyhedron([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(0, 3); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has 3 faces; a polyhedron needs at least 4" },
    { "polyhedron face of 2 ids", polyhedron([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(1, 2); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has face 0 of 2 ids (3 are needed)" },
    { "polyhedron face past the end", polyhedron([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(26, 100); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has face 5 of 100 ids past the end of the faces array" },
    { "polyhedron face naming another point",
      polyhedron([](vtkUnstructuredGrid* g) { g->GetFaces()->SetValue(3, 1000000); }),
      "cell 0 (type 42, VTK_POLYHEDRON) has face 0 with point id 1000000, not one of the cell's points" },
    { "polydata polygon with id 99 (block 1 of a multiblock)",
      [] {
        vtkNew<vtkPolyData> pd;
        pd->SetPoints(CubePoints(8));
        vtkNew<vtkCellArray> polys;
        const vtkIdType good[3] = { 0, 1, 2 }, bad[3] = { 0, 1, 99 };
        polys->InsertNextCell(3, good);
        polys->InsertNextCell(3, bad);
        pd->SetPolys(polys);
        vtkNew<vtkCellArray> verts;
        const vtkIdType v0 = 0;
        verts->InsertNextCell(1, &v0);
        pd->SetVerts(verts);
        AddLinear(pd);
        auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
        mb->SetBlock(0, Box());
        mb->SetBlock(1, pd);
        mb->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "surface");
        return vtkSmartPointer<vtkDataObject>(mb);
      },
      "field block 1 'surface': cell 2 (a polygon) has point id 99, out of range [0, 8)" },
    { "polydata line of 1 id",
      [] {
        vtkNew<vtkPolyData> pd;
        pd->SetPoints(CubePoints(8));
        vtkNew<vtkCellArray> lines;
        const vtkIdType one = 3;
        lines->InsertNextCell(1, &one);
        pd->SetLines(lines);
        AddLinear(pd);
        return vtkSmartPointer<vtkDataObject>(pd);
      },
      "the field's cell 0 (a line) has 1 points; it needs at least 2" },
    { "structured grid 3 x 3 x 3 of 20 points",
      [] {
        vtkNew<vtkStructuredGrid> sg;
        sg->SetDimensions(3, 3, 3);
        sg->SetPoints(CubePoints(20));
        AddLinear(sg);
        return vtkSmartPointer<vtkDataObject>(sg);
      },
      "the field's structured grid of dimensions 3 x 3 x 3 has 20 points for 27 nodes" },
    { "structured grid without points",
      [] {
        vtkNew<vtkStructuredGrid> sg;
        sg->SetDimensions(3, 3, 3);
        return vtkSmartPointer<vtkDataObject>(sg);
      },
      "the field's structured grid of dimensions 3 x 3 x 3 has no points array for 27 nodes" },
    // Accepted: every count VTK gives an order, and degrees that fit.
    { "Lagrange hexahedron of 27 points", ug(27, { { VTK_LAGRANGE_HEXAHEDRON, Iota(27) } }), "" },
    { "Lagrange tetrahedra of 15 and 20 points",
      ug(20, { { VTK_LAGRANGE_TETRAHEDRON, Iota(15) }, { VTK_LAGRANGE_TETRAHEDRON, Iota(20) } }), "" },
    { "Lagrange wedges of 18 and 21 points",
      ug(21, { { VTK_LAGRANGE_WEDGE, Iota(18) }, { VTK_LAGRANGE_WEDGE, Iota(21) } }), "" },
    { "Lagrange triangles of 7 and 10 points, quadrilateral of 9",
      ug(10, { { VTK_HEXAHEDRON, Iota(8) }, { VTK_LAGRANGE_TRIANGLE, Iota(7) },
               { VTK_LAGRANGE_TRIANGLE, Iota(10) }, { VTK_LAGRANGE_QUADRILATERAL, Iota(9) } }),
      "" },
    { "Lagrange hexahedron of 12 points, degrees (1, 2, 1)",
      withDegrees(12, VTK_LAGRANGE_HEXAHEDRON, 1, 2, 1, 3), "" },
    { "polyhedron (a cube)", polyhedron([](vtkUnstructuredGrid*) {}), "" },
  };
  int failures = 0;
  for (const BadCase& c : cases)
  {
    vtkSmartPointer<vtkDataObject> input = c.Make();
    const std::string error = FieldError(input);
    const bool ok = *c.Says ? error.find(c.Says) != std::string::npos : error.empty();
    std::printf("bad cells, %s: %s%s\n", c.Name, ok ? "" : "UNEXPECTED: ",
      error.empty() ? "accepted" : error.c_str());
    failures += ok ? 0 : 1;
  }
  FV_CHECK(failures == 0, "%d bad-cell cases answered otherwise", failures);
  // Through the filter: an error event naming the cell, an empty output.
  Result r = Run(Grid(4, { { VTK_TETRA, { 0, 1, 2, 1000000 } } }));
  std::printf("filter, tetra with id 1000000: %d errors, %lld tets: %s", r.Errors,
    static_cast<long long>(r.Out->GetNumberOfCells()), r.Text.c_str());
  FV_CHECK(r.Errors > 0 && r.Out->GetNumberOfCells() == 0 &&
      r.Text.find("cell 0 (type 10, VTK_TETRA) has point id 1000000") != std::string::npos,
    "filter: %s", r.Text.c_str());
  return EXIT_SUCCESS;
}

/// The cost of the validation pass against building the locator, on n^3
/// hexahedra (5 repeats each; --time-cells, not run by CTest).
int TimeCellCheck(int n)
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  const int m = n + 1;
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m) * m * m);
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        pts->SetPoint(i + m * (j + static_cast<vtkIdType>(m) * k), i, j, k);
      }
    }
  }
  g->SetPoints(pts);
  g->AllocateExact(static_cast<vtkIdType>(n) * n * n, 8LL * n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType o = i + m * (j + static_cast<vtkIdType>(m) * k);
        const vtkIdType dy = m, dz = static_cast<vtkIdType>(m) * m;
        const vtkIdType ids[8] = { o, o + 1, o + 1 + dy, o + dy, o + dz, o + 1 + dz, o + 1 + dy + dz,
          o + dy + dz };
        g->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
      }
    }
  }
  std::vector<double> check, locate;
  for (int rep = 0; rep < 5; ++rep)
  {
    std::string why;
    auto t0 = std::chrono::steady_clock::now();
    const bool ok = flowvolumes::CheckFieldCells(g, why);
    auto t1 = std::chrono::steady_clock::now();
    vtkNew<vtkStaticCellLocator> loc;
    loc->SetDataSet(g);
    loc->BuildLocator();
    auto t2 = std::chrono::steady_clock::now();
    FV_CHECK(ok, "the hexahedra were refused: %s", why.c_str());
    check.push_back(std::chrono::duration<double>(t1 - t0).count());
    locate.push_back(std::chrono::duration<double>(t2 - t1).count());
  }
  std::sort(check.begin(), check.end());
  std::sort(locate.begin(), locate.end());
  std::printf("%lld hexahedra: cell check min/median/max %.4f/%.4f/%.4f s; locator build "
              "%.4f/%.4f/%.4f s\n",
    static_cast<long long>(g->GetNumberOfCells()), check[0], check[2], check[4], locate[0],
    locate[2], locate[4]);
  return EXIT_SUCCESS;
}
}

/// The field of ds with its point vectors "Velocity"/GetVectors().
std::unique_ptr<flowvolumes::Field> PointField(vtkDataObject* ds, std::string& error)
{
  flowvolumes::DataSetFieldInfo info;
  return flowvolumes::MakeDataSetField(ds, [](vtkDataSet* d, int& a) {
    a = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    return d->GetPointData()->GetVectors(); }, info, error);
}

/// Largest difference between f and LinearAt at n points x(pc) of random
/// pc in the unit tetrahedron (r, s, t >= 0, r + s + t <= 1; inside
/// != nullptr: of the unit cube) mapped by x = 2 pc - 0.5.
double CellProbe(const flowvolumes::Field& f, int n, bool cube, unsigned seed, vtkCell* within = nullptr)
{
  int used = 0;
  auto cache = f.NewCache();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  double worst = 0;
  for (int i = 0; i < n; ++i)
  {
    double pc[3] = { u(rng), u(rng), u(rng) };
    if (!cube && pc[0] + pc[1] + pc[2] > 0.97)
    {
      --i;
      continue;
    }
    double x[3], v[3], e[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = cube ? pc[k] : 2.0 * pc[k] - 0.5;
    }
    double cl[3], p[3], d2, w[64];
    int sub;
    if (within && within->EvaluatePosition(x, cl, sub, p, d2, w) != 1)
    {
      continue; // not in within's own idea of the cell
    }
    ++used;
    if (f.Sample(x, v, *cache) != flowvolumes::SampleStatus::Ok)
    {
      return HUGE_VAL;
    }
    LinearAt(x, e);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(v, e)));
  }
  return used > n / 2 ? worst : HUGE_VAL;
}

/// Cells on which VTK 9.2 aborts, is not thread-safe or is very slow.
int TestCostlyCells()
{
  // Lagrange and Bezier wedges of triangle order 1 (6 points): refused.
  for (int type : { VTK_LAGRANGE_WEDGE, VTK_BEZIER_WEDGE })
  {
    const std::string e = FieldError(Grid(8, { { type, Iota(6) }, { VTK_TETRA, { 0, 1, 2, 4 } } }));
    std::printf("wedge of order 1: %s\n", e.c_str());
    FV_CHECK(e.find("triangle order 1") != std::string::npos, "wedge of order 1 (%d): '%s'", type,
      e.c_str());
  }
  // A Bezier tetrahedron of order 6 (84 points) with its control points on
  // the lattice of x = 2 pc - 0.5: x(pc) is linear and so is the field.
  // VTK's functions take ~100 ms a call there; sampling must be exact and fast.
  vtkNew<vtkBezierTetra> bt;
  bt->GetPointIds()->SetNumberOfIds(84);
  bt->GetPoints()->SetNumberOfPoints(84);
  bt->Initialize();
  const double* pcs = bt->GetParametricCoords();
  auto tet = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < 84; ++k)
  {
    pts->InsertNextPoint(2 * pcs[3 * k] - 0.5, 2 * pcs[3 * k + 1] - 0.5, 2 * pcs[3 * k + 2] - 0.5);
  }
  tet->SetPoints(pts);
  tet->InsertNextCell(VTK_BEZIER_TETRAHEDRON, 84, Iota(84).data());
  AddLinear(tet);
  std::string error;
  auto bf = PointField(tet, error);
  FV_CHECK(bf, "Bezier tetra: %s", error.c_str());
  auto t0 = std::chrono::steady_clock::now();
  const double be = CellProbe(*bf, 300, false, 3);
  const double bs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("Bezier tetrahedron of order 6: 300 samples, error %.3g, %.3f s\n", be, bs);
  FV_CHECK(be < 1e-9 && bs < 5.0, "Bezier tetra: error %g, %g s", be, bs);
  // A convex point set of 7 points: the corners of the probe's tetrahedron
  // and 3 inside it; exact for a linear field (its weights are those of one
  // tetrahedron of its triangulation, so their least is 0). Probed where
  // VTK's EvaluatePosition holds the point inside: VTK 9.2's triangulation
  // of a convex point set leaves gaps in its hull.
  auto cps = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> cpts;
  const double corners[7][3] = { { -0.5, -0.5, -0.5 }, { 1.5, -0.5, -0.5 }, { -0.5, 1.5, -0.5 },
    { -0.5, -0.5, 1.5 }, { 0.1, 0.0, -0.1 }, { -0.2, 0.3, 0.15 }, { 0.05, -0.25, 0.4 } };
  for (const auto& p : corners)
  {
    cpts->InsertNextPoint(p);
  }
  cps->SetPoints(cpts);
  cps->InsertNextCell(VTK_CONVEX_POINT_SET, 7, Iota(7).data());
  AddLinear(cps);
  auto cf = PointField(cps, error);
  FV_CHECK(cf, "convex point set: %s", error.c_str());
  t0 = std::chrono::steady_clock::now();
  vtkNew<vtkGenericCell> cpsCell;
  cps->GetCell(0, cpsCell);
  const double ce = CellProbe(*cf, 3000, false, 4, cpsCell);
  const double cs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("convex point set: 3000 samples, error %.3g, %.3f s\n", ce, cs);
  FV_CHECK(ce < 1e-9, "convex point set: error %g", ce);
  // A polyhedron sampled by 4 threads at once (vtkPolyhedron draws ray
  // directions from vtkMath's one global random sequence).
  auto pf = PointField(CubePolyhedron(), error);
  FV_CHECK(pf, "polyhedron: %s", error.c_str());
  double worst[4] = { 0, 0, 0, 0 };
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
  {
    threads.emplace_back([&, t] { worst[t] = CellProbe(*pf, 2000, true, 10 + t); });
  }
  for (auto& th : threads)
  {
    th.join();
  }
  const double pe = *std::max_element(worst, worst + 4);
  std::printf("polyhedron, 4 threads: error %.3g\n", pe);
  FV_CHECK(pe < 1e-9, "polyhedron in threads: error %g", pe);
  return EXIT_SUCCESS;
}

int TestFlowVolumeFieldInput(int argc, char* argv[])
{
  if (argc > 1 && std::string(argv[1]) == "--time-cells")
  {
    return TimeCellCheck(argc > 2 ? std::atoi(argv[2]) : 100);
  }
  int rc = EXIT_SUCCESS;
  auto box = Box();
  Result reference = Run(box);
  FV_CHECK(reference.Errors == 0 && reference.Out->GetNumberOfCells() > 0, "reference: %s",
    reference.Text.c_str());
  const std::function<int()> tests[] = { [&] { return TestQuadraticTets(reference.Out); },
    [&] { return TestLagrange(reference.Out); }, [] { return TestAMR(0); },
    [] { return TestAMR(vtkDataSetAttributes::REFINEDCELL); },
    [] { return TestAMR(vtkDataSetAttributes::HIDDENCELL); }, TestOverlaps,
    [&] { return TestFlat(box); }, TestRectilinear, TestSource, TestBadCells,
    TestCostlyCells };
  for (const auto& test : tests)
  {
    if (test() != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  return rc;
}
