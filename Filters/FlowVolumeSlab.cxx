// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeSlab.h"

#include "FlowVolumePlanarField.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRectilinearGrid.h>
#include <vtkUniformGridAMR.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace flowvolumes
{
namespace
{
using planar::CommonPlane;
using planar::ForEachLeaf;
using planar::Plane;
using planar::Vec;

/// v without its component along n, as doubles, named as a.
vtkSmartPointer<vtkDoubleArray> InPlane(vtkDataArray* a, const double n[3])
{
  auto v = vtkSmartPointer<vtkDoubleArray>::New();
  v->SetName(a->GetName());
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double t[3];
    a->GetTuple(i, t);
    const double d = vtkMath::Dot(t, n);
    for (int k = 0; k < 3; ++k)
    {
      t[k] -= d * n[k];
    }
    v->SetTypedTuple(i, t);
  }
  return v;
}

/// Point data of a structured slab (flat axis r doubled) from that of the
/// plane: every (i, j, k) of the slab takes the plane's (flat index 0).
vtkSmartPointer<vtkDoubleArray> DoubledPoints(vtkDoubleArray* v, const int dims[3], int r)
{
  int nd[3] = { dims[0], dims[1], dims[2] };
  nd[r] = 2;
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetName(v->GetName());
  out->SetNumberOfComponents(3);
  out->SetNumberOfTuples(static_cast<vtkIdType>(nd[0]) * nd[1] * nd[2]);
  vtkIdType id = 0;
  for (int k = 0; k < nd[2]; ++k)
  {
    for (int j = 0; j < nd[1]; ++j)
    {
      for (int i = 0; i < nd[0]; ++i, ++id)
      {
        int ijk[3] = { i, j, k };
        ijk[r] = 0;
        out->SetTuple(
          id, ijk[0] + static_cast<vtkIdType>(dims[0]) * (ijk[1] + dims[1] * ijk[2]), v);
      }
    }
  }
  return out;
}

/// The slab of an image or rectilinear grid (flat axis r).
vtkSmartPointer<vtkDataSet> StructuredSlab(vtkDataSet* ds, const Plane& p, double h)
{
  int dims[3];
  int r = 0;
  vtkSmartPointer<vtkDataSet> out;
  if (auto* img = vtkImageData::SafeDownCast(ds))
  {
    img->GetDimensions(dims);
    r = dims[0] == 1 ? 0 : (dims[1] == 1 ? 1 : 2);
    auto slab = vtkSmartPointer<vtkImageData>::New();
    int ext[6];
    img->GetExtent(ext);
    double spacing[3], origin[3], x0[3];
    img->GetSpacing(spacing);
    // The point of flat index ext[2r] at in-plane indices 0.
    int ijk[3] = { 0, 0, 0 };
    ijk[r] = ext[2 * r];
    img->TransformIndexToPhysicalPoint(ijk, x0);
    vtkNew<vtkMatrix3x3> dir;
    dir->DeepCopy(img->GetDirectionMatrix());
    for (int k = 0; k < 3; ++k)
    {
      dir->SetElement(k, r, p.N[k]);
      origin[k] = x0[k] - 0.5 * h * p.N[k];
    }
    ext[2 * r] = 0;
    ext[2 * r + 1] = 1;
    spacing[r] = h;
    slab->SetExtent(ext);
    slab->SetSpacing(spacing);
    slab->SetDirectionMatrix(dir);
    slab->SetOrigin(origin);
    out = slab;
  }
  else
  {
    auto* rg = vtkRectilinearGrid::SafeDownCast(ds);
    rg->GetDimensions(dims);
    r = dims[0] == 1 ? 0 : (dims[1] == 1 ? 1 : 2);
    auto slab = vtkSmartPointer<vtkRectilinearGrid>::New();
    int nd[3] = { dims[0], dims[1], dims[2] };
    nd[r] = 2;
    slab->SetDimensions(nd);
    vtkDataArray* c[3] = { rg->GetXCoordinates(), rg->GetYCoordinates(), rg->GetZCoordinates() };
    vtkSmartPointer<vtkDoubleArray> cc[3];
    for (int a = 0; a < 3; ++a)
    {
      cc[a] = vtkSmartPointer<vtkDoubleArray>::New();
      cc[a]->SetNumberOfTuples(nd[a]);
      for (int k = 0; k < nd[a]; ++k)
      {
        cc[a]->SetValue(k,
          a == r ? c[a]->GetComponent(0, 0) + (k == 0 ? -0.5 : 0.5) * h : c[a]->GetComponent(k, 0));
      }
    }
    slab->SetXCoordinates(cc[0]);
    slab->SetYCoordinates(cc[1]);
    slab->SetZCoordinates(cc[2]);
    out = slab;
  }
  return out;
}

/// The slab of a point set: an unstructured grid of wedges and hexahedra;
/// cellOf: the source cell of each new cell.
vtkSmartPointer<vtkUnstructuredGrid> PointSetSlab(
  vtkDataSet* ds, const Plane& p, double h, std::vector<vtkIdType>& cellOf)
{
  const vtkIdType n = ds->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3], d[3];
    ds->GetPoint(i, x);
    vtkMath::Subtract(x, p.C, d);
    const double off = vtkMath::Dot(d, p.N);
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k)
    {
      const double q = x[k] - off * p.N[k];
      lo[k] = q - 0.5 * h * p.N[k];
      hi[k] = q + 0.5 * h * p.N[k];
    }
    points->SetPoint(i, lo);
    points->SetPoint(n + i, hi);
  }
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(points);
  ug->AllocateEstimate(ds->GetNumberOfCells(), 8);
  vtkNew<vtkIdList> ids, triIds;
  vtkNew<vtkPoints> triPoints;
  vtkNew<vtkGenericCell> cell;
  // Orientation of a face a, b, c (its normal along the plane's or not).
  auto up = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    double xa[3], xb[3], xc[3], e1[3], e2[3], nn[3];
    points->GetPoint(a, xa);
    points->GetPoint(b, xb);
    points->GetPoint(c, xc);
    vtkMath::Subtract(xb, xa, e1);
    vtkMath::Subtract(xc, xa, e2);
    vtkMath::Cross(e1, e2, nn);
    const double s = vtkMath::Dot(nn, p.N);
    return s > 0.0 ? 1 : (s < 0.0 ? -1 : 0);
  };
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType source)
  {
    const int s = up(a, b, c);
    if (s == 0)
    {
      return; // degenerate: a wedge of no volume
    }
    // A VTK wedge's base (0, 1, 2) faces away from its top (3, 4, 5).
    const vtkIdType w[6] = { a + n, b + n, c + n, a, b, c };
    const vtkIdType wr[6] = { a, b, c, a + n, b + n, c + n };
    ug->InsertNextCell(VTK_WEDGE, 6, s > 0 ? w : wr);
    cellOf.push_back(source);
  };
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    const int type = ds->GetCellType(c);
    if (vtkCellTypes::GetDimension(static_cast<unsigned char>(type)) != 2)
    {
      continue;
    }
    ds->GetCellPoints(c, ids);
    const vtkIdType* q = ids->GetPointer(0);
    if (type == VTK_TRIANGLE)
    {
      addTriangle(q[0], q[1], q[2], c);
    }
    else if (type == VTK_QUAD || type == VTK_PIXEL)
    {
      // A VTK hexahedron's base (0, 1, 2, 3) faces its top (4, 5, 6, 7).
      const vtkIdType a = q[0], b = q[1], cc = type == VTK_PIXEL ? q[3] : q[2],
                      d = type == VTK_PIXEL ? q[2] : q[3];
      const int s = up(a, b, cc);
      const vtkIdType hx[8] = { a, b, cc, d, a + n, b + n, cc + n, d + n };
      const vtkIdType hr[8] = { a + n, b + n, cc + n, d + n, a, b, cc, d };
      if (s != 0)
      {
        ug->InsertNextCell(VTK_HEXAHEDRON, 8, s > 0 ? hx : hr);
        cellOf.push_back(c);
      }
    }
    else
    {
      ds->GetCell(c, cell);
      cell->Triangulate(0, triIds, triPoints);
      for (vtkIdType t = 0; t + 2 < triIds->GetNumberOfIds(); t += 3)
      {
        addTriangle(triIds->GetId(t), triIds->GetId(t + 1), triIds->GetId(t + 2), c);
      }
    }
  }
  return ug;
}

