// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFaceTable.h
 * @brief The cells of a vtkUnstructuredGrid of linear 3D cells read in place
 * (MeshView) and the table of their face neighbours (FaceTable), for the
 * field that walks from cell to cell (FlowVolumeUnstructuredField). Private
 * to the module.
 *
 * The table also decides whether a walk may answer at all: the walk takes
 * a cell that a point lies clearly inside as the answer, which is the
 * locator field's answer only where no other cell holds that point. So the
 * table refuses (and the locator field alone answers) a grid with a face
 * shared by more than two cells, a fold (two cells on one side of the face
 * they share), or more than MaxParts parts that are not face-connected;
 * where parts' boxes overlap, a sample in another part's box is left to the
 * locator field (OtherPartHolds).
 */
#ifndef FlowVolumeFaceTable_h
#define FlowVolumeFaceTable_h

#include <vtkType.h>

#include <cstddef>
#include <string>
#include <vector>

class vtkUnstructuredGrid;

namespace flowvolumes
{
namespace datasetfield
{

/// The faces of a cell type the walk knows (tetrahedron, hexahedron, wedge,
/// pyramid, voxel), as local point indices, in the order the walk names
/// them (see FlowVolumeUnstructuredField.cxx).
struct WalkCellType
{
  int Points;
  int Faces;
  int FaceSize[6];
  int Face[6][4];
};

/// The faces in the walk's order (FlowVolumeUnstructuredField.cxx): a
/// tetrahedron's face k is the one opposite its point k (the point whose
/// weight is least leaves through it); the others by the parametric
/// coordinate that vanishes on them: hexahedron and voxel r = 0, r = 1,
/// s = 0, s = 1, t = 0, t = 1; wedge r = 0, s = 0, r + s = 1, t = 0, t = 1;
/// pyramid r = 0, r = 1, s = 0, s = 1, t = 0. Quadrilaterals go round.
namespace walktypes
{
inline constexpr WalkCellType Tetra = { 4, 4, { 3, 3, 3, 3 },
  { { 1, 2, 3, -1 }, { 0, 2, 3, -1 }, { 0, 1, 3, -1 }, { 0, 1, 2, -1 } } };
inline constexpr WalkCellType Voxel = { 8, 6, { 4, 4, 4, 4, 4, 4 },
  { { 0, 2, 6, 4 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 0, 1, 3, 2 },
    { 4, 5, 7, 6 } } };
inline constexpr WalkCellType Hexahedron = { 8, 6, { 4, 4, 4, 4, 4, 4 },
  { { 0, 3, 7, 4 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 2, 6, 7 }, { 0, 1, 2, 3 },
    { 4, 5, 6, 7 } } };
inline constexpr WalkCellType Wedge = { 6, 5, { 4, 4, 4, 3, 3 },
  { { 0, 2, 5, 3 }, { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 0, 1, 2, -1 }, { 3, 4, 5, -1 } } };
inline constexpr WalkCellType Pyramid = { 5, 5, { 3, 3, 3, 3, 4 },
  { { 0, 3, 4, -1 }, { 1, 2, 4, -1 }, { 0, 1, 4, -1 }, { 2, 3, 4, -1 }, { 0, 1, 2, 3 } } };
} // namespace walktypes

/// The walk's description of a VTK cell type (VTK_TETRA 10, VTK_VOXEL 11,
/// VTK_HEXAHEDRON 12, VTK_WEDGE 13, VTK_PYRAMID 14); nullptr for any other
/// type.
inline const WalkCellType* WalkType(int vtkType)
{
  static constexpr const WalkCellType* types[5] = { &walktypes::Tetra, &walktypes::Voxel,
    &walktypes::Hexahedron, &walktypes::Wedge, &walktypes::Pyramid };
  return vtkType >= 10 && vtkType <= 14 ? types[vtkType - 10] : nullptr;
}

/// The cells, points and types of a vtkUnstructuredGrid, read in place
/// (32- or 64-bit connectivity, float or double points; other point arrays
/// are copied to double once).
class MeshView
{
public:
  void Read(vtkUnstructuredGrid* ug);

  long long Cells() const { return this->NumberOfCells; }
  long long Points() const { return this->NumberOfPoints; }
  int Type(long long cell) const { return this->Types[cell]; }
  /// Point k of cell.
  long long PointId(long long cell, int k) const
  {
    return this->O64 ? this->C64[this->O64[cell] + k] : this->C32[this->O32[cell] + k];
  }
  /// The coordinates of point id, as VTK hands them to a cell (double).
  void Point(long long id, double p[3]) const
  {
    if (this->PF)
    {
      p[0] = static_cast<double>(this->PF[3 * id]);
      p[1] = static_cast<double>(this->PF[3 * id + 1]);
      p[2] = static_cast<double>(this->PF[3 * id + 2]);
      return;
    }
    p[0] = this->PD[3 * id];
    p[1] = this->PD[3 * id + 1];
    p[2] = this->PD[3 * id + 2];
  }

private:
  const vtkTypeInt64* O64 = nullptr;
  const vtkTypeInt64* C64 = nullptr;
  const vtkTypeInt32* O32 = nullptr;
  const vtkTypeInt32* C32 = nullptr;
  const float* PF = nullptr;
  const double* PD = nullptr;
  std::vector<double> Copy; ///< the points as doubles, where not read in place
  const unsigned char* Types = nullptr;
  long long NumberOfCells = 0;
  long long NumberOfPoints = 0;
};

/**
 * The face neighbours of every cell of a mesh whose cells are all of a
 * WalkType: Neighbour(cell, face) is the one other cell with the same
 * points on that face, -1 where there is none (a boundary face, a face
 * that does not match its neighbour's, a face with a repeated point).
 * Built once, in parallel over the cells; read-only after.
 */
class FaceTable
{
public:
  /// Parts (face-connected sets of cells) above which the table refuses.
  static constexpr int MaxParts = 64;

  /// Build the table of mesh; false with why where the walk must not
  /// answer (see the file's comment). keepRows: keep the cells of each
  /// point (CellsOf).
  bool Build(const MeshView& mesh, std::string& why, bool keepRows = false);

  /// The cells that hold point (Build with keepRows): [begin, end), in
  /// increasing order, a cell that repeats the point once per repeat.
  void CellsOf(long long point, const int*& begin, const int*& end) const
  {
    begin = this->Incident.data() + this->Start[point];
    end = this->Incident.data() + this->Start[point + 1];
  }

  int Neighbour(long long cell, int face) const { return this->Neighbours[6 * cell + face]; }

  /// True where x lies in the box of a part other than cell's that
  /// overlaps cell's part's box (the locator field decides there).
  bool OtherPartHolds(long long cell, const double x[3]) const
  {
    return !this->Part.empty() && this->InOtherPart(cell, x);
  }

  /// Bytes held by the table.
  std::size_t Bytes() const;

private:
  bool InOtherPart(long long cell, const double x[3]) const;

  /// The parts (union of face neighbours) and their overlapping boxes.
  bool FindParts(const MeshView& mesh, std::string& why);

  std::vector<int> Neighbours; ///< 6 per cell
  std::vector<int> Start;      ///< kept rows (keepRows): per point, its first entry in Incident
  std::vector<int> Incident;
  std::vector<int> Part; ///< per cell; empty: one part
  /// Per part: the parts whose boxes overlap its box (theirs, 6 doubles each).
  std::vector<std::vector<int>> Overlapping;
  std::vector<double> PartBoxes;
};

} // namespace datasetfield
} // namespace flowvolumes

#endif
