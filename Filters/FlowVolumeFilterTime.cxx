// SPDX-License-Identifier: BSD-3-Clause
// vtkFlowVolumeFilter and time (a room of vtkFlowVolumeFilter.cxx): the
// volume type and start time, the time steps asked of the input, and the
// walk of a path volume over them, one time step per pass
// (FlowVolumeTimeWalk.h).
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeFilterRunContext.h"
#include "FlowVolumeFilterStreak.h"
#include "FlowVolumeOutput.h"
#include "FlowVolumeTimeWalk.h"
#include "FlowVolumeWarnOnce.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <sstream>

namespace
{
namespace fv = flowvolumes;

/// The output's time: the one asked for downstream (the path volume does not
/// depend on it), so the executive does not run the filter again for it.
void SetOutputTime(vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    vtkDataObject* out = outInfo->Get(vtkDataObject::DATA_OBJECT());
    if (out && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      out->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
        outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
    }
  }
}

std::string StepName(int k, double t)
{
  std::ostringstream s;
  s.precision(15);
  s << "time step " << k << " (t = " << t << ")";
  return s.str();
}
} // namespace

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::CheckTimeParameters() const
{
  if (!std::isfinite(this->StartTime))
  {
    std::ostringstream e;
    e << "StartTime must be finite (it is " << this->StartTime << ")";
    return e.str();
  }
  if (this->VolumeType == STREAK_VOLUME && this->IntegrationDirection != FORWARD)
  {
    return "a streak volume integrates forward only: the seed keeps releasing smoke that the flow "
           "carries downstream (set IntegrationDirection to FORWARD)";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkFlowVolumeFilter::WalksTimeSteps() const
{
  return (this->VolumeType == PATH_VOLUME || this->VolumeType == STREAK_VOLUME) &&
    this->Time->HasTimeSteps() && !this->UseAnalyticField;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // A flow volume keeps the input's TIME_STEPS and TIME_RANGE (the
  // executive's default copy): it is the field at the view time; so does a
  // streak volume (it changes with the view time).
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  this->Time->ReadTimeSteps(inInfo);
  if (this->VolumeType == PATH_VOLUME)
  {
    // A path volume does not depend on the view time: no time of its own (as
    // Temporal Statistics), so the executive runs it only when it or its
    // input changes, and a display does not take it again at every frame.
    // ParaView's animation still has the input's time steps (the source's).
    for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    {
      vtkInformation* outInfo = outputVector->GetInformationObject(port);
      outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    }
  }
  // A streak volume of a steady input changes with the view time: its time
  // range, so that the executive runs it again as the animation plays.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const double span = this->TimeStep * this->NumberOfSteps;
  if (this->VolumeType == STREAK_VOLUME && outInfo &&
    !(inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE())) && span > 0.0 &&
    std::isfinite(span) && std::isfinite(this->StartTime))
  {
    const double range[2] = { this->StartTime, this->StartTime + span };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::RequestTimeStep(vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (inInfo && this->WalksTimeSteps() && this->VolumeType == STREAK_VOLUME)
  {
    this->RequestStreakTimeStep(inInfo, outInfo); // FlowVolumeFilterStreak.cxx
    return;
  }
  if (!inInfo || !this->WalksTimeSteps())
  {
    return; // the time asked for downstream (the executive's default copy)
  }
  fv::TimeWalk& walk = *this->Time;
  double t = 0.0;
  int k = 0;
  if (walk.Phase != fv::TimeWalk::Idle)
  {
    t = walk.NextTime();
  }
  else if (walk.GetResultFilterTime() == this->GetMTime())
  {
    t = walk.GetLastTime(); // the input as it is: the last path volume may be reused
  }
  else if (walk.FindFirstStep("StartTime", this->StartTime, k).empty())
  {
    t = walk.GetTimes()[k];
  }
  else
  {
    return; // RequestData says why
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), t);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetUpTime(vtkDataObject* input, RunContext& ctx)
{
  ctx.StartTime = 0.0; // a steady field: the same flow volume at every t0, bit for bit
  if (this->VolumeType == STREAK_VOLUME)
  {
    ctx.StartTime = this->StartTime; // the first release, steady field or not
    ctx.StreakVolume = true;
  }
  else if (ctx.Windowed)
  {
    ctx.StartTime = this->StartTime;
    ctx.PathVolume = true;
  }
  else if (this->VolumeType == PATH_VOLUME && ctx.Field->IsSteady() &&
    !this->Time->GetTimes().empty() && !this->UseAnalyticField)
  {
    // Time steps all at one time (one step, or ForceTime): nothing to walk.
    std::ostringstream w;
    w.precision(15);
    w << "Flow volume: the input has only one time (t = " << this->Time->GetTimes()[0]
      << "): the path volume is the flow volume of that field, taken as steady.";
    this->Warn(ctx.Speak, w.str());
  }
  else if (!ctx.Field->IsSteady() && this->VolumeType == PATH_VOLUME)
  {
    ctx.StartTime = this->StartTime; // a field that answers at every time (analytic)
    ctx.PathVolume = true;
  }
  else if (!ctx.Field->IsSteady())
  {
    // A flow volume: the field at the input's time, taken as steady.
    const double t = input && input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())
      ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
      : 0.0;
    ctx.Frozen = std::make_unique<fv::FrozenField>(*ctx.Field, t);
    ctx.Field = ctx.Frozen.get();
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::WriteTimeCounts(
  const RunContext& ctx, const fv::BuilderOutput& out, vtkUnstructuredGrid* output)
{
  if (this->VolumeType == FLOW_VOLUME)
  {
    return; // no new arrays: flow volumes as before
  }
  if (ctx.StreakVolume)
  {
    this->WriteStreakCounts(ctx, output); // FlowVolumeFilterStreak.cxx
    return;
  }
  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkIntArray> type;
  type->SetName("VolumeType");
  type->InsertNextValue(ctx.PathVolume ? PATH_VOLUME : FLOW_VOLUME); // steady: a flow volume
  fd->AddArray(type);
  fv::WriteValue(fd, "StartTime", ctx.StartTime);
  if (!ctx.Windowed)
  {
    return;
  }
  const fv::BuilderOptions& opt = *ctx.Options;
  const int layers = ctx.LayersDone;
  fv::WriteValue(fd, "TimeStepsRead", static_cast<double>(this->Time->Read));
  fv::WriteValue(fd, "TimeStepsHeld", ctx.Temporal ? ctx.Temporal->GetPeakSnapshots() : 0);
  fv::WriteValue(fd, "OutsideTimeSamples",
    ctx.Temporal ? static_cast<double>(ctx.Temporal->GetOutsideSamples()) : 0.0);
  fv::WriteValue(fd, "EstimatedMidpoints", static_cast<double>(out.Counters.EstimatedMidpoints));
  fv::WriteValue(fd, "EstimatedImages", static_cast<double>(out.Counters.EstimatedImages));
  fv::WriteValue(fd, "PathEndTime", opt.StartTime + layers * opt.TimeStep);
  fv::WriteValue(fd, "PathStepsMissing", ctx.SeriesEnded ? opt.NumberOfSteps - layers : 0);
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestPathVolume(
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
  const fv::ParallelContext ranks(vtkMultiProcessController::GetGlobalController());
  std::string error;
  if (walk.Phase == fv::TimeWalk::Idle)
  {
    // Only the view time changed (every rank alike): the last path volume.
    if (!ranks.Any(!walk.Reusable(this->GetMTime(), input)))
    {
      walk.Restore(output, seedOutput);
      SetOutputTime(outputVector);
      return 1;
    }
    walk.Forget();
    this->Warnings->Rearm(this->WarningSettings(input));
    error = input ? this->CheckParameters() : "no input field";
    if (error.empty() && this->IntegrationDirection != FORWARD)
    {
      error = "a path volume walked over the input's time steps integrates forward only (set "
              "IntegrationDirection to FORWARD)";
    }
    if (error.empty())
    {
      error = walk.Begin("StartTime", this->StartTime);
    }
  }
  bool more = false;
  ++walk.Passes;
  if (error.empty())
  {
    error = this->CheckDelivery(input, more);
  }
  if (error.empty() && !more)
  {
    const bool first = walk.Phase == fv::TimeWalk::Starting;
    error = this->ReadWalkStep(inputVector, input);
    RunContext* ctx = this->Walk.get();
    std::string message;
    if (error.empty() && ctx->Session && !first)
    {
      ctx->Phase = "building the path volume";
      fv::Builder::Result r =
        ctx->Started ? fv::Builder::Success : ctx->Session->Start(ctx->Seed, message);
      ctx->Started = true;
      if (r == fv::Builder::Success)
      {
        r = ctx->Session->RunUntil(walk.NextTime(), message);
      }
      error = r == fv::Builder::Failure ? "Cannot build the flow volume: " + message + "." : "";
      ctx->Aborted = r == fv::Builder::Aborted;
    }
    const bool going = error.empty() && ctx && !ctx->Aborted && ctx->Session &&
      (!ctx->Started || !ctx->Session->IsDone()) &&
      walk.Next + 1 < static_cast<int>(walk.GetTimes().size());
    more = ranks.Any(going);
    if (error.empty() && more)
    {
      ++walk.Next;
    }
    else if (error.empty())
    {
      error = this->FinishWalk(output, seedOutput);
    }
  }
  error = ranks.AgreeOnError(error);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
  }
  if (!more || !error.empty())
  {
    const bool keep = error.empty() && this->Walk && !this->Walk->Aborted;
    if (keep)
    {
      walk.Keep(this->GetMTime(), input, output, seedOutput);
    }
    this->EndWalk(request, outputVector, !keep);
    return error.empty() ? 1 : 0;
  }
  request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::CheckDelivery(vtkDataObject* input, bool& wait)
{
  const fv::TimeWalk& walk = *this->Time;
  const fv::ParallelContext ranks(vtkMultiProcessController::GetGlobalController());
  wait = false;
  if (walk.TooManyPasses())
  {
    return "the input does not deliver the time step asked for (" +
      StepName(walk.Next, walk.NextTime()) + ")";
  }
  wait = ranks.Any(!walk.Delivered(input)); // the step asked for comes with the next pass
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::ReadWalkStep(
  vtkInformationVector** inputVector, vtkDataObject* input)
{
  const fv::ParallelContext ranks(vtkMultiProcessController::GetGlobalController());
  const bool first = this->Time->Phase == fv::TimeWalk::Starting;
  std::string error = first ? this->StartWalk(inputVector, input) : this->AddTimeStep(input, false);
  error = ranks.AgreeOnError(error); // before the build or streak samples collectively
  if (error.empty() && !first)
  {
    error = ranks.AgreeOnError(this->HoldTimeStep(false));
  }
  return error;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::EndWalk(
  vtkInformation* request, vtkInformationVector* outputVector, bool clear)
{
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  if (clear)
  {
    vtkUnstructuredGrid::GetData(outputVector, 0)->Initialize();
    if (vtkPolyData* seedOutput = vtkPolyData::GetData(outputVector, 1))
    {
      seedOutput->Initialize();
    }
  }
  this->Time->Reset();
  this->Walk.reset();
  SetOutputTime(outputVector);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::StartWalk(vtkInformationVector** inputVector, vtkDataObject* input)
{
  this->Walk = std::make_unique<RunContext>(vtkMultiProcessController::GetGlobalController());
  RunContext& ctx = *this->Walk;
  ctx.Windowed = true;
  // A streak frame that advances keeps the seed and scales it was built with.
  ctx.ReuseStreak = this->VolumeType == STREAK_VOLUME && this->Streak->Advance;
  this->Time->Phase = fv::TimeWalk::Running;
  std::string error = this->AddTimeStep(input, true);
  if (error.empty() && this->SeedType == SOURCE)
  {
    error = this->ReadSeedSource(inputVector[1], ctx);
  }
  error = ctx.Parallel.AgreeOnError(error);
  if (error.empty())
  {
    error = this->DecideRanks(ctx.HasPiece, ctx);
  }
  if (error.empty())
  {
    error = ctx.Parallel.AgreeOnError(this->HoldTimeStep(true));
  }
  if (error.empty() && !ctx.Idle)
  {
    // The seed and the scales from the first step's field; the build starts.
    error = this->Execute(inputVector, ctx, nullptr, nullptr);
  }
  ctx.FirstStep.reset(); // held by the temporal field while it is in its window
  return error;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::StartSession(RunContext& ctx)
{
  ctx.Options = std::make_unique<fv::BuilderOptions>();
  this->SetUpOptions(ctx, *ctx.Options);
  // The build samples the time steps interpolated (each step collectively
  // when the field is split over the ranks: HoldTimeStep).
  fv::Field* field = ctx.Temporal.get();
  ctx.Field = field;
  const fv::ParallelContext& ranks = ctx.Parallel;
  const bool collective = ctx.Collective;
  auto progress = [this, &ranks, collective](double f)
  {
    this->UpdateProgress(f);
    const bool abort = this->CheckAbort();
    return !(collective ? ranks.Any(abort) : abort); // every rank stops together
  };
  // Started with the second step, when the field answers at t0 (the seed is
  // oriented along the flow there).
  ctx.Session = std::make_unique<fv::BuildSession>(*field, *ctx.Options, ctx.Out, progress);
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::AddTimeStep(vtkDataObject* input, bool first)
{
  RunContext& ctx = *this->Walk;
  fv::TimeWalk& walk = *this->Time;
  const double t = walk.NextTime();
  const std::string step = StepName(walk.Next, t);
  if (!input)
  {
    return "no input field at " + step;
  }
  // A shallow copy: the input's data object is refilled by the next step.
  auto field = std::make_shared<fv::TimeStepField>();
  field->Copy.TakeReference(input->NewInstance());
  field->Copy->ShallowCopy(input);
  bool hasPiece = false;
  std::string error = this->PrepareField(field->Copy, hasPiece, field->Prepared);
  if (!error.empty())
  {
    return first ? error : "At " + step + ": " + error;
  }
  ++walk.Read;
  const fv::DataSetFieldInfo& info = field->Prepared.GetInfo();
  vtkIdType points = 0, cells = 0;
  fv::CountPointsAndCells(field->Copy, points, cells);
  if (first)
  {
    ctx.HasPiece = hasPiece;
    ctx.FirstStep = field;
    ctx.Prepared = &field->Prepared;
    // A streak volume's state lags up to one release behind: three held.
    ctx.Temporal = std::make_unique<fv::TemporalField>(this->VolumeType == STREAK_VOLUME ? 3 : 2);
    walk.ArrayName.clear();
    walk.Points = points;
    walk.Cells = cells;
  }
  else if (hasPiece != ctx.HasPiece && !ctx.Collective)
  {
    // One rank holds the field (or serial): the same rank must hold every step.
    return "The time steps differ: " + step + (hasPiece ? " has" : " has no") +
      " dataset with points and cells" + (ctx.Parallel.IsParallel() ? " on this rank" : "") +
      " where the first step read had " + (ctx.HasPiece ? "one" : "none") + ".";
  }
  if (hasPiece && walk.ArrayName.empty())
  {
    walk.ArrayName = info.ArrayName;
  }
  else if (hasPiece && info.ArrayName != walk.ArrayName)
  {
    return "The time steps differ: " + step + " has the vectors '" + info.ArrayName +
      "' where the first step read had '" + walk.ArrayName + "'.";
  }
  // Each step is its own field: a moving or remeshed series is sampled on
  // each step's own mesh (HoldTimeStep adds it once every rank agreed).
  ctx.Pending = field;
  ctx.PendingTime = t;
  ctx.PendingPiece = hasPiece;
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::HoldTimeStep(bool first)
{
  RunContext& ctx = *this->Walk;
  std::shared_ptr<fv::TimeStepField> field = std::move(ctx.Pending);
  const std::string step = StepName(this->Time->Next, ctx.PendingTime);
  if (!field || (ctx.Idle && !ctx.Collective))
  {
    return std::string(); // another rank holds the whole field
  }
  fv::DataSetFieldInfo info = ctx.PendingPiece ? field->Prepared.GetInfo() : fv::DataSetFieldInfo();
  std::shared_ptr<const fv::Field> snapshot;
  if (ctx.Collective)
  {
    info = ctx.Parallel.WholeFieldInfo(info);
    ctx.StepFields.push_back(
      ctx.Parallel.SampleCollectively(ctx.PendingPiece ? field->Prepared.GetField() : nullptr));
    // The step's ownership keeps its piece alive while the field is held.
    snapshot = std::shared_ptr<const fv::Field>(field, ctx.StepFields.back().get());
  }
  else if (ctx.PendingPiece)
  {
    snapshot = std::shared_ptr<const fv::Field>(field, field->Prepared.GetField());
  }
  // The first step's vectors are checked with the seed (SetUpField).
  const std::string name = this->Time->ArrayName;
  if (!first && ctx.Collective && info.Vectors == 0)
  {
    return "At " + step + ": the field is empty (no rank holds a dataset with points and cells).";
  }
  if (!first && info.Vectors > 0 && info.NonFiniteVectors == info.Vectors)
  {
    return "At " + step + ": every vector of '" + name + "' is NaN or infinite.";
  }
  if (!first && info.NonFiniteVectors > 0 && ctx.Speak)
  {
    this->Warn("Flow volume: at " + step + ", " + std::to_string(info.NonFiniteVectors) + " of " +
      std::to_string(info.Vectors) + " vectors of '" + name +
      "' are NaN or infinite; vertices that reach them stop there.");
  }
  const std::string error = snapshot ? ctx.Temporal->Add(ctx.PendingTime, snapshot) : "";
  return error.empty() ? error : "At " + step + ": " + error + ".";
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::FinishWalk(vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  RunContext& ctx = *this->Walk;
  if (ctx.Idle || !ctx.Session || ctx.Aborted)
  {
    return std::string(); // another rank holds the whole field (or aborted: nothing)
  }
  ctx.SeriesEnded = !ctx.Session->IsDone();
  ctx.LayersDone = ctx.Session->GetLayersDone();
  std::string message;
  if (ctx.SeriesEnded && ctx.LayersDone == 0)
  {
    std::ostringstream e;
    e.precision(15);
    e << "the path volume has no layer: StartTime + TimeStep ("
      << ctx.Options->StartTime + ctx.Options->TimeStep << ") is past the input's last time step ("
      << this->Time->GetTimes().back() << "); choose an earlier StartTime or a smaller TimeStep";
    return e.str();
  }
  if (ctx.Session->Finish(message) == fv::Builder::Failure)
  {
    return "Cannot build the flow volume: " + message + ".";
  }
  if (ctx.SeriesEnded && ctx.Speak)
  {
    std::ostringstream w;
    w << "Flow volume: the path volume runs past the input's last time step (t = "
      << this->Time->NextTime() << "): it ends there, at step " << ctx.LayersDone << " of "
      << ctx.Options->NumberOfSteps
      << " (field data PathStepsMissing; lower NumberOfSteps or TimeStep, or an earlier "
         "StartTime).";
    this->Warn(w.str());
  }
  ctx.Phase = "writing the output";
  if (ctx.Collective)
  {
    // The traffic of the seed's sampling (first step) and of every step's.
    auto add = [&ctx](const fv::CollectiveField* f)
    {
      if (f)
      {
        const fv::CollectiveCounters& c = f->GetCounters();
        fv::CollectiveCounters& sum = ctx.Traffic;
        sum.Exchanges += c.Exchanges;
        sum.Reductions += c.Reductions;
        sum.Points += c.Points;
        sum.FirstTry += c.FirstTry;
        sum.LocalSamples += c.LocalSamples;
        sum.Bytes += c.Bytes;
      }
    };
    add(ctx.CollectiveField.get());
    for (const auto& f : ctx.StepFields)
    {
      add(f.get());
    }
  }
  return this->WriteResult(ctx, *ctx.Options, ctx.Out, message, output, seedOutput);
}