/// The slab of one planar leaf with its vectors (select's pick, in plane).
std::string LeafSlab(vtkDataSet* ds, const ArraySelector& select, const Plane& p, double h,
  vtkSmartPointer<vtkDataSet>& out)
{
  int association = -1;
  vtkDataArray* a = select ? select(ds, association) : nullptr;
  if (!a)
  {
    return "no vector array to process";
  }
  const bool cell = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  const std::string name = a->GetName() ? a->GetName() : "";
  if ((!cell && association != vtkDataObject::FIELD_ASSOCIATION_POINTS) ||
    a->GetNumberOfComponents() != 3 ||
    a->GetNumberOfTuples() < (cell ? ds->GetNumberOfCells() : ds->GetNumberOfPoints()))
  {
    return "the vector array '" + name +
      "' must be 3-component point or cell data with a tuple per point resp. cell";
  }
  vtkSmartPointer<vtkDoubleArray> v = InPlane(a, p.N);
  if (vtkImageData::SafeDownCast(ds) || vtkRectilinearGrid::SafeDownCast(ds))
  {
    out = StructuredSlab(ds, p, h);
    int dims[3];
    vtkImageData::SafeDownCast(ds) ? vtkImageData::SafeDownCast(ds)->GetDimensions(dims)
                                   : vtkRectilinearGrid::SafeDownCast(ds)->GetDimensions(dims);
    const int r = dims[0] == 1 ? 0 : (dims[1] == 1 ? 1 : 2);
    // Cells of the plane and of the slab (one cell across) share their order.
    if (cell)
    {
      out->GetCellData()->SetVectors(v);
    }
    else
    {
      out->GetPointData()->SetVectors(DoubledPoints(v, dims, r));
    }
    return std::string();
  }
  std::vector<vtkIdType> cellOf;
  vtkSmartPointer<vtkUnstructuredGrid> ug = PointSetSlab(ds, p, h, cellOf);
  if (ug->GetNumberOfCells() == 0)
  {
    return "its 2D cells are degenerate (no area)";
  }
  vtkNew<vtkDoubleArray> w;
  w->SetName(name.c_str());
  w->SetNumberOfComponents(3);
  const vtkIdType n = cell ? static_cast<vtkIdType>(cellOf.size()) : 2 * ds->GetNumberOfPoints();
  w->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    w->SetTuple(i, cell ? cellOf[i] : i % ds->GetNumberOfPoints(), v);
  }
  (cell ? static_cast<vtkDataSetAttributes*>(ug->GetCellData())
        : static_cast<vtkDataSetAttributes*>(ug->GetPointData()))
    ->SetVectors(w);
  out = ug;
  return std::string();
}

} // namespace

