// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeTimeWalk.h"

#include "FlowVolumeForEachDataSet.h"

#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkInformation.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace flowvolumes
{

//------------------------------------------------------------------------------
void TimeWalk::ReadTimeSteps(vtkInformation* inInfo)
{
  this->Times.clear();
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    this->Times.resize(n);
    if (n > 0)
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), this->Times.data());
    }
  }
}

//------------------------------------------------------------------------------
std::string TimeWalk::FindFirstStep(const char* name, double t, int& k) const
{
  std::ostringstream e;
  e.precision(15);
  const std::size_t n = this->Times.size();
  if (n < 2)
  {
    return "the input has fewer than 2 time steps";
  }
  for (std::size_t i = 1; i < n; ++i)
  {
    if (!(this->Times[i] > this->Times[i - 1]))
    {
      e << "the input's time steps are not increasing (" << this->Times[i - 1] << " then "
        << this->Times[i] << ")";
      return e.str();
    }
  }
  if (!(t >= this->Times.front() && t < this->Times.back()))
  {
    e << name << " (" << t
      << ") is outside the input's time steps: a path or streak volume starts at a time "
      << "from the first step (" << this->Times.front() << ") to before the last ("
      << this->Times.back() << ")";
    return e.str();
  }
  k = static_cast<int>(
        std::upper_bound(this->Times.begin(), this->Times.end(), t) - this->Times.begin()) -
    1;
  return std::string();
}

//------------------------------------------------------------------------------
std::string TimeWalk::Begin(const char* name, double t)
{
  int k = 0;
  const std::string error = this->FindFirstStep(name, t, k);
  if (!error.empty())
  {
    return error;
  }
  this->Phase = Starting;
  this->Next = k;
  this->Passes = 0;
  this->Read = 0;
  return std::string();
}

//------------------------------------------------------------------------------
void TimeWalk::Reset()
{
  this->Phase = Idle;
  this->Passes = 0;
}

//------------------------------------------------------------------------------
bool TimeWalk::Delivered(vtkDataObject* input) const
{
  if (!input || !input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    return true;
  }
  const double t = input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  const double want = this->NextTime();
  return std::abs(t - want) <= 1e-12 * std::max(1.0, std::abs(want));
}

//------------------------------------------------------------------------------
bool TimeWalk::Reusable(vtkMTimeType filterTime, vtkDataObject* input) const
{
  return this->Result && this->FilterTime == filterTime && this->Input == input && input &&
    this->InputTime == input->GetMTime();
}

//------------------------------------------------------------------------------
void TimeWalk::Keep(
  vtkMTimeType filterTime, vtkDataObject* input, vtkUnstructuredGrid* output, vtkPolyData* seed)
{
  this->Result = vtkSmartPointer<vtkUnstructuredGrid>::New();
  this->Result->ShallowCopy(output);
  this->ResultSeed = nullptr;
  if (seed)
  {
    this->ResultSeed = vtkSmartPointer<vtkPolyData>::New();
    this->ResultSeed->ShallowCopy(seed);
  }
  this->FilterTime = filterTime;
  this->Input = input;
  this->InputTime = input ? input->GetMTime() : 0;
  this->LastTime = this->NextTime();
}

//------------------------------------------------------------------------------
void TimeWalk::Restore(vtkUnstructuredGrid* output, vtkPolyData* seed) const
{
  output->ShallowCopy(this->Result);
  if (seed && this->ResultSeed)
  {
    seed->ShallowCopy(this->ResultSeed);
  }
}

//------------------------------------------------------------------------------
void TimeWalk::Forget()
{
  this->Result = nullptr;
  this->ResultSeed = nullptr;
  this->Input = nullptr;
}

//------------------------------------------------------------------------------
void TimeWalk::PrintSelf(std::ostream& os, vtkIndent indent) const
{
  os << indent << "Input time steps: " << this->Times.size();
  if (!this->Times.empty())
  {
    os << " (" << this->Times.front() << " to " << this->Times.back() << ")";
  }
  os << "\n"
     << indent << "Time-step walk: "
     << (this->Phase == Idle ? "idle" : (this->Phase == Starting ? "starting" : "running"))
     << ", steps read " << this->Read << " (the first: " << this->Points << " points, "
     << this->Cells << " cells)" << (this->Result ? ", a path volume kept" : "") << "\n";
}

//------------------------------------------------------------------------------
void CountPointsAndCells(vtkDataObject* input, vtkIdType& points, vtkIdType& cells)
{
  points = cells = 0;
  ForEachDataSet(input,
    [&](vtkDataSet* ds)
    {
      points += ds->GetNumberOfPoints();
      cells += ds->GetNumberOfCells();
    });
}

} // namespace flowvolumes
