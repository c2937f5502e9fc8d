// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeVectorChoice.h"

#include "FlowVolumeForEachDataSet.h"
#include "vtkFlowVolumeVectorNames.h"

#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <tuple>
#include <vector>

namespace flowvolumes
{
namespace
{
/// A 3-component array of the input, and its place in the order of
/// preference (see FlowVolumeVectorChoice.h).
struct Candidate
{
  std::string Name;
  int Association;
  int Kind;    ///< vtkFlowVolumeVectorNames::Kinds
  bool Active; ///< the leaf's active vectors (today's pick)
  int Order;   ///< first seen: points before cells, array order, leaf order

  std::tuple<int, int, int> Key() const
  {
    return std::make_tuple(this->Kind, !this->Active, this->Order);
  }
};

/// The named 3-component numeric arrays of input, each (name, association)
/// once. The active vectors are those the constructor's selection takes:
/// the point vectors, else the cell vectors.
std::vector<Candidate> Candidates(vtkDataObject* input)
{
  std::vector<Candidate> all;
  int order = 0;
  ForEachDataSet(input,
    [&](vtkDataSet* ds)
    {
      vtkDataSetAttributes* attributes[2] = { ds->GetPointData(), ds->GetCellData() };
      const int associations[2] = { vtkDataObject::FIELD_ASSOCIATION_POINTS,
        vtkDataObject::FIELD_ASSOCIATION_CELLS };
      vtkDataArray* active = attributes[0] ? attributes[0]->GetVectors() : nullptr;
      if (!active && attributes[1])
      {
        active = attributes[1]->GetVectors();
      }
      for (int k = 0; k < 2; ++k)
      {
        for (int i = 0; attributes[k] && i < attributes[k]->GetNumberOfArrays(); ++i)
        {
          vtkDataArray* a = attributes[k]->GetArray(i);
          if (!a || !a->GetName() || a->GetNumberOfComponents() != 3)
          {
            continue;
          }
          bool seen = false;
          for (Candidate& c : all)
          {
            if (c.Name == a->GetName() && c.Association == associations[k])
            {
              c.Active = c.Active || a == active;
              seen = true;
            }
          }
          if (!seen)
          {
            all.push_back({ a->GetName(), associations[k],
              vtkFlowVolumeVectorNames::Classify(a->GetName()), a == active, order++ });
          }
        }
      }
    });
  return all;
}

/// The filter's selection is its constructor's: no array name, the active
/// vectors of the points, else of the cells. An empty name, what ParaView
/// sets before its domain knew the input's arrays (pvpython's
/// `FlowVolume(Input=source)` before the source ran), names no array
/// either: the filter chooses.
bool IsDefaultSelection(vtkInformation* info)
{
  if (info && info->Has(vtkDataObject::FIELD_NAME()))
  {
    const char* name = info->Get(vtkDataObject::FIELD_NAME());
    return !name || !*name;
  }
  return info && !info->Has(vtkDataObject::FIELD_NAME()) &&
    info->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()) &&
    info->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE()) == vtkDataSetAttributes::VECTORS &&
    info->Has(vtkDataObject::FIELD_ASSOCIATION()) &&
    info->Get(vtkDataObject::FIELD_ASSOCIATION()) ==
    vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS;
}
} // namespace

//------------------------------------------------------------------------------
VectorChoice ChooseVectors(vtkDataObject* input, vtkInformation* arrayInformation)
{
  VectorChoice choice;
  choice.Default = IsDefaultSelection(arrayInformation);
  if (!choice.Default)
  {
    return choice;
  }
  const Candidate* best = nullptr;
  const std::vector<Candidate> all = Candidates(input);
  for (const Candidate& c : all)
  {
    if (!best || c.Key() < best->Key())
    {
      best = &c;
    }
  }
  if (best)
  {
    choice.Name = best->Name;
    choice.Association = best->Association;
  }
  return choice;
}

//------------------------------------------------------------------------------
vtkDataArray* SelectChosenVectors(vtkDataSet* ds, const VectorChoice& choice, int& association)
{
  if (!choice.Default || choice.Name.empty())
  {
    return nullptr;
  }
  vtkDataSetAttributes* attributes = choice.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
    : static_cast<vtkDataSetAttributes*>(ds->GetPointData());
  vtkDataArray* a = attributes ? attributes->GetArray(choice.Name.c_str()) : nullptr;
  if (a)
  {
    association = choice.Association;
  }
  return a;
}

//------------------------------------------------------------------------------
std::string VectorNameWarning(
  vtkDataObject* input, vtkInformation* arrayInformation, const std::string& followed)
{
  if (vtkFlowVolumeVectorNames::Classify(followed.c_str()) !=
    vtkFlowVolumeVectorNames::NOT_VELOCITY)
  {
    return std::string();
  }
  const std::string what = vtkFlowVolumeVectorNames::Describe(followed.c_str());
  std::string text = "The vectors followed, '" + followed + "', are by their name " + what +
    ", not a velocity; the flow volume takes them as a velocity (dx/dt = v). ";
  const Candidate* better = nullptr;
  const std::vector<Candidate> all = Candidates(input);
  for (const Candidate& c : all)
  {
    if (c.Kind == vtkFlowVolumeVectorNames::VELOCITY && (!better || c.Order < better->Order))
    {
      better = &c;
    }
  }
  if (better)
  {
    text += "The " +
      std::string(
        better->Association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? "cell" : "point") +
      " array '" + better->Name +
      "' is named as a velocity: select it (SetInputArrayToProcess; in ParaView the Vectors "
      "property).";
  }
  else
  {
    text += IsDefaultSelection(arrayInformation)
      ? "No 3-component array of the input is named as a velocity or neutrally, so the filter "
        "took this one by default. "
      : "No 3-component array of the input is named as a velocity. ";
    text += what.find("momentum") != std::string::npos
      ? "Divide a momentum by the density first (for example with a Calculator: "
        "Momentum/Density; the PLOT3D reader computes Velocity as its function 200)."
      : "Compute or select the velocity.";
  }
  return text;
}

} // namespace flowvolumes