//------------------------------------------------------------------------------
std::string MakeSlab(vtkDataObject* input, const ArraySelector& select, double thickness,
  vtkSmartPointer<vtkDataObject>& out, SlabInfo& info)
{
  out = nullptr;
  info = SlabInfo();
  info.Thickness = thickness;
  if (vtkUniformGridAMR::SafeDownCast(input))
  {
    return "SlabThickness does not take AMR input (its levels would be lost); resample it to "
           "one image first";
  }
  const Plane p = CommonPlane(input);
  if (p.ThreeD)
  {
    std::ostringstream s;
    s << "SlabThickness (" << thickness << ") is ignored: the field is 3D.";
    info.Ignored = s.str();
    return std::string();
  }
  if (!p.Planar)
  {
    return "SlabThickness needs a planar field (all points in one plane), and " +
      (p.Why.empty() ? std::string("the field is empty") : p.Why);
  }
  std::string error;
  auto* cds = vtkCompositeDataSet::SafeDownCast(input);
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  unsigned int block = 0;
  ForEachLeaf(input,
    [&](vtkDataSet* ds, int index, const char* name)
    {
      vtkSmartPointer<vtkDataSet> leaf;
      if (!error.empty())
      {
        return;
      }
      error = LeafSlab(ds, select, p, thickness, leaf);
      if (!error.empty())
      {
        error = (cds ? "field block " + std::to_string(index) + ": " : std::string()) + error;
        return;
      }
      blocks->SetBlock(block, leaf);
      if (name)
      {
        blocks->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), name);
      }
      out = leaf;
      ++block;
    });
  if (!error.empty())
  {
    out = nullptr;
    return error;
  }
  if (cds)
  {
    out = blocks;
  }
  info.Used = true;
  std::copy(p.N, p.N + 3, info.Normal);
  std::copy(p.C, p.C + 3, info.Center);
  return std::string();
}

