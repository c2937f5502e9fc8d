// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzInputs.h
 * @brief Random real VTK data objects and random vtkFlowVolumeFilter settings
 * for the filter and mapper fuzz harnesses: every case is a function of one
 * 64-bit seed, and comes with a one-line description of what it built.
 *
 * Fields: vtkImageData (random extents, spacing incl. 0 / negative / huge,
 * direction matrices incl. singular and NaN), vtkRectilinearGrid (coordinate
 * arrays non-monotonic, of integer type, shorter than the dimensions),
 * vtkStructuredGrid (warped, collapsed), vtkUnstructuredGrid (tetrahedralised
 * images; valid cells of every linear, quadratic, Lagrange, Bezier and
 * polyhedral type; garbage cells), vtkPolyData (polygons up to 200 sides,
 * polylines, strips, vertices), vtkAnalyticFlowSource (also moved by
 * vtkImageChangeInformation), vtkOverlappingAMR (REFINEDCELL blanking),
 * vtkMultiBlockDataSet and vtkPartitionedDataSetCollection (nested, empty
 * blocks). Vectors of every array type (AOS and SOA) and 1, 2, 3, 4 or 9
 * components, point or cell data, with NaN / Inf / huge / denormal values;
 * ghost arrays (HIDDENCELL, REFINEDCELL, DUPLICATE*, HIDDENPOINT).
 */
#ifndef FlowVolumeFuzzInputs_h
#define FlowVolumeFuzzInputs_h

#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include <vtkAMRBox.h>
#include <vtkAMRUtilities.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericCell.h>
#include <vtkImageChangeInformation.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOverlappingAMR.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSOADataArrayTemplate.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkUniformGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fvfuzz
{

/// Random numbers of one case, with the description of what was drawn.
struct Rng
{
  explicit Rng(std::uint64_t seed)
    : Engine(seed * 0x9E3779B97F4A7C15ULL + 12345)
  {
  }
  std::mt19937_64 Engine;
  std::string Desc;

  double U(double a = 0.0, double b = 1.0)
  {
    return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(this->Engine);
  }
  int I(int n) { return n <= 0 ? 0 : static_cast<int>(this->Engine() % static_cast<unsigned>(n)); }
  int Range(int lo, int hi) { return lo + this->I(hi - lo + 1); }
  bool P(double p) { return this->U() < p; }
  double LogU(double lo, double hi) { return std::pow(10.0, this->U(std::log10(lo), std::log10(hi))); }
  /// A value that breaks arithmetic: NaN, +-Inf, +-1e300, denormal, 0, -0, 1e154, 1e-162.
  double Special()
  {
    static const double v[] = { std::numeric_limits<double>::quiet_NaN(), HUGE_VAL, -HUGE_VAL,
      1e300, -1e300, 4e-320, 0.0, -0.0, 1.5e154, 1e-162, std::numeric_limits<double>::max() };
    return v[this->I(sizeof(v) / sizeof(v[0]))];
  }
  void Say(const std::string& s)
  {
    if (!this->Desc.empty())
    {
      this->Desc += ' ';
    }
    this->Desc += s;
  }
};

inline std::string Num(double v)
{
  char b[32];
  std::snprintf(b, sizeof(b), "%.3g", v);
  return b;
}

/// A smooth random field v(x) = B + A (x - C) + Amp sin(K x), with special
/// values (NaN, Inf, huge, denormal) sprinkled or everywhere, or a scale.
struct FieldFunction
{
  double A[9], B[3], C[3] = { 0, 0, 0 }, K = 0.0, Amp = 0.0;
  double Scale = 1.0;
  double SpecialFraction = 0.0;
  bool AllSpecial = false;
  double SpecialValue = 0.0;

  void Draw(Rng& r)
  {
    const double s = r.P(0.1) ? r.LogU(1e-3, 1e3) : 1.0;
    for (double& a : this->A)
    {
      a = r.U(-1, 1) * s;
    }
    for (double& b : this->B)
    {
      b = r.U(-1, 1);
    }
    if (r.P(0.2))
    {
      this->B[0] = this->B[1] = this->B[2] = 0.0; // a stagnation point somewhere
    }
    this->K = r.U(0, 6);
    this->Amp = r.P(0.5) ? r.U(0, 0.5) : 0.0;
    std::string d = "v=lin";
    const int mode = r.I(20);
    if (mode == 0)
    {
      this->Scale = r.Special();
      d += "*" + Num(this->Scale);
    }
    else if (mode == 1)
    {
      this->Scale = r.P(0.5) ? r.LogU(1e150, 1e300) : r.LogU(1e-320, 1e-150);
      d += "*" + Num(this->Scale);
    }
    else if (mode == 2)
    {
      this->AllSpecial = true;
      this->SpecialValue = r.Special();
      d += " all=" + Num(this->SpecialValue);
    }
    else if (mode < 6)
    {
      this->SpecialFraction = r.U(0.0, 0.3);
      this->SpecialValue = r.Special();
      d += " " + Num(this->SpecialFraction) + "x" + Num(this->SpecialValue);
    }
    else if (mode == 6)
    {
      for (double& a : this->A)
      {
        a = 0.0; // uniform
      }
      this->Amp = 0.0;
      d += " uniform";
    }
    r.Say(d);
  }

  void operator()(Rng& r, const double x[3], double v[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      v[i] = this->B[i] + this->Amp * std::sin(this->K * x[(i + 1) % 3]);
      for (int k = 0; k < 3; ++k)
      {
        v[i] += this->A[3 * i + k] * (x[k] - this->C[k]);
      }
      v[i] *= this->Scale;
    }
    if (this->AllSpecial || (this->SpecialFraction > 0.0 && r.P(this->SpecialFraction)))
    {
      v[r.I(3)] = this->SpecialValue;
    }
  }
};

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
      static const int types[] = { VTK_INT, VTK_SHORT, VTK_CHAR, VTK_SIGNED_CHAR,
        VTK_UNSIGNED_CHAR, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG };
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
  const bool unsignedType = a->GetDataType() == VTK_UNSIGNED_CHAR ||
    a->GetDataType() == VTK_UNSIGNED_LONG_LONG;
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
        r.P(frac) ? (r.P(0.5) ? vtkDataSetAttributes::HIDDENPOINT : vtkDataSetAttributes::DUPLICATEPOINT)
                  : 0);
    }
    ds->GetPointData()->AddArray(g);
    r.Say("point-ghosts" + Num(frac));
  }
}

