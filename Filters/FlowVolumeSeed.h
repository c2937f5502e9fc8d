// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeSeed.h
 * @brief The seed surface S0 of a flow volume: the built-in disk (aligned
 * with the flow or not), the checks a seed must pass and the orientation of
 * its triangles along the flow.
 *
 * A seed comes either from the filter's built-in polygon (MakeDiskSeed, a
 * disk triangulated in rings: Disk) or from the user's polydata
 * (triangulated by ReadSeed, FlowVolumeSeedPolyData.h). The builder then keeps the triangles with
 * three distinct finite points that are not degenerate, makes a particle of
 * each point they use (in point-id order: the global vertex order of the
 * builder) and turns each triangle so that its normal points along the flow
 * (SetUpSeed). What the builder finally uses, after its refinement of S0 as
 * well, is BuilderOutput::Seed.
 */
#ifndef FlowVolumeSeed_h
#define FlowVolumeSeed_h

#include "FlowVolumeField.h"
#include "FlowVolumesFiltersModule.h" // for export macro

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace flowvolumes
{

class ParticlePool;

/// The generating surface: points and triangles (indices into Points / 3).
struct SeedSurface
{
  std::vector<double> Points;
  std::vector<std::int64_t> Triangles;
};

/// A triangle of the front: three vertex ids.
using Triangle = std::array<int, 3>;

/// The settings of the built-in disk seed (the filter's Seed* properties,
/// with the filter's defaults).
struct DiskSeedOptions
{
  double Center[3] = { 0, 0, 0 };
  /// The disk's normal; replaced by the velocity at Center with AlignWithFlow
  /// where that is finite and non-zero.
  double Normal[3] = { 0, 0, 1 };
  double Radius = 0.1;
  int NumberOfSides = 24;
  bool AlignWithFlow = true;
  /// The time of the velocity AlignWithFlow aligns with (the release time t0).
  double StartTime = 0.0;
  /// The vertex cap of the builder: the disk gets fewer rings to stay below it.
  std::int64_t MaximumNumberOfVertices = 20000;
};

/// The built-in disk seed as made.
struct DiskSeed
{
  SeedSurface Surface;
  double Normal[3] = { 0, 0, 0 }; ///< the unit normal used
  /// What the caller should tell the user (one sentence each): the flow could
  /// not be aligned with, or the rings were reduced for the vertex cap.
  std::vector<std::string> Warnings;
};

/// The built-in seed: a regular polygon of ns sides (its vertices on the
/// circle of radius r about c in the plane spanned by the unit vectors u, w),
/// triangulated in concentric rings so that the triangles are close to
/// equilateral (a fan of thin triangles shears into inverted prisms much
/// sooner). Ring k of R has about ns k / R points; the outer ring is the
/// polygon. About ns (R + 1) / 2 + 1 points in all. The triangles turn
/// counter-clockwise about u x w.
FLOWVOLUMESFILTERS_EXPORT void Disk(const double c[3], const double u[3], const double w[3],
  double r, int ns, int rings, SeedSurface& seed);

/// The disk of options in field: its normal along the velocity at the centre
/// (AlignWithFlow, sampled once; else or where that fails, Normal), in
/// ns / 2 pi rings (fewer under the vertex cap). Returns the empty string, or
/// why no disk can be made (a zero or non-finite normal); warnings either way.
FLOWVOLUMESFILTERS_EXPORT std::string MakeDiskSeed(
  const Field& field, const DiskSeedOptions& options, DiskSeed& disk);

/**
 * Whether the whole seed read from the seed source (gathered on every rank)
 * can be used: "The seed source has no polygons." when it has no
 * triangles; an error naming both counts when its triangles use more than
 * maximumVertices points (MaximumNumberOfVertices, the cap on every
 * surface); "" else.
 */
FLOWVOLUMESFILTERS_EXPORT std::string CheckSeedSource(
  const SeedSurface& seed, std::int64_t maximumVertices);

/// The longest edge of the seed's triangles (those with valid ids; finite
/// lengths only); 0 without any.
FLOWVOLUMESFILTERS_EXPORT double LongestEdge(const SeedSurface& seed);

/// What SetUpSeed found.
struct SeedReport
{
  std::int64_t DegenerateTriangles = 0; ///< skipped: repeated, non-finite or flat
  std::int64_t VerticesOutside = 0;     ///< outside the field or at non-finite velocities
  std::int64_t TrianglesOutside = 0;    ///< dropped: a vertex outside (as VerticesOutside)
  /// The longest edge of the triangles with finite points, squared
  /// (degenerate ones included).
  double LongestEdge2 = 0.0;
};

/// Check seed and make S0 of it in pool: a particle at t = 0 of every point
/// the usable triangles use, in point-id order (vertexParticles: vertex id ->
/// particle; its velocity sampled, those outside the field stopped), and the
/// triangles in vertex ids, each turned so that its normal points along the
/// velocity at its centroid (where that is not known, the sum of its
/// vertices' velocities). The seed is clipped to the field: a triangle with a
/// vertex outside it (or at a non-finite velocity) is dropped, and so are the
/// vertices only such triangles use (report.TrianglesOutside), so that no tet
/// joins a point that never entered the field. Returns the empty string, or
/// why the seed cannot be used (a bad point id, no usable triangle, no vertex
/// inside the field, no triangle inside it).
std::string SetUpSeed(const SeedSurface& seed, ParticlePool& pool,
  std::vector<int>& vertexParticles, std::vector<Triangle>& triangles, SeedReport& report);

} // namespace flowvolumes

#endif
