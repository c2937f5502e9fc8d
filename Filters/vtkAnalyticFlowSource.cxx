// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAnalyticFlowSource.h"

#include "FlowVolumeAnalyticFlows.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkAnalyticFlowSource);

namespace
{
const char* FlowName(int t)
{
  switch (t)
  {
    case vtkAnalyticFlowSource::TORNADO:
      return "Tornado";
    case vtkAnalyticFlowSource::ROTATION:
      return "Rotation";
    case vtkAnalyticFlowSource::LINEAR:
      return "Linear";
    case vtkAnalyticFlowSource::ABC:
      return "ABC";
    case vtkAnalyticFlowSource::HILL:
      return "Hill";
    case vtkAnalyticFlowSource::UNSTEADY_ROTATION:
      return "UnsteadyRotation";
    case vtkAnalyticFlowSource::UNSTEADY_STRAIN:
      return "UnsteadyStrain";
    case vtkAnalyticFlowSource::DOUBLE_GYRE_3D:
      return "DoubleGyre3D";
    case vtkAnalyticFlowSource::UNSTEADY_ABC:
      return "UnsteadyABC";
    default:
      return "Uniform";
  }
}
}

//------------------------------------------------------------------------------
bool vtkAnalyticFlowSource::CheckProperties(std::string& why) const
{
  for (int i = 0; i < 3; ++i)
  {
    const double lo = this->ModelBounds[2 * i], hi = this->ModelBounds[2 * i + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi))
    {
      why = "ModelBounds is not finite";
      return false;
    }
    if (!(lo < hi))
    {
      why = std::string("ModelBounds is empty along ") + "xyz"[i] + " (min " + std::to_string(lo) +
        " >= max " + std::to_string(hi) + ")";
      return false;
    }
  }
  struct Named
  {
    const char* Name;
    const double* Values;
    int Count;
  } props[] = { { "TornadoTime", &this->TornadoTime, 1 }, { "Omega", &this->Omega, 1 },
    { "Matrix", this->Matrix, 9 }, { "UniformVector", this->UniformVector, 3 },
    { "Amplitude", &this->Amplitude, 1 }, { "Frequency", &this->Frequency, 1 },
    { "AxialSpeed", &this->AxialSpeed, 1 }, { "StrainRate", &this->StrainRate, 1 },
    { "GyreAmplitude", &this->GyreAmplitude, 1 }, { "TimeInterval", this->TimeInterval, 2 } };
  for (const Named& p : props)
  {
    for (int k = 0; k < p.Count; ++k)
    {
      if (!std::isfinite(p.Values[k]))
      {
        why = std::string(p.Name) + " is not finite";
        return false;
      }
    }
  }
  if (this->IsUnsteady())
  {
    const double t0 = this->TimeInterval[0], t1 = this->TimeInterval[1];
    if (t0 > t1 || (t0 == t1 && this->NumberOfTimeSteps > 1))
    {
      why = "TimeInterval " + std::to_string(t0) + " .. " + std::to_string(t1) +
        (t0 > t1 ? " has min > max" : " is empty") + " for " +
        std::to_string(this->NumberOfTimeSteps) + " time steps";
      return false;
    }
    const std::vector<double> times = this->GetTimeSteps();
    for (std::size_t i = 1; i < times.size(); ++i)
    {
      if (!(times[i] > times[i - 1]))
      {
        why = "TimeInterval " + std::to_string(t0) + " .. " + std::to_string(t1) +
          " is too short for " + std::to_string(this->NumberOfTimeSteps) + " distinct time steps";
        return false;
      }
    }
  }
  // Points, and bytes of the two arrays (3 + 1 doubles a point): within
  // vtkIdType and size_t.
  double points = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    points *= std::max(2, this->Dimensions[i]);
  }
  const double limit = std::min(static_cast<double>(std::numeric_limits<vtkIdType>::max()),
                         static_cast<double>(std::numeric_limits<std::size_t>::max())) /
    (4.0 * sizeof(double));
  if (!(points <= limit))
  {
    why = "Dimensions " + std::to_string(this->Dimensions[0]) + " x " +
      std::to_string(this->Dimensions[1]) + " x " + std::to_string(this->Dimensions[2]) + " give " +
      std::to_string(points) + " points, more than can be addressed";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkAnalyticFlowSource::vtkAnalyticFlowSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::Evaluate(const double x[3], double v[3]) const
{
  this->Evaluate(x, 0.0, v);
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::Evaluate(const double x[3], double t, double v[3]) const
{
  double params[flowvolumes::flows::NumberOfUnsteadyParameters];
  this->GetUnsteadyParameters(params, t);
  flowvolumes::flows::EvaluateAt(params, x, t, v);
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::GetUnsteadyParameters(double params[24], double time) const
{
  this->GetParameters(params);
  params[16] = this->Amplitude;
  params[17] = this->Frequency;
  params[18] = this->AxialSpeed;
  params[19] = this->StrainRate;
  params[20] = this->GyreAmplitude;
  params[21] = time;
  params[22] = params[23] = 0.0;
}

//------------------------------------------------------------------------------
std::vector<double> vtkAnalyticFlowSource::GetTimeSteps() const
{
  std::vector<double> times;
  if (!this->IsUnsteady())
  {
    return times;
  }
  const int n = std::max(1, this->NumberOfTimeSteps);
  const double t0 = this->TimeInterval[0], t1 = this->TimeInterval[1];
  times.resize(n);
  for (int i = 0; i < n; ++i)
  {
    // The last is t1 itself, not t0 + (n - 1) h rounded.
    times[i] = i == n - 1 && n > 1 ? t1 : t0 + (t1 - t0) * i / (n - 1);
  }
  return times;
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::GetParameters(double params[16]) const
{
  params[0] = this->FlowType;
  params[1] = this->TornadoTime;
  params[2] = this->Omega;
  std::copy(this->Matrix, this->Matrix + 9, params + 3);
  std::copy(this->UniformVector, this->UniformVector + 3, params + 12);
  params[15] = 0.0;
}

//------------------------------------------------------------------------------
int vtkAnalyticFlowSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // Time steps: an unsteady flow's only (a steady flow advertises none, and
  // none stays from an unsteady flow chosen before).
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  std::string why;
  if (!this->CheckProperties(why))
  {
    // Said by RequestData (the output is then empty).
    int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    return 1;
  }
  int dims[3];
  double origin[3], spacing[3];
  for (int i = 0; i < 3; ++i)
  {
    dims[i] = std::max(2, this->Dimensions[i]);
    origin[i] = this->ModelBounds[2 * i];
    const double len = this->ModelBounds[2 * i + 1] - this->ModelBounds[2 * i];
    spacing[i] = len / (dims[i] - 1); // len > 0: CheckProperties
  }
  int extent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 3);
  // Any sub-extent can be produced: in parallel, each rank computes its own
  // piece of the image.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  const std::vector<double> times = this->GetTimeSteps();
  if (!times.empty())
  {
    outInfo->Set(
      vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
    const double range[2] = { times.front(), times.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::ExecuteDataWithInformation(
  vtkDataObject* output, vtkInformation* outInfo)
{
  vtkImageData* img = vtkImageData::SafeDownCast(output);
  if (!img)
  {
    return;
  }
  img->Initialize();
  std::string why;
  if (!this->CheckProperties(why))
  {
    vtkErrorMacro("Cannot sample the flow: " << why << ".");
    return;
  }
  int ext[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  img->SetExtent(ext);
  const vtkIdType n = img->GetNumberOfPoints();
  // The two arrays are allocated here, so that a failure is an error and
  // not an abort (vtkDataArray's own resize aborts when out of memory).
  const std::size_t count = static_cast<std::size_t>(n);
  double* vbuf = count ? static_cast<double*>(std::malloc(3 * count * sizeof(double))) : nullptr;
  double* sbuf = count ? static_cast<double*>(std::malloc(count * sizeof(double))) : nullptr;
  if (count && (!vbuf || !sbuf))
  {
    std::free(vbuf);
    std::free(sbuf);
    img->Initialize();
    vtkErrorMacro("Cannot allocate " << n << " points (" << (4.0 * sizeof(double) * n / 1e9)
                                     << " GB) for Dimensions " << this->Dimensions[0] << " x "
                                     << this->Dimensions[1] << " x " << this->Dimensions[2] << ".");
    return;
  }
  vtkNew<vtkDoubleArray> vel;
  vtkNew<vtkDoubleArray> speed;
  vel->SetNumberOfComponents(3);
  if (count)
  {
    vel->SetArray(
      vbuf, static_cast<vtkIdType>(3 * count), 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    speed->SetArray(sbuf, n, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  }
  vel->SetName("Velocity");
  speed->SetName("Speed");
  const int nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1;
  // An unsteady flow at exactly the time asked for (no snapping to a time
  // step); without a request, at the start of TimeInterval.
  const bool unsteady = this->IsUnsteady();
  const double time = unsteady && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : this->TimeInterval[0];
  if (!std::isfinite(time))
  {
    img->Initialize();
    vtkErrorMacro("Cannot sample the flow: the time requested (" << time << ") is not finite.");
    return;
  }
  const int nParams = unsteady ? flowvolumes::flows::NumberOfUnsteadyParameters
                               : flowvolumes::flows::NumberOfParameters;
  double params[flowvolumes::flows::NumberOfUnsteadyParameters];
  this->GetUnsteadyParameters(params, time);
  double* v = vbuf;
  double* s = sbuf;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const int ijk[3] = { ext[0] + static_cast<int>(id % nx),
          ext[2] + static_cast<int>((id / nx) % ny),
          ext[4] + static_cast<int>(id / (static_cast<vtkIdType>(nx) * ny)) };
        double x[3];
        img->TransformIndexToPhysicalPoint(ijk, x);
        flowvolumes::flows::EvaluateAt(params, x, time, v + 3 * id);
        s[id] = std::sqrt(
          v[3 * id] * v[3 * id] + v[3 * id + 1] * v[3 * id + 1] + v[3 * id + 2] * v[3 * id + 2]);
      }
    });
  img->GetPointData()->SetVectors(vel);
  img->GetPointData()->AddArray(speed);
  // The closed form travels with the samples (vtkFlowVolumeFilter's
  // UseAnalyticField evaluates it instead of interpolating), with the
  // geometry it was sampled on: a filter that moves the image keeps the
  // field data, so the consumer compares the geometry before trusting it.
  vtkNew<vtkDoubleArray> flow;
  flow->SetName("AnalyticFlow");
  flow->SetNumberOfTuples(nParams);
  std::copy(params, params + nParams, flow->GetPointer(0));
  img->GetFieldData()->AddArray(flow);
  if (unsteady)
  {
    img->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  }
  int whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  vtkNew<vtkDoubleArray> geometry;
  geometry->SetName("AnalyticFlowGeometry");
  geometry->SetNumberOfTuples(flowvolumes::flows::NumberOfGeometryValues);
  flowvolumes::flows::PackGeometry(img->GetOrigin(), img->GetSpacing(),
    img->GetDirectionMatrix()->GetData(), whole, geometry->GetPointer(0));
  img->GetFieldData()->AddArray(geometry);
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FlowType: " << FlowName(this->FlowType) << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "ModelBounds:";
  for (double b : this->ModelBounds)
  {
    os << " " << b;
  }
  os << "\n" << indent << "TornadoTime: " << this->TornadoTime << "\n";
  os << indent << "Omega: " << this->Omega << "\n";
  os << indent << "Matrix:";
  for (double m : this->Matrix)
  {
    os << " " << m;
  }
  os << "\n"
     << indent << "UniformVector: " << this->UniformVector[0] << " " << this->UniformVector[1]
     << " " << this->UniformVector[2] << "\n";
  os << indent << "Amplitude: " << this->Amplitude << "\n";
  os << indent << "Frequency: " << this->Frequency << "\n";
  os << indent << "AxialSpeed: " << this->AxialSpeed << "\n";
  os << indent << "StrainRate: " << this->StrainRate << "\n";
  os << indent << "GyreAmplitude: " << this->GyreAmplitude << "\n";
  os << indent << "TimeInterval: " << this->TimeInterval[0] << " " << this->TimeInterval[1] << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
}
