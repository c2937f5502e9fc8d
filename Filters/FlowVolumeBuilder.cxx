// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeBuilder.h"

#include "FlowVolumeFront.h"
#include "FlowVolumeLayer.h"
#include "FlowVolumeParticlePool.h"
#include "FlowVolumeSeed.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flowvolumes
{
namespace
{
/// The integrator's options: the builder's, with its time step and start time.
IntegratorOptions IntegratorOptionsOf(const BuilderOptions& options)
{
  IntegratorOptions integrator = options.Integrator;
  integrator.TimeStep = options.TimeStep;
  integrator.StartTime = options.StartTime;
  return integrator;
}

/// What helps against folds, as measured (docs/stability.md, "Folds").
const char* const FoldAdvice =
  "where the surfaces lie almost along the flow (a seed straddling a stagnation line, whose "
  "surface wraps the obstacle), straight prisms fold at any time step, and a smaller one or "
  "finer refinement shrinks that only slowly; a seed moved off the stagnation line, or fewer "
  "steps, avoids it (near a vortex core, where the flow turns within one step, a smaller time "
  "step does help)";

/// The warnings about prisms that fold over: dropped (DropFoldedPrisms),
/// above 1% of the tets or of the volume; or written as inverted tets, above
/// 1% of the tets.
void FoldWarnings(const BuilderCounters& counters, std::int64_t nTets, std::ostringstream& w)
{
  // How much smaller the flow volume is without them: their signed volume
  // (inverted tets cancel the overlaps) against the volume with them.
  const double all = counters.WrittenVolume + counters.FoldedNetVolume;
  const double share = all > 0.0 ? 100.0 * std::max(0.0, counters.FoldedNetVolume) / all : 0.0;
  if (counters.FoldedTets > 0 &&
    ((counters.FoldedTets * 100 > nTets + counters.FoldedTets) || share > 1.0))
  {
    std::ostringstream percent;
    percent << std::setprecision(2) << share;
    w << counters.FoldedPrisms << " prisms (" << counters.FoldedTets
      << " tetrahedra) folded over and were left out, and the flow volume is " << percent.str()
      << "% smaller without them: " << FoldAdvice
      << "; DropFoldedPrisms off keeps them, as inverted tetrahedra\n";
  }
  if (nTets > 0 && counters.InvertedTets * 100 > nTets)
  {
    w << counters.InvertedTets << " of " << nTets
      << " tetrahedra are inverted (their prisms fold over): " << FoldAdvice
      << "; DropFoldedPrisms on leaves such prisms out\n";
  }
}

/// The warnings of a successful run (one per line): what the counters say
/// the user should know.
std::string WarningReport(
  const BuilderCounters& counters, const BuilderOptions& options, std::int64_t nTets)
{
  const RefinementOptions& refinement = options.Refinement;
  std::ostringstream w;
  if (counters.CapReachedAtStep >= 0)
  {
    w << "the vertex cap (" << refinement.MaximumNumberOfVertices << ") was reached at step "
      << counters.CapReachedAtStep << "; " << counters.SplitsRefusedByCap
      << " edge splits were refused\n";
  }
  if (counters.TetBudgetReachedAtStep > 0)
  {
    w << "the work budget MaximumNumberOfTets (" << options.MaximumNumberOfTets
      << ") was reached at step " << counters.TetBudgetReachedAtStep << " of "
      << options.NumberOfSteps
      << ": the flow volume ends there (raise MaximumNumberOfTets, or lower NumberOfSteps or "
         "MaximumNumberOfVertices)\n";
  }
  if (counters.VerticesStalled > 0)
  {
    w << counters.VerticesStalled << " vertices stopped: the sub-step cap per layer was reached\n";
  }
  if (counters.Integration.StabilityLimited > 0)
  {
    w << counters.Integration.StabilityLimited
      << " RK4 sub-steps were beyond the stability limit of the field (stiff): the step was "
         "shortened; DOPRI5 or a smaller time step is cheaper\n";
  }
  if (counters.Integration.ForcedMinimum > 0)
  {
    w << counters.Integration.ForcedMinimum
      << " sub-steps were accepted at the minimum step size above the tolerance\n";
  }
  if (counters.DegenerateSeedTriangles > 0)
  {
    w << counters.DegenerateSeedTriangles << " degenerate seed triangles were skipped\n";
  }
  if (counters.SeedVerticesOutside > 0)
  {
    w << counters.SeedVerticesOutside
      << " seed vertices lie outside the field (or at non-finite velocities): the "
      << counters.SeedTrianglesOutside
      << " seed triangles that use them were left out, the flow volume starts from the part of "
         "the seed inside the field\n";
  }
  FoldWarnings(counters, nTets, w);
  if (nTets == 0)
  {
    w << "the flow volume is empty: no tetrahedron has a positive volume";
    if (counters.DroppedTets > 0)
    {
      w << " (" << counters.DroppedTets << " were dropped as flat: |6 V| below "
        << options.DegenerateVolumeTolerance
        << " of their longest edge cubed; a seed "
           "that lies along the flow, or one much smaller than the distance the flow moves it in "
           "one TimeStep (needles), makes only such tets: turn the seed across the flow, or use "
           "a larger seed or a smaller TimeStep)";
    }
    w << "\n";
  }
  return w.str();
}

/**
 * One run of the builder: the particle pool, the front and the layer it
 * writes, and the steps of the algorithm (FlowVolumeBuilder.h) over them.
 */
class Build
{
public:
  Build(const Field& field, const BuilderOptions& options, BuilderOutput& out,
    const Builder::ProgressFunction& progress)
    : Options(options)
    , Out(out)
    , Progress(progress)
    , Integrator(IntegratorOptionsOf(options))
    , Pool(field, this->Integrator, options.ComputeDensityScale, out.Counters.Integration)
    , Surface(this->Pool, options.Refinement, out.Counters)
    , Layers(this->Pool, options, out)
  {
    this->Pool.SetProgress(progress);
  }

  /// The options checked and S0 made (Failure: message says why).
  Builder::Result Begin(const SeedSurface& seed, std::string& message);
  /// The layers whose top surface is at most until, and every live
  /// particle carried to until (Builder::Run: until = +inf).
  Builder::Result RunUntil(double until);
  /// Why vertices stopped; the warnings (into message).
  void End(std::string& message);
  /// No layer left to build (all built, the front stopped, or the budget).
  bool IsDone() const { return this->Stopped || this->Next >= this->Options.NumberOfSteps; }
  int GetLayersDone() const { return this->Next; }
  double GetTime() const { return this->Now; }

private:
  std::string Start(const SeedSurface& seed);
  void AdvectSurface(int n, double tNext);
  std::vector<int> RefineSurface(int step);
  void RenewMidpoints(double tNext, bool dead, const std::vector<int>& splits);
  bool WithinBudget(int n, std::int64_t tetsBefore);

  const BuilderOptions& Options;
  BuilderOutput& Out;
  const Builder::ProgressFunction& Progress;
  const IntegratorOptions Integrator;
  ParticlePool Pool;
  Front Surface;
  Layer Layers;
  bool Projected = false; ///< the budget's early warning was given
  int Next = 0;           ///< the next layer to build
  bool Stopped = false;   ///< the front stopped, or the budget ended the run
  double Now = 0.0;       ///< the time every live particle stands at
  std::chrono::steady_clock::time_point Started = std::chrono::steady_clock::now();
};

//------------------------------------------------------------------------------
// S0: the seed checked and oriented, the collapse scale, S0 refined, its
// points written.
std::string Build::Start(const SeedSurface& seed)
{
  std::vector<int> vertexParticles;
  std::vector<Triangle> triangles;
  SeedReport report;
  const std::string error = SetUpSeed(seed, this->Pool, vertexParticles, triangles, report);
  this->Out.Counters.DegenerateSeedTriangles += report.DegenerateTriangles;
  this->Out.Counters.SeedVerticesOutside += report.VerticesOutside;
  this->Out.Counters.SeedTrianglesOutside += report.TrianglesOutside;
  if (!error.empty())
  {
    return error;
  }
  this->Surface.Start(std::move(vertexParticles), std::move(triangles));
  // The squared length below which geometry is collapsed (a sink): 1e-9
  // seed edge, or 10x the DOPRI5 absolute tolerance (positions below it are
  // integration noise), the latter counting only up to 1e-3 of the seed's
  // edge: a loose tolerance must not drop a flow volume that is merely
  // small. Such edges are not split, such tetrahedra are dropped.
  const double noise = this->Integrator.Method == IntegratorOptions::DOPRI5
    ? 10.0 * this->Integrator.AbsoluteTolerance
    : 0.0;
  const double seedEdge2 = report.LongestEdge2;
  const double collapsed2 = std::max(1e-18 * seedEdge2, std::min(noise * noise, 1e-6 * seedEdge2));
  this->Surface.SetCollapsedLength2(collapsed2);
  this->Layers.SetCollapsedLength2(collapsed2);
  this->Surface.RefineSeed();
  this->Surface.GetSurface(this->Out.Seed);
  this->Layers.EmitSeedSurface(this->Surface, this->Options.NumberOfSteps);
  return std::string();
}

//------------------------------------------------------------------------------
// Step 1: every live particle (vertices and midpoints) to t_n+1.
void Build::AdvectSurface(int n, double tNext)
{
  const int nSteps = this->Options.NumberOfSteps;
  std::vector<int> active;
  for (int i = 0; i < this->Pool.Size(); ++i)
  {
    if (this->Pool.IsAlive(i) && this->Pool.Get(i).State == ParticleState::Active)
    {
      active.push_back(i);
    }
  }
  this->Pool.SetProgressRange(static_cast<double>(n) / nSteps, (n + 0.9) / nSteps);
  this->Pool.Advect(active, tNext);
  this->Pool.SetProgressRange((n + 0.9) / nSteps, (n + 1.0) / nSteps);
  if (n == 0 && this->Options.ComputeDensityScale)
  {
    this->Pool.StoreAllImages();
  }
}

//------------------------------------------------------------------------------
// Step 4: the edges of S_step to split, split on the front and in the layer
// (with the images of the new vertices for the density scale).
std::vector<int> Build::RefineSurface(int step)
{
  std::vector<int> splits;
  if (!this->Surface.Refines())
  {
    this->Surface.ForgetSplits();
    return splits;
  }
  splits = this->Surface.ChooseSplits(step);
  this->Surface.Split(splits);
  this->Layers.Bisect(this->Surface, splits, step);
  if (this->Options.ComputeDensityScale && this->Options.Windowed)
  {
    // No history: the image of a new vertex is estimated from the split
    // edge's ends.
    for (int v = this->Surface.GetFirstNewVertex(); v < this->Surface.GetNumberOfVertices(); ++v)
    {
      const int p = this->Surface.VertexParticle(v);
      if (!this->Pool.HasImageOf(p))
      {
        const std::array<int, 2>& ends = this->Surface.GetParents(v);
        const double* a = this->Pool.Image(this->Surface.VertexParticle(ends[0]));
        const double* b = this->Pool.Image(this->Surface.VertexParticle(ends[1]));
        const double x[3] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
        this->Pool.SetImage(p, x);
        ++this->Out.Counters.EstimatedImages;
      }
    }
  }
  else if (this->Options.ComputeDensityScale)
  {
    std::vector<int> fresh;
    for (int v = this->Surface.GetFirstNewVertex(); v < this->Surface.GetNumberOfVertices(); ++v)
    {
      fresh.push_back(this->Surface.VertexParticle(v));
    }
    this->Pool.ComputeImages(fresh);
  }
  return splits;
}

//------------------------------------------------------------------------------
// Step 6, with refinement: the edges of the new front where it changed
// (triangles died or split), with midpoints for the new edges (re-advected
// from S0 to tNext, or estimated).
void Build::RenewMidpoints(double tNext, bool dead, const std::vector<int>& splits)
{
  if (!this->Surface.Refines() || !(dead || !splits.empty()))
  {
    return;
  }
  std::vector<int> readvect;
  const bool asked = this->Options.Refinement.Midpoints == RefinementOptions::Readvect;
  const bool exact = asked && !this->Options.Windowed; // no history to re-advect from
  const int made = this->Surface.BuildEdges(tNext, exact ? &readvect : nullptr);
  if (asked && !exact)
  {
    this->Out.Counters.EstimatedMidpoints += made;
  }
  if (exact && !readvect.empty())
  {
    if (this->Options.ComputeDensityScale)
    {
      this->Pool.Advect(readvect, this->Options.StartTime + this->Options.TimeStep);
      this->Pool.StoreImages(readvect);
    }
    this->Pool.Advect(readvect, tNext);
  }
}

//------------------------------------------------------------------------------
// After layer n: false when the work budget ends the flow volume there (the
// early warning once the layers' growth projects past it).
bool Build::WithinBudget(int n, std::int64_t tetsBefore)
{
  const std::int64_t budget = this->Options.MaximumNumberOfTets;
  if (budget <= 0)
  {
    return true;
  }
  const std::int64_t tets = this->Out.GetNumberOfTets();
  const int nSteps = this->Options.NumberOfSteps;
  if (tets >= budget && n + 1 < nSteps)
  {
    this->Out.Counters.TetBudgetReachedAtStep = n + 1;
    return false;
  }
  const double layer = static_cast<double>(tets - tetsBefore);
  const double projected = static_cast<double>(tets) + layer * (nSteps - n - 1);
  if (!this->Projected && n + 1 < nSteps && projected > static_cast<double>(budget) &&
    this->Options.Notify)
  {
    this->Projected = true;
    const double left = layer > 0.0 ? (static_cast<double>(budget) - tets) / layer : 0.0;
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Started).count();
    std::ostringstream w;
    w.precision(3);
    w << "at " << tets << " tetrahedra after step " << n + 1 << " of " << nSteps << ", growing by "
      << static_cast<std::int64_t>(layer) << " a step, the flow volume would reach about "
      << projected << " tetrahedra, past the work budget MaximumNumberOfTets (" << budget
      << "): it will end near step " << n + 1 + static_cast<int>(std::ceil(left)) << ", in about "
      << std::max(1.0, std::round(seconds / (n + 1) * (n + 1 + std::ceil(left)))) << " s in all";
    this->Options.Notify(w.str());
  }
  return true;
}

//------------------------------------------------------------------------------
Builder::Result Build::Begin(const SeedSurface& seed, std::string& message)
{
  message = CheckBuilderOptions(this->Options);
  if (message.empty())
  {
    message = this->Start(seed);
  }
  this->Now = this->Options.StartTime;
  return message.empty() ? Builder::Success : Builder::Failure;
}

//------------------------------------------------------------------------------
Builder::Result Build::RunUntil(double until)
{
  const int nSteps = this->Options.NumberOfSteps;
  // DOPRI5 steps no further than the last surface, nor than the field
  // answers (a windowed time series: its step time until, so no step
  // crosses the kink of the linear interpolation in time there).
  this->Pool.SetHorizon(std::min(until, this->Options.StartTime + nSteps * this->Options.TimeStep));
  while (!this->IsDone())
  {
    const int n = this->Next;
    const std::int64_t tetsBefore = this->Out.GetNumberOfTets();
    const double tNext = this->Options.StartTime + (n + 1) * this->Options.TimeStep;
    if (tNext > until)
    {
      // The field answers only up to until: the particles go that far, the
      // layer is finished later.
      if (until > this->Now)
      {
        std::vector<int> active;
        for (int i = 0; i < this->Pool.Size(); ++i)
        {
          if (this->Pool.IsAlive(i) && this->Pool.Get(i).State == ParticleState::Active)
          {
            active.push_back(i);
          }
        }
        this->Pool.SetProgressRange(static_cast<double>(n) / nSteps, (n + 0.9) / nSteps);
        this->Pool.Advect(active, until);
        this->Now = until;
      }
      return Builder::Success;
    }
    // 1. Advect every live particle (vertices and midpoints) to t_n+1.
    this->AdvectSurface(n, tNext);
    this->Now = tNext;
    // 2. Points of S_n+1: moving vertices and those that stopped in this layer.
    this->Layers.EmitSurface(this->Surface, n + 1);
    // 3. Prisms of layer n, three tets each.
    this->Surface.StartChildren();
    this->Layers.BuildPrisms(this->Surface);
    // 4. Refinement on S_n+1, bisecting layer n to stay conforming.
    const std::vector<int> splits = this->RefineSurface(n + 1);
    // 5. Emit layer n.
    this->Layers.Finish(n);
    // 6. The next front: children of the triangles that still move.
    const bool dead = this->Surface.Advance(this->Layers.GetDeadPrisms());
    this->RenewMidpoints(tNext, dead, splits);
    this->Next = n + 1;
    if (this->Progress && !this->Progress(static_cast<double>(n + 1) / nSteps))
    {
      return Builder::Aborted;
    }
    // Everything stopped, or the work budget ends the flow volume here.
    this->Stopped = this->Surface.GetTriangles().empty() || !this->WithinBudget(n, tetsBefore);
  }
  return Builder::Success;
}

//------------------------------------------------------------------------------
void Build::End(std::string& message)
{
  // Why vertices stopped; what to tell the user.
  this->Surface.CountStoppedVertices(this->Out.Counters);
  message = WarningReport(this->Out.Counters, this->Options, this->Out.GetNumberOfTets());
}

/// A failed or aborted run leaves its counters alone in out.
void KeepCountersOnly(BuilderOutput& out)
{
  const BuilderCounters keep = out.Counters;
  out.Clear();
  out.Counters = keep;
}

/// Runs step() with the builder's failure modes as results.
template <typename Step>
Builder::Result Guarded(BuilderOutput& out, std::string& message, Step step)
{
  Builder::Result r;
  try
  {
    r = step();
  }
  catch (const AbortSignal&)
  {
    r = Builder::Aborted;
  }
  catch (const std::bad_alloc&)
  {
    message = "out of memory";
    r = Builder::Failure;
  }
  catch (const std::overflow_error& e)
  {
    message = e.what();
    r = Builder::Failure;
  }
  if (r != Builder::Success)
  {
    KeepCountersOnly(out);
  }
  return r;
}

} // namespace

