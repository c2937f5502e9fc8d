// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAnalyticFlowSource.h"

#include "FlowVolumeAnalyticFlows.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cmath>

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
    default:
      return "Uniform";
  }
}
}

//------------------------------------------------------------------------------
vtkAnalyticFlowSource::vtkAnalyticFlowSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::Evaluate(const double x[3], double v[3]) const
{
  double params[flowvolumes::flows::NumberOfParameters];
  this->GetParameters(params);
  flowvolumes::flows::Evaluate(params, x, v);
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
  int dims[3];
  double origin[3], spacing[3];
  for (int i = 0; i < 3; ++i)
  {
    dims[i] = std::max(2, this->Dimensions[i]);
    origin[i] = this->ModelBounds[2 * i];
    const double len = this->ModelBounds[2 * i + 1] - this->ModelBounds[2 * i];
    spacing[i] = len > 0.0 ? len / (dims[i] - 1) : 1.0;
  }
  int extent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 3);
  // Any sub-extent can be produced: in parallel, each rank computes its own
  // piece of the image.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::ExecuteDataWithInformation(
  vtkDataObject* output, vtkInformation* outInfo)
{
  vtkImageData* img = this->AllocateOutputData(output, outInfo);
  // AllocateOutputData made a scalar array we do not need.
  img->GetPointData()->SetScalars(nullptr);
  const int* ext = img->GetExtent();
  const vtkIdType n = img->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> vel;
  vel->SetName("Velocity");
  vel->SetNumberOfComponents(3);
  vel->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> speed;
  speed->SetName("Speed");
  speed->SetNumberOfTuples(n);
  const int nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1;
  double params[flowvolumes::flows::NumberOfParameters];
  this->GetParameters(params);
  double* v = vel->GetPointer(0);
  double* s = speed->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const int ijk[3] = { ext[0] + static_cast<int>(id % nx),
        ext[2] + static_cast<int>((id / nx) % ny), ext[4] + static_cast<int>(id / (nx * ny)) };
      double x[3];
      img->TransformIndexToPhysicalPoint(ijk, x);
      flowvolumes::flows::Evaluate(params, x, v + 3 * id);
      s[id] = std::sqrt(v[3 * id] * v[3 * id] + v[3 * id + 1] * v[3 * id + 1] +
        v[3 * id + 2] * v[3 * id + 2]);
    }
  });
  img->GetPointData()->SetVectors(vel);
  img->GetPointData()->AddArray(speed);
  // The closed form travels with the samples (vtkFlowVolumeFilter's
  // UseAnalyticField evaluates it instead of interpolating).
  vtkNew<vtkDoubleArray> flow;
  flow->SetName("AnalyticFlow");
  flow->SetNumberOfTuples(flowvolumes::flows::NumberOfParameters);
  std::copy(params, params + flowvolumes::flows::NumberOfParameters, flow->GetPointer(0));
  img->GetFieldData()->AddArray(flow);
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
  os << "\n" << indent << "UniformVector: " << this->UniformVector[0] << " "
     << this->UniformVector[1] << " " << this->UniformVector[2] << "\n";
}
