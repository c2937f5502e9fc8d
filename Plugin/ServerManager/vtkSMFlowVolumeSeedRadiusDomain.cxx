// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMFlowVolumeSeedRadiusDomain.h"

#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkPVDataInformation.h>

vtkStandardNewMacro(vtkSMFlowVolumeSeedRadiusDomain);

//------------------------------------------------------------------------------
int vtkSMFlowVolumeSeedRadiusDomain::SetDefaultValues(vtkSMProperty* prop, bool useUncheckedValues)
{
  vtkPVDataInformation* info = this->GetInputInformation();
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  if (info)
  {
    info->GetBounds(bounds);
  }
  if (!info || !vtkMath::AreBoundsInitialized(bounds))
  {
    return 0; // the input has not run yet: the filter chooses when it runs
  }
  return this->Superclass::SetDefaultValues(prop, useUncheckedValues);
}

//------------------------------------------------------------------------------
void vtkSMFlowVolumeSeedRadiusDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