//------------------------------------------------------------------------------
ArraySelector SlabSelector()
{
  return [](vtkDataSet* ds, int& association) -> vtkDataArray*
  {
    if (vtkDataArray* a = ds->GetPointData()->GetVectors())
    {
      association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      return a;
    }
    association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
    return ds->GetCellData()->GetVectors();
  };
}

//------------------------------------------------------------------------------
std::string FlatFieldAdvice(vtkDataObject* input)
{
  const Plane p = CommonPlane(input);
  if (p.ThreeD)
  {
    return std::string();
  }
  if (p.Planar)
  {
    return "The field is planar (normal " + Vec(p.N) +
      "): set SlabThickness (> 0; in ParaView an advanced property) to treat it as the same "
      "across a slab of that thickness centred on its plane, or follow the 2D flow with a "
      "Stream Tracer.";
  }
  return "A flow volume cannot be built on a surface or lines (" + p.Why +
    "): for vectors on a surface use a Stream Tracer with Surface Streamlines, or Surface LIC; "
    "or give the filter the 3D field the surface was taken from.";
}

//------------------------------------------------------------------------------
void WriteSlab(const SlabInfo& info, vtkDataObject* output)
{
  if (!info.Used || !output)
  {
    return;
  }
  auto add = [output](const char* name, const double* v, int n)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(n);
    a->InsertNextTuple(v);
    output->GetFieldData()->AddArray(a);
  };
  add("SlabThickness", &info.Thickness, 1);
  add("SlabNormal", info.Normal, 3);
  add("SlabCenter", info.Center, 3);
}

//------------------------------------------------------------------------------
std::string ThinFieldWarning(const double bounds[6], const std::vector<double>& seedPoints,
  std::int64_t seedVerticesOutside, const SlabInfo& slab)
{
  if (seedVerticesOutside <= 0 || seedPoints.empty())
  {
    return std::string();
  }
  // The thinnest direction: the slab's normal, else the thinnest axis.
  double axis[3] = { 0, 0, 0 };
  double thickness = slab.Used ? slab.Thickness : 0.0;
  if (slab.Used)
  {
    std::copy(slab.Normal, slab.Normal + 3, axis);
  }
  else
  {
    int r = 0;
    for (int k = 1; k < 3; ++k)
    {
      r = bounds[2 * k + 1] - bounds[2 * k] < bounds[2 * r + 1] - bounds[2 * r] ? k : r;
    }
    axis[r] = 1.0;
    thickness = bounds[2 * r + 1] - bounds[2 * r];
  }
  double lo = vtkMath::Inf(), hi = -vtkMath::Inf();
  for (std::size_t i = 0; i + 2 < seedPoints.size(); i += 3)
  {
    const double d = vtkMath::Dot(&seedPoints[i], axis);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  if (!(hi - lo > thickness))
  {
    return std::string();
  }
  std::ostringstream s;
  s << "The field is only " << thickness << " thick along " << Vec(axis) << " and the seed spans "
    << (hi - lo) << " there: " << seedVerticesOutside
    << " seed vertices lie outside it and were left out with their triangles (a 2D field given "
       "as a slab one cell thick is such a field). Use a seed inside the field (SeedRadius at most "
    << 0.5 * thickness << " centred in it, or a seed source in its plane)"
    << (slab.Used ? ", or a larger SlabThickness." : ".");
  return s.str();
}

} // namespace flowvolumes
