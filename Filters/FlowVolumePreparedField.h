// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumePreparedField.h
 * @brief The filter's input as a vector field, prepared once and kept
 * between runs.
 *
 * Preparing a field is the costly part of a run on a large input (cell
 * validation, locators, array views: MakeDataSetField), so the sampler is
 * kept and rebuilt only when the input, its modification time, the array
 * selection or UseAnalyticField changes: moving the seed costs only the
 * advection. The blanked cells and points of the input are counted once per
 * field, too; the warnings about the input are said at every run
 * (WarnAboutInput).
 *
 * Not to be confused with flowvolumes::FieldCache (FlowVolumeField.h), the
 * per-thread cache of a sampler. Not wrapped.
 */
#ifndef FlowVolumePreparedField_h
#define FlowVolumePreparedField_h

#include "FlowVolumeDataSetField.h" // for ArraySelector, DataSetFieldInfo
#include "FlowVolumeSlab.h"         // for SlabInfo

#include <vtkType.h> // for vtkMTimeType, vtkIdType

#include <memory>
#include <string>

class vtkDataObject;
class vtkInformation;
class vtkObject;

namespace flowvolumes
{

/**
 * @class PreparedField
 * @brief The sampler of this rank's piece of the filter's input (or of the
 * closed form an analytic source carries), kept while nothing it depends on
 * changes.
 */
class PreparedField
{
public:
  /**
   * Make the field of input, or keep the one made before when input, its
   * modification time, the selection's and analytic are the same.
   * select picks a leaf's vector array (the filter's array to process);
   * arrayInformation is the filter's input array information (its
   * modification time is the selection's; its array name goes into the
   * message that none was found); analytic: evaluate the closed form of a
   * vtkAnalyticFlowSource output instead of its samples. hasPiece: whether
   * input has a dataset with points and cells (a piece without cells has no
   * field here: another rank may hold it, and that is no error).
   * slabThickness > 0: a planar input is sampled as the slab of that
   * thickness (FlowVolumeSlab.h). Returns an error ("Cannot use the input as
   * a vector field: ..."; for a field without thickness, with what to do
   * instead), "" when none.
   */
  std::string Prepare(vtkDataObject* input, const ArraySelector& select,
    vtkInformation* arrayInformation, bool analytic, bool& hasPiece, double slabThickness = 0.0);

  /// What SlabThickness did for the field made last.
  const SlabInfo& GetSlab() const { return this->Slab; }

  /// The sampler of this rank's piece; nullptr when it has none.
  Field* GetField() const { return this->Sampler.get(); }

  /// Counts and names of this rank's piece (array, blocks, non-finite vectors).
  const DataSetFieldInfo& GetInfo() const { return this->Info; }

  /**
   * The warnings about the input, said by filter: a time-varying input
   * taken as steady (once per input and number of time steps; inInfo is the
   * input's pipeline information), blocks without thickness and overlapping
   * blocks that disagree (info: of the whole field), blanked cells and
   * points (of this rank's piece, said on every rank), a SlabThickness that
   * is ignored (the field is 3D). speak: whether this
   * rank says the warnings about the whole run.
   */
  void WarnAboutInput(vtkObject* filter, vtkInformation* inInfo, vtkDataObject* input,
    const DataSetFieldInfo& info, bool speak);

private:
  std::unique_ptr<Field> Sampler;
  DataSetFieldInfo Info;
  vtkDataObject* Input = nullptr; ///< the input Sampler was made of
  vtkMTimeType InputTime = 0;     ///< its modification time then
  vtkMTimeType SelectionTime = 0; ///< the array selection's (the filter's input array information)
  bool Analytic = false;          ///< made of the closed form
  double SlabThickness = 0.0;     ///< the slab thickness it was made with
  SlabInfo Slab;                  ///< what the slab did
  vtkSmartPointer<vtkDataObject> SlabInput; ///< the slab Sampler samples (when used)
  int WarnedTimes = 0;                      ///< time steps last warned about
  vtkDataObject* WarnedInput = nullptr;     ///< the input last warned about
  /// Blanked cells whose vectors are used (HIDDENCELL where blanked cells
  /// are not skipped) and blanked points: counted once per field.
  vtkIdType HiddenCells = 0;
  vtkIdType HiddenPoints = 0;
};

} // namespace flowvolumes

#endif
