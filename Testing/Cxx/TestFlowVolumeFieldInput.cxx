// SPDX-License-Identifier: BSD-3-Clause
// Field input that used to crash or answer wrongly, one class each, every
// answer compared with a closed form or an independent computation:
//  - overlapping AMR and overlapping multiblocks (finest level, canonical);
//  - flat fields (2D images, degenerate geometry, surfaces, lines);
//  - rectilinear grids with bad coordinates;
//  - vtkAnalyticFlowSource's bad properties and its marker after a transform.
// Higher-order and costly cells: TestFlowVolumeHigherOrderCells; malformed
// cells: TestFlowVolumeBadCells.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeFieldInputUtilities.h"

#include <vtkAMRBox.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkImageChangeInformation.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOverlappingAMR.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkRegularPolygonSource.h>
#include <vtkUniformGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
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
using namespace fvfield;

/// A uniform grid with u_x = ux(x), 0, 0 at its points.
vtkSmartPointer<vtkUniformGrid> Level(
  const int lo[3], const int hi[3], double h, const std::function<double(double)>& ux)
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
  const int lo0[3] = { 0, 0, 0 }, hi0[3] = { 7, 7, 7 }, lo1[3] = { 8, 0, 0 },
            hi1[3] = { 15, 15, 15 };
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
  Result r = Run(amr,
    [](vtkFlowVolumeFilter* f)
    {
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
    flag, static_cast<long long>(r.Out->GetNumberOfCells()), worst, 0.9 - (1.5 - std::exp(-0.4)));
  FV_CHECK(
    r.Errors == 0 && worst < 1e-6, "AMR flag %d: x error %g, %s", flag, worst, r.Text.c_str());
  return EXIT_SUCCESS;
}

/// An image block of [x0, x0 + 0.5] x [0, 1]^2, spacing 0.125, u = (ux, 0, 0).
vtkSmartPointer<vtkImageData> Slab(double x0, double ux)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(5, 9, 9);
  img->SetOrigin(x0, 0, 0);
  img->SetSpacing(0.125, 0.125, 0.125);
  AddLinear(img,
    [ux](const double*, double* v)
    {
      v[0] = ux;
      v[1] = v[2] = 0.0;
    });
  return img;
}

/// Overlapping blocks: the answer is the first block's, whatever the hint;
/// disagreeing overlaps are counted, agreeing and touching ones are not.
int TestOverlaps()
{
  auto select = [](vtkDataSet* d, int& a)
  {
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
    FV_CHECK(f->Sample(only1, 0.0, v, *cache) == flowvolumes::SampleStatus::Ok && v[0] == k.U1,
      "block 1 alone: %g", v[0]);
    FV_CHECK(f->Sample(both, 0.0, v, *cache) == flowvolumes::SampleStatus::Ok && v[0] == 1.0,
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
  const double d = fvtest::MaxDistance(r.Out, ref.Out);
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
  } cases[] = { { "x coordinates shorter than the dimensions", { 0.0, 0.5, 1.0 },
                  "coordinates for" },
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
    Result r = Run(rg,
      [](vtkFlowVolumeFilter* f)
      {
        f->SetSeedCenter(0.5, 0.5, 0.5);
        f->SetSeedRadius(0.1);
      });
    std::printf("rectilinear, %s: %s", c.Name, r.Text.c_str());
    FV_CHECK(
      r.Errors > 0 && r.Text.find(c.Says) != std::string::npos && r.Out->GetNumberOfCells() == 0,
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
    { "ModelBounds xmin >= xmax",
      [](vtkAnalyticFlowSource* s) { s->SetModelBounds(1, 0, 0, 1, 0, 1); }, "ModelBounds" },
    { "NaN Omega", [nan](vtkAnalyticFlowSource* s) { s->SetOmega(nan); }, "Omega" },
    { "NaN Matrix", [nan](vtkAnalyticFlowSource* s) { s->SetMatrix(1, 0, 0, 0, nan, 0, 0, 0, 1); },
      "Matrix" },
    { "NaN TornadoTime", [nan](vtkAnalyticFlowSource* s) { s->SetTornadoTime(nan); },
      "TornadoTime" },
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
    vtkNew<fvtest::Messages> obs;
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
    Result r = Run(upstream->GetOutputDataObject(0),
      [](vtkFlowVolumeFilter* f)
      {
        f->UseAnalyticFieldOn();
        f->SetSeedCenter(0.5, 0.0, 0.0);
        f->SetSeedRadius(0.1);
      });
    std::printf("UseAnalyticField, %s image: %d errors, %lld tets: %s",
      moved ? "moved" : "original", r.Errors, static_cast<long long>(r.Out->GetNumberOfCells()),
      r.Text.c_str());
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
}

int TestFlowVolumeFieldInput(int, char*[])
{
  int rc = EXIT_SUCCESS;
  auto box = Box();
  const std::function<int()> tests[] = { [] { return TestAMR(0); },
    [] { return TestAMR(vtkDataSetAttributes::REFINEDCELL); },
    [] { return TestAMR(vtkDataSetAttributes::HIDDENCELL); }, TestOverlaps,
    [&] { return TestFlat(box); }, TestRectilinear, TestSource };
  for (const auto& test : tests)
  {
    if (test() != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  return rc;
}