/// Dimensions with at most about maxPoints points.
inline void Dims(Rng& r, int d[3], int maxPoints, int lo = 1)
{
  for (int k = 0; k < 3; ++k)
  {
    d[k] = r.Range(lo, 14);
  }
  while (d[0] * d[1] * d[2] > maxPoints)
  {
    int& m = *std::max_element(d, d + 3);
    m = std::max(lo, m / 2);
  }
}

inline vtkSmartPointer<vtkImageData> MakeImage(Rng& r, bool quiet = false)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  int d[3];
  Dims(r, d, 3000);
  int e0[3];
  for (int k = 0; k < 3; ++k)
  {
    e0[k] = r.P(0.3) ? r.Range(-5, 5) : 0;
  }
  img->SetExtent(e0[0], e0[0] + d[0] - 1, e0[1], e0[1] + d[1] - 1, e0[2], e0[2] + d[2] - 1);
  double sp[3], o[3];
  std::string ds;
  for (int k = 0; k < 3; ++k)
  {
    sp[k] = 1.0 / std::max(1, d[k] - 1) * r.U(0.5, 2.0);
    o[k] = r.U(-1, 0);
  }
  const int sm = r.I(12);
  if (sm == 0)
  {
    sp[r.I(3)] = 0.0;
    ds = " spacing0";
  }
  else if (sm == 1)
  {
    sp[r.I(3)] *= -1.0;
    ds = " spacing<0";
  }
  else if (sm == 2)
  {
    const double s = r.P(0.5) ? r.LogU(1e100, 1e300) : r.LogU(1e-300, 1e-100);
    for (double& x : sp)
    {
      x *= s;
    }
    for (double& x : o)
    {
      x *= s;
    }
    ds = " scale" + Num(s);
  }
  else if (sm == 3)
  {
    sp[r.I(3)] = r.Special();
    ds = " spacing=" + Num(sp[0]) + "," + Num(sp[1]) + "," + Num(sp[2]);
  }
  img->SetSpacing(sp);
  img->SetOrigin(o);
  const int dm = r.I(10);
  if (dm == 0 || dm == 1)
  {
    // A random rotation (Gram-Schmidt of a random matrix).
    double m[9];
    for (double& x : m)
    {
      x = r.U(-1, 1);
    }
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < i; ++j)
      {
        double dot = 0;
        for (int k = 0; k < 3; ++k)
        {
          dot += m[3 * k + i] * m[3 * k + j];
        }
        for (int k = 0; k < 3; ++k)
        {
          m[3 * k + i] -= dot * m[3 * k + j];
        }
      }
      const double n = std::sqrt(m[i] * m[i] + m[3 + i] * m[3 + i] + m[6 + i] * m[6 + i]);
      for (int k = 0; k < 3; ++k)
      {
        m[3 * k + i] /= n;
      }
    }
    img->SetDirectionMatrix(m);
    ds += " rotated";
  }
  else if (dm == 2)
  {
    double m[9];
    for (double& x : m)
    {
      x = r.U(-1, 1);
    }
    img->SetDirectionMatrix(m);
    ds += " sheared";
  }
  else if (dm == 3)
  {
    double m[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    const int c = r.I(3);
    for (int k = 0; k < 3; ++k)
    {
      m[3 * k + c] = r.P(0.5) ? 0.0 : m[3 * k + (c + 1) % 3]; // a zero or repeated column
    }
    img->SetDirectionMatrix(m);
    ds += " singular-dir";
  }
  else if (dm == 4 && r.P(0.3))
  {
    double m[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    m[r.I(9)] = r.Special();
    img->SetDirectionMatrix(m);
    ds += " dir=" + Num(m[0]);
  }
  if (!quiet)
  {
    r.Say("image " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
      std::to_string(d[2]) + ds);
  }
  return img;
}

inline vtkSmartPointer<vtkDataArray> Coordinates(Rng& r, int n, std::string& d)
{
  vtkSmartPointer<vtkDataArray> a;
  const int t = r.I(6);
  a.TakeReference(vtkDataArray::CreateDataArray(t < 3 ? VTK_DOUBLE : t < 5 ? VTK_FLOAT : VTK_INT));
  const int m = n;
  a->SetNumberOfTuples(m);
  double x = r.U(-1, 0);
  const int mode = r.I(12);
  for (int i = 0; i < m; ++i)
  {
    a->SetComponent(i, 0, t == 5 ? std::round(x * 10) : x);
    double step = r.U(0.01, 0.3);
    if (mode == 0)
    {
      step = -step; // decreasing
    }
    else if (mode == 1)
    {
      step *= r.P(0.5) ? -1.0 : 1.0; // non-monotonic
    }
    else if (mode == 2 && r.P(0.3))
    {
      step = 0.0; // repeated
    }
    else if (mode == 3 && r.P(0.2))
    {
      step = r.Special();
    }
    x += step;
  }
  static const char* modes[] = { "dec", "nonmono", "repeat", "special" };
  if (mode < 4)
  {
    d += modes[mode];
  }
  d += ",";
  return a;
}

inline vtkSmartPointer<vtkRectilinearGrid> MakeRectilinear(Rng& r)
{
  auto g = vtkSmartPointer<vtkRectilinearGrid>::New();
  int d[3];
  Dims(r, d, 3000);
  g->SetDimensions(d);
  std::string desc;
  g->SetXCoordinates(Coordinates(r, d[0], desc));
  g->SetYCoordinates(Coordinates(r, d[1], desc));
  g->SetZCoordinates(Coordinates(r, d[2], desc));
  r.Say("rectilinear " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
    std::to_string(d[2]) + " " + desc);
  return g;
}

/// After the arrays are made (VTK itself reads the coordinates by the
/// dimensions): sometimes one coordinate array shorter than its dimension.
inline void MaybeShortenCoordinates(Rng& r, vtkRectilinearGrid* g)
{
  if (!r.P(0.05))
  {
    return;
  }
  const int axis = r.I(3);
  vtkDataArray* a =
    axis == 0 ? g->GetXCoordinates() : axis == 1 ? g->GetYCoordinates() : g->GetZCoordinates();
  if (a->GetNumberOfTuples() > 1)
  {
    const int m = r.Range(1, static_cast<int>(a->GetNumberOfTuples()) - 1);
    a->SetNumberOfTuples(m);
    r.Say("short-coords" + std::to_string(axis) + "=" + std::to_string(m));
  }
}

inline vtkSmartPointer<vtkStructuredGrid> MakeStructured(Rng& r)
{
  auto g = vtkSmartPointer<vtkStructuredGrid>::New();
  int d[3];
  Dims(r, d, 3000);
  g->SetDimensions(d);
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  const int mode = r.I(8);
  const double w = r.U(0, 0.3), collapse = mode == 1 ? 0.0 : 1.0;
  const int axis = r.I(3);
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        double x[3] = { i / std::max(1.0, d[0] - 1.0), j / std::max(1.0, d[1] - 1.0),
          k / std::max(1.0, d[2] - 1.0) };
        const double y[3] = { x[0] + w * std::sin(3 * x[1]), x[1] + w * std::sin(3 * x[2]),
          x[2] + w * std::sin(3 * x[0]) };
        std::copy(y, y + 3, x);
        if (mode == 0)
        {
          x[0] = x[1] = x[2] = 0.25; // every point the same
        }
        x[axis] *= collapse;
        if (mode == 2 && r.P(0.05))
        {
          x[r.I(3)] = r.Special();
        }
        if (mode == 3)
        {
          x[0] = -x[0]; // inverted cells
        }
        p->InsertNextPoint(x);
      }
    }
  }
  g->SetPoints(p);
  static const char* modes[] = { " collapsed-point", " collapsed-plane", " special-pts",
    " inverted" };
  r.Say("structured " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
    std::to_string(d[2]) + " warp" + Num(w) + (mode < 4 ? modes[mode] : ""));
  return g;
}

