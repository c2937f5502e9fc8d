// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeTetMesh
 * @brief The CPU side of one vtkFlowVolumeMapper upload: the input's
 * validation, its oriented tetrahedra, the face pairing, and the host
 * buffers the GPU buffers are filled from. No OpenGL.
 *
 * As VTK keeps the projected-tetrahedra CPU helpers in the GL-free
 * vtkProjectedTetrahedraMapper, this class holds everything the mapper
 * prepares on the host, so it can be tested without a GL context. One
 * object serves one upload, in this order:
 *
 *  1. Validate(): the one pass over every point (finite; bounds) and every
 *     cell (VTK_TETRA, 4 point ids in range, finite points, and the density
 *     scale and layer index when given); InvalidCellsMessage() names the
 *     causes, CenterPoints() the float-range problem.
 *  2. Orient(): the drawable tets, positively oriented, degenerate ones
 *     dropped; kept as their 4 vertex ids (LinearAlpha, ExpTexture) or as
 *     their 4 faces (Exact: paired by sorting in JumpFaces()).
 *  3. The host buffers, one at a time (each freed by the caller through
 *     GetBudget() once uploaded): ShiftedPoints(), FaceIndices(),
 *     FacePlanes(), JumpFaces(), CellValues().
 *
 * Every host allocation goes through the budget (vtkFlowVolumeHostBudget):
 * beyond its limit it throws std::bad_alloc, as a failed allocation does.
 * Points are taken relative to the centre of the finite points' bounds
 * (GetShift()) and stored as floats.
 */
#ifndef vtkFlowVolumeTetMesh_h
#define vtkFlowVolumeTetMesh_h

#include "FlowVolumesRenderingModule.h" // for export macro
#include "vtkFlowVolumeHostBudget.h"    // for the budget member

#include <vtkType.h> // for vtkIdType

#include <vtkDataArray.h> // for the time of a point

#include <array>   // for std::array
#include <cmath>   // for std::abs
#include <cstddef> // for std::size_t
#include <string>  // for std::string
#include <vector>  // for std::vector

class vtkDataArray;
class vtkUnstructuredGridBase;

class FLOWVOLUMESRENDERING_EXPORT vtkFlowVolumeTetMesh
{
public:
  /**
   * What the validation pass found: the counts of cells not drawn, per
   * cause; Skip and BadPoints exist only when needed.
   */
  struct Validation
  {
    vtkIdType Cells = 0, Points = 0;
    vtkIdType NotTet = 0, BadSize = 0, BadId = 0, BadPoint = 0, BadDensity = 0, BadStep = 0;
    vtkIdType BadTime = 0; ///< using a point whose release time is not finite
    vtkIdType NonFinitePoints = 0;
    std::vector<bool> BadPoints; ///< per point, when NonFinitePoints > 0
    std::vector<bool> Skip;      ///< per cell, when Invalid() > 0
    /// The finite points' bounds (empty: min > max).
    double Bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    /// The largest density scale of the valid cells (0 without density).
    double MaximumDensityScale = 0.0;
    /// The number of cells not drawn.
    vtkIdType Invalid() const
    {
      return this->NotTet + this->BadSize + this->BadId + this->BadPoint + this->BadDensity +
        this->BadStep + this->BadTime;
    }
  };

  /**
   * A mesh of `input`; `density` (the density scale per cell) and `step` (a layer
   * index per cell) may be null, and must have a value per cell otherwise.
   * `hostLimit`: the budget's limit in bytes (0: none). Allocates nothing.
   */
  vtkFlowVolumeTetMesh(
    vtkUnstructuredGridBase* input, vtkDataArray* density, vtkDataArray* step, vtkIdType hostLimit);

  /**
   * The point array of release times (vtkFlowVolumeFilter's "Time") for
   * growing smoke, before Validate(); nullptr (the default): none. It must
   * have a value per point. Cells using a point whose time is not finite
   * are not drawn (BadTime).
   */
  void SetTime(vtkDataArray* time) { this->Time = time; }

  /// The host allocations so far (limit, bytes held, peak, request under way).
  vtkFlowVolumeHostBudget& GetBudget() { return this->Budget; }

  /// The validation pass (step 1). Throws std::bad_alloc beyond the budget.
  void Validate();
  /// What Validate() found.
  const Validation& GetValidation() const { return this->Checked; }

  /**
   * "a of b cells are not drawn: ..." naming each cause Validate() found
   * (with the arrays' names), or "" when every cell is valid.
   */
  std::string InvalidCellsMessage(const char* densityName, const char* stepName) const;

  /**
   * Sets the shift (the centre of the finite points' bounds, per axis; 0
   * without finite points). Returns "" or, when the points span more than
   * the float range along an axis, the error saying so.
   */
  std::string CenterPoints();
  /// The shift subtracted from every point (see CenterPoints()).
  const double* GetShift() const { return this->Shift; }

