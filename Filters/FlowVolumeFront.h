// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFront.h
 * @brief The front of a flow-volume build: the current surface S_n, its
 * edges with their midpoint particles, and its adaptive refinement.
 *
 * Vertex ids only grow (a new vertex takes the next id), which gives the
 * global vertex order the prisms split by (FlowVolumeBuilder.h). Each edge
 * carries a midpoint particle, advected with the vertices; ChooseSplits picks
 * the edges to split (by length and by the angle at their midpoint) in one
 * global order, longest first; Split turns each midpoint into a vertex and
 * bisects the triangles holding the edge. During a layer the triangles of
 * S_n keep their children on S_n+1 as singly linked lists, so that the layer
 * can bisect its tetrahedra alike (FlowVolumeLayer.h).
 */
#ifndef FlowVolumeFront_h
#define FlowVolumeFront_h

#include "FlowVolumeBuilderOptions.h"
#include "FlowVolumeParticlePool.h"
#include "FlowVolumeSeed.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace flowvolumes
{

/// An edge of the front: its vertices (A < B), its midpoint particle (-1:
/// none, or handed to the vertex that split it), the front triangles on
/// either side (-1: none), and whether more than two triangles hold it.
struct FrontEdge
{
  int A, B;
  int Midpoint;
  int FirstTriangle, SecondTriangle;
  bool NonManifold;
};

/**
 * @class Front
 * @brief The surface S_n being advected: vertices, triangles, edges with
 * midpoints, and their refinement.
 */
class Front
{
public:
  /// pool, options and counters (splits, cap) must outlive the front.
  Front(ParticlePool& pool, const RefinementOptions& options, BuilderCounters& counters);

  /// S0: the vertices' particles and the triangles (SetUpSeed).
  void Start(std::vector<int> vertexParticles, std::vector<Triangle> triangles);
  /// Lengths squared below which geometry counts as collapsed (a sink):
  /// such edges are not split.
  void SetCollapsedLength2(double length2) { this->CollapsedLength2 = length2; }

  /// Refine S0 to the length limit (it is its own pre-image: midpoints are
  /// exact), then give its edges their midpoints (with refinement on).
  void RefineSeed();

  /// Whether the front is refined at all.
  bool Refines() const { return this->Refine; }
  /// The vertices of the current surface.
  int GetNumberOfVertices() const { return static_cast<int>(this->VertexParticles.size()); }
  /// The particle of vertex v.
  int VertexParticle(int v) const { return this->VertexParticles[v]; }
  /// The position of vertex v.
  const double* X(int v) const { return this->Pool.X(this->VertexParticles[v]); }
  /// The first vertex made by the last Split.
  int GetFirstNewVertex() const { return this->FirstNewVertex; }
  /// The two ends of the edge the new vertex v (>= GetFirstNewVertex()) split.
  const std::array<int, 2>& GetParents(int v) const
  {
    return this->NewVertexParents[v - this->FirstNewVertex];
  }
  /// The triangles of the current surface (vertex ids).
  const std::vector<Triangle>& GetTriangles() const { return this->Triangles; }
  /// Its edges, each with its midpoint particle and adjacent triangles.
  const std::vector<FrontEdge>& GetEdges() const { return this->Edges; }
  /// The surface as a seed: the vertices' positions and the triangles.
  void GetSurface(SeedSurface& surface) const;

  /// Edges of the current triangles. Edges that survive keep their
  /// midpoints, those that vanished free theirs; new edges get one at t =
  /// tNow: re-advected from S0 when readvect is given (the particles to
  /// advect are appended to it, at t = 0), else estimated (a parabola along
  /// edges split in the last Split, the straight midpoint otherwise).
  /// Returns the number of new midpoints made.
  int BuildEdges(double tNow, std::vector<int>* readvect);
  /// The edges to split on S_step: longer than the length limit or bent at
  /// their midpoint beyond the angle limit, longest first (ties by vertex
  /// ids), at most as many as the vertex cap leaves room for.
  std::vector<int> ChooseSplits(int step);
  /// Every triangle its own single child, before a Split.
  void StartChildren();
  /// Split the edges splits (ChooseSplits' order): each midpoint becomes a
  /// new vertex, and the children of the triangles holding the edge are
  /// bisected at it.
  void Split(const std::vector<int>& splits);
  /// No split in this layer.
  void ForgetSplits();
  /// The next front: the children of the triangles that are not dead.
  /// Returns whether any triangle died.
  bool Advance(const std::vector<char>& deadTriangles);
  /// Count why the vertices stopped (LeftDomain, InvalidVelocity, Stalled).
  void CountStoppedVertices(BuilderCounters& counters) const;

private:
  void MakeMidpoint(FrontEdge& edge, double tNow, std::vector<int>* readvect);
  void SplitChildren(const FrontEdge& edge, int newVertex);

  ParticlePool& Pool;
  const RefinementOptions& Options;
  BuilderCounters& Counters;
  bool Refine;
  double CosMaximumAngle;
  double MaximumLength2;
  double CollapsedLength2 = 0.0;

  std::vector<int> VertexParticles; ///< vertex id -> particle
  int FirstNewVertex = 0;
  /// The endpoints of the edge each new vertex (from FirstNewVertex) split.
  std::vector<std::array<int, 2>> NewVertexParents;

  std::vector<Triangle> Triangles;
  std::vector<FrontEdge> Edges;
  std::unordered_map<std::uint64_t, int> EdgeIndex;

  // Children of each triangle in the current layer, as singly linked lists
  // into a flat array: FirstChild[t], then NextChild[c] until -1.
  std::vector<Triangle> Children;
  std::vector<int> NextChild;
  std::vector<int> FirstChild;
};

} // namespace flowvolumes

#endif
