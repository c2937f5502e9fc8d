// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeForEachDataSet.h
 * @brief Visit the datasets of the filter's input: the dataset itself, or
 * the leaves of a composite. Not wrapped.
 */
#ifndef FlowVolumeForEachDataSet_h
#define FlowVolumeForEachDataSet_h

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkSmartPointer.h>

namespace flowvolumes
{

/// Calls f(ds) on every dataset of input (a dataset, or the leaves of a
/// composite in traversal order).
template <typename F>
void ForEachDataSet(vtkDataObject* input, F&& f)
{
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        f(ds);
      }
    }
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    f(ds);
  }
}

} // namespace flowvolumes

#endif