/// Point count of a Lagrange / Bezier cell of the given order.
inline int HigherOrderPoints(int type, int o)
{
  switch (type)
  {
    case VTK_LAGRANGE_CURVE:
    case VTK_BEZIER_CURVE:
      return o + 1;
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      return (o + 1) * (o + 2) / 2;
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      return (o + 1) * (o + 1);
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return (o + 1) * (o + 2) * (o + 3) / 6;
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return (o + 1) * (o + 1) * (o + 1);
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
    default:
      return (o + 1) * (o + 1) * (o + 2) / 2;
  }
}

/// Name of a cell type (short).
inline std::string TypeName(int type)
{
  const char* n = vtkCellTypes::GetClassNameFromTypeId(type);
  std::string s = n ? n : ("type" + std::to_string(type));
  return s.rfind("vtk", 0) == 0 ? s.substr(3) : s;
}

/// One valid cell of `type` (its canonical parametric points mapped by a
/// random affine map into the slot at `origin` of size `size`), appended
/// to `ug` (points appended to `pts`).
inline void AddValidCell(Rng& r, vtkUnstructuredGrid* ug, vtkPoints* pts, int type, int order,
  const double origin[3], double size)
{
  int n = 0;
  switch (type)
  {
    case VTK_POLYGON:
      n = r.P(0.3) ? 200 : r.Range(3, 12);
      break;
    case VTK_POLY_LINE:
      n = r.P(0.3) ? 101 : r.Range(2, 12);
      break;
    case VTK_POLY_VERTEX:
      n = r.Range(1, 8);
      break;
    case VTK_TRIANGLE_STRIP:
      n = r.Range(3, 12);
      break;
    case VTK_POLYHEDRON:
    case VTK_CONVEX_POINT_SET:
      n = 8;
      break;
    default:
      if (type >= VTK_LAGRANGE_CURVE && type <= VTK_BEZIER_PYRAMID)
      {
        n = HigherOrderPoints(type, order);
      }
      else
      {
        vtkNew<vtkGenericCell> c;
        c->SetCellType(type);
        n = static_cast<int>(c->GetNumberOfPoints());
      }
  }
  // Canonical parametric coordinates.
  std::vector<double> pc(3 * n, 0.0);
  bool havePc = false;
  if (type == VTK_POLYGON || type == VTK_POLY_LINE || type == VTK_TRIANGLE_STRIP ||
    type == VTK_POLY_VERTEX)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * M_PI * i / n;
      pc[3 * i] = 0.5 + 0.5 * std::cos(a);
      pc[3 * i + 1] = 0.5 + 0.5 * std::sin(a);
      pc[3 * i + 2] = type == VTK_POLY_LINE ? static_cast<double>(i) / n : 0.0;
      if (type == VTK_TRIANGLE_STRIP)
      {
        pc[3 * i] = 0.5 * (i / 2);
        pc[3 * i + 1] = i % 2;
      }
    }
    havePc = true;
  }
  else if (type == VTK_POLYHEDRON || type == VTK_CONVEX_POINT_SET)
  {
    for (int i = 0; i < 8; ++i)
    {
      pc[3 * i] = i & 1;
      pc[3 * i + 1] = (i >> 1) & 1;
      pc[3 * i + 2] = (i >> 2) & 1;
    }
    havePc = true;
  }
  else
  {
    vtkNew<vtkUnstructuredGrid> tmp;
    vtkNew<vtkPoints> tp;
    tp->SetNumberOfPoints(n);
    for (int i = 0; i < n; ++i)
    {
      tp->SetPoint(i, 0, 0, 0);
    }
    tmp->SetPoints(tp);
    std::vector<vtkIdType> ids(n);
    for (int i = 0; i < n; ++i)
    {
      ids[i] = i;
    }
    tmp->InsertNextCell(type, n, ids.data());
    vtkNew<vtkGenericCell> c;
    tmp->GetCell(0, c);
    if (const double* p = c->GetParametricCoords())
    {
      std::copy(p, p + 3 * n, pc.begin());
      havePc = true;
    }
  }
  if (!havePc)
  {
    for (double& x : pc)
    {
      x = r.U();
    }
  }
  double m[9];
  for (int i = 0; i < 9; ++i)
  {
    m[i] = (i % 4 == 0 ? 1.0 : 0.0) + r.U(-0.2, 0.2);
  }
  const vtkIdType first = pts->GetNumberOfPoints();
  for (int i = 0; i < n; ++i)
  {
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = origin[k] +
        size * (m[3 * k] * pc[3 * i] + m[3 * k + 1] * pc[3 * i + 1] + m[3 * k + 2] * pc[3 * i + 2]);
    }
    pts->InsertNextPoint(x);
  }
  std::vector<vtkIdType> ids(n);
  for (int i = 0; i < n; ++i)
  {
    ids[i] = first + i;
  }
  if (type == VTK_POLYHEDRON)
  {
    // A hexahedron as six quads, outward.
    const vtkIdType f[] = { 4, 0, 2, 3, 1, 4, 4, 5, 7, 6, 4, 0, 1, 5, 4, 4, 2, 6, 7, 3, 4, 0, 4, 6,
      2, 4, 1, 3, 7, 5 };
    std::vector<vtkIdType> faces(std::begin(f), std::end(f));
    for (std::size_t i = 0; i < faces.size(); i += 5)
    {
      for (int k = 1; k <= 4; ++k)
      {
        faces[i + k] += first;
      }
    }
    ug->InsertNextCell(VTK_POLYHEDRON, n, ids.data(), 6, faces.data());
  }
  else
  {
    ug->InsertNextCell(type, n, ids.data());
  }
}

