// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeBuilder.h
 * @brief The FlowVolumes core: advect a seed surface S0 into surfaces S_n and
 * fill the layers between them with conforming tetrahedra.
 *
 * Algorithm (Max, Becker, Crawfis 1993, with two changes said below):
 *
 *  1. S0 is a triangulated surface; each triangle is oriented so that its
 *     normal points along the flow at its centroid. Every vertex is a particle
 *     integrated in time, dx/dt = v(x), to exactly t_n = n dt.
 *  2. Layer n, between S_n and S_n+1: each triangle with its image is a prism,
 *     split into three tetrahedra. Edges are oriented by a global vertex order
 *     (vertex ids only grow), which has no cycles, so the diagonals chosen on a
 *     quadrilateral face agree between the two prisms that share it.
 *  3. Adaptive refinement on S_n+1: each edge carries a midpoint particle D
 *     advected with the vertices; an edge A-B splits when |B-A| exceeds the
 *     length limit or the angle between D-A and B-D exceeds the angle limit.
 *     The new vertex is D itself. Change 1: instead of leaving a hanging
 *     vertex on S_n+1 (the paper puts it at the straight midpoint), every
 *     tetrahedron of layer n and every triangle of S_n+1 holding the edge is
 *     bisected at D, edge by edge in one global order (longest first, ties by
 *     vertex ids). Bisecting all cells around an edge keeps the mesh
 *     conforming, and the common order makes the top faces of layer n equal
 *     to the triangles of S_n+1. With two split edges, longest-first cuts the
 *     quadrilateral along the median to the longer edge, the shorter
 *     diagonal. New edges get midpoints either by the paper's estimate
 *     (parabola along split edges, linear across triangles) or, change 2, by
 *     re-advecting their pre-image on S0 from t = 0 (exact, costs more).
 *  4. Vertices that leave the domain or meet a non-finite velocity stop at the
 *     crossing (see FlowVolumeIntegrator.h) and keep one output point; cells
 *     that collapse on them have zero volume and are dropped.
 */
#ifndef FlowVolumeBuilder_h
#define FlowVolumeBuilder_h

#include "FlowVolumeBuffer.h"
#include "FlowVolumeField.h"
#include "FlowVolumeIntegrator.h"
#include "FlowVolumeSeed.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace flowvolumes
{

/// How the surfaces S_n are refined (step 3 above).
struct RefinementOptions
{
  bool Enabled = true;
  /// Split edges longer than this (length units); <= 0: no length criterion.
  double MaximumEdgeLength = 0.0;
  /// Split edges whose advected midpoint bends more than this (degrees); <= 0: none.
  double MaximumAngle = 10.0;
  enum MidpointType
  {
    Estimate = 0, ///< the paper: parabola along split edges, linear across triangles
    Readvect = 1  ///< exact: integrate the pre-image on S0 from t = 0
  };
  MidpointType Midpoints = Estimate;
  /// Cap on the vertices of one surface S_n; refinement stops there.
  std::int64_t MaximumNumberOfVertices = 1000000;
};

/// What to build: the time step and number of surfaces, how to integrate and
/// refine, which arrays to compute.
struct BuilderOptions
{
  double TimeStep = DefaultTimeStep; ///< dt between surfaces (time units), > 0
  int NumberOfSteps = 10;            ///< layers (surfaces after S0), >= 1
  IntegratorOptions Integrator;
  RefinementOptions Refinement;
  bool ComputeDensityScale = true; ///< pre-image volumes and the cell array DensityScale
  bool ComputeVolume = true;      ///< store the per-tet volume array
  bool ComputeSeedPoints = false; ///< store each point's pre-image on S0
  /// Tets with |6 V| <= this times (longest edge)^3 are dropped as degenerate.
  double DegenerateVolumeTolerance = 1e-12;
  /// Write the connectivity as 32-bit ids (Connectivity32) instead of 64-bit.
  /// The caller must make sure the points stay below 2^31: Run fails
  /// otherwise.
  bool Use32BitIds = false;
};

/// Counts of everything that happened (all failure modes included).
struct BuilderCounters
{
  IntegratorCounters Integration;
  std::int64_t Splits = 0;
  std::int64_t SplitsRefusedByCap = 0;
  int CapReachedAtStep = -1;
  std::int64_t VerticesLeftDomain = 0;
  std::int64_t VerticesInvalidVelocity = 0;
  std::int64_t VerticesStalled = 0;
  std::int64_t DroppedTets = 0;
  std::int64_t InvertedTets = 0;
  std::int64_t DegenerateSeedTriangles = 0;
  std::int64_t SeedVerticesOutside = 0;
  std::int64_t FrozenVertices() const
  {
    return this->VerticesLeftDomain + this->VerticesInvalidVelocity + this->VerticesStalled;
  }
};

/// The flow volume: points with arrays, tetrahedra with arrays.
struct BuilderOutput
{
  Buffer<double> Points;               ///< xyz
  Buffer<double> PointTime;            ///< time of the point (n dt unless stopped earlier)
  Buffer<int> PointStep;               ///< index n of the surface S_n
  Buffer<unsigned char> PointState;    ///< ParticleState of the point
  Buffer<double> SeedPoints;           ///< xyz pre-image on S0 (ComputeSeedPoints)
  Buffer<std::int64_t> Connectivity;   ///< 4 point ids per tet (64-bit ids)
  Buffer<std::int32_t> Connectivity32; ///< 4 point ids per tet (Use32BitIds)
  Buffer<int> CellStep;                ///< layer index n
  Buffer<double> Volume;               ///< |volume| (ComputeVolume)
  Buffer<double> DensityScale;         ///< pre-image volume / volume (ComputeDensityScale)
  /// The surface S0 the flow volume grew from: the seed's usable triangles
  /// (checked, each turned along the flow) after the refinement of S0. Its
  /// points are the flow volume's first points, in their order (point i of
  /// Seed is output point i); its triangles are in those ids.
  SeedSurface Seed;
  BuilderCounters Counters;

  std::int64_t GetNumberOfPoints() const { return static_cast<std::int64_t>(this->PointTime.size()); }
  std::int64_t GetNumberOfTets() const { return static_cast<std::int64_t>(this->CellStep.size()); }
};

/// Why Builder::Run refuses options (TimeStep not finite and above 0,
/// NumberOfSteps below 1), in the words of the filter's properties; the empty
/// string when it takes them.
FLOWVOLUMESFILTERS_EXPORT std::string CheckBuilderOptions(const BuilderOptions& options);

/// The flow-volume builder (the algorithm above).
class FLOWVOLUMESFILTERS_EXPORT Builder
{
public:
  enum Result
  {
    Success = 0,
    Aborted = 1,
    Failure = 2
  };

  /// progress(fraction) is called after each layer; return false to abort.
  using ProgressFunction = std::function<bool(double)>;

  /// Build the flow volume of seed in field. On Failure, Message says why and
  /// out holds nothing; on Success Message may carry warnings (one per line).
  static Result Run(const Field& field, const SeedSurface& seed, const BuilderOptions& options,
    BuilderOutput& out, std::string& message, const ProgressFunction& progress = nullptr);
};

} // namespace flowvolumes

#endif