  /**
   * The largest density scale (1 without density or when every scale is 0):
   * CellValues() holds the scales over it, and tau is multiplied by it.
   */
  double GetMaximumDensityScale() const;

  /**
   * Step 2: the drawable tets, oriented. `faces`: keep their 4 outward faces
   * (Exact) instead of their vertex ids, and with `vertices` the ids too
   * (Exact with growth: the growth fronts are drawn per tet); `cells`: keep
   * the input cell of each (for CellValues()). Returns the number of
   * degenerate tets dropped.
   */
  vtkIdType Orient(bool faces, bool cells, bool vertices = false);
  /// The number of tets Orient() kept.
  vtkIdType GetNumberOfTets() const { return this->Tets; }
  /// The 4 oriented vertex ids of each tet (Orient() without faces).
  const std::vector<unsigned int>& GetTetVertices() const { return this->Vertices; }

  /// Every point as 3 floats, relative to the shift.
  void ShiftedPoints(std::vector<float>& points);
  /// Per tet its 4 outward faces (3 ids each), in the order the shaders read them.
  void FaceIndices(std::vector<unsigned int>& faces);
  /// Per tet its 4 outward face planes (unit normal, offset), as FaceIndices().
  void FacePlanes(std::vector<float>& planes);

  /**
   * The faces where tau can jump (after Orient() with faces): the boundary
   * faces and the folds, or every face when `everyFace` (tau varies per
   * tet). `vertices`: 3 shifted vertices per face, wound outward from its
   * first tet; `tets`: per face its first tet and the second (tet + 1,
   * negative for a fold, 0 on the boundary); `times` (growth; may be null):
   * the absolute release time of each of those vertices. Frees the faces.
   * Returns the number of faces (the buffers hold one zero face when it is 0).
   */
  vtkIdType JumpFaces(bool everyFace, std::vector<float>& vertices, std::vector<float>& tets,
    std::vector<float>* times = nullptr);

  /// The absolute release time |Time| of every point (0 without a time array).
  void PointTimes(std::vector<float>& times);

  /**
   * Per tet (after Orient() with cells) its density scale over GetMaximumDensityScale()
   * (1 without density) and its layer index (0 without step).
   */
  void CellValues(std::vector<float>& values);
  /**
   * Per tet (after Orient() with vertex ids) the linear function of model
   * position (shifted) that interpolates the absolute release times |Time|
   * of its 4 vertices, as 4 floats: gradient g, offset c (time = g . x + c),
   * computed in double. All zero without a time array (every vertex at 0).
   * (LinearAlpha and ExpTexture; Exact draws from the vertices' own times.)
   */
  void TimePlanes(std::vector<float>& planes);

  /// The number of tets CellValues() gives values for.
  vtkIdType GetNumberOfCellValues() const { return static_cast<vtkIdType>(this->CellOf.size()); }

  /**
   * Upper bound of the host bytes held at once while uploading `tets` cells
   * over `points` points (see vtkFlowVolumeMapper::EstimateHostBytes): Exact
   * (`exact`), ExpTexture (`expTexture`) or LinearAlpha (neither), with cell
   * data or not, with growing smoke or not.
   */
  static vtkIdType EstimateHostBytes(vtkIdType points, vtkIdType tets, bool exact, bool expTexture,
    bool cellData, bool growth = false);

private:
  /**
   * One face of one tet, for pairing faces by sorting: its sorted point ids,
   * and tet * 4 + face with, in the top bit, whether sorting the face's
   * outward winding took an odd permutation (two tets whose windings have
   * the same parity have the same outward normal: a fold). 16 bytes.
   */
  struct FaceRef
  {
    std::array<unsigned int, 3> Key;
    unsigned int TetFace;
    unsigned int Tet() const { return (this->TetFace & 0x7fffffffU) >> 2; }
    int Face() const { return static_cast<int>(this->TetFace & 3U); }
    bool Odd() const { return (this->TetFace >> 31) != 0; }
  };
  void AddFaces(const unsigned int v[4]);
  double TimeOf(vtkIdType point) const
  {
    return this->Time ? std::abs(this->Time->GetComponent(point, 0)) : 0.0;
  }

  vtkUnstructuredGridBase* Input;
  vtkDataArray* Density;
  vtkDataArray* Step;
  vtkDataArray* Time = nullptr;
  vtkFlowVolumeHostBudget Budget;
  Validation Checked;
  double Shift[3] = { 0.0, 0.0, 0.0 };
  vtkIdType Tets = 0;
  std::vector<FaceRef> Faces;         // Orient() with faces: 4 per tet
  std::vector<unsigned int> Vertices; // Orient() without faces (or with vertices): 4 per tet
  std::vector<unsigned int> CellOf;   // Orient() with cells: the input cell of each tet
};

#endif
