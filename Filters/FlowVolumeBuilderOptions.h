// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeBuilderOptions.h
 * @brief What a flow-volume build is asked for and what it gives back: the
 * refinement and builder options, the counters of everything that happened
 * and the output buffers. Shared by the builder (FlowVolumeBuilder.h) and its
 * rooms (FlowVolumeFront.h, FlowVolumeLayer.h) and read by the filter's
 * output conversion (FlowVolumeOutput.h).
 */
#ifndef FlowVolumeBuilderOptions_h
#define FlowVolumeBuilderOptions_h

#include "FlowVolumeBuffer.h"
#include "FlowVolumeIntegrator.h"
#include "FlowVolumeSeed.h"

#include <cstdint>
#include <functional>
#include <string>

namespace flowvolumes
{

/// How the surfaces S_n are refined (step 3 of FlowVolumeBuilder.h).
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
  /// t0: the time S0 is released at (finite); S_n is the seed carried to
  /// t0 + n dt. A steady field gives the same flow volume at every t0; an
  /// unsteady one gives its path volume from t0.
  double StartTime = 0.0;
  int NumberOfSteps = 10; ///< layers (surfaces after S0), >= 1
  IntegratorOptions Integrator;
  RefinementOptions Refinement;
  bool ComputeDensityScale = true; ///< pre-image volumes and the cell array DensityScale
  bool ComputeVolume = true;       ///< store the per-tet volume array
  bool ComputeSeedPoints = false;  ///< store each point's pre-image on S0
  /// Tets with |6 V| <= this times (longest edge)^3 are dropped as degenerate.
  double DegenerateVolumeTolerance = 1e-12;
  /// The work budget: no layer is started once the output has this many
  /// tets (0: no limit); see Counters.TetBudgetReachedAtStep.
  std::int64_t MaximumNumberOfTets = 0;
  /// Told during the run, once, when the growth of the layers projects the
  /// output past MaximumNumberOfTets (a sentence without a final stop);
  /// optional.
  std::function<void(const std::string&)> Notify;
  /// Write the connectivity as 32-bit ids (Connectivity32) instead of 64-bit.
  /// The caller must make sure the points stay below 2^31: Run fails
  /// otherwise.
  bool Use32BitIds = false;
  /// Drop every prism that folds over (one of its tets, bisected ones
  /// included, is inverted): all its tets are left out, counted
  /// (BuilderCounters::FoldedPrisms, FoldedTets, FoldedVolume). Where the
  /// surfaces lie almost along the flow (a seed straddling a stagnation line
  /// wraps the obstacle) straight prisms cannot follow them at any time step
  /// (docs/stability.md); dropping them keeps the mesh conforming and free of
  /// overlaps. false: they are written, inverted tets and all.
  bool DropFoldedPrisms = true;
  /// The field answers only in a window of time moving forward (a time
  /// series walked step by step, FlowVolumeTemporalField.h): nothing is
  /// re-advected from S0. Midpoints asked for as Readvect are estimated
  /// (Counters.EstimatedMidpoints), and so are the density-scale images of
  /// vertices made after the first layer (Counters.EstimatedImages: the
  /// mean of the images of the split edge's ends). false (the default): the
  /// field answers at every time, as a steady or analytic field does.
  bool Windowed = false;
};

/// Counts of everything that happened (all failure modes included).
struct BuilderCounters
{
  IntegratorCounters Integration;           ///< evaluations and sub-steps of every particle
  std::int64_t Splits = 0;                  ///< edges split by refinement
  std::int64_t SplitsRefusedByCap = 0;      ///< splits left out at the vertex cap
  int CapReachedAtStep = -1;                ///< first surface at the cap; -1: never
  int TetBudgetReachedAtStep = 0;           ///< the last surface when the budget ended it; 0: never
  std::int64_t VerticesLeftDomain = 0;      ///< vertices stopped at the field's boundary
  std::int64_t VerticesInvalidVelocity = 0; ///< stopped at a non-finite velocity
  std::int64_t VerticesStalled = 0;         ///< stopped at the sub-step cap
  std::int64_t DroppedTets = 0;             ///< flat or degenerate tets not written
  std::int64_t InvertedTets = 0;            ///< tets written with negative orientation
  std::int64_t FoldedPrisms = 0;            ///< prisms with an inverted tet (DropFoldedPrisms)
  std::int64_t FoldedTets = 0;              ///< their tets, not written (DropFoldedPrisms)
  /// The volume of those tets, |volume| each (as the cell array Volume and
  /// the smoke would have taken them).
  double FoldedVolume = 0.0;
  /// Their signed volume: how much smaller the flow volume is without them
  /// (overlaps and inverted tets cancel); not an output count.
  double FoldedNetVolume = 0.0;
  /// The volume of the tets written (|volume| each); not an output count.
  double WrittenVolume = 0.0;
  std::int64_t DegenerateSeedTriangles = 0; ///< seed triangles the builder cannot use
  std::int64_t SeedVerticesOutside = 0;     ///< seed vertices outside the field
  std::int64_t SeedTrianglesOutside = 0;    ///< seed triangles dropped: a vertex outside
  /// Windowed builds: midpoints estimated where Readvect was asked for, and
  /// density-scale images estimated (see BuilderOptions::Windowed).
  std::int64_t EstimatedMidpoints = 0;
  std::int64_t EstimatedImages = 0;
  /// All stopped vertices.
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

  std::int64_t GetNumberOfPoints() const
  {
    return static_cast<std::int64_t>(this->PointTime.size());
  }
  std::int64_t GetNumberOfTets() const { return static_cast<std::int64_t>(this->CellStep.size()); }

  /// Empty every array, the seed and the counters.
  void Clear()
  {
    this->Points.clear();
    this->PointTime.clear();
    this->PointStep.clear();
    this->PointState.clear();
    this->SeedPoints.clear();
    this->Connectivity.clear();
    this->Connectivity32.clear();
    this->CellStep.clear();
    this->Volume.clear();
    this->DensityScale.clear();
    this->Seed = SeedSurface();
    this->Counters = BuilderCounters();
  }
};

} // namespace flowvolumes

#endif
