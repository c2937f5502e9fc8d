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
 *  5. A prism with an inverted tet folds over; with
 *     BuilderOptions::DropFoldedPrisms (the default) it is left out whole,
 *     counted. Where a seed straddles a stagnation line its surface wraps
 *     the obstacle and comes to lie almost along the flow, and straight
 *     prisms fold at any time step (docs/stability.md, "Folds").
 */
#ifndef FlowVolumeBuilder_h
#define FlowVolumeBuilder_h

#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeField.h"
#include "FlowVolumeSeed.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <functional>
#include <memory>
#include <string>

namespace flowvolumes
{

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

  /// progress(fraction) is called after each layer and between the advection
  /// rounds within one; return false to abort.
  using ProgressFunction = std::function<bool(double)>;

  /// Build the flow volume of seed in field. On Failure, Message says why and
  /// out holds nothing; on Success Message may carry warnings (one per line).
  static Result Run(const Field& field, const SeedSurface& seed, const BuilderOptions& options,
    BuilderOutput& out, std::string& message, const ProgressFunction& progress = nullptr);
};

/**
 * @class BuildSession
 * @brief A build that stops and goes on: Start, RunUntil(time) each time the
 * field reaches further in time, Finish. Builder::Run is Start,
 * RunUntil(+inf), Finish, with the same arithmetic.
 *
 * RunUntil(T) builds every layer whose top surface S_n+1 (at t0 + (n+1) dt)
 * is at most T and carries every live particle to T, so the field must
 * answer on [GetTime(), T] only; the layer in progress is finished by a
 * later call. A time series walked step by step (the filter's path volume)
 * calls it once per time step with BuilderOptions::Windowed set. field,
 * out and the session outlive every call; options and progress are copied.
 * On Failure or Aborted out keeps only its counters and the session is
 * over (Failure: message says why).
 */
class FLOWVOLUMESFILTERS_EXPORT BuildSession
{
public:
  BuildSession(const Field& field, const BuilderOptions& options, BuilderOutput& out,
    const Builder::ProgressFunction& progress = nullptr);
  ~BuildSession();

  /// Check the options and make S0 (its points are written).
  Builder::Result Start(const SeedSurface& seed, std::string& message);
  /// The layers up to time, and the particles carried to time (above).
  Builder::Result RunUntil(double time, std::string& message);
  /// No layer left: all built, the front stopped, the budget reached, or failed.
  bool IsDone() const;
  /// Layers built so far; the time the live particles stand at.
  int GetLayersDone() const;
  double GetTime() const;
  /// Count the stopped vertices; the warnings of the run into message (as
  /// Builder::Run's). The output then stays as it is.
  Builder::Result Finish(std::string& message);

private:
  struct Internals;
  const Field& Field_;
  BuilderOutput& Out;
  std::unique_ptr<Internals> P;

  BuildSession(const BuildSession&) = delete;
  void operator=(const BuildSession&) = delete;
};

} // namespace flowvolumes

#endif