inline int RandomCellType(Rng& r, int& order)
{
  static const int linear[] = { VTK_VERTEX, VTK_POLY_VERTEX, VTK_LINE, VTK_POLY_LINE, VTK_TRIANGLE,
    VTK_TRIANGLE_STRIP, VTK_POLYGON, VTK_PIXEL, VTK_QUAD, VTK_TETRA, VTK_VOXEL, VTK_HEXAHEDRON,
    VTK_WEDGE, VTK_PYRAMID, VTK_PENTAGONAL_PRISM, VTK_HEXAGONAL_PRISM, VTK_POLYHEDRON,
    VTK_CONVEX_POINT_SET };
  static const int quadratic[] = { VTK_QUADRATIC_EDGE, VTK_QUADRATIC_TRIANGLE, VTK_QUADRATIC_QUAD,
    VTK_QUADRATIC_POLYGON, VTK_QUADRATIC_TETRA, VTK_QUADRATIC_HEXAHEDRON, VTK_QUADRATIC_WEDGE,
    VTK_QUADRATIC_PYRAMID, VTK_BIQUADRATIC_QUAD, VTK_TRIQUADRATIC_HEXAHEDRON,
    VTK_TRIQUADRATIC_PYRAMID, VTK_QUADRATIC_LINEAR_QUAD, VTK_QUADRATIC_LINEAR_WEDGE,
    VTK_BIQUADRATIC_QUADRATIC_WEDGE, VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON,
    VTK_BIQUADRATIC_TRIANGLE, VTK_CUBIC_LINE };
  static const int higher[] = { VTK_LAGRANGE_CURVE, VTK_LAGRANGE_TRIANGLE,
    VTK_LAGRANGE_QUADRILATERAL, VTK_LAGRANGE_TETRAHEDRON, VTK_LAGRANGE_HEXAHEDRON,
    VTK_LAGRANGE_WEDGE, VTK_BEZIER_CURVE, VTK_BEZIER_TRIANGLE, VTK_BEZIER_QUADRILATERAL,
    VTK_BEZIER_TETRAHEDRON, VTK_BEZIER_HEXAHEDRON, VTK_BEZIER_WEDGE };
  order = 0;
  const int k = r.I(3);
  if (k == 0)
  {
    return linear[r.I(sizeof(linear) / sizeof(int))];
  }
  if (k == 1)
  {
    int t = quadratic[r.I(sizeof(quadratic) / sizeof(int))];
    return t == VTK_QUADRATIC_POLYGON ? VTK_QUADRATIC_TRIANGLE : t; // no canonical points
  }
  const int t = higher[r.I(sizeof(higher) / sizeof(int))];
  order = r.P(0.15) ? r.Range(5, 7) : r.Range(1, 4);
  if ((t == VTK_LAGRANGE_TETRAHEDRON || t == VTK_BEZIER_TETRAHEDRON) && order == 2)
  {
    order = 3; // 10 points is fine, but keep away from the 15-point special case
  }
  return t;
}

