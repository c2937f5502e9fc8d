// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeInputChecks
 * @brief The checks vtkFlowVolumeMapper makes of an input as a whole before
 * it prepares an upload, and the messages it reports for them. No OpenGL.
 *
 * Each check returns the message the mapper reports (as an error or a
 * warning; see vtkFlowVolumeMapper::Report), or an empty string when the
 * input passes. The cell-by-cell validation is vtkFlowVolumeTetMesh's.
 */
#ifndef vtkFlowVolumeInputChecks_h
#define vtkFlowVolumeInputChecks_h

#include <vtkType.h> // for vtkIdType

#include <string> // for std::string

class vtkDataArray;
class vtkFlowVolumeHostBudget;
class vtkUnstructuredGridBase;

class vtkFlowVolumeInputChecks
{
public:
  /**
   * Why a non-empty input cannot be drawn at all: its cell types array is
   * shorter than its cells, or it has too many points for 32-bit indices.
   */
  static std::string IndexProblem(vtkUnstructuredGridBase* input);

  /**
   * Why `cells` tetrahedra do not fit a texture buffer of `limit` texels (4
   * plane texels per tet, up to 4 jump faces per tet, 4 faces per tet
   * numbered in 31 bits); limit 0: none but the 31 bits.
   */
  static std::string TexelProblem(vtkIdType cells, vtkIdType limit);

  /**
   * The cell array (or with `points` the point array) `name` of input that
   * property (Compressible, Puffs, Growth) uses, or nullptr, with `problem`
   * saying why and that `fallback` applies, when it is missing or has fewer
   * values than cells (points).
   */
  static vtkDataArray* InputArray(vtkUnstructuredGridBase* input, bool points, const char* name,
    const char* property, const char* fallback, std::string& problem);

  /**
   * The message when no tet is left to draw: `invalid` (the invalid cells'
   * message, or "") and the number of degenerate tets dropped.
   */
  static std::string NothingToDraw(const std::string& invalid, vtkIdType degenerate);

  /**
   * The bounds of the input's finite points (min > max when it has none):
   * a NaN or Inf point would make a prop's bounds useless.
   */
  static void FiniteBounds(vtkUnstructuredGridBase* input, double bounds[6]);

  /**
   * The error when preparing `cells` cells ran out of host memory (`what`:
   * the exception's text): the failed request and the bytes held (budget),
   * the estimate of the whole upload, and MaximumHostBytes when set (> 0).
   */
  static std::string OutOfHostMemory(vtkIdType cells, const char* what,
    const vtkFlowVolumeHostBudget& budget, vtkIdType estimate, vtkIdType maximumHostBytes);
};

#endif
