// SPDX-License-Identifier: BSD-3-Clause
// vtkFlowVolumeFilter: the checks of the parameters (a room of
// vtkFlowVolumeFilter.cxx, which declares the class's steps).
#include "vtkFlowVolumeFilter.h"

#include <cmath>
#include <sstream>
#include <string>

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::CheckParameters() const
{
  const std::string timeError = this->CheckTimeParameters(); // FlowVolumeFilterTime.cxx
  if (!timeError.empty())
  {
    return timeError;
  }
  std::ostringstream e;
  auto finite = [&e](const char* name, double v, double low, bool lowOpen)
  {
    if (!std::isfinite(v) || v < low || (lowOpen && v == low))
    {
      e << name << " must be finite and " << (lowOpen ? "above " : "at least ") << low << " (it is "
        << v << ")";
      return false;
    }
    return true;
  };
  if (!finite("TimeStep", this->TimeStep, 0.0, false))
  {
    return e.str() + "; 0 chooses it from the field";
  }
  if (this->NumberOfSteps < 0)
  {
    return "NumberOfSteps must be at least 1, or 0 to choose it from the field (it is " +
      std::to_string(this->NumberOfSteps) + ")";
  }
  if (!std::isfinite(this->StepFraction) || !(this->StepFraction > 0.0) || this->StepFraction > 1.0)
  {
    return "StepFraction must be above 0 and at most 1 (it is " +
      std::to_string(this->StepFraction) + ")";
  }
  if (this->MaximumNumberOfTets < 0)
  {
    return "MaximumNumberOfTets must be 0 (no limit) or more (it is " +
      std::to_string(this->MaximumNumberOfTets) + ")";
  }
  if (!finite("AbsoluteTolerance", this->AbsoluteTolerance, 0.0, false) ||
    !finite("RelativeTolerance", this->RelativeTolerance, 0.0, false) ||
    !finite("MinimumStepSize", this->MinimumStepSize, 0.0, false) ||
    !finite("MaximumStepSize", this->MaximumStepSize, 0.0, false) ||
    !finite("MaximumAngle", this->MaximumAngle, 0.0, false) ||
    !finite("SlabThickness", this->SlabThickness, 0.0, false))
  {
    return e.str();
  }
  if (this->MinimumStepSize > 0.0 && this->MaximumStepSize > 0.0 &&
    this->MinimumStepSize > this->MaximumStepSize)
  {
    std::ostringstream m;
    m << "MinimumStepSize (" << this->MinimumStepSize << ") is above MaximumStepSize ("
      << this->MaximumStepSize << ")";
    return m.str();
  }
  if (this->MaximumAngle > 180.0)
  {
    return "MaximumAngle must be at most 180 degrees (it is " + std::to_string(this->MaximumAngle) +
      ")";
  }
  struct Count
  {
    const char* Name;
    long long Value, Least;
  };
  const Count counts[] = { { "NumberOfSubSteps", this->NumberOfSubSteps, 1 },
    { "MaximumNumberOfSubSteps", this->MaximumNumberOfSubSteps, 1 },
    { "MaximumNumberOfVertices", this->MaximumNumberOfVertices, 3 } };
  for (const Count& c : counts)
  {
    if (c.Value < c.Least)
    {
      return std::string(c.Name) + " must be at least " + std::to_string(c.Least) + " (it is " +
        std::to_string(c.Value) + ")";
    }
  }
  if (this->NumberOfThreads < 0)
  {
    return "NumberOfThreads must be 0 (all cores) or more (it is " +
      std::to_string(this->NumberOfThreads) + ")";
  }
  if (std::isnan(this->MaximumEdgeLength))
  {
    return "MaximumEdgeLength is NaN (0: the seed's longest edge; < 0: no length criterion)";
  }
  if (this->SeedType == POLYGON)
  {
    if (!finite("SeedRadius", this->SeedRadius, 0.0, false))
    {
      return e.str() + "; 0 chooses 5% of the field's largest extent";
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(this->SeedCenter[k]) || !std::isfinite(this->SeedNormal[k]))
      {
        return std::string(std::isfinite(this->SeedCenter[k]) ? "SeedNormal" : "SeedCenter") +
          " is not finite";
      }
    }
    if (this->NumberOfSides < 3)
    {
      return "NumberOfSides must be at least 3 (it is " + std::to_string(this->NumberOfSides) + ")";
    }
    if (this->NumberOfSides > this->MaximumNumberOfVertices - 1)
    {
      return "NumberOfSides (" + std::to_string(this->NumberOfSides) +
        ") exceeds MaximumNumberOfVertices - 1 (" +
        std::to_string(this->MaximumNumberOfVertices - 1) + ")";
    }
  }
  return std::string();
}
