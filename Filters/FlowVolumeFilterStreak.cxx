// SPDX-License-Identifier: BSD-3-Clause
// vtkFlowVolumeFilter and streak volumes (a room of vtkFlowVolumeFilter.cxx):
// the streak volume kept between frames (flowvolumes::StreakSession), the
// frame's plan (advance from the last release, or rebuild from StartTime),
// and, for an input with time steps, the walk over the steps from the one at
// or before the last release to the first at or after the view time, one per
// pass (FlowVolumeTimeWalk.h).
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeFilterRunContext.h"
#include "FlowVolumeFilterStreak.h"
#include "FlowVolumeOutput.h"
#include "FlowVolumeTimeWalk.h"
#include "FlowVolumeWarnOnce.h"

#include <vtkAlgorithm.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

namespace
{
namespace fv = flowvolumes;

/// The view time asked of the output (NaN: none asked).
double AskedTime(vtkInformation* outInfo)
{
  return outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : std::numeric_limits<double>::quiet_NaN();
}

/// Before StartTime (to round-off): nothing released yet.
bool BeforeStart(double T, double t0)
{
  return std::isfinite(T) && T < t0 - 1e-12 * std::max(1.0, std::abs(t0));
}

/// A time in a warning, always with a decimal point, so that the warnings
/// of every frame are of one kind (FlowVolumeWarnOnce.h: "0" and "0.5" are not).
std::string TimeText(double t)
{
  std::ostringstream s;
  s.precision(17);
  s << t;
  std::string text = s.str();
  if (text.find_first_of(".en") == std::string::npos)
  {
    text += ".0";
  }
  return text;
}

/// The note said once when the view time comes before the first release.
std::string BeforeStartNote(double T, double t0)
{
  return "Flow volume: the view time " + TimeText(T) + " is before StartTime " + TimeText(t0) +
    ": nothing is released yet, the streak volume is empty until then.";
}

/// The particle advances of a streak volume so far (its work).
std::int64_t Work(const fv::StreakSession& session)
{
  const fv::StreakVolume* v = session.Get();
  return v ? v->GetStreakCounters().AdvancedParticles + v->GetStreakCounters().ViewParticles : 0;
}

/// Add a collective field's traffic to sum.
void AddTraffic(const fv::CollectiveField* f, fv::CollectiveCounters& sum)
{
  if (f)
  {
    const fv::CollectiveCounters& c = f->GetCounters();
    sum.Exchanges += c.Exchanges;
    sum.Reductions += c.Reductions;
    sum.Points += c.Points;
    sum.FirstTry += c.FirstTry;
    sum.LocalSamples += c.LocalSamples;
    sum.Bytes += c.Bytes;
  }
}

/// The largest modification time upstream of a (the algorithms, and the
/// data given with SetInputData through their trivial producers).
void UpstreamTime(vtkAlgorithm* a, vtkMTimeType& m, std::set<vtkAlgorithm*>& seen)
{
  if (!a || !seen.insert(a).second)
  {
    return;
  }
  m = std::max(m, a->GetMTime());
  for (int port = 0; port < a->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; c < a->GetNumberOfInputConnections(port); ++c)
    {
      UpstreamTime(a->GetInputAlgorithm(port, c), m, seen);
    }
  }
}

/**
 * A windowed time series seen through the held interval's ends: a time
 * within round-off of an end (a release time t0 + j dt computed a few ulps
 * past the time step it lands on) is taken at that end; beyond, the
 * TemporalField answers and counts it as outside.
 */
class RoundedTimeField : public fv::Field
{
public:
  explicit RoundedTimeField(const fv::TemporalField& field)
    : Source(field)
  {
  }
  std::unique_ptr<fv::FieldCache> NewCache() const override { return this->Source.NewCache(); }
  fv::SampleStatus Sample(
    const double x[3], double t, double v[3], fv::FieldCache& cache) const override
  {
    const double a = this->Source.GetFirstTime(), b = this->Source.GetLastTime();
    const double tol = 1e-9 * std::max(b - a, 1e-300);
    if (t < a && t >= a - tol)
    {
      t = a;
    }
    else if (t > b && t <= b + tol)
    {
      t = b;
    }
    return this->Source.Sample(x, t, v, cache);
  }
  bool IsSteady() const override { return false; }
  void GetBounds(double bounds[6]) const override { this->Source.GetBounds(bounds); }

private:
  const fv::TemporalField& Source;
};

