// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCellSolver.h
 * @brief Locating a point inside one VTK cell: its parametric coordinates,
 * interpolation weights and how far inside the cell it is. Private to the
 * module (used by the locator field).
 *
 * Linear cells: VTK's EvaluatePosition, the least weight (barycentric
 * coordinates) as the distance inside. Non-linear cells (quadratic,
 * Lagrange, Bezier), whose weights are negative inside the cell: Newton's
 * method on x(pc) = x, and the distance of pc to the faces of the reference
 * cell of the cell's family. Bezier tetrahedra are evaluated in closed form
 * (VTK 9.2's functions cost 4^order).
 */
#ifndef FlowVolumeCellSolver_h
#define FlowVolumeCellSolver_h

#include <vtkType.h>

#include <array>
#include <cstddef>
#include <map>
#include <vector>

class vtkCell;
class vtkDataSet;
class vtkGenericCell;

namespace flowvolumes
{
namespace datasetfield
{

/// Make w hold at least n values; its data.
inline double* Room(std::vector<double>& w, vtkIdType n)
{
  if (static_cast<vtkIdType>(w.size()) < n)
  {
    w.resize(static_cast<std::size_t>(n));
  }
  return w.data();
}

/// The reference-cell family of a non-linear cell type (CellSolver::Inside).
enum class Family
{
  Other,
  Tetra,
  Hexahedron,
  Wedge
};

/// The family of the non-linear 3D cell type; Other for any other type.
Family FamilyOf(int type);

/**
 * Locates a point x in one cell of a dataset (see the file's comment). One
 * solver per field holds the closed forms of its Bezier tetrahedra and the
 * squared distance from a cell still taken as inside it; the per-thread
 * state of Newton's method is a Scratch, kept in the field's cache. The
 * solver is read-only once built: any number of threads may use it.
 */
class CellSolver
{
public:
  /// Interpolation weights above Band: clearly inside (Newton's parametric
  /// coordinates are good to about 1e-6); within +-Band: on a face.
  static constexpr double Band = 1e-4;

  /// Per-thread state of Newton's method.
  struct Scratch
  {
    /// The weights of a trial step (at least the cell's point count).
    std::vector<double> Trial;
    /// The cell the inverse Jacobian of x(pc) was last computed for (at
    /// some pc of it); -1: none.
    vtkIdType JacobianCell = -1;
    double InverseJacobian[3][3];
  };

  /// The squared distance from a cell (a 2D cell's plane) still inside;
  /// default 0.
  void SetSquaredTolerance(double tolerance) { this->SquaredTolerance = tolerance; }
  double GetSquaredTolerance() const { return this->SquaredTolerance; }

  /// Build the closed forms of the Bezier tetrahedra of ds (one per point
  /// count), loading them into cell. Serial, before any sample.
  void AddBezierTables(vtkDataSet* ds, vtkGenericCell* cell);

  /// Locate x in cell (id: its id in the dataset, for the cached Jacobian):
  /// its parametric coordinates pc, weights w and how far inside it is (mw,
  /// as Inside()). Non-linear cells: Newton's method from the reference
  /// cell's centre (Solve); where it converges, x is in the cell iff mw >=
  /// -Band (a point further out is outside, not sampled by extrapolation);
  /// VTK's EvaluatePosition only where it does not converge (it costs
  /// hundreds of evaluations of a higher-order cell's functions). Linear
  /// cells: EvaluatePosition. False: x is not in it.
  bool Locate(Scratch& scratch, vtkCell* cell, vtkIdType id, const double x[3], double pc[3],
    double* w, double& mw) const;

  /// How far inside the cell x is (its parametric coordinates pc and
  /// interpolation weights w from EvaluatePosition): > Band clearly inside,
  /// within +-Band on a face. Linear cells: the least weight (barycentric
  /// coordinates). Non-linear cells, whose weights are negative inside the
  /// cell: pc is first polished by Newton's method (Solve, w recomputed),
  /// then the distance of pc to the faces of the reference cell of its
  /// family. id: the cell's id (for the cached Jacobian).
  double Inside(Scratch& scratch, vtkCell* cell, vtkIdType id, const double x[3], double pc[3],
    double* w) const;

  /// Newton's method on x(pc) = x from pc (EvaluatePosition of non-linear
  /// cells stops at about 1e-5 in pc; a previous sample's pc is closer
  /// still): the Jacobian is reused while the residual keeps falling by 4x
  /// per step (it is cached per cell, so a particle inside one cell often
  /// needs no new one), and recomputed otherwise; a step is kept only where
  /// it reduces the residual; it stops once the correction is below
  /// round-off or the residual cannot fall, and after MaxMaps evaluations of
  /// the cell's functions at most. pc and w: the best coordinates and their
  /// weights. True where x(pc) is within the tolerance of x.
  bool Solve(Scratch& scratch, vtkCell* cell, vtkIdType id, const double x[3], double pc[3],
    double* w) const;

  /// The reference-cell family of a cell that Inside() polishes; Other
  /// for linear cells and the types it does not know.
  static Family NonLinear(vtkCell* cell);

  /// The distance of pc to the faces of the reference cell of its family
  /// (negative outside).
  static double Distance(Family family, const double pc[3]);

private:
  /// Bernstein basis of a Bezier tetrahedron of one order: per point its
  /// exponents of the barycentric coordinates (Lambda order) and its
  /// multinomial coefficient.
  struct Bernstein
  {
    int Order = 0;
    int Lambda[4] = { 0, 1, 2, 3 }; // slot j of an index: barycentric Lambda[j]
    std::vector<std::array<int, 4>> Exponents;
    std::vector<double> Coefficients;
  };

  static double MinWeight(const double* w, vtkIdType n);

  /// A convex point set's weights are the barycentric coordinates of one
  /// tetrahedron of its triangulation, 0 for its other points (so the least
  /// weight is 0 everywhere): the least of the 4 that are not 0, or 0 where
  /// fewer are (x on a face of that tetrahedron: maybe on the cell's face).
  static double ConvexWeight(const double* w, vtkIdType n);

  /// The interpolation functions of cell at q. VTK 9.2's
  /// vtkBezierTetra::InterpolateFunctions recurses de Casteljau's algorithm
  /// over every path (4^order calls: about 1 ms at order 3, over 100 ms at
  /// order 6); a Bezier tetrahedron with a table (BuildBernstein) is
  /// evaluated here in closed form instead.
  void Functions(vtkCell* cell, const double q[3], double* w) const;

  static void EvalBernstein(const Bernstein& b, const double q[3], double* w);

  /// A table for the Bezier tetrahedra of cell's order, kept only where it
  /// gives VTK's functions (to 1e-10) at test points, whichever barycentric
  /// coordinate each slot of VTK's index is; none for rational cells
  /// (rational: the dataset has RationalWeights), the 15-point tetrahedron
  /// and orders above 30.
  void BuildBernstein(vtkCell* cell, bool rational);

  /// x(q) = sum of the cell's points weighted by its functions at q.
  void Map(vtkCell* cell, const double q[3], double* w, double out[3]) const;

  /// The inverse of the Jacobian of x(pc) at q by forward differences of the
  /// interpolation functions (VTK's InterpolateDerivs has no common layout
  /// across the higher-order types, and is wrong for some of them); xq =
  /// x(q), tmp: the cell's point count of doubles. False where singular.
  bool Jacobian(
    vtkCell* cell, const double q[3], const double xq[3], double* tmp, double inv[3][3]) const;

  double SquaredTolerance = 0.0;
  std::map<vtkIdType, Bernstein> Tables; ///< Bezier tetrahedra by point count
};

} // namespace datasetfield
} // namespace flowvolumes

#endif
