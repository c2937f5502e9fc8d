// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumePreparedField.h"

#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeForEachDataSet.h"

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkExplicitStructuredGrid.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>

#include <array>

namespace flowvolumes
{

namespace
{
/// The closed form carried by vtkAnalyticFlowSource's output (field-data
/// arrays "AnalyticFlow" and "AnalyticFlowGeometry"), defined inside the
/// image's bounds: steady v(x), or for an unsteady flow v(x, t) at any t (a
/// field that is not IsSteady); nullptr (and why) when the input does not
/// carry one or was moved since it was sampled.
std::unique_ptr<Field> MakeAnalyticField(
  vtkDataObject* input, DataSetFieldInfo& info, std::string& error)
{
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  std::array<double, flows::NumberOfUnsteadyParameters> params;
  if (!ReadAnalyticMarker(image, params.data(), error))
  {
    return nullptr;
  }
  info = DataSetFieldInfo();
  info.Blocks = 1;
  info.Vectors = 1;
  info.ArrayName = "AnalyticFlow";
  if (flows::IsUnsteady(params[0]))
  {
    return std::make_unique<FunctionField>(
      FunctionField::UnsteadyFunction([params](const double x[3], double t, double v[3])
        { flows::EvaluateAt(params.data(), x, t, v); }),
      image->GetBounds());
  }
  return std::make_unique<FunctionField>(
    FunctionField::Function(
      [params](const double x[3], double v[3]) { flows::Evaluate(params.data(), x, v); }),
    image->GetBounds());
}

/// Whether input has a dataset with points and cells: something to sample.
/// (A piece with points but no cells is no piece of the field.)
bool HasCells(vtkDataObject* input)
{
  bool any = false;
  ForEachDataSet(input,
    [&any](vtkDataSet* ds)
    { any = any || (ds->GetNumberOfPoints() > 0 && ds->GetNumberOfCells() > 0); });
  return any;
}

/// Cells (or points) of input's datasets whose ghost array has flag set.
vtkIdType CountGhosts(vtkDataObject* input, bool cells, unsigned char flag)
{
  vtkIdType n = 0;
  ForEachDataSet(input,
    [&](vtkDataSet* ds)
    {
      vtkUnsignedCharArray* ghost = cells ? ds->GetCellGhostArray() : ds->GetPointGhostArray();
      for (vtkIdType i = 0; ghost && i < ghost->GetNumberOfValues(); ++i)
      {
        n += (ghost->GetValue(i) & flag) != 0;
      }
    });
  return n;
}

/// " (the filter was asked for ...)": the array the filter was told to
/// process, for the message that none was found.
std::string RequestedArray(vtkInformation* info)
{
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()))
  {
    return " (no array was named and the input has no active vectors)";
  }
  const int association = info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : -1;
  const char* where = association == vtkDataObject::FIELD_ASSOCIATION_POINTS ? "point "
    : association == vtkDataObject::FIELD_ASSOCIATION_CELLS                  ? "cell "
    : association == vtkDataObject::FIELD_ASSOCIATION_NONE                   ? "field-data "
                                                                             : "";
  return std::string(" (the filter was asked for the ") + where + "array '" +
    info->Get(vtkDataObject::FIELD_NAME()) + "')";
}
} // namespace

