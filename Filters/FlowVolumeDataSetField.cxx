// SPDX-License-Identifier: BSD-3-Clause
// The factory of the VTK field adapter: the checks of each leaf, its vector
// array, and the leaf fields (FlowVolumeStructuredFields,
// FlowVolumeCurvilinearField, FlowVolumeUnstructuredField,
// FlowVolumeLocatorField) or their composite (FlowVolumeCompositeField).
#include "FlowVolumeDataSetField.h"

#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeCellChecks.h"
#include "FlowVolumeCompositeField.h"
#include "FlowVolumeCurvilinearField.h"
#include "FlowVolumeDataSetFieldInternals.h"
#include "FlowVolumeGeometryChecks.h"
#include "FlowVolumeLocatorField.h"
#include "FlowVolumeStructuredFields.h"
#include "FlowVolumeUnstructuredField.h"

#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMatrix3x3.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkUniformGridAMRDataIterator.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/// The REFINEDCELL and HIDDENCELL flags of a leaf's cells; empty when none.
std::vector<unsigned char> CellFlags(vtkDataSet* ds)
{
  std::vector<unsigned char> flags;
  vtkUnsignedCharArray* g = ds->GetCellData() ? ds->GetCellData()->GetGhostArray() : nullptr;
  if (!g || g->GetNumberOfComponents() != 1)
  {
    return flags;
  }
  const unsigned char mask = vtkDataSetAttributes::REFINEDCELL | vtkDataSetAttributes::HIDDENCELL;
  const vtkIdType n = std::min(g->GetNumberOfTuples(), ds->GetNumberOfCells());
  bool any = false;
  flags.resize(static_cast<std::size_t>(ds->GetNumberOfCells()), 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    flags[i] = (g->GetValue(i) & mask) ? 1 : 0;
    any = any || flags[i];
  }
  if (!any)
  {
    flags.clear();
  }
  return flags;
}

template <typename T>
std::unique_ptr<Leaf> MakeLeafT(vtkDataSet* ds, vtkDataArray* a, bool cell)
{
  auto* sg = vtkStructuredGrid::SafeDownCast(ds);
  if (sg && UseCurvilinearField(sg))
  {
    return NewCurvilinearField<T>(sg, a, cell);
  }
  auto* ug = vtkUnstructuredGrid::SafeDownCast(ds);
  if (ug && UseUnstructuredField(ug))
  {
    return NewUnstructuredField<T>(ug, a, cell);
  }
  VectorArray<T> vectors;
  vectors.Read(a);
  if (auto* img = vtkImageData::SafeDownCast(ds))
  {
    return NewImageField<T>(img, std::move(vectors), cell);
  }
  if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
  {
    return NewRectilinearField<T>(rg, std::move(vectors), cell);
  }
  return NewLocatorField<T>(ds, std::move(vectors), cell);
}

/// The vector array select picks on ds, checked: point or cell data (cell:
/// which), 3 components, a tuple per point resp. cell; else nullptr and
/// error.
vtkDataArray* SelectVectors(
  vtkDataSet* ds, const ArraySelector& select, bool& cell, std::string& error)
{
  int association = -1;
  vtkDataArray* a = select ? select(ds, association) : nullptr;
  if (!a)
  {
    error = "no vector array to process";
    return nullptr;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    error = "the vector array '" + std::string(a->GetName() ? a->GetName() : "") +
      "' must be point or cell data";
    return nullptr;
  }
  cell = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (a->GetNumberOfComponents() != 3)
  {
    error = "the vector array '" + std::string(a->GetName() ? a->GetName() : "") + "' has " +
      std::to_string(a->GetNumberOfComponents()) + " components; 3 are needed";
    return nullptr;
  }
  const vtkIdType expected = cell ? ds->GetNumberOfCells() : ds->GetNumberOfPoints();
  if (a->GetNumberOfTuples() < expected)
  {
    error = "the vector array has fewer tuples than the dataset has " +
      std::string(cell ? "cells" : "points");
    return nullptr;
  }
  return a;
}

/// The field of one leaf; nullptr with error empty: skipped (no points or
/// cells; flat, in a composite: counted in info.FlatBlocks). where names
/// the leaf in errors about its cells.
std::unique_ptr<Leaf> MakeLeaf(vtkDataSet* ds, const ArraySelector& select, DataSetFieldInfo& info,
  std::string& error, bool inComposite, const std::string& where)
{
  std::string why;
  auto* sg = vtkStructuredGrid::SafeDownCast(ds);
  if (sg && !CheckStructuredPoints(sg, why))
  {
    error = where + why;
    return nullptr;
  }
  if (ds->GetNumberOfPoints() == 0 || ds->GetNumberOfCells() == 0)
  {
    return nullptr; // nothing to sample: skipped
  }
  // Before anything reads the cells (bounds of a polydata, the locator).
  if (!CheckFieldCells(ds, why))
  {
    error = where + why;
    return nullptr;
  }
  bool flat = false;
  if (!CheckGeometry(ds, why, flat))
  {
    if (flat && inComposite)
    {
      if (info.FlatBlocks++ == 0)
      {
        info.FlatReason = why;
      }
      return nullptr;
    }
    error = flat ? NoThickness(why) : why;
    return nullptr;
  }
  bool cell = false;
  vtkDataArray* a = SelectVectors(ds, select, cell, error);
  if (!a)
  {
    return nullptr;
  }
  const vtkIdType expected = cell ? ds->GetNumberOfCells() : ds->GetNumberOfPoints();
  info.CellVectors = cell;
  info.ArrayName = a->GetName() ? a->GetName() : "";
  ++info.Blocks;
  info.Vectors += expected;
  for (vtkIdType i = 0; i < expected; ++i)
  {
    double t[3];
    a->GetTuple(i, t);
    if (!Finite3(t))
    {
      ++info.NonFiniteVectors;
    }
  }
  std::unique_ptr<Leaf> leaf =
    a->GetDataType() == VTK_FLOAT ? MakeLeafT<float>(ds, a, cell) : MakeLeafT<double>(ds, a, cell);
  if (inComposite)
  {
    leaf->SetFlags(CellFlags(ds));
  }
  return leaf;
}