/// Unstructured grids: a tetrahedralised image, cells of random types in a
/// lattice, or garbage (random ids, wrong counts, out-of-range ids).
inline vtkSmartPointer<vtkUnstructuredGrid> MakeUnstructured(Rng& r)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  const int mode = r.I(10);
  if (mode < 3)
  {
    auto img = MakeImage(r, true);
    int d[3];
    img->GetDimensions(d);
    vtkNew<vtkDataSetTriangleFilter> tf;
    tf->SetInputData(img);
    tf->Update();
    ug->ShallowCopy(tf->GetOutput());
    r.Say("ug tets-of-image " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
      std::to_string(d[2]) + " " + std::to_string(ug->GetNumberOfCells()) + "cells");
    return ug;
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  ug->SetPoints(pts);
  ug->Allocate(64);
  if (mode < 8)
  {
    // Valid cells in a lattice of slots; a few types, several cells each.
    const int ntypes = r.Range(1, 3);
    std::string d = "ug cells";
    const int side = r.Range(1, 4);
    const double size = 1.0 / side;
    std::vector<int> types, orders;
    for (int t = 0; t < ntypes; ++t)
    {
      int order;
      types.push_back(RandomCellType(r, order));
      orders.push_back(order);
      d += " " + TypeName(types.back()) + (order ? "/o" + std::to_string(order) : "");
    }
    int count = 0;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k)
        {
          if (r.P(0.2))
          {
            continue;
          }
          const int t = r.I(ntypes);
          const double o[3] = { i * size, j * size, k * size };
          AddValidCell(r, ug, pts, types[t], orders[t], o, size);
          ++count;
        }
    r.Say(d + " x" + std::to_string(count));
  }
  else
  {
    // Garbage: random types with random ids and counts.
    const int np = r.Range(1, 60);
    for (int i = 0; i < np; ++i)
    {
      pts->InsertNextPoint(r.U(), r.U(), r.U());
    }
    const bool outOfRange = r.P(0.1);
    const int nc = r.Range(1, 30);
    std::string d = "ug garbage " + std::to_string(nc) + "cells " + std::to_string(np) + "pts";
    for (int c = 0; c < nc; ++c)
    {
      int order;
      int type = RandomCellType(r, order);
      if (type == VTK_POLYHEDRON)
      {
        type = VTK_TETRA;
      }
      const int n = r.Range(1, 30);
      std::vector<vtkIdType> ids(n);
      for (vtkIdType& id : ids)
      {
        id = outOfRange && r.P(0.2) ? (r.P(0.5) ? -1 : np + r.I(1000000)) : r.I(np);
      }
      ug->InsertNextCell(type, n, ids.data());
    }
    if (outOfRange)
    {
      d += " ids-out-of-range";
    }
    r.Say(d);
  }
  if (r.P(0.05) && ug->GetNumberOfPoints() > 0)
  {
    pts->SetPoint(r.I(static_cast<int>(pts->GetNumberOfPoints())), r.Special(), 0.5, 0.5);
    r.Say("special-point");
  }
  return ug;
}