//------------------------------------------------------------------------------
std::string PreparedField::Prepare(vtkDataObject* input, const ArraySelector& select,
  vtkInformation* arrayInformation, bool analytic, bool& hasPiece, double slabThickness)
{
  hasPiece = HasCells(input);
  if (!hasPiece)
  {
    this->Sampler.reset(); // nothing to sample here (another rank may hold the field)
    this->Info = DataSetFieldInfo();
    this->Input = nullptr;
    this->HiddenCells = this->HiddenPoints = 0;
    return std::string();
  }
  const vtkMTimeType inputTime = input->GetMTime();
  if (this->Sampler && this->Input == input && this->InputTime == inputTime &&
    this->SelectionTime == arrayInformation->GetMTime() && this->Analytic == analytic &&
    this->SlabThickness == slabThickness)
  {
    return std::string(); // the field is reused while nothing changed
  }
  std::string error;
  this->Sampler.reset();
  this->Input = nullptr;
  try
  {
    this->Analytic = analytic;
    this->SlabThickness = slabThickness;
    this->Slab = SlabInfo();
    this->SlabInput = nullptr;
    if (!analytic && slabThickness > 0.0)
    {
      error = MakeSlab(input, select, slabThickness, this->SlabInput, this->Slab);
    }
    if (!error.empty())
    {
      this->Sampler.reset();
    }
    else if (this->SlabInput)
    {
      this->Sampler = MakeDataSetField(this->SlabInput, SlabSelector(), this->Info, error);
    }
    else
    {
      this->Sampler = this->Analytic ? MakeAnalyticField(input, this->Info, error)
                                     : MakeDataSetField(input, select, this->Info, error);
    }
  }
  catch (const std::exception& x)
  {
    this->Sampler.reset();
    error = std::string("out of memory (") + x.what() + ")";
  }
  if (!this->Sampler)
  {
    if (error == "no vector array to process")
    {
      error += RequestedArray(arrayInformation);
    }
    // A field without thickness: what to do instead (SlabThickness, ...).
    const std::string advice = !analytic && error.find("no thickness") != std::string::npos
      ? " " + FlatFieldAdvice(input)
      : std::string();
    return "Cannot use the input as a vector field: " + (error.empty() ? "it is empty" : error) +
      "." + (advice.size() > 1 ? advice : std::string());
  }
  this->Input = input;
  this->InputTime = inputTime;
  this->SelectionTime = arrayInformation->GetMTime();
  // Blanked cells and points (warned at each run, counted once here). In a
  // composite (AMR above all) a blanked cell does not answer where another
  // block holds the point, and structured and explicit structured grids make
  // their blanked cells empty (a point there is outside the field): those
  // are not counted. Elsewhere blanked cells' vectors are used as they are.
  const bool skipsBlanked = vtkCompositeDataSet::SafeDownCast(input) ||
    vtkStructuredGrid::SafeDownCast(input) || vtkExplicitStructuredGrid::SafeDownCast(input);
  this->HiddenCells = skipsBlanked ? 0 : CountGhosts(input, true, vtkDataSetAttributes::HIDDENCELL);
  this->HiddenPoints = CountGhosts(input, false, vtkDataSetAttributes::HIDDENPOINT);
  return std::string();
}

//------------------------------------------------------------------------------
void PreparedField::WarnAboutInput(vtkObject* filter, vtkInformation* inInfo, vtkDataObject* input,
  const DataSetFieldInfo& info, bool speak)
{
  // A time-varying input: the field at the requested time is taken as
  // steady (said once per input and number of time steps).
  const int nTimes = inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
    ? inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
    : 0;
  if (nTimes > 1 && speak && (this->WarnedTimes != nTimes || this->WarnedInput != input))
  {
    const double t = input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())
      ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
      : 0.0;
    vtkWarningWithObjectMacro(filter,
      "The input has " << nTimes << " time steps: the field at time " << t
                       << " is taken as steady (Volume Type FLOW_VOLUME); Volume Type "
                          "PATH_VOLUME follows the field through its time steps.");
    this->WarnedTimes = nTimes;
    this->WarnedInput = input;
  }
  // Blocks of a composite: skipped (no thickness) or overlapping with
  // different vectors.
  if (info.FlatBlocks > 0 && speak)
  {
    vtkWarningWithObjectMacro(filter,
      << info.FlatBlocks << " blocks of the input have no thickness and are not used as a field"
      << (info.FlatReason.empty() ? std::string() : " (" + info.FlatReason + ")") << ".");
  }
  if (info.DisagreeingBlockPairs > 0 && speak)
  {
    vtkWarningWithObjectMacro(
      filter, << info.DisagreeingBlockPairs
              << " pairs of overlapping blocks of the input have different vectors where "
                 "they overlap; there a point is answered by the first block in order.");
  }
  if (!this->Slab.Ignored.empty() && speak)
  {
    vtkWarningWithObjectMacro(filter, << this->Slab.Ignored);
  }
  const vtkIdType hiddenCells = this->HiddenCells;
  if (hiddenCells > 0)
  {
    vtkWarningWithObjectMacro(
      filter, << hiddenCells
              << " cells of the input are blanked (vtkGhostType HIDDENCELL); "
                 "the flow volume does not skip them: their vectors are interpolated "
                 "like any other. Remove them first (for example with Extract Ghost "
                 "Cells / Threshold) if their vectors are not valid.");
  }
  if (const vtkIdType hidden = this->HiddenPoints)
  {
    vtkWarningWithObjectMacro(
      filter, << hidden
              << " points of the input are blanked (vtkGhostType HIDDENPOINT); "
                 "the flow volume does not skip them: their vectors are interpolated "
                 "like any other. Remove the cells that use them first if their "
                 "vectors are not valid.");
  }
}

} // namespace flowvolumes