std::unique_ptr<Field> MakeCompositeField(
  vtkCompositeDataSet* cd, const ArraySelector& select, DataSetFieldInfo& info, std::string& error)
{
  std::vector<Block> blocks;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  auto* amr = vtkUniformGridAMRDataIterator::SafeDownCast(it);
  int index = 0;
  int leaf = 0; // datasets in traversal order, for messages
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ds)
    {
      continue;
    }
    std::string where = "field block " + std::to_string(leaf);
    if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
    {
      where += std::string(" '") + it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME()) + "'";
    }
    ++leaf;
    auto f = MakeLeaf(ds, select, info, error, true, where + ": ");
    if (!error.empty())
    {
      return nullptr;
    }
    if (f)
    {
      Block b;
      f->GetBounds(b.Bounds.data());
      b.LeafField = std::move(f);
      b.Level = amr ? static_cast<int>(amr->GetCurrentLevel()) : 0;
      b.Index = index++;
      blocks.push_back(std::move(b));
    }
  }
  if (blocks.empty())
  {
    error = info.FlatBlocks > 0 ? "every block of the field has no thickness (" + info.FlatReason +
        "); a flow volume needs a 3D field"
                                : "the field is empty: no block has points and cells";
    return nullptr;
  }
  if (blocks.size() == 1)
  {
    return std::move(blocks.front().LeafField);
  }
  auto field = std::make_unique<CompositeField>(std::move(blocks));
  field->CheckOverlaps(info.OverlappingBlockPairs, info.DisagreeingBlockPairs);
  return field;
}

} // namespace
} // namespace datasetfield

bool ReadAnalyticMarker(
  vtkImageData* image, double params[flows::NumberOfUnsteadyParameters], std::string& error)
{
  vtkFieldData* fd = image ? image->GetFieldData() : nullptr;
  vtkDataArray* flow = fd ? fd->GetArray("AnalyticFlow") : nullptr;
  const vtkIdType n = flow ? flow->GetNumberOfTuples() : 0;
  if (!flow || flow->GetNumberOfComponents() != 1 ||
    (n != flows::NumberOfParameters && n != flows::NumberOfUnsteadyParameters))
  {
    error = "UseAnalyticField needs the output of vtkAnalyticFlowSource (image data with the "
            "field-data array 'AnalyticFlow')";
    return false;
  }
  std::fill(params, params + flows::NumberOfUnsteadyParameters, 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    params[i] = flow->GetComponent(i, 0);
    if (!std::isfinite(params[i]))
    {
      error = "the 'AnalyticFlow' parameters are not finite";
      return false;
    }
  }
  if (flows::ParameterCount(params[0]) != n)
  {
    error = "the 'AnalyticFlow' parameters (" + std::to_string(n) +
      " values) do not fit its flow type " + std::to_string(params[0]) + " (" +
      std::to_string(flows::ParameterCount(params[0])) + " values)";
    return false;
  }
  vtkDataArray* geometry = fd->GetArray("AnalyticFlowGeometry");
  if (!geometry || geometry->GetNumberOfComponents() != 1 ||
    geometry->GetNumberOfTuples() != flows::NumberOfGeometryValues)
  {
    error = "UseAnalyticField: the image carries 'AnalyticFlow' without 'AnalyticFlowGeometry' "
            "(the geometry the closed form was sampled on); regenerate it with "
            "vtkAnalyticFlowSource or turn UseAnalyticField off";
    return false;
  }
  double packed[flows::NumberOfGeometryValues];
  for (int i = 0; i < flows::NumberOfGeometryValues; ++i)
  {
    packed[i] = geometry->GetComponent(i, 0);
  }
  if (const char* what = flows::GeometryDiffers(packed, image->GetOrigin(), image->GetSpacing(),
        image->GetDirectionMatrix()->GetData(), image->GetExtent()))
  {
    error = std::string("UseAnalyticField: ") + what +
      " differs from the geometry the 'AnalyticFlow' closed form was sampled on (the image was "
      "moved or resampled after vtkAnalyticFlowSource); turn UseAnalyticField off to "
      "interpolate the samples";
    return false;
  }
  std::string why;
  bool flat = false;
  if (!datasetfield::CheckImage(image, why, flat))
  {
    error = flat ? datasetfield::NoThickness(why) : why;
    return false;
  }
  return true;
}

std::unique_ptr<Field> MakeDataSetField(
  vtkDataObject* input, const ArraySelector& select, DataSetFieldInfo& info, std::string& error)
{
  info = DataSetFieldInfo();
  error.clear();
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    auto f = datasetfield::MakeLeaf(ds, select, info, error, false, "the field's ");
    if (!f && error.empty())
    {
      error = "the field is empty (no points or no cells)";
    }
    return f;
  }
  auto* cd = vtkCompositeDataSet::SafeDownCast(input);
  if (!cd)
  {
    error = "the field must be a vtkDataSet or a composite dataset";
    return nullptr;
  }
  return datasetfield::MakeCompositeField(cd, select, info, error);
}

} // namespace flowvolumes
