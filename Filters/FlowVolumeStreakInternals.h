// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeStreakInternals.h
 * @brief The state of a StreakVolume (FlowVolumeStreak.h), shared by its
 * two rooms: the advance and refinement (FlowVolumeStreak.cxx) and the
 * output (FlowVolumeStreakWrite.cxx).
 */
#ifndef FlowVolumeStreakInternals_h
#define FlowVolumeStreakInternals_h

#include "FlowVolumeStreak.h"

#include "FlowVolumeIntegrator.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

namespace flowvolumes
{

/// An edge of the common triangulation: its vertices (A < B), the triangles
/// on either side (-1: none), whether more hold it (never split), and
/// whether it still exists (a split edge does not; its id stays).
struct StreakEdge
{
  int A, B;
  int T0, T1;
  bool NonManifold;
  bool Alive;
};

/// A step of a refinement pass, applied to every surface in order: a new
/// vertex (the midpoint particle of Edge), or the midpoint of a new edge
/// Edge, on the parabola 3/8 X + 3/4 D - 1/8 Y or the straight middle of X
/// and D.
struct SplitOp
{
  enum KindType
  {
    Vertex = 0,
    Parabola = 1,
    Linear = 2
  };
  KindType Kind;
  int Edge;
  int X, D, Y;
};

/// One release: its index j and time t_j, a particle per vertex (V) and per
/// edge midpoint (M, by edge id), and once it is dt old their positions at
/// t_j + dt (the images of the density scale).
struct StreakSurface
{
  int Index = 0;
  double Time = 0.0;
  std::vector<Particle> V;
  std::vector<Particle> M;
  std::vector<std::array<double, 3>> VImage;
  std::vector<std::array<double, 3>> MImage;
  bool HasImages = false;
  /// At the last refinement pass an edge asked for a split in this surface
  /// (older than the fresh release) and the split was refused by a budget:
  /// the surface is not resolved, Write leaves it and the older ones out.
  bool Unresolved = false;

  /// The current positions become the images.
  void StoreImages();
};

/// The particles ps advanced to tEnd, threaded (or collectively) by a
/// ParticlePool made for this call: the pool's arithmetic, so a particle
/// moves as it would in the builder; DOPRI5's steps reach at most horizon
/// (ParticlePool::SetHorizon; each particle keeps its dense-output step).
void AdvectParticles(const Field& field, const IntegratorOptions& options,
  const std::vector<Particle*>& ps, double tEnd, double horizon, IntegratorCounters& counters);

struct StreakVolume::Internals
{
  Internals(const SeedSurface& seed, const BuilderOptions& options);

  SeedSurface InputSeed;
  BuilderOptions Options;
  IntegratorOptions Integrator;
  bool Refine = false;
  double CosMaximumAngle = -2.0;
  double MaximumLength2 = HUGE_VAL;
  double Collapsed2 = 0.0;

  bool Started = false;
  int G = 0;             ///< the release the state is at (t_G)
  double ViewTime = 0.0; ///< T of the last AdvanceTo

  // The common triangulation: parameter points (on the seed), triangles,
  // edges.
  std::vector<std::array<double, 3>> P;
  std::vector<Triangle> Tris;
  std::vector<StreakEdge> Edges;
  std::unordered_map<std::uint64_t, int> EdgeIndex;

  std::deque<StreakSurface> Surfaces; ///< the releases kept, oldest first

  // The view at ViewTime: the state itself (OnGrid), or the vertices of
  // each release in view carried to ViewTime (ViewV, by Surfaces index;
  // empty: not in view) and the seed at ViewTime.
  bool OnGrid = true;
  std::vector<std::vector<Particle>> ViewV;
  std::vector<Particle> ViewSeed;

  BuilderCounters Counters; ///< cumulative: integration, splits, the seed
  StreakCounters Streak;

  double ReleaseTime(int j) const;
  /// DOPRI5's horizon for an advance to tEnd: none where the field answers
  /// at every time (steady, analytic), so the state at a release time does
  /// not depend on the view times asked before; tEnd in a windowed time
  /// series (each advance lands, as before dense output: the window held
  /// moves with the view).
  double Horizon(double tEnd) const;
  double StateTime() const { return this->ReleaseTime(this->G); }
  void Reset();
  std::string Start(const Field& field);
  std::string Target(double T, int& g, bool& onGrid) const;
  int AddEdge(int a, int b);
  void Attach(int e, int t);
  void EdgeMidpoint(int e, double m[3]) const;
  void Release(const Field& field, int j);
  void Step(const Field& field, bool history);
  std::vector<int> ChooseSplits();
  void MarkUnresolved(const std::vector<int>& refused);
  void SplitEdge(int e, std::vector<SplitOp>& ops);
  void RefinePass(const Field& field, bool history);
  void ApplySplits(
    StreakSurface& s, const std::vector<SplitOp>& ops, bool history, std::vector<int>& exact) const;
  void MakeView(const Field& field, double T, bool onGrid);
};

} // namespace flowvolumes

#endif
