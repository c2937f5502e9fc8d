// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeSeedPolyData.h
 * @brief The VTK door of the seed: a vtkPolyData read into the core's
 * SeedSurface (input 1 of the filter, SeedType SOURCE) and a SeedSurface
 * written as a vtkPolyData of triangles (output 1, the seed used).
 *
 * The core (the builder and its seed checks) sees only SeedSurface: points
 * and triangles as plain arrays. Reading triangulates every polygon (a simple
 * planar polygon with vtkPolygon, any other as a fan, so that every point is
 * kept) and every triangle strip; writing keeps the triangles the builder
 * can use. Between the two, the whole seed is checked (CheckSeedSource, in
 * FlowVolumeSeed.h). Not wrapped.
 */
#ifndef FlowVolumeSeedPolyData_h
#define FlowVolumeSeedPolyData_h

#include "FlowVolumeSeed.h" // for SeedSurface

#include <cstdint>
#include <string>

class vtkPolyData;

namespace flowvolumes
{

/**
 * Read pd into seed (empty on entry): its points, and the triangles of its
 * polygons and strips (polygons first, then strips, each in cell order; a
 * strip's odd triangles turned to the strip's orientation). Polygons of
 * fewer than 3 points are skipped and added to skipped. An error (and no
 * triangles) when a polygon or strip refers to a point pd does not have:
 * "The seed source's cell c refers to point p, but it has n points."; ""
 * else.
 */
std::string ReadSeed(vtkPolyData* pd, SeedSurface& seed, std::int64_t& skipped);

/**
 * The seed as polydata (points in double precision): its triangles with
 * three finite, distinct points (those the builder can use), in their order,
 * and the points they use, in theirs.
 */
void WriteSeed(const SeedSurface& seed, vtkPolyData* seedOutput);

} // namespace flowvolumes

#endif
