// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeStreak.h
 * @brief Streak volumes: the seed releases smoke continuously (Becker, Max
 * and Lane 1995, "Unsteady Flow Volumes"), and the flow volume at a view
 * time T is the smoke released before T, carried to T.
 *
 * Releases. The seed S is released at t_j = t0 + j dt (t0 =
 * BuilderOptions::StartTime, dt = TimeStep): release j is a surface of
 * particles that start on S at t_j. At view time T the surfaces are, from
 * the youngest: the seed itself at T (age 0, StepIndex 0), then the
 * releases t_j <= T carried to T, youngest first (StepIndex 1, 2, ...),
 * each of age T - t_j, as long as the age is at most NumberOfSteps dt.
 * Between consecutive surfaces lies a layer of prisms, three tets each.
 * When T is a release time (to 1e-9 dt) the seed at T is release j itself,
 * and every layer is a full one; otherwise the youngest layer (from the
 * seed at T to the last release) is partial, of age T - t_j < dt. So a
 * streak volume has NumberOfSteps layers once T >= t0 + NumberOfSteps dt;
 * in a steady field it is then the flow volume of the same seed
 * (FlowVolumeBuilder.h), surface n of age n dt.
 *
 * State and cost. The state is kept at the last release time t_g <= T
 * (GetStateTime): every particle of every release. AdvanceTo(T) goes from
 * release to release (advance every live particle to the next release time,
 * threaded; release the seed there; drop the release older than
 * NumberOfSteps dt; refine), then carries copies of the vertices from t_g
 * to T for the view. The work of a frame is therefore O(particles) (the
 * releases crossed, and at most dt of the vertices for the view), flat as
 * the animation runs; and the state depends only on the releases, not on
 * the view times: AdvanceTo(T1) then AdvanceTo(T2) gives bit for bit what
 * AdvanceTo(T2) gives from the start.
 *
 * Refinement and conformity. All surfaces share one triangulation of the
 * seed (the parameter domain): vertex v of every surface is the particle
 * released at the seed point P_v. The seed is first refined to the length
 * limit as the builder does (Front::RefineSeed). Each edge carries a
 * midpoint particle in every surface; at each release an edge is split
 * where, in ANY surface, it is longer than MaximumEdgeLength or bends more
 * than MaximumAngle at its midpoint, and it is split in all surfaces
 * (longest first, ties by vertex ids; under MaximumNumberOfVertices and a
 * triangle count that keeps NumberOfSteps layers under
 * MaximumNumberOfTets, the splits refused counted). The new vertex is the
 * edge's midpoint particle in each surface; the new edges' midpoints are
 * integrated from their release point and time (history = true, exact), or
 * estimated from their neighbours (history = false: a parabola through the
 * split edge's ends and its midpoint along the halves, the straight middle
 * across, as Front does; their images at release + dt alike), counted
 * (StreakCounters). The prisms are split by the global vertex order, the
 * same in every layer, so the tets are conforming by construction: the top
 * face of layer k is the bottom face of layer k+1, and two prisms sharing
 * a quadrilateral choose the same diagonal.
 *
 * Arrays (Write), as the builder's: point Time = the age of the point,
 * p.T - t_j (T - t_j unless it stopped earlier); point StepIndex = k, its
 * surface counted from the seed at T; VertexState; SeedPoints = the release
 * point P_v; cell StepIndex = k of the layer's younger surface; Volume =
 * |volume|; DensityScale = |volume of the tet when its layer was complete|
 * / |volume now|, where the younger surface of a full layer, released at
 * t_j, was at P and the older one at its image at age dt (each tet's own
 * history: the density a compressible flow gives the smoke); 1 in the
 * partial layer, which has not been complete yet.
 *
 * Stopped particles (left the field, non-finite velocity, sub-step cap)
 * stay where they stopped, with their state, as in the builder; a prism
 * whose six vertices all stopped is left out (counted in DroppedTets), and
 * the flat and degenerate tets are dropped as the builder drops them. The
 * prisms that fold over (an inverted tet) are left out whole with
 * DropFoldedPrisms. MaximumNumberOfTets ends the output after the layer
 * that reaches it (TetBudgetReachedAtStep: the layers written).
 *
 * Unresolved smoke. When a split the criteria ask for is refused (the
 * vertex cap or the tet budget), the surfaces that asked for it are not
 * resolved: their edges grow without bound in a stretching flow, and their
 * layers would span the domain. Each refinement pass marks the surfaces
 * older than the fresh release that ask for a refused split (the fresh
 * release is the seed as refined and is never marked); Write leaves out the
 * youngest marked surface and every older one, with their layers: the
 * smoke ends in age where it can no longer be resolved (GetTruncation: the
 * layers left out and the age where it ends; warned with the remedy). The
 * mark is a function of the state alone, which is not changed: the
 * particles of the left-out surfaces are still carried, so incremental and
 * from-scratch runs stay bit for bit alike, and the layers come back at a
 * later frame where no refused split is asked for (the marked surfaces
 * aged out, or the flow contracted them). A view between releases uses the
 * marks of the last release.
 *
 * The field. With history = true the field answers on [t0, T]; with
 * history = false only on [GetStateTime(), T] (t0 at the first call): the
 * advance never looks back further than the last release.
 */
