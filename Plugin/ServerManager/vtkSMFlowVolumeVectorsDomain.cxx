// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMFlowVolumeVectorsDomain.h"

#include "vtkFlowVolumeVectorNames.h"

#include <vtkDataObject.h>
#include <vtkObjectFactory.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMStringVectorProperty.h>

#include <string>

vtkStandardNewMacro(vtkSMFlowVolumeVectorsDomain);

//------------------------------------------------------------------------------
int vtkSMFlowVolumeVectorsDomain::SetDefaultValues(vtkSMProperty* prop, bool useUncheckedValues)
{
  const int set = this->Superclass::SetDefaultValues(prop, useUncheckedValues);
  auto* svp = vtkSMStringVectorProperty::SafeDownCast(prop);
  const unsigned int n = this->GetNumberOfStrings();
  if (!svp || n == 0)
  {
    return set;
  }
  vtkSMPropertyHelper helper(prop);
  helper.SetUseUnchecked(useUncheckedValues);
  const unsigned int nameIndex = helper.GetNumberOfElements() == 5 ? 4 : 0;
  if (helper.GetNumberOfElements() <= nameIndex)
  {
    return set;
  }
  // The superclass's pick, and its kind.
  // Field-data arrays (the counts and SeedNormal of an upstream flow volume)
  // are no field: never picked, and a pick of one is replaced.
  auto sampled = [](int association)
  {
    return association == vtkDataObject::FIELD_ASSOCIATION_POINTS ||
      association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  };
  const char* picked = set ? helper.GetAsString(nameIndex) : nullptr;
  const std::string pickedName = picked ? picked : "";
  const bool pickedSampled = nameIndex != 4 || sampled(helper.GetAsInt(3));
  int bestKind = set && pickedSampled ? vtkFlowVolumeVectorNames::Classify(pickedName.c_str())
                                      : vtkFlowVolumeVectorNames::NOT_VELOCITY + 1;
  int best = -1;
  for (unsigned int i = 0; i < n; ++i)
  {
    if (!sampled(this->GetFieldAssociation(i)))
    {
      continue;
    }
    const char* name = this->GetString(i);
    const int kind = vtkFlowVolumeVectorNames::Classify(name);
    if (kind < bestKind)
    {
      bestKind = kind;
      best = static_cast<int>(i);
    }
  }
  if (best < 0)
  {
    return set;
  }
  if (nameIndex == 4)
  {
    helper.Set(3, this->GetFieldAssociation(static_cast<unsigned int>(best)));
  }
  helper.Set(nameIndex, this->GetString(static_cast<unsigned int>(best)));
  return 1;
}

//------------------------------------------------------------------------------
void vtkSMFlowVolumeVectorsDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