//------------------------------------------------------------------------------
std::string CheckBuilderOptions(const BuilderOptions& options)
{
  if (!std::isfinite(options.TimeStep) || !(options.TimeStep > 0.0))
  {
    std::ostringstream e;
    e << "TimeStep must be finite and above " << 0.0 << " (it is " << options.TimeStep << ")";
    return e.str();
  }
  if (options.NumberOfSteps < 1)
  {
    return "NumberOfSteps must be at least 1 (it is " + std::to_string(options.NumberOfSteps) + ")";
  }
  if (!std::isfinite(options.StartTime) ||
    !std::isfinite(options.StartTime + options.NumberOfSteps * options.TimeStep))
  {
    std::ostringstream e;
    e << "StartTime must be finite, and so must its last surface's time (it is "
      << options.StartTime << ")";
    return e.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
Builder::Result Builder::Run(const Field& field, const SeedSurface& seed,
  const BuilderOptions& options, BuilderOutput& out, std::string& message,
  const ProgressFunction& progress)
{
  out.Clear();
  message.clear();
  return Guarded(out, message,
    [&]
    {
      Build build(field, options, out, progress);
      Result r = build.Begin(seed, message);
      if (r == Success)
      {
        r = build.RunUntil(HUGE_VAL);
      }
      if (r == Success)
      {
        build.End(message);
      }
      return r;
    });
}

//------------------------------------------------------------------------------
struct BuildSession::Internals
{
  Internals(const BuilderOptions& options, const Builder::ProgressFunction& progress)
    : Options(options)
    , Progress(progress)
  {
  }
  const BuilderOptions Options;
  const Builder::ProgressFunction Progress;
  std::unique_ptr<Build> Run;
  bool Failed = false;
};

//------------------------------------------------------------------------------
BuildSession::BuildSession(const Field& field, const BuilderOptions& options, BuilderOutput& out,
  const Builder::ProgressFunction& progress)
  : Field_(field)
  , Out(out)
  , P(new Internals(options, progress))
{
}

//------------------------------------------------------------------------------
BuildSession::~BuildSession() = default;

//------------------------------------------------------------------------------
Builder::Result BuildSession::Start(const SeedSurface& seed, std::string& message)
{
  this->Out.Clear();
  message.clear();
  const Builder::Result r = Guarded(this->Out, message,
    [&]
    {
      this->P->Run =
        std::make_unique<Build>(this->Field_, this->P->Options, this->Out, this->P->Progress);
      return this->P->Run->Begin(seed, message);
    });
  this->P->Failed = r != Builder::Success;
  return r;
}

//------------------------------------------------------------------------------
Builder::Result BuildSession::RunUntil(double time, std::string& message)
{
  message.clear();
  if (!this->P->Run || this->P->Failed)
  {
    message = "the build was not started, or has failed";
    return Builder::Failure;
  }
  const Builder::Result r =
    Guarded(this->Out, message, [&] { return this->P->Run->RunUntil(time); });
  this->P->Failed = r != Builder::Success;
  return r;
}

//------------------------------------------------------------------------------
bool BuildSession::IsDone() const
{
  return !this->P->Run || this->P->Failed || this->P->Run->IsDone();
}

//------------------------------------------------------------------------------
int BuildSession::GetLayersDone() const
{
  return this->P->Run ? this->P->Run->GetLayersDone() : 0;
}

//------------------------------------------------------------------------------
double BuildSession::GetTime() const
{
  return this->P->Run ? this->P->Run->GetTime() : this->P->Options.StartTime;
}

//------------------------------------------------------------------------------
Builder::Result BuildSession::Finish(std::string& message)
{
  message.clear();
  if (!this->P->Run || this->P->Failed)
  {
    message = "the build was not started, or has failed";
    return Builder::Failure;
  }
  const Builder::Result r = Guarded(this->Out, message,
    [&]
    {
      this->P->Run->End(message);
      return Builder::Success;
    });
  this->P->Run.reset();
  return r;
}

} // namespace flowvolumes