inline vtkSmartPointer<vtkPolyData> MakePolyDataField(Rng& r)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys, lines, strips, verts;
  const int mode = r.I(5);
  std::string d;
  if (mode == 0)
  {
    const int n = r.P(0.5) ? 200 : r.Range(3, 100);
    std::vector<vtkIdType> ids(n);
    for (int i = 0; i < n; ++i)
    {
      const double a = 2 * M_PI * i / n;
      ids[i] = pts->InsertNextPoint(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a),
        r.P(0.2) ? r.U(0, 0.1) : 0.0);
    }
    polys->InsertNextCell(n, ids.data());
    d = "polydata polygon" + std::to_string(n);
  }
  else if (mode == 1)
  {
    const int nl = r.Range(1, 5);
    for (int l = 0; l < nl; ++l)
    {
      const int n = r.P(0.5) ? 101 : r.Range(2, 50);
      std::vector<vtkIdType> ids(n);
      for (int i = 0; i < n; ++i)
      {
        const double t = static_cast<double>(i) / n;
        ids[i] = pts->InsertNextPoint(
          0.5 + 0.4 * std::cos(6 * t + l), 0.5 + 0.4 * std::sin(6 * t + l), t);
      }
      lines->InsertNextCell(n, ids.data());
    }
    d = "polydata polylines" + std::to_string(nl);
  }
  else if (mode == 2)
  {
    const int n = r.Range(2, 20);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        pts->InsertNextPoint(i / (n - 1.0), j / (n - 1.0), 0.2 * std::sin(3.0 * i / n));
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i)
      {
        const vtkIdType a = j * n + i;
        const vtkIdType q[4] = { a, a + 1, a + n + 1, a + n };
        polys->InsertNextCell(4, q);
      }
    d = "polydata quads" + std::to_string(n);
  }
  else if (mode == 3)
  {
    const int n = r.Range(3, 40);
    std::vector<vtkIdType> ids(n);
    for (int i = 0; i < n; ++i)
    {
      ids[i] = pts->InsertNextPoint(0.5 * (i / 2), i % 2, 0.1 * i);
    }
    strips->InsertNextCell(n, ids.data());
    d = "polydata strip" + std::to_string(n);
  }
  else
  {
    const int n = r.Range(1, 50);
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType id = pts->InsertNextPoint(r.U(), r.U(), r.U());
      verts->InsertNextCell(1, &id);
    }
    d = "polydata verts" + std::to_string(n);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->SetLines(lines);
  pd->SetStrips(strips);
  pd->SetVerts(verts);
  r.Say(d);
  return pd;
}

