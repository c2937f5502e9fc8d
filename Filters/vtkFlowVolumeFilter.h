// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeFilter
 * @brief Flow volumes: a seed polygon advected by a steady vector field into
 * a conforming mesh of tetrahedra (Max, Becker, Crawfis, Visualization '93).
 *
 * Input 0 is the field: any vtkDataSet (image, rectilinear, structured,
 * unstructured, ...) or composite dataset. The vectors are chosen with
 * SetInputArrayToProcess(0, ...), followed as given. By default the filter
 * prefers, among the 3-component point and cell arrays, one named as a
 * velocity, then one whose name says nothing either way, then the others,
 * and within each the active vectors (points, then cells) first
 * (vtkFlowVolumeVectorNames has the names); it warns when the vectors
 * followed are named as something else (Momentum, Normals, ...). Point
 * vectors are interpolated, cell vectors taken as constant in each cell. A
 * field without thickness is an error, unless it is planar and
 * SlabThickness is set.
 *
 * The seed S0 is either the built-in regular polygon (SeedType POLYGON:
 * SeedCenter, SeedRadius, SeedNormal, NumberOfSides; with AlignSeedWithFlow
 * its normal is the velocity direction at its centre) or the polygons of the
 * vtkPolyData on input 1 (SeedType SOURCE), triangulated.
 *
 * Every vertex of S0 is integrated in time, dx/dt = v(x), with RK4 (fixed
 * sub-steps) or Dormand-Prince 5(4) (error control; across layer times with
 * dense output where the field is smooth, see MaximumStepSize); every
 * vertex of S_n sits at exactly t_n = n TimeStep. Each layer between S_n and S_n+1 is a set of
 * prisms, each split into three tetrahedra with diagonals chosen by a global
 * vertex order, so neighbouring prisms agree. With Refinement on, edges of
 * S_n+1 that are too long or whose advected midpoint bends too much are split
 * and the cells of the layer below are bisected with them: the output is
 * always conforming (every interior face shared by exactly two tetrahedra).
 * Vertices that leave the field (or meet a non-finite velocity) stop at the
 * crossing, found by bisection, and are flagged; zero-volume tetrahedra are
 * dropped, inverted ones counted.
 *
 * Output 1 is the seed actually used, S0 as the builder took it (a
 * vtkPolyData of triangles: the built-in polygon or the triangulated source,
 * less its degenerate triangles, each triangle turned so that its normal
 * points along the flow, refined to MaximumEdgeLength). In a serial run its
 * points are the first points of output 0, in their order (a collective run
 * compacts each rank's share of output 0, and an empty flow volume keeps the
 * seed alone).
 *
 * Output 0 (vtkUnstructuredGrid of VTK_TETRA):
 *  - point arrays: "Time" (the point's time, n TimeStep unless it stopped
 *    earlier), "StepIndex" (n of S_n), "VertexState" (0 moving, 1 left the
 *    field, 2 non-finite velocity, 3 sub-step cap), optionally "SeedPoint"
 *    (the point's pre-image on S0);
 *  - cell arrays: "StepIndex" (layer n), optionally "Volume" and
 *    "DensityScale" = (volume of the tetrahedron's pre-image in the first
 *    layer) / (its volume), the density scale of compressible smoke;
 *  - field data: counts of velocity evaluations ("VelocityEvaluations"),
 *    accepted, rejected, forced and stability-limited sub-steps, boundary
 *    retries, splits (and splits refused by the vertex cap), stopped
 *    vertices by cause, dropped and inverted tetrahedra, degenerate seed
 *    triangles, seed vertices outside the field, in a collective run the
 *    exchanges, reductions and points sent, and the seed normal used
 *    ("SeedNormal").
 * No array is made the active scalars: the smoke has one colour, so ParaView
 * shows the output with "Solid Color" (no colour legend) until the user
 * colours it by an array.
 *
 * Threads: the vertices of each layer are integrated in parallel with
 * vtkSMPTools. VTK's Sequential backend (the default of many builds) does not
 * thread, so with NumberOfThreads != 1 the filter runs on the STDThread
 * backend unless the environment variable VTK_SMP_BACKEND_IN_USE names a
 * backend explicitly. Results do not depend on the number of threads.
 *
 * Parallel runs (pvbatch / pvserver on several ranks, the global
 * vtkMultiProcessController): a field held by one rank is processed there
 * alone. A field distributed over several ranks (a parallel reader, an
 * extent-splitting source, RedistributeDataSet) is sampled collectively:
 * every rank runs the same front builder on the whole seed, and each velocity
 * sample is taken by the rank whose piece holds the point and shared with an
 * all-reduce, so no rank needs the whole field, the seed may span pieces,
 * and the flow volume is the serial one. Each rank then outputs a contiguous
 * share of the tetrahedra (in layer order; their union, in rank order, is the
 * serial output) with the counts of the whole run, and this rank's traffic:
 * "CollectiveExchanges", "CollectiveReductions", "CollectivePoints",
 * "CollectiveFirstTry", "LocalSamples" and "CollectiveBytes". Rank 0 outputs
 * the seed and says the warnings. A seed source whose pieces differ between
 * the ranks (distributed upstream, or held by some ranks only) is gathered
 * into the whole seed on every rank first. Every error, wherever it arises
 * (a parameter, one rank's piece of the field or of the seed, the run), is
 * agreed on by all ranks before any returns: every rank reports the same
 * error ("rank k: ..." when it arose on some ranks only) and outputs
 * nothing. A rank whose piece has points but no cells takes part without a
 * piece.
 *
 * Warnings are said once per setting: a warning already said is not said
 * again, with other numbers in it, while only the seed's placement
 * (SeedCenter, SeedNormal, the seed source) changes, as at every step of a
 * widget drag; any other parameter, or a new or modified input, lets every
 * warning be said again. Errors are always said. The counts stay in the
 * output's field data either way.
 *
 * Bad input never crashes or hangs: NaN in any floating property is refused
 * with a message naming it; running out of memory in any step is an error;
 * progress is reported, and abort honoured, several times per layer (the
 * vertices advance in rounds of bounded work).
 *
 * @sa vtkAnalyticFlowSource vtkStreamTracer vtkStreamSurface
 */
#ifndef vtkFlowVolumeFilter_h
#define vtkFlowVolumeFilter_h

#include "FlowVolumesFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkPolyData;
namespace flowvolumes
{
struct BuilderOptions;
struct BuilderOutput;
class PreparedField;
class TimeWalk;
class WarnOnce;
}

class FLOWVOLUMESFILTERS_EXPORT vtkFlowVolumeFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkFlowVolumeFilter* New();
  vtkTypeMacro(vtkFlowVolumeFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SeedTypes
  {
    POLYGON = 0,
    SOURCE = 1
  };
  enum Integrators
  {
    RUNGE_KUTTA_4 = 0,
    DORMAND_PRINCE_5 = 1
  };
  enum MidpointMethods
  {
    ESTIMATE = 0,
    READVECT = 1
  };
  enum VolumeTypes
  {
    FLOW_VOLUME = 0,
    PATH_VOLUME = 1,
    STREAK_VOLUME = 2
  };
  enum IntegrationDirections
  {
    FORWARD = 0,
    BACKWARD = 1,
    BOTH = 2
  };

  /**
   * Connect the seed source (a vtkPolyData with polygons) to input 1. Used
   * when SeedType is SOURCE.
   */
  void SetSourceConnection(vtkAlgorithmOutput* algOutput);
  void SetSourceData(vtkPolyData* source);

  ///@{
  /**
   * POLYGON: the built-in regular polygon; SOURCE: the polygons on input 1.
   * Default: POLYGON.
   */
  vtkSetClampMacro(SeedType, int, POLYGON, SOURCE);
  vtkGetMacro(SeedType, int);
  void SetSeedTypeToPolygon() { this->SetSeedType(POLYGON); }
  void SetSeedTypeToSource() { this->SetSeedType(SOURCE); }
  ///@}

  ///@{
  /**
   * Centre of the built-in polygon. Default: (0, 0, 0).
   */
  vtkSetVector3Macro(SeedCenter, double);
  vtkGetVector3Macro(SeedCenter, double);
  ///@}

  ///@{
  /**
   * Normal of the built-in polygon, used as given when AlignSeedWithFlow is
   * off or the velocity at the centre is unavailable. Default: (0, 0, 1).
   */
  vtkSetVector3Macro(SeedNormal, double);
  vtkGetVector3Macro(SeedNormal, double);
  ///@}

  ///@{
  /**
   * Circumradius of the built-in polygon (> 0; 0: automatic, 5% of the
   * field's largest extent, as the ParaView panel's default). Default: 0.1.
   */
  vtkSetMacro(SeedRadius, double);
  vtkGetMacro(SeedRadius, double);
  ///@}

  ///@{
  /**
   * Number of sides of the built-in polygon (>= 3); it is triangulated in
   * concentric rings of near-equilateral triangles. Default: 24.
   */
  vtkSetMacro(NumberOfSides, int);
  vtkGetMacro(NumberOfSides, int);
  ///@}

  ///@{
  /**
   * Keep the built-in polygon's centre inside the field's bounds, as the
   * paper's cursor is: a centre outside is moved to the nearest point of
   * the bounding box. Off: a seed outside is an error. Default: off (on in
   * ParaView).
   */
  vtkSetMacro(ClampSeedToBounds, vtkTypeBool);
  vtkGetMacro(ClampSeedToBounds, vtkTypeBool);
  vtkBooleanMacro(ClampSeedToBounds, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Turn the built-in polygon normal to the flow at its centre (the paper's
   * cursor). When the centre is outside the field or the velocity there is
   * zero or not finite, SeedNormal is used with a warning. Default: on.
   */
  vtkSetMacro(AlignSeedWithFlow, vtkTypeBool);
  vtkGetMacro(AlignSeedWithFlow, vtkTypeBool);
  vtkBooleanMacro(AlignSeedWithFlow, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Move the built-in polygon's centre into the flow when it is outside the
   * field, or where the speed is under 1% of the field's typical speed (the
   * 90th percentile of the non-zero |v| on a 24^3 lattice of its bounds: solid, still
   * air): to the nearest lattice point in the flow, with a warning. A centre
   * in the flow is kept as it is. Default: off (on in ParaView).
   */
  vtkSetMacro(MoveSeedIntoFlow, vtkTypeBool);
  vtkGetMacro(MoveSeedIntoFlow, vtkTypeBool);
  vtkBooleanMacro(MoveSeedIntoFlow, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Time between successive surfaces S_n and S_n+1 (in the time unit of the
   * field: length / velocity). 0 (the default): chosen from the field, so
   * that the seed moves StepFraction of the field's diagonal per step at
   * the speed near the seed (the median of |v| at the seed's points and
   * along short probe paths from its centre; see FlowVolumeAutomatic.h).
   * The time step used is in the output's field data ("TimeStepUsed", with
   * "ProbeSpeed"). A value > 0 is used as it is. Negative or not finite is
   * an error. Default: 0.
   */
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  ///@}

  ///@{
  /**
   * With TimeStep 0: the fraction of the field's bounding-box diagonal the
   * seed moves per step, in (0, 1]. Default: 0.01.
   */
  vtkSetMacro(StepFraction, double);
  vtkGetMacro(StepFraction, double);
  ///@}

  ///@{
  /**
   * FORWARD (downstream of the seed, t = 0 .. N TimeStep), BACKWARD
   * (upstream, where the smoke came from: t = 0 .. -N TimeStep; the point
   * array "Time" and the "StepIndex" arrays are then negative) or BOTH (the
   * two joined at the seed). As vtkStreamTracer's IntegrationDirection.
   * Default: FORWARD.
   */
  vtkSetClampMacro(IntegrationDirection, int, FORWARD, BOTH);
  vtkGetMacro(IntegrationDirection, int);
  void SetIntegrationDirectionToForward() { this->SetIntegrationDirection(FORWARD); }
  void SetIntegrationDirectionToBackward() { this->SetIntegrationDirection(BACKWARD); }
  void SetIntegrationDirectionToBoth() { this->SetIntegrationDirection(BOTH); }
  ///@}

  ///@{
  /**
   * Number of layers N: the output spans t = 0 .. N TimeStep. 0 (the
   * default): enough to cross the field's diagonal at the speed near the
   * seed (1 / StepFraction steps with an automatic TimeStep; at most
   * 10000), within MaximumNumberOfTets ("NumberOfStepsUsed" in the field
   * data). Negative is an error. Default: 0.
   */
  vtkSetMacro(NumberOfSteps, int);
  vtkGetMacro(NumberOfSteps, int);
  ///@}

  ///@{
  /**
   * The work budget: no layer is started once the flow volume has this many
   * tetrahedra (it then ends there, with a warning and the field-data count
   * "TetBudgetReachedAtStep"); a warning comes early, as soon as the growth
   * of the layers projects past it. With IntegrationDirection BOTH each
   * direction gets half (the warnings give that half). 0: no limit.
   * Negative is an error.
   * Default: 1000000.
   */
  vtkSetMacro(MaximumNumberOfTets, vtkIdType);
  vtkGetMacro(MaximumNumberOfTets, vtkIdType);
  ///@}

  ///@{
  /**
   * RUNGE_KUTTA_4 (fixed sub-steps) or DORMAND_PRINCE_5 (error-controlled).
   * Default: DORMAND_PRINCE_5.
   */
  vtkSetClampMacro(Integrator, int, RUNGE_KUTTA_4, DORMAND_PRINCE_5);
  vtkGetMacro(Integrator, int);
  void SetIntegratorToRungeKutta4() { this->SetIntegrator(RUNGE_KUTTA_4); }
  void SetIntegratorToDormandPrince5() { this->SetIntegrator(DORMAND_PRINCE_5); }
  ///@}

  ///@{
  /**
   * RK4: sub-steps per TimeStep (>= 1; below is an error). Default: 4.
   */
  vtkSetMacro(NumberOfSubSteps, int);
  vtkGetMacro(NumberOfSubSteps, int);
  ///@}

  ///@{
  /**
   * DOPRI5 absolute tolerance on positions, in units of the field's
   * bounding-box diagonal (so it does not depend on units). When the
   * tolerance at the seed exceeds 1 % of the seed's edge (a seed tiny
   * against the field) a warning says the flow volume may be integration
   * noise. Negative, NaN or infinite: an error.
   * Default: 1e-6.
   */
  vtkSetMacro(AbsoluteTolerance, double);
  vtkGetMacro(AbsoluteTolerance, double);
  ///@}

  ///@{
  /**
   * DOPRI5 relative tolerance, times the distance from the field's centre
   * (so a shifted field gets the same accuracy). Negative, NaN or infinite:
   * an error. Default: 1e-6.
   */
  vtkSetMacro(RelativeTolerance, double);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  ///@{
  /**
   * DOPRI5 smallest sub-step, in time units; a sub-step this small is
   * accepted even above the tolerance (counted). 0: 1e-10 TimeStep.
   * Default: 0.
   */
  vtkSetMacro(MinimumStepSize, double);
  vtkGetMacro(MinimumStepSize, double);
  ///@}

  ///@{
  /**
   * DOPRI5 largest sub-step, in time units. 0 (automatic): with
   * UseAnalyticField (a smooth field) DOPRI5 takes the steps its tolerance
   * allows, across layer times, and gives each S_n by its dense output
   * (the fourth-order continuous extension); on a sampled field each layer
   * ends on its time and sub-steps stay below TimeStep (trilinear
   * interpolation has a kink at every cell face, which the error estimate
   * misses on steps across many cells). > 0: steps at most this long,
   * across layer times with dense output on any field. Default: 0.
   */
  vtkSetMacro(MaximumStepSize, double);
  vtkGetMacro(MaximumStepSize, double);
  ///@}

  ///@{
  /**
   * Cap on sub-steps of one vertex in one layer; a vertex past it stops
   * (VertexState 3, counted); below 1 is an error. Default: 100000.
   */
  vtkSetMacro(MaximumNumberOfSubSteps, int);
  vtkGetMacro(MaximumNumberOfSubSteps, int);
  ///@}

  ///@{
  /**
   * Adaptive refinement of the surfaces S_n. Off: no midpoints are tracked
   * and nothing is split. Default: on.
   */
  vtkSetMacro(Refinement, vtkTypeBool);
  vtkGetMacro(Refinement, vtkTypeBool);
  vtkBooleanMacro(Refinement, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Split edges longer than this (length units). 0: the longest edge of the
   * triangulated seed; < 0: no length limit. A positive value below the seed's
   * edges also refines S0 itself. Default: 0.
   */
  vtkSetMacro(MaximumEdgeLength, double);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Split edges whose advected midpoint D makes an angle between D-A and B-D
   * above this, in degrees; 0: no angle test; outside [0, 180] an error.
   * Default: 10.
   */
  vtkSetMacro(MaximumAngle, double);
  vtkGetMacro(MaximumAngle, double);
  ///@}

  ///@{
  /**
   * Midpoints of new edges: ESTIMATE (the paper: a parabola along split
   * edges, linear across triangles) or READVECT (integrate the edge's
   * pre-image on S0 from t = 0: exact, costlier). Default: ESTIMATE.
   */
  vtkSetClampMacro(MidpointMethod, int, ESTIMATE, READVECT);
  vtkGetMacro(MidpointMethod, int);
  void SetMidpointMethodToEstimate() { this->SetMidpointMethod(ESTIMATE); }
  void SetMidpointMethodToReadvect() { this->SetMidpointMethod(READVECT); }
  ///@}

  ///@{
  /**
   * Cap on the vertices of a surface S_n; refinement stops there with a
   * warning. It bounds the output at about 6 x cap x NumberOfSteps tets when
   * the flow stretches the surfaces without end (chaotic or vortex flows).
   * A seed (the polygon or a seed source) with more vertices than the cap
   * is an error; below 3 is an error. Default: 20000.
   */
  vtkSetMacro(MaximumNumberOfVertices, vtkIdType);
  vtkGetMacro(MaximumNumberOfVertices, vtkIdType);
  ///@}

  ///@{
  /**
   * Leave out the prisms that fold over (one of their tets is inverted):
   * where the surfaces lie almost along the flow, as where a seed straddles
   * a stagnation line and its surface wraps an obstacle, straight prisms
   * cannot follow them at any time step. Their tets are counted in the field
   * data (FoldedPrisms, FoldedTets, and FoldedVolume, the volume left out;
   * written only when some folded) and the mesh stays conforming. Off: they
   * are written, and InvertedTets counts their inverted tets. Default: on.
   */
  vtkSetMacro(DropFoldedPrisms, vtkTypeBool);
  vtkGetMacro(DropFoldedPrisms, vtkTypeBool);
  vtkBooleanMacro(DropFoldedPrisms, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Compute the cell array "DensityScale" (pre-image volumes). Default: on.
   */
  vtkSetMacro(ComputeDensityScale, vtkTypeBool);
  vtkGetMacro(ComputeDensityScale, vtkTypeBool);
  vtkBooleanMacro(ComputeDensityScale, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Store the cell array "Volume": each tet's |volume| (never negative, so
   * it cannot show an inverted tet: the field-data count InvertedTets does;
   * with DropFoldedPrisms on none is written). Default: on.
   */
  vtkSetMacro(ComputeVolume, vtkTypeBool);
  vtkGetMacro(ComputeVolume, vtkTypeBool);
  vtkBooleanMacro(ComputeVolume, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Store the point array "SeedPoint" (each point's pre-image on S0).
   * Default: off.
   */
  vtkSetMacro(ComputeSeedPoints, vtkTypeBool);
  vtkGetMacro(ComputeSeedPoints, vtkTypeBool);
  vtkBooleanMacro(ComputeSeedPoints, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Threads for the integration: 0 all cores, 1 serial, k at most k;
   * negative is an error. Default: 0.
   */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Evaluate the closed form of a vtkAnalyticFlowSource output (its
   * field-data array "AnalyticFlow") instead of interpolating its samples,
   * inside the same bounds: integration error without sampling error, for
   * accuracy studies. Any other input is an error. Default: off.
   */
  vtkSetMacro(UseAnalyticField, vtkTypeBool);
  vtkGetMacro(UseAnalyticField, vtkTypeBool);
  vtkBooleanMacro(UseAnalyticField, vtkTypeBool);
  ///@}

  ///@{
  /**
   * A planar field (a 2D image, a one-layer grid, a planar surface with
   * vectors: all points in one plane, whatever its orientation) is taken as
   * the same across a slab of this thickness centred on its plane: it is
   * sampled at the projection onto the plane, the vectors' component normal
   * to the plane is dropped (the flow stays in the slab), and outside the
   * slab is outside the field. The output's field data then holds
   * "SlabThickness", "SlabNormal" and "SlabCenter". A seed must lie in the
   * slab (SeedRadius at most half the thickness for the built-in polygon,
   * which the flow turns across the plane). 0: off (a field without
   * thickness is an error that says so). Ignored, with a warning, for a 3D
   * field; a field neither 3D nor planar (a curved surface) is an error.
   * Negative, NaN or infinite: an error. Default: 0.
   */
  vtkSetMacro(SlabThickness, double);
  vtkGetMacro(SlabThickness, double);
  ///@}

  ///@{
  /**
   * What the smoke shows in a time-varying field.
   *
   * FLOW_VOLUME (the default): the field at one time, taken as steady: an
   * input with time steps is sampled at the time ParaView asks for (warned
   * once), and the output follows the animation as today.
   *
   * PATH_VOLUME: the seed released once at StartTime, S_n the seed carried
   * to StartTime + n TimeStep through the unsteady field. An input with
   * time steps (TIME_STEPS: a time series, a PVD/series file) is walked
   * step by step: the filter asks its input for the steps from the one at
   * or before StartTime to the first at or after the last surface's time,
   * one per pass (CONTINUE_EXECUTING, as vtkParticleTracerBase), samples
   * v(x, t) linearly interpolated in time between the two steps held
   * (flowvolumes::TemporalField; at most two held at once) and builds each
   * layer as the steps reach it. Refinement midpoints and density-scale
   * images of later vertices are then estimated (field data
   * EstimatedMidpoints, EstimatedImages). A StartTime outside [first,
   * last) time step is an error naming it; a path volume that runs past
   * the last time step ends there, warned and counted (field data
   * PathEndTime, PathStepsMissing). The result does not depend on the view
   * time: playing the animation reuses it (no new walk) until a setting or
   * the input changes. Only FORWARD integration walks time steps
   * (BACKWARD and BOTH: an error). With UseAnalyticField the closed form
   * of an unsteady analytic source is sampled at any time (exact, nothing
   * estimated). A steady input (no time steps) gives its flow volume, bit
   * for bit.
   *
   * STREAK_VOLUME: continuous release from StartTime on (Becker, Max and
   * Lane 1995): the seed is released every TimeStep (t_j = StartTime + j
   * TimeStep), and the output at view time T (the UPDATE_TIME_STEP
   * ParaView asks for; DATA_TIME_STEP is set to it) is the smoke released
   * before T carried to T, NumberOfSteps layers at most (flowvolumes::
   * StreakVolume). The point array Time is the age of each vertex at T.
   * Playing the animation forward advances the streak volume kept from the
   * last frame (only the releases crossed and the vertices' move to T: the
   * work of a frame does not grow with the frames played); a jump back in
   * time, another setting, or a change upstream (an algorithm's
   * modification time) builds it again from StartTime. Field data:
   * VolumeType, StartTime, ViewTime, StreakAction (1 advanced, 2 rebuilt,
   * 0 empty), StreakRebuilds, FrameParticleAdvances (particle advances of
   * this frame), and the streak counters (Releases, DroppedReleases,
   * ExactParticles, EstimatedParticles, SplitsRefusedByTetBudget,
   * GridSteps, AdvancedParticles, ViewParticles: since the last rebuild),
   * UnresolvedLayersLeftOut and StreakEndAge (the smoke ends in age where a
   * budget refused splits its surfaces ask for: the layers left out, the
   * age of the oldest surface written; 0 and -1 when none, warned).
   * A view time before StartTime gives an empty output, with a warning
   * said once (nothing is released yet); no view time asked (a plain
   * Update) shows StartTime + NumberOfSteps TimeStep. An input with time
   * steps is walked as for a path volume, but only over the steps from the
   * one at or before the last release to the first at or after T (at most
   * three held; TimeStepsRead, TimeStepsHeld, OutsideTimeSamples); the new
   * particles of refinement are then estimated (EstimatedParticles), the
   * seed and the automatic scales are those of the step at StartTime, the
   * release interval may be at most the input's smallest step spacing
   * (longer: an error; an automatic one is shortened to it, the automatic
   * NumberOfSteps lengthened to keep the span), and a view time after the
   * last step shows the last step (warned). A steady input or an analytic
   * field (UseAnalyticField) answers at every time: new particles are
   * integrated from their release. A steady input has no time of its own:
   * the output then declares the time range [StartTime, StartTime +
   * NumberOfSteps TimeStep] when both are set, so that ParaView's
   * animation plays it. Only FORWARD integration (BACKWARD and BOTH: an
   * error).
   */
  vtkSetClampMacro(VolumeType, int, FLOW_VOLUME, STREAK_VOLUME);
  vtkGetMacro(VolumeType, int);
  ///@}

  ///@{
  /**
   * t0, the time the seed is released at (PATH_VOLUME; the first release
   * of a STREAK_VOLUME), in the input's time units. Ignored by FLOW_VOLUME
   * and by steady fields. NaN or infinite: an error naming it. Default: 0.
   */
  vtkSetMacro(StartTime, double);
  vtkGetMacro(StartTime, double);
  ///@}

protected:
  vtkFlowVolumeFilter();
  ~vtkFlowVolumeFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The whole seed on every rank (as vtkStreamTracer asks for its source).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The input's time steps (a path volume walks them); the output keeps them.
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SeedType = POLYGON;
  double SeedCenter[3] = { 0.0, 0.0, 0.0 };
  double SeedNormal[3] = { 0.0, 0.0, 1.0 };
  double SeedRadius = 0.1;
  int NumberOfSides = 24;
  vtkTypeBool AlignSeedWithFlow = 1;
  vtkTypeBool ClampSeedToBounds = 0;
  vtkTypeBool MoveSeedIntoFlow = 0;
  double TimeStep = 0.0;
  double StepFraction = 0.01;
  int NumberOfSteps = 0;
  vtkIdType MaximumNumberOfTets = 1000000;
  int IntegrationDirection = FORWARD;
  int Integrator = DORMAND_PRINCE_5;
  int NumberOfSubSteps = 4;
  double AbsoluteTolerance = 1e-6;
  double RelativeTolerance = 1e-6;
  double MinimumStepSize = 0.0;
  double MaximumStepSize = 0.0;
  int MaximumNumberOfSubSteps = 100000;
  vtkTypeBool Refinement = 1;
  double MaximumEdgeLength = 0.0;
  double MaximumAngle = 10.0;
  int MidpointMethod = ESTIMATE;
  vtkIdType MaximumNumberOfVertices = 20000;
  vtkTypeBool DropFoldedPrisms = 1;
  vtkTypeBool ComputeDensityScale = 1;
  vtkTypeBool ComputeVolume = 1;
  vtkTypeBool ComputeSeedPoints = 0;
  int NumberOfThreads = 0;
  vtkTypeBool UseAnalyticField = 0;
  double SlabThickness = 0.0;
  int VolumeType = FLOW_VOLUME;
  double StartTime = 0.0;

private:
  // RequestData's steps (see there); each returns an error, "" when none.
  struct RunContext;
  std::string CheckParameters() const;
  std::string PrepareField(vtkDataObject* input, bool& hasPiece, flowvolumes::PreparedField& into);
  std::string ReadSeedSource(vtkInformationVector* seedInput, RunContext& ctx);
  std::string DecideRanks(bool hasPiece, RunContext& ctx);
  std::string Execute(vtkInformationVector** inputVector, RunContext& ctx,
    vtkUnstructuredGrid* output, vtkPolyData* seedOutput);
  std::string SetUpField(vtkInformationVector** inputVector, RunContext& ctx);
  std::string MakeDiskSeed(RunContext& ctx);
  void SetUpOptions(const RunContext& ctx, flowvolumes::BuilderOptions& opt);
  std::string BuildAndWrite(RunContext& ctx, vtkUnstructuredGrid* output, vtkPolyData* seedOutput);
  std::string WriteResult(RunContext& ctx, const flowvolumes::BuilderOptions& opt,
    flowvolumes::BuilderOutput& out, const std::string& message, vtkUnstructuredGrid* output,
    vtkPolyData* seedOutput);

  // Time (FlowVolumeFilterTime.cxx).
  std::string CheckTimeParameters() const;
  /// Whether this run walks the input's time steps (a path volume of a time series).
  bool WalksTimeSteps() const;
  /// t0 of the build; an unsteady field taken at the input's time (flow volume).
  void SetUpTime(vtkDataObject* input, RunContext& ctx);
  /// The field-data arrays of a path volume.
  void WriteTimeCounts(
    const RunContext& ctx, const flowvolumes::BuilderOutput& out, vtkUnstructuredGrid* output);
  /// One pass of the walk over the time steps (RequestData of a path volume).
  int RequestPathVolume(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  std::string StartWalk(vtkInformationVector** inputVector, vtkDataObject* input);
  std::string AddTimeStep(vtkDataObject* input, bool first);
  /// The step read last into the walk's field, once every rank agreed
  /// (collective: each step's pieces sampled across the ranks).
  std::string HoldTimeStep(bool first);
  /// A pass of a walk: an error when the input keeps not delivering the
  /// step asked for; wait: it comes with the next pass (every rank alike).
  std::string CheckDelivery(vtkDataObject* input, bool& wait);
  /// A pass of a walk: start it (the first pass) or read and hold the step
  /// delivered, agreed on by every rank.
  std::string ReadWalkStep(vtkInformationVector** inputVector, vtkDataObject* input);
  /// The walk's last pass: no more passes, the outputs emptied (clear), the
  /// walk's state dropped, the output's time set.
  void EndWalk(vtkInformation* request, vtkInformationVector* outputVector, bool clear);
  std::string FinishWalk(vtkUnstructuredGrid* output, vtkPolyData* seedOutput);
  /// The build of a walk started once its field and seed are set up.
  std::string StartSession(RunContext& ctx);
  /// The time the walk asks its input for (RequestUpdateExtent).
  void RequestTimeStep(vtkInformation* inInfo, vtkInformation* outInfo);
  std::unique_ptr<RunContext> Walk; ///< the walk in progress (between passes)

  // Streak volumes (FlowVolumeFilterStreak.cxx).
  struct StreakState;
  /// One pass of a streak volume walked over the input's time steps.
  int RequestStreakVolume(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  /// The step a streak walk asks for (RequestUpdateExtent).
  void RequestStreakTimeStep(vtkInformation* inInfo, vtkInformation* outInfo);
  /// Plan the frame at view time T: advance (from the last release) or rebuild.
  void PlanStreakFrame(double T);
  /// The streak volume's options and field once the seed and scales are known.
  std::string StartStreak(RunContext& ctx, vtkUnstructuredGrid* output, vtkPolyData* seedOutput);
  /// Bring the streak volume to the frame's time (and write it when last).
  std::string UpdateStreak(
    RunContext& ctx, double T, bool write, vtkUnstructuredGrid* output, vtkPolyData* seedOutput);
  /// The field-data arrays of a streak volume.
  void WriteStreakCounts(const RunContext& ctx, vtkUnstructuredGrid* output);
  /// A key of the input that changes when anything upstream is modified
  /// (not when a time request refills the data).
  unsigned long long StreakInputKey() const;
  std::unique_ptr<StreakState> Streak; ///< the streak volume kept between frames

  /// Says a warning unless one of its kind (its text without its numbers)
  /// was said since the settings last changed (see the class description).
  void Warn(const std::string& text);
  /// Warn(text) when speak (this rank speaks for the run) and text is not empty.
  void Warn(bool speak, const std::string& text);
  /// The settings that re-arm the warnings: every parameter but the seed's
  /// placement, the input and its modification time.
  std::string WarningSettings(vtkDataObject* input) const;
  std::unique_ptr<flowvolumes::WarnOnce> Warnings; ///< kinds said under the last settings

  // The input as a field (its sampler: locator, array views) is kept between
  // runs and rebuilt only when the input or the selected array changes, so
  // moving the seed costs only the advection.
  std::unique_ptr<flowvolumes::PreparedField> InputField;
  /// The input's time steps, the walk's position, the last path volume.
  std::unique_ptr<flowvolumes::TimeWalk> Time;

  vtkFlowVolumeFilter(const vtkFlowVolumeFilter&) = delete;
  void operator=(const vtkFlowVolumeFilter&) = delete;
};

#endif