#ifndef FlowVolumeStreak_h
#define FlowVolumeStreak_h

#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeField.h"
#include "FlowVolumeSeed.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <cstdint>
#include <memory>
#include <string>

namespace flowvolumes
{

/// What a streak volume did beyond the builder's counters.
struct StreakCounters
{
  std::int64_t Releases = 0;           ///< surfaces released so far
  std::int64_t DroppedReleases = 0;    ///< surfaces dropped as older than NumberOfSteps dt
  std::int64_t ExactParticles = 0;     ///< new particles integrated from their release (history)
  std::int64_t EstimatedParticles = 0; ///< new particles estimated from their neighbours
  std::int64_t SplitsRefusedByTetBudget = 0; ///< splits left out to keep under MaximumNumberOfTets
  std::int64_t GridSteps = 0;                ///< release intervals advanced
  std::int64_t AdvancedParticles = 0; ///< particles advanced over a release interval (summed)
  std::int64_t ViewParticles = 0; ///< vertex copies carried from the last release to a view time
};

/// Where Write ended the streak volume because it is not resolved: a
/// surface asked for a split that a budget refused (the algorithm above).
struct StreakTruncation
{
  int LayersLeftOut = 0;    ///< layers (and their older surfaces) left out; 0: none
  double EndAge = -1.0;     ///< the age of the oldest surface written (-1: none left out)
  double AgeLeftOut = -1.0; ///< the age of the oldest surface left out (-1: none)
};

/**
 * @class StreakVolume
 * @brief The streak volume of a seed, carried forward in time (the
 * algorithm above).
 */
class FLOWVOLUMESFILTERS_EXPORT StreakVolume
{
public:
  /// The seed and the options: t0 = StartTime, dt = TimeStep (the release
  /// interval), NumberOfSteps = the layers kept. Nothing is computed yet.
  StreakVolume(const SeedSurface& seed, const BuilderOptions& options);
  ~StreakVolume();
  StreakVolume(const StreakVolume&) = delete;
  StreakVolume& operator=(const StreakVolume&) = delete;

  /// Carry the streak volume to view time T (finite, >= t0, >= GetTime()):
  /// the first call sets the seed up (its checks, its refinement) and
  /// releases it at t0. history: the field answers on [t0, T] too, so new
  /// particles are integrated from their release; else it answers only on
  /// [GetStateTime(), T] and they are estimated. Returns the empty string,
  /// or why not (the state is then as before; after a failure on the way,
  /// such as running out of memory, it is reset to not started).
  std::string AdvanceTo(const Field& field, double T, bool history);

  /// The view time of the last AdvanceTo (NaN before the first).
  double GetTime() const;
  /// The release time the state is kept at, t_g <= GetTime() (up to 1e-9
  /// dt); t0 before the first AdvanceTo.
  double GetStateTime() const;
  /// Whether AdvanceTo has set the seed up.
  bool IsStarted() const;
  /// The vertices of the common triangulation (of every surface).
  std::int64_t GetNumberOfVertices() const;

  /// The streak volume at GetTime(): points, tets, the arrays of the
  /// builder (above) and the counters; Seed is the common triangulation.
  /// Empty before the first AdvanceTo.
  void Write(BuilderOutput& out) const;
  /// The warnings (one per line) about an output of Write.
  std::string Warnings(const BuilderOutput& out) const;
  /// Where Write ends the streak volume at GetTime() because a budget
  /// refused splits its surfaces ask for (none before the first AdvanceTo).
  StreakTruncation GetTruncation() const;
  /// The counters beyond the builder's.
  const StreakCounters& GetStreakCounters() const;

  /// The state (FlowVolumeStreakInternals.h; for the core's own rooms).
  struct Internals;

private:
  std::unique_ptr<Internals> I;
};

} // namespace flowvolumes

#endif
