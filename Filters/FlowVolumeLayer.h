// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeLayer.h
 * @brief The layers of a flow volume: the points of each surface S_n, the
 * prisms between S_n and S_n+1 as three tetrahedra each, their bisection
 * where the front splits an edge, and the tetrahedra written out with their
 * volume and density scale (those of prisms that fold over left out).
 */
#ifndef FlowVolumeLayer_h
#define FlowVolumeLayer_h

#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeFront.h"
#include "FlowVolumeParticlePool.h"

#include <array>
#include <cstdint>
#include <vector>

namespace flowvolumes
{

/**
 * @class Layer
 * @brief Writes the points and tetrahedra of the flow volume into a
 * BuilderOutput, one layer n (between S_n and S_n+1) at a time.
 *
 * Each front vertex has a current output point (its last position written)
 * and a flag once it stopped and its last point is out. A layer: EmitSurface
 * writes the points of S_n+1, BuildPrisms makes three tets of each front
 * triangle with its image (split by the global vertex order), Bisect halves
 * the tets holding an edge the front split, Finish writes the tets that are
 * not degenerate with their arrays, less those of the prisms that fold over
 * (an inverted tet) when BuilderOptions::DropFoldedPrisms is set.
 */
class Layer
{
public:
  using Id = std::int64_t;
  using Tet = std::array<Id, 4>;

  /// pool, options and out must outlive the layer.
  Layer(ParticlePool& pool, const BuilderOptions& options, BuilderOutput& out);

  /// Lengths squared below which tets count as collapsed (dropped).
  void SetCollapsedLength2(double length2) { this->CollapsedLength2 = length2; }
  /// Write the points of S0 (every front vertex) and reserve the output for
  /// numberOfSteps layers (exact without refinement, a lower bound with it).
  void EmitSeedSurface(const Front& front, int numberOfSteps);
  /// Write the points of S_step: the vertices that moved and those that
  /// stopped in this layer (a vertex that stopped without moving keeps its
  /// last point, whose state is updated).
  void EmitSurface(const Front& front, int step);
  /// The prisms of the layer below the surface written last: three tets per
  /// front triangle; a triangle whose vertices all stopped before is dead.
  void BuildPrisms(const Front& front);
  /// For each edge of splits (just split by front, in its order): write the
  /// point of its new vertex on S_step and bisect the tets holding the edge.
  void Bisect(const Front& front, const std::vector<int>& splits, int step);
  /// Write the tets of layer step that are not degenerate, with their arrays
  /// (not those of folded prisms with DropFoldedPrisms: counted instead).
  void Finish(int step);
  /// Per front triangle: whether its prism is dead (BuildPrisms).
  const std::vector<char>& GetDeadPrisms() const { return this->DeadPrism; }

private:
  Id EmitPoint(int particle, int step);
  void Reserve(const Front& front, int numberOfSteps);
  void MeasureTets(int step);
  void DropFolded();

  ParticlePool& Pool;
  const BuilderOptions& Options;
  BuilderOutput& Out;
  double CollapsedLength2 = 0.0;

  std::vector<Id> VertexPoint;    ///< vertex id -> its current output point
  std::vector<char> VertexDone;   ///< vertex stopped and its last point is out
  std::vector<Id> BottomPoint;    ///< vertex id -> its point on the layer's bottom
  std::vector<int> PointParticle; ///< output point -> particle (density only)

  // The tets of each prism, as singly linked lists into a flat array:
  // FirstTet[t], then NextTet[k] until -1 (FirstTet -1: a dead prism).
  std::vector<Tet> Tets;
  std::vector<int> NextTet;
  std::vector<int> FirstTet;
  std::vector<char> DeadPrism;

  // Per-layer scratch of Finish.
  std::vector<double> TetVolume6;
  std::vector<double> TetDensityScale;
  std::vector<unsigned char> TetFlag;
};

} // namespace flowvolumes

#endif