/// The step a streak walk reads first: the one whose interval holds from
/// (at most the last but one); an error when StartTime is outside the steps.
std::string FirstStreakStep(const fv::TimeWalk& walk, double startTime, double from, int& k)
{
  std::string error = walk.FindFirstStep("StartTime", startTime, k);
  if (error.empty())
  {
    const std::vector<double>& times = walk.GetTimes();
    const int n = static_cast<int>(times.size());
    k = static_cast<int>(std::upper_bound(times.begin(), times.end(), from) - times.begin()) - 1;
    k = std::min(std::max(k, 0), n - 2);
    // A release a few ulps before a step is at that step (RoundedTimeField).
    if (k + 2 < n && times[k + 1] - from <= 1e-9 * (times[k + 1] - times[k]))
    {
      ++k;
    }
  }
  return error;
}
} // namespace

//------------------------------------------------------------------------------
unsigned long long vtkFlowVolumeFilter::StreakInputKey() const
{
  vtkMTimeType m = 0;
  std::set<vtkAlgorithm*> seen;
  auto* self = const_cast<vtkFlowVolumeFilter*>(this);
  for (int port = 0; port < self->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; c < self->GetNumberOfInputConnections(port); ++c)
    {
      UpstreamTime(self->GetInputAlgorithm(port, c), m, seen);
    }
  }
  return static_cast<unsigned long long>(m);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::PlanStreakFrame(double T)
{
  StreakState& st = *this->Streak;
  const fv::StreakVolume* v = st.Session.Get();
  st.Target = T;
  st.Advance = st.Valid && v && v->IsStarted() && st.FilterTime == this->GetMTime() &&
    st.Key == this->StreakInputKey() && std::isfinite(T) && T >= v->GetTime();
  st.WalkStart = st.Advance ? v->GetStateTime() : this->StartTime;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::RequestStreakTimeStep(vtkInformation* inInfo, vtkInformation* outInfo)
{
  fv::TimeWalk& walk = *this->Time;
  int k = 0;
  if (walk.Phase != fv::TimeWalk::Idle)
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), walk.NextTime());
    return;
  }
  const double T = AskedTime(outInfo);
  this->PlanStreakFrame(T);
  if (BeforeStart(T, this->StartTime) ||
    !FirstStreakStep(walk, this->StartTime, this->Streak->WalkStart, k).empty())
  {
    return; // nothing to read (RequestData says why)
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), walk.GetTimes()[k]);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::StartStreak(
  RunContext& ctx, vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  StreakState& st = *this->Streak;
  st.Rebuilt = false;
  st.FrameStartWork = Work(st.Session);
  if (ctx.ReuseStreak)
  {
    ctx.Seed = st.Seed;
    ctx.Scales = st.Scales;
    std::copy(st.NormalUsed, st.NormalUsed + 3, ctx.NormalUsed);
  }
  else if (ctx.Windowed)
  {
    // Every release interval within one input step (the state lags one
    // release behind, and three steps are held).
    const std::vector<double>& times = this->Time->GetTimes();
    double spacing = HUGE_VAL;
    for (std::size_t i = static_cast<std::size_t>(this->Time->Next); i + 1 < times.size(); ++i)
    {
      spacing = std::min(spacing, times[i + 1] - times[i]);
    }
    if (this->TimeStep == 0.0 && ctx.Scales.TimeStep > spacing)
    {
      if (this->NumberOfSteps == 0)
      {
        const double n = std::ceil(ctx.Scales.NumberOfSteps * ctx.Scales.TimeStep / spacing);
        ctx.Scales.NumberOfSteps =
          static_cast<int>(std::min(n, static_cast<double>(fv::MaximumAutomaticSteps)));
      }
      ctx.Scales.TimeStep = spacing;
    }
    else if (ctx.Scales.TimeStep > spacing * (1.0 + 1e-12))
    {
      std::ostringstream e;
      e.precision(17);
      e << "TimeStep (" << ctx.Scales.TimeStep << ") is longer than the input's time-step spacing ("
        << spacing << "): a streak volume of a time series releases at least once per input "
        << "step (it holds at most three steps); set TimeStep to at most " << spacing;
      return e.str();
    }
  }
  ctx.Options = std::make_unique<fv::BuilderOptions>();
  this->SetUpOptions(ctx, *ctx.Options);
  if (ctx.ReuseStreak)
  {
    std::function<void(const std::string&)> notify = ctx.Options->Notify;
    *ctx.Options = st.Options;
    ctx.Options->Notify = notify;
  }
  else if (ctx.Windowed)
  {
    st.Session.Clear(); // planned as a rebuild (a setting or the input changed)
  }
  // The view time: asked, or all layers released; within the steps.
  double T = ctx.Windowed ? st.Target : AskedTime(this->GetOutputInformation(0));
  if (!std::isfinite(T))
  {
    T = ctx.StartTime + ctx.Scales.NumberOfSteps * ctx.Scales.TimeStep;
  }
  if (ctx.Windowed && T > this->Time->GetTimes().back())
  {
    this->Warn(ctx.Speak,
      "Flow volume: the view time " + TimeText(T) + " is after the input's last time step (" +
        TimeText(this->Time->GetTimes().back()) + "): the streak volume is shown at that step.");
    T = this->Time->GetTimes().back();
  }
  ctx.ViewTime = T;
  if (ctx.Windowed)
  {
    // The walk samples the held steps (each collectively when the series is
    // split over the ranks: HoldTimeStep).
    ctx.Rounded = std::make_unique<RoundedTimeField>(*ctx.Temporal);
    ctx.Field = ctx.Rounded.get();
    return std::string();
  }
  return this->UpdateStreak(ctx, T, true, output, seedOutput);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::UpdateStreak(
  RunContext& ctx, double T, bool write, vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  StreakState& st = *this->Streak;
  const fv::BuilderOptions& opt = *ctx.Options;
  if (BeforeStart(T, opt.StartTime))
  {
    if (write)
    {
      ctx.ViewTime = T;
      this->Warn(ctx.Speak, BeforeStartNote(T, opt.StartTime));
      this->WriteStreakCounts(ctx, output);
    }
    return std::string();
  }
  const unsigned long long key =
    this->StreakInputKey() ^ (this->GetMTime() * 0x9E3779B97F4A7C15ull);
  if (ctx.Collective && ctx.Parallel.Any(!st.Session.WouldAdvance(ctx.Seed, opt, key, T)))
  {
    st.Session.Clear(); // every rank rebuilds alike (they sample together)
  }
  if (ctx.Windowed && ctx.Temporal && ctx.Temporal->GetNumberOfSnapshots() > 0)
  {
    // The field answers from the last release on (StreakVolume::AdvanceTo).
    const double from = st.Session.GetRequiredStartTime(ctx.Seed, opt, key, T);
    const double a = ctx.Temporal->GetFirstTime(), b = ctx.Temporal->GetLastTime();
    const double tol = 1e-9 * (b - a);
    if (from < a - tol || T > b + tol)
    {
      std::ostringstream e;
      e.precision(17);
      e << "the time steps held (" << a << " to " << b << ") do not cover the streak volume's "
        << "advance from " << from << " to " << T;
      return e.str();
    }
  }
  const std::string error = st.Session.Update(*ctx.Field, ctx.Seed, opt, key, T, !ctx.Windowed);
  if (st.Session.GetLastAction() == fv::StreakSession::Rebuilt)
  {
    st.Rebuilt = true;
    st.FrameStartWork = 0;
  }
  if (!error.empty())
  {
    st.Valid = false;
    st.Session.Clear();
    return "Cannot build the streak volume: " + error + ".";
  }
  st.Valid = true;
  st.FilterTime = this->GetMTime();
  st.Key = this->StreakInputKey();
  st.Seed = ctx.Seed;
  st.Scales = ctx.Scales;
  st.Options = opt;
  st.Options.Notify = nullptr;
  std::copy(ctx.NormalUsed, ctx.NormalUsed + 3, st.NormalUsed);
  if (!write)
  {
    return std::string();
  }
  ctx.ViewTime = T;
  ctx.Phase = "writing the streak volume";
  fv::BuilderOutput out;
  st.Session.Get()->Write(out);
  const std::string message = st.Session.Get()->Warnings(out);
  ++st.Frames;
  if (ctx.Windowed && ctx.Collective)
  {
    // The traffic of the seed's sampling and of every step's this frame.
    ctx.Traffic = fv::CollectiveCounters();
    AddTraffic(ctx.CollectiveField.get(), ctx.Traffic);
    for (const auto& f : ctx.StepFields)
    {
      AddTraffic(f.get(), ctx.Traffic);
    }
  }
  return this->WriteResult(ctx, opt, out, message, output, seedOutput);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::WriteStreakCounts(const RunContext& ctx, vtkUnstructuredGrid* output)
{
  const StreakState& st = *this->Streak;
  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkIntArray> type;
  type->SetName("VolumeType");
  type->InsertNextValue(STREAK_VOLUME);
  fd->AddArray(type);
  fv::WriteValue(fd, "StartTime", this->StartTime);
  fv::WriteValue(fd, "ViewTime", ctx.ViewTime);
  const bool empty = BeforeStart(ctx.ViewTime, this->StartTime) || !st.Session.Get();
  fv::WriteValue(fd, "StreakAction", empty ? 0 : (st.Rebuilt ? 2 : 1));
  fv::WriteValue(fd, "StreakRebuilds", static_cast<double>(st.Session.GetRebuilds()));
  fv::WriteValue(fd, "FrameParticleAdvances",
    empty ? 0.0 : static_cast<double>(Work(st.Session) - st.FrameStartWork));
  const fv::StreakCounters none;
  const fv::StreakCounters& c = empty ? none : st.Session.Get()->GetStreakCounters();
  const std::pair<const char*, std::int64_t> counts[] = { { "Releases", c.Releases },
    { "DroppedReleases", c.DroppedReleases }, { "ExactParticles", c.ExactParticles },
    { "EstimatedParticles", c.EstimatedParticles },
    { "SplitsRefusedByTetBudget", c.SplitsRefusedByTetBudget }, { "GridSteps", c.GridSteps },
    { "AdvancedParticles", c.AdvancedParticles }, { "ViewParticles", c.ViewParticles } };
  for (const auto& count : counts)
  {
    fv::WriteValue(fd, count.first, static_cast<double>(count.second));
  }
  const fv::StreakTruncation cut =
    empty ? fv::StreakTruncation() : st.Session.Get()->GetTruncation();
  fv::WriteValue(fd, "UnresolvedLayersLeftOut", cut.LayersLeftOut);
  fv::WriteValue(fd, "StreakEndAge", cut.EndAge);
  if (ctx.Windowed)
  {
    fv::WriteValue(fd, "TimeStepsRead", static_cast<double>(this->Time->Read));
    fv::WriteValue(fd, "TimeStepsHeld", ctx.Temporal ? ctx.Temporal->GetPeakSnapshots() : 0);
    fv::WriteValue(fd, "OutsideTimeSamples",
      ctx.Temporal ? static_cast<double>(ctx.Temporal->GetOutsideSamples()) : 0.0);
  }
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestStreakVolume(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* seedOutput = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  if (seedOutput)
  {
    seedOutput->Initialize();
  }
  fv::TimeWalk& walk = *this->Time;
  StreakState& st = *this->Streak;
  const fv::ParallelContext ranks(vtkMultiProcessController::GetGlobalController());
  std::string error;
  bool done = false; // the frame is written (or empty)
  if (walk.Phase == fv::TimeWalk::Idle)
  {
    this->Warnings->Rearm(this->WarningSettings(input));
    const double T = AskedTime(outputVector->GetInformationObject(0));
    this->PlanStreakFrame(T);
    if (ranks.Any(!st.Advance))
    {
      st.Advance = false; // every rank rebuilds alike
      st.WalkStart = this->StartTime;
    }
    error = input ? this->CheckParameters() : "no input field";
    int k = 0;
    if (error.empty())
    {
      error = FirstStreakStep(walk, this->StartTime, st.WalkStart, k);
    }
    if (error.empty() && BeforeStart(T, this->StartTime))
    {
      // Nothing released yet: an empty streak volume, said once.
      RunContext ctx(vtkMultiProcessController::GetGlobalController());
      ctx.ViewTime = T;
      this->Warn(ranks.GetRank() == 0, BeforeStartNote(T, this->StartTime));
      this->WriteStreakCounts(ctx, output);
      done = true;
    }
    else if (error.empty())
    {
      error = walk.Begin("StartTime", walk.GetTimes()[k]);
    }
  }
  bool more = false;
  walk.Passes += done ? 0 : 1;
  if (done || !error.empty())
  {
    // the frame is empty, or the error is said below
  }
  else if (!(error = this->CheckDelivery(input, more)).empty() || more)
  {
    // an error, said below, or the step asked for comes with the next pass
  }
  else
  {
    const bool first = walk.Phase == fv::TimeWalk::Starting;
    error = this->ReadWalkStep(inputVector, input);
    RunContext* ctx = this->Walk.get();
    const bool working = error.empty() && ctx && !ctx->Idle && ctx->Options;
    const double tj = walk.NextTime();
    const bool last =
      working && (tj >= ctx->ViewTime || walk.Next + 1 >= static_cast<int>(walk.GetTimes().size()));
    // A step before the last frame's view time (the walk starts at the last
    // release before it) crosses no release: nothing to advance yet.
    const double target = working ? std::min(tj, ctx->ViewTime) : tj;
    const fv::StreakVolume* kept = st.Session.Get();
    if (working && !first && (last || !kept || target >= kept->GetTime()))
    {
      ctx->Phase = "advancing the streak volume";
      error = this->UpdateStreak(*ctx, target, last, output, seedOutput);
    }
    // The first pass only holds one step: it always goes on.
    const bool going = error.empty() && working && (first || !last) &&
      walk.Next + 1 < static_cast<int>(walk.GetTimes().size());
    more = ranks.Any(going);
    if (error.empty() && more)
    {
      ++walk.Next;
    }
  }
  error = ranks.AgreeOnError(error);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    st.Valid = false;
    st.Session.Clear();
  }
  if (!more || !error.empty())
  {
    this->EndWalk(request, outputVector, !error.empty());
    return error.empty() ? 1 : 0;
  }
  request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
  return 1;
}
