// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeOutput.h
 * @brief The builder's output as the filter's vtkUnstructuredGrid: its
 * buffers handed to VTK arrays without copies, this rank's share of a
 * collective run, and the counts in the field data.
 *
 * The builder (the core) writes its mesh into flowvolumes::Buffer, plain
 * arrays it can release; here they become the VTK arrays of output 0:
 *
 *  - points (double), point arrays "Time", "StepIndex", "VertexState" and
 *    optionally "SeedPoint";
 *  - VTK_TETRA cells (32-bit connectivity and offsets when
 *    BuilderOptions::Use32BitIds, else vtkIdType), cell arrays "StepIndex"
 *    and optionally "Volume" (|volume|: never negative, so it cannot show an
 *    inverted tet; InvertedTets counts them) and "DensityScale";
 *  - no active scalars: the smoke has one colour, so ParaView shows it
 *    with "Solid Color" and no colour legend (colour by an array by choice);
 *  - field data: one 64-bit count per array (VelocityEvaluations ...
 *    SeedVerticesOutside, SeedTrianglesOutside, this rank's Collective* traffic in a collective
 *    run) and "SeedNormal" for the built-in polygon.
 *
 * Not wrapped.
 */
#ifndef FlowVolumeOutput_h
#define FlowVolumeOutput_h

#include "FlowVolumeAutomatic.h"      // for AutomaticScales
#include "FlowVolumeBuilderOptions.h" // for BuilderOutput, BuilderOptions, BuilderCounters

#include <cstdint>

class vtkFieldData;
class vtkUnstructuredGrid;

namespace flowvolumes
{

struct CollectiveCounters;

/**
 * Hand the builder's buffers of out to the VTK arrays of output (no copies:
 * the arrays take the memory and free it; the buffers handed over are left
 * empty). The optional arrays are those opt asked for.
 */
void WriteFlowVolume(BuilderOutput& out, const BuilderOptions& opt, vtkUnstructuredGrid* output);

/**
 * Keep the tets [first, last) of out (clamped to its tets), and the points
 * they use (in their order): this rank's share of a flow volume built on
 * every rank. use32: whether out holds 32-bit connectivity
 * (BuilderOptions::Use32BitIds).
 */
void KeepTets(BuilderOutput& out, std::int64_t first, std::int64_t last, bool use32);

/**
 * The counts of the run as one-value arrays of output's field data, in this
 * order: VelocityEvaluations, AcceptedSubSteps, RejectedSubSteps,
 * ForcedMinimumSubSteps, BoundaryRetries, StabilityLimitedSubSteps, Splits,
 * SplitsRefusedByCap, FrozenVertices, VerticesLeftDomain,
 * VerticesInvalidVelocity, VerticesStalled, DroppedTets, InvertedTets,
 * then, only when prisms folded and were left out (BuilderOptions::
 * DropFoldedPrisms), FoldedPrisms, FoldedTets and FoldedVolume (a double:
 * the |volume| of the tets left out); DegenerateSeedTriangles (the
 * builder's plus skippedSeedCells, the seed cells of fewer than 3 points),
 * SeedVerticesOutside, SeedTrianglesOutside, TetBudgetReachedAtStep (0: not
 * reached); then, when collective is given, this rank's
 * CollectiveExchanges, CollectiveReductions, CollectivePoints,
 * CollectiveFirstTry, LocalSamples and CollectiveBytes; then, when
 * seedNormal is given (the built-in polygon), "SeedNormal". An output
 * without tetrahedra (the builder warned why) is emptied of its points too;
 * the counts stay, they say what happened.
 */
void WriteCounts(const BuilderCounters& counters, std::int64_t skippedSeedCells,
  const CollectiveCounters* collective, const double seedNormal[3], vtkUnstructuredGrid* output);

/**
 * Whether the flow volume of opt (seedPoints seed points; both directions
 * or one) surely fits 32-bit ids: points are the seed's, then at most the
 * vertex cap per surface; 32-bit offsets also need 4 x tets below 2^31 (6
 * tets per point at most, roughly).
 */
bool Fits32BitIds(const BuilderOptions& opt, std::int64_t seedPoints, bool both);

/**
 * The scales of the run in output's field data: "TimeStepUsed" and
 * "NumberOfStepsUsed" (as given, or chosen from the field), "ProbeSpeed"
 * (the speed near the seed they were chosen from; 0 when both were given),
 * "SeedDiameter" (the seed's largest extent: the length the Flow Volume
 * representation's automatic opacity is relative to).
 */
void WriteScales(const AutomaticScales& scales, double seedExtent, vtkUnstructuredGrid* output);

/// A one-value double array named name in fd (the field data of a run's
/// scales and times).
void WriteValue(vtkFieldData* fd, const char* name, double value);

} // namespace flowvolumes

#endif