inline vtkSmartPointer<vtkDataObject> MakeAnalytic(Rng& r)
{
  vtkNew<vtkAnalyticFlowSource> src;
  const int d = r.Range(2, 12);
  src->SetDimensions(d, d, r.P(0.2) ? 1 : d);
  src->SetFlowType(r.I(6));
  std::string desc = "analytic type" + std::to_string(src->GetFlowType()) + " " +
    std::to_string(d);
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

/// Bounds of any data object (leaves of a composite), NaN-safe: empty is
/// the unit box.
inline void Bounds(vtkDataObject* o, double b[6])
{
  double out[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  auto add = [&out](vtkDataSet* ds) {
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
    pts->InsertNextPoint(c[0] + rad * r.U(-1, 1), c[1] + rad * r.U(-1, 1),
      c[2] + (r.P(0.5) ? 0.0 : rad * r.U(-1, 1)));
  }
  std::string d = "seed-source " + std::to_string(np) + "pts";
  if (np > 0 && r.P(0.08))
  {
    pts->SetPoint(r.I(np), r.Special(), c[1], c[2]);
    d += " special-pt";
  }
  const bool outOfRange = r.P(0.05);
  auto id = [&]() -> vtkIdType {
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
    vtkCellArray* ca = kind < 2 ? polys.Get() : kind == 2 ? strips.Get() : kind == 3 ? lines.Get()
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
    std::to_string(lines->GetNumberOfCells()) + "lines " + std::to_string(verts->GetNumberOfCells()) +
    "verts" + (outOfRange ? " ids-out-of-range" : "");
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  pd->SetLines(lines);
  pd->SetVerts(verts);
  r.Say(d);
  return pd;
}

/// Random filter settings, with a work guard: few steps, small vertex and
/// sub-step caps (a rare case lifts them, to catch slow paths).
inline void Configure(Rng& r, vtkFlowVolumeFilter* fv, vtkDataObject* field)
{
  double b[6];
  Bounds(field, b);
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
  std::string d = "|";
  auto pick = [&](double normal, double p, const char* name) {
    double v = normal;
    if (r.P(p))
    {
      v = r.Special();
      d += std::string(" ") + name + "=" + Num(v);
    }
    return v;
  };
  double dt = r.LogU(1e-3, 0.3) * diag;
  if (r.P(0.05))
  {
    dt = r.P(0.5) ? r.LogU(1e-300, 1e-20) : r.LogU(1e20, 1e300);
    d += " dt=" + Num(dt);
  }
  fv->SetTimeStep(pick(dt, 0.04, "dt"));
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
  fv->SetAbsoluteTolerance(pick(r.LogU(1e-10, 1e-2), 0.04, "atol"));
  fv->SetRelativeTolerance(pick(r.LogU(1e-10, 1e-2), 0.04, "rtol"));
  if (r.P(0.1))
  {
    fv->SetMinimumStepSize(pick(dt * r.LogU(1e-6, 1), 0.3, "hmin"));
  }
  if (r.P(0.1))
  {
    fv->SetMaximumStepSize(pick(dt * r.LogU(1e-3, 2), 0.3, "hmax"));
  }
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
  fv->SetRefinement(r.P(0.7));
  if (fv->GetRefinement())
  {
    const int em = r.I(5);
    fv->SetMaximumEdgeLength(em == 0 ? 0.0 : em == 1 ? -1.0 : pick(diag * r.LogU(1e-3, 1), 0.1, "edge"));
    fv->SetMaximumAngle(pick(r.U(0, 60), 0.04, "angle"));
    fv->SetMidpointMethod(r.I(2));
    d += fv->GetMidpointMethod() ? " refine-readvect" : " refine";
  }
  double c[3];
  PointIn(r, b, c, r.P(0.1) ? 0.5 : 0.0);
  if (r.P(0.04))
  {
    c[r.I(3)] = r.Special();
    d += " centre=" + Num(c[0]) + "," + Num(c[1]) + "," + Num(c[2]);
  }
  fv->SetSeedCenter(c);
  fv->SetSeedRadius(pick(diag * r.LogU(1e-3, 0.3), 0.04, "radius"));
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
  fv->SetComputeDensityScale(r.P(0.7));
  fv->SetComputeVolume(r.P(0.7));
  fv->SetComputeSeedPoints(r.P(0.5));
  fv->SetNumberOfThreads(r.P(0.8) ? 1 : 2);
  if (r.P(0.05))
  {
    fv->SetUseAnalyticField(1);
    d += " analytic";
  }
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
  r.Say(d);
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

/// One case: the field and the configured filter, from a seed.
inline vtkSmartPointer<vtkFlowVolumeFilter> MakeCase(std::uint64_t seed, std::string& desc)
{
  Rng r(seed);
  auto field = MakeField(r);
  auto fv = vtkSmartPointer<vtkFlowVolumeFilter>::New();
  fv->SetInputData(field);
  Configure(r, fv, field);
  desc = r.Desc;
  return fv;
}

} // namespace fvfuzz

#endif
