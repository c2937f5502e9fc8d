// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeDirection.h"
#include "FlowVolumeFilterRunContext.h"
#include "FlowVolumeFilterStreak.h"
#include "FlowVolumeOutput.h"
#include "FlowVolumeRun.h"
#include "FlowVolumeSeed.h"
#include "FlowVolumeSeedPolyData.h"
#include "FlowVolumeSlab.h"
#include "FlowVolumeTimeWalk.h"
#include "FlowVolumeVectorChoice.h"
#include "FlowVolumeWarnOnce.h"

#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

vtkStandardNewMacro(vtkFlowVolumeFilter);

namespace
{
namespace fv = flowvolumes;
/// SeedRadius 0: this share of the field's largest extent (the panel's default).
constexpr double AutomaticSeedRadiusFraction = 0.05;
} // namespace

//------------------------------------------------------------------------------
vtkFlowVolumeFilter::~vtkFlowVolumeFilter() = default;

//------------------------------------------------------------------------------
vtkFlowVolumeFilter::vtkFlowVolumeFilter()
  : InputField(new fv::PreparedField)
  , Warnings(new fv::WarnOnce)
  , Time(new fv::TimeWalk)
  , Streak(new StreakState)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetSourceConnection(vtkAlgorithmOutput* algOutput)
{
  this->SetInputConnection(1, algOutput);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetSourceData(vtkPolyData* source)
{
  this->SetInputData(1, source);
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The field: the piece asked of the output (the executive's default copy,
  // distributed in parallel).
  // The seed: whole, on every rank (every rank builds the whole front).
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* seedInfo = inputVector[1]->GetInformationObject(0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  // The field's time: a path or streak volume walks the time steps
  // (FlowVolumeFilterTime.cxx, FlowVolumeFilterStreak.cxx).
  this->RequestTimeStep(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->WalksTimeSteps())
  {
    return this->VolumeType == STREAK_VOLUME
      ? this->RequestStreakVolume(request, inputVector, outputVector) // FlowVolumeFilterStreak.cxx
      : this->RequestPathVolume(request, inputVector, outputVector);  // FlowVolumeFilterTime.cxx
  }
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* seedOutput = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  if (seedOutput)
  {
    seedOutput->Initialize();
  }
  RunContext ctx(vtkMultiProcessController::GetGlobalController());
  ctx.Prepared = this->InputField.get();
  const std::string settings = this->WarningSettings(input);
  this->Warnings->Rearm(settings);

  // 1. Local checks: the parameters, this rank's piece of the field, the
  // seed source. 2. Agreed on by every rank before any goes on.
  std::string error = this->CheckParameters();
  bool hasPiece = false;
  if (error.empty())
  {
    error = input ? this->PrepareField(input, hasPiece, *this->InputField) : "no input field";
  }
  if (error.empty() && this->SeedType == SOURCE)
  {
    error = this->ReadSeedSource(inputVector[1], ctx);
  }
  error = ctx.Parallel.AgreeOnError(error);
  // 3. Which ranks work; the whole seed everywhere.
  if (error.empty())
  {
    error = this->DecideRanks(hasPiece, ctx);
  }
  // 4. The flow volume (on the rank that holds the field alone, or on all).
  if (error.empty() && !ctx.Idle)
  {
    error = this->Execute(inputVector, ctx, output, seedOutput);
  }
  // 5. Every rank returns the same answer.
  if (ctx.Parallel.IsParallel())
  {
    error = ctx.Parallel.AgreeOnError(error);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    if (seedOutput)
    {
      seedOutput->Initialize();
    }
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::PrepareField(
  vtkDataObject* input, bool& hasPiece, fv::PreparedField& into)
{
  // The default selection prefers an array named as a velocity
  // (FlowVolumeVectorChoice.h); a selection by name is taken as given.
  const fv::VectorChoice choice = fv::ChooseVectors(input, this->GetInputArrayInformation(0));
  auto select = [this, &choice](vtkDataSet* ds, int& association)
  {
    vtkDataArray* chosen = fv::SelectChosenVectors(ds, choice, association);
    return chosen ? chosen : this->GetInputArrayToProcess(0, ds, association);
  };
  return into.Prepare(input, select, this->GetInputArrayInformation(0), this->UseAnalyticField != 0,
    hasPiece, this->SlabThickness);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::ReadSeedSource(vtkInformationVector* seedInput, RunContext& ctx)
{
  vtkPolyData* source = vtkPolyData::GetData(seedInput, 0);
  if (!source)
  {
    return "SeedType is SOURCE but no seed polydata is connected to input 1.";
  }
  try
  {
    return fv::ReadSeed(source, ctx.Seed, ctx.SkippedCells);
  }
  catch (const std::exception& x)
  {
    ctx.Seed = fv::SeedSurface();
    return std::string("Out of memory reading the seed source (") + x.what() + ").";
  }
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::DecideRanks(bool hasPiece, RunContext& ctx)
{
  // How many ranks hold a piece of the field. One: it works alone, the
  // others output nothing. Several: the field is sampled collectively (every
  // rank builds the same front, each samples inside its own piece) and every
  // rank takes part, with or without a piece.
  const int holders = ctx.Parallel.Count(hasPiece);
  if (holders == 0)
  {
    return ctx.Parallel.IsParallel()
      ? "Cannot use the input as a vector field: no rank holds a point and a cell of it."
      : "Cannot use the input as a vector field: the field is empty (no dataset with points and "
        "cells).";
  }
  if (this->SeedType == SOURCE)
  {
    // Every rank builds the whole front: a seed whose pieces differ between
    // the ranks (distributed upstream, or on some ranks only) is gathered.
    try
    {
      ctx.Parallel.MakeSeedWhole(ctx.Seed);
    }
    catch (const std::exception& x)
    {
      return std::string("Out of memory gathering the seed (") + x.what() + ").";
    }
    const std::string error = fv::CheckSeedSource(ctx.Seed, this->MaximumNumberOfVertices);
    if (!error.empty())
    {
      return error;
    }
  }
  ctx.Collective = holders > 1;
  ctx.Idle = ctx.Parallel.IsParallel() && holders == 1 && !hasPiece;
  ctx.Rank = ctx.Collective ? ctx.Parallel.GetRank() : 0;
  ctx.Ranks = ctx.Collective ? ctx.Parallel.GetSize() : 1;
  ctx.Speak = ctx.Rank == 0;
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::Execute(vtkInformationVector** inputVector, RunContext& ctx,
  vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  try
  {
    ctx.Phase = "preparing the field";
    std::string error = this->SetUpField(inputVector, ctx);
    if (error.empty() && this->SeedType == POLYGON && !ctx.ReuseStreak)
    {
      ctx.Phase = "building the seed";
      error = this->MakeDiskSeed(ctx);
    }
    if (error.empty() && !ctx.ReuseStreak) // else the kept streak volume's
    {
      ctx.Phase = "choosing the time scale";
      ctx.Scales.TimeStep = this->TimeStep;
      ctx.Scales.NumberOfSteps = this->NumberOfSteps;
      error =
        fv::ChooseScales(*ctx.Field, ctx.Seed, this->SeedCenter, ctx.Diagonal, this->StepFraction,
          static_cast<fv::Direction>(this->IntegrationDirection), ctx.Scales, ctx.StartTime);
      if (error.empty() && this->VolumeType == PATH_VOLUME && this->Time->HasTimeSteps())
      {
        // The input's times end the path volume: automatic scales fit in them.
        const std::string note = fv::FitScalesToTime(ctx.Scales, this->TimeStep == 0.0,
          this->NumberOfSteps == 0, this->Time->GetTimes().back() - ctx.StartTime);
        this->Warn(ctx.Speak, note.empty() ? note : "Flow volume: " + note + ".");
      }
    }
    error = ctx.Agree(error);
    if (!error.empty())
    {
      return error;
    }
    ctx.Phase = "building the flow volume";
    if (ctx.StreakVolume)
    {
      return this->StartStreak(ctx, output, seedOutput); // FlowVolumeFilterStreak.cxx
    }
    return ctx.Windowed ? this->StartSession(ctx) : this->BuildAndWrite(ctx, output, seedOutput);
  }
  catch (const std::bad_alloc&)
  {
    return "Out of memory while " + ctx.Phase + ".";
  }
  catch (const std::exception& x)
  {
    return "Cannot build the flow volume while " + ctx.Phase + ": " + x.what() + ".";
  }
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::SetUpField(vtkInformationVector** inputVector, RunContext& ctx)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  fv::PreparedField& prepared = *ctx.Prepared;
  ctx.Info = prepared.GetInfo();
  ctx.Field = prepared.GetField();
  ctx.Slab = prepared.GetSlab();
  if (ctx.Collective)
  {
    // Counts and bounds of the whole field, and the field that samples it
    // across the ranks.
    ctx.Info = ctx.Parallel.WholeFieldInfo(ctx.Info);
    ctx.CollectiveField = ctx.Parallel.SampleCollectively(ctx.Field);
    ctx.Field = ctx.CollectiveField.get();
  }
  if (ctx.Info.NonFiniteVectors == ctx.Info.Vectors)
  {
    return "Every vector of '" + ctx.Info.ArrayName + "' is NaN or infinite.";
  }
  if (ctx.Info.NonFiniteVectors > 0 && ctx.Speak)
  {
    this->Warn(std::to_string(ctx.Info.NonFiniteVectors) + " of " +
      std::to_string(ctx.Info.Vectors) + " vectors of '" + ctx.Info.ArrayName +
      "' are NaN or infinite; vertices that reach them stop there.");
  }
  this->Warn(
    ctx.Speak, fv::VectorNameWarning(input, this->GetInputArrayInformation(0), ctx.Info.ArrayName));
  // The time steps: taken as steady by a flow volume only (warned).
  prepared.WarnAboutInput(this,
    this->VolumeType == FLOW_VOLUME ? inputVector[0]->GetInformationObject(0) : nullptr, input,
    ctx.Info, ctx.Speak);
  this->SetUpTime(input, ctx); // t0, and an unsteady field at the input's time

  ctx.Field->GetBounds(ctx.Bounds);
  const double* b = ctx.Bounds;
  ctx.Diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::MakeDiskSeed(RunContext& ctx)
{
  fv::DiskSeedOptions options;
  for (int k = 0; k < 3; ++k)
  {
    options.Center[k] = this->ClampSeedToBounds
      ? std::min(std::max(this->SeedCenter[k], ctx.Bounds[2 * k]), ctx.Bounds[2 * k + 1])
      : this->SeedCenter[k];
    options.Normal[k] = this->SeedNormal[k];
  }
  if (this->MoveSeedIntoFlow)
  {
    this->Warn(ctx.Speak, fv::MoveIntoFlow(*ctx.Field, options.Center));
  }
  options.Radius = this->SeedRadius > 0.0 ? this->SeedRadius
                                          : AutomaticSeedRadiusFraction *
      std::max({ ctx.Bounds[1] - ctx.Bounds[0], ctx.Bounds[3] - ctx.Bounds[2],
        ctx.Bounds[5] - ctx.Bounds[4] });
  options.NumberOfSides = this->NumberOfSides;
  options.AlignWithFlow = this->AlignSeedWithFlow != 0;
  options.StartTime = ctx.StartTime; // aligned with the flow at the release
  options.MaximumNumberOfVertices = this->MaximumNumberOfVertices;
  fv::DiskSeed disk;
  // Aligned with the direction of integration: upstream alone, along -v.
  const fv::ReversedField reversed(*ctx.Field);
  const fv::Field& field =
    this->IntegrationDirection == BACKWARD ? static_cast<const fv::Field&>(reversed) : *ctx.Field;
  const std::string error = fv::MakeDiskSeed(field, options, disk);
  for (const std::string& warning : disk.Warnings)
  {
    if (ctx.Speak)
    {
      this->Warn(warning);
    }
  }
  ctx.Seed = std::move(disk.Surface);
  std::copy(disk.Normal, disk.Normal + 3, ctx.NormalUsed);
  return error;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetUpOptions(const RunContext& ctx, fv::BuilderOptions& opt)
{
  opt.TimeStep = ctx.Scales.TimeStep;
  opt.StartTime = ctx.StartTime;
  opt.Windowed = ctx.Windowed;
  opt.NumberOfSteps = ctx.Scales.NumberOfSteps;
  // The budget of the whole output: half for each of both directions.
  const vtkIdType budget = this->MaximumNumberOfTets;
  opt.MaximumNumberOfTets = this->IntegrationDirection == BOTH ? budget / 2 + budget % 2 : budget;
  if (ctx.Speak)
  {
    opt.Notify = [this](const std::string& text) { this->Warn("Flow volume: " + text + "."); };
  }
  fv::IntegratorOptions& io = opt.Integrator;
  io.Method =
    this->Integrator == RUNGE_KUTTA_4 ? fv::IntegratorOptions::RK4 : fv::IntegratorOptions::DOPRI5;
  io.SubSteps = this->NumberOfSubSteps;
  const double scale = ctx.Diagonal > 0.0 && std::isfinite(ctx.Diagonal) ? ctx.Diagonal : 1.0;
  io.AbsoluteTolerance = this->AbsoluteTolerance * scale;
  io.RelativeTolerance = this->RelativeTolerance;
  if (!(io.AbsoluteTolerance > 0.0) && !(io.RelativeTolerance > 0.0))
  {
    io.AbsoluteTolerance = 1e-15 * scale; // both zero: as tight as doubles allow
  }
  io.LengthScale = scale;
  this->Warn(ctx.Speak, fv::TinySeedWarning(io, fv::LongestEdge(ctx.Seed)));
  for (int k = 0; k < 3; ++k)
  {
    io.Center[k] = 0.5 * (ctx.Bounds[2 * k] + ctx.Bounds[2 * k + 1]);
  }
  io.MinimumStep = this->MinimumStepSize;
  io.MaximumStep = this->MaximumStepSize;
  // DOPRI5 across layers (dense output) where the field is smooth (the
  // closed form) or a step cap is set; a sampled field is only continuous
  // across cell faces, so there each layer lands and steps stay below dt.
  io.DenseOutput = this->UseAnalyticField || this->MaximumStepSize > 0.0;
  io.MaximumSubStepsPerLayer = this->MaximumNumberOfSubSteps;
  fv::RefinementOptions& ro = opt.Refinement;
  ro.Enabled = this->Refinement != 0;
  ro.MaximumEdgeLength = this->MaximumEdgeLength > 0.0
    ? this->MaximumEdgeLength
    : (this->MaximumEdgeLength == 0.0 ? fv::LongestEdge(ctx.Seed) : 0.0);
  ro.MaximumAngle = this->MaximumAngle;
  ro.Midpoints = this->MidpointMethod == READVECT ? fv::RefinementOptions::Readvect
                                                  : fv::RefinementOptions::Estimate;
  ro.MaximumNumberOfVertices = this->MaximumNumberOfVertices;
  opt.DropFoldedPrisms = this->DropFoldedPrisms != 0;
  opt.ComputeDensityScale = this->ComputeDensityScale != 0;
  opt.ComputeVolume = this->ComputeVolume != 0;
  opt.ComputeSeedPoints = this->ComputeSeedPoints != 0;
  opt.Use32BitIds = fv::Fits32BitIds(
    opt, static_cast<std::int64_t>(ctx.Seed.Points.size() / 3), this->IntegrationDirection == BOTH);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::BuildAndWrite(
  RunContext& ctx, vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  fv::BuilderOptions opt;
  this->SetUpOptions(ctx, opt);

  // Run, threaded as configured; progress and abort (together on every
  // rank of a collective run) several times per layer.
  fv::BuilderOutput out;
  std::string message;
  // Progress and abort (together on every rank of a collective run)
  // several times per layer.
  const fv::ParallelContext& ranks = ctx.Parallel;
  const bool collective = ctx.Collective;
  auto progress = [&](double f)
  {
    this->UpdateProgress(f);
    const bool abort = this->CheckAbort();
    return !(collective ? ranks.Any(abort) : abort); // every rank stops together
  };
  const fv::Builder::Result result =
    fv::RunBuild(*ctx.Field, ctx.Seed, opt, static_cast<fv::Direction>(this->IntegrationDirection),
      this->NumberOfThreads, progress, out, message);
  if (result == fv::Builder::Failure)
  {
    return "Cannot build the flow volume: " + message + ".";
  }
  if (result == fv::Builder::Aborted)
  {
    output->Initialize();
    return std::string();
  }
  return this->WriteResult(ctx, opt, out, message, output, seedOutput);
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::WriteResult(RunContext& ctx, const fv::BuilderOptions& opt,
  fv::BuilderOutput& out, const std::string& message, vtkUnstructuredGrid* output,
  vtkPolyData* seedOutput)
{
  if (ctx.SkippedCells > 0 && ctx.Speak)
  {
    this->Warn(
      std::to_string(ctx.SkippedCells) + " seed cells with fewer than 3 points were skipped.");
  }
  std::istringstream lines(message);
  for (std::string line; ctx.Speak && std::getline(lines, line);)
  {
    if (!line.empty())
    {
      this->Warn("Flow volume: " + line + ".");
    }
  }
  const fv::SlabInfo& slab = ctx.Slab;
  this->Warn(ctx.Speak,
    fv::ThinFieldWarning(ctx.Bounds, ctx.Seed.Points, out.Counters.SeedVerticesOutside, slab));
  ctx.Phase = "writing the output";
  // Collective: this rank's contiguous share of the tets (layer order).
  if (ctx.Collective)
  {
    const std::int64_t nt = out.GetNumberOfTets();
    KeepTets(out, nt * ctx.Rank / ctx.Ranks, nt * (ctx.Rank + 1) / ctx.Ranks, opt.Use32BitIds);
  }
  if (seedOutput && ctx.Speak)
  {
    fv::WriteSeed(out.Seed, seedOutput); // S0 as the builder used it: once (on rank 0)
  }
  WriteFlowVolume(out, opt, output);
  fv::WriteCounts(out.Counters, ctx.SkippedCells,
    ctx.Windowed && ctx.Collective
      ? &ctx.Traffic
      : (ctx.CollectiveField ? &ctx.CollectiveField->GetCounters() : nullptr),
    this->SeedType == POLYGON ? ctx.NormalUsed : nullptr, output);
  fv::WriteScales(ctx.Scales, fv::SeedExtent(out.Seed), output);
  fv::WriteSlab(slab, output);
  this->WriteTimeCounts(ctx, out, output); // FlowVolumeFilterTime.cxx
  return std::string();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::Warn(const std::string& text)
{
  if (this->Warnings->First(text))
  {
    vtkWarningMacro(<< text);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::Warn(bool speak, const std::string& text)
{
  if (speak && !text.empty())
  {
    this->Warn(text);
  }
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::WarningSettings(vtkDataObject* input) const
{
  std::ostringstream s;
  s.precision(17);
  s << this->SeedType << ' ' << this->SeedRadius << ' ' << this->NumberOfSides << ' '
    << this->AlignSeedWithFlow << ' ' << this->ClampSeedToBounds << ' ' << this->MoveSeedIntoFlow
    << ' ' << this->TimeStep << ' ' << this->StepFraction << ' ' << this->MaximumNumberOfTets << ' '
    << this->NumberOfSteps << ' ' << this->IntegrationDirection << ' ' << this->Integrator << ' '
    << this->NumberOfSubSteps << ' ' << this->AbsoluteTolerance << ' ' << this->RelativeTolerance
    << ' ' << this->MinimumStepSize << ' ' << this->MaximumStepSize << ' '
    << this->MaximumNumberOfSubSteps << ' ' << this->Refinement << ' ' << this->MaximumEdgeLength
    << ' ' << this->MaximumAngle << ' ' << this->MidpointMethod << ' '
    << this->MaximumNumberOfVertices << ' ' << this->ComputeDensityScale << ' '
    << this->ComputeVolume << ' ' << this->ComputeSeedPoints << ' ' << this->NumberOfThreads << ' '
    << this->UseAnalyticField << ' ' << this->SlabThickness << ' ' << this->DropFoldedPrisms << ' '
    << this->VolumeType << ' ' << this->StartTime << ' ';
  if (this->VolumeType == STREAK_VOLUME)
  {
    s << this->StreakInputKey(); // not the data a time request refills (every frame)
  }
  else
  {
    s << static_cast<const void*>(input) << ' ' << (input ? input->GetMTime() : 0);
  }
  vtkInformation* array = const_cast<vtkFlowVolumeFilter*>(this)->GetInputArrayInformation(0);
  if (array && array->Has(vtkDataObject::FIELD_NAME()))
  {
    s << ' ' << array->Get(vtkDataObject::FIELD_NAME());
  }
  return s.str();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Warnings said since the settings last changed: " << this->Warnings->Count()
     << "\n";
  os << indent << "SeedType: " << (this->SeedType == SOURCE ? "Source" : "Polygon") << "\n";
  os << indent << "SeedCenter: " << this->SeedCenter[0] << " " << this->SeedCenter[1] << " "
     << this->SeedCenter[2] << "\n";
  os << indent << "SeedNormal: " << this->SeedNormal[0] << " " << this->SeedNormal[1] << " "
     << this->SeedNormal[2] << "\n";
  os << indent << "SeedRadius: " << this->SeedRadius << "\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
  os << indent << "AlignSeedWithFlow: " << (this->AlignSeedWithFlow ? "On" : "Off") << "\n";
  os << indent << "ClampSeedToBounds: " << (this->ClampSeedToBounds ? "On" : "Off") << "\n";
  os << indent << "MoveSeedIntoFlow: " << (this->MoveSeedIntoFlow ? "On" : "Off") << "\n";
  os << indent << "TimeStep: " << this->TimeStep << (this->TimeStep == 0.0 ? " (automatic)" : "")
     << "\n";
  os << indent << "StepFraction: " << this->StepFraction << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps
     << (this->NumberOfSteps == 0 ? " (automatic)" : "") << "\n";
  os << indent << "MaximumNumberOfTets: " << this->MaximumNumberOfTets << "\n";
  os << indent << "IntegrationDirection: "
     << (this->IntegrationDirection == FORWARD
            ? "FORWARD"
            : (this->IntegrationDirection == BACKWARD ? "BACKWARD" : "BOTH"))
     << "\n";
  os << indent
     << "Integrator: " << (this->Integrator == RUNGE_KUTTA_4 ? "RungeKutta4" : "DormandPrince5")
     << "\n";
  os << indent << "NumberOfSubSteps: " << this->NumberOfSubSteps << "\n";
  os << indent << "AbsoluteTolerance: " << this->AbsoluteTolerance << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "MinimumStepSize: " << this->MinimumStepSize << "\n";
  os << indent << "MaximumStepSize: " << this->MaximumStepSize << "\n";
  os << indent << "MaximumNumberOfSubSteps: " << this->MaximumNumberOfSubSteps << "\n";
  os << indent << "Refinement: " << (this->Refinement ? "On" : "Off") << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "MidpointMethod: " << (this->MidpointMethod == READVECT ? "Readvect" : "Estimate")
     << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
  os << indent << "DropFoldedPrisms: " << (this->DropFoldedPrisms ? "On" : "Off") << "\n";
  os << indent << "ComputeDensityScale: " << (this->ComputeDensityScale ? "On" : "Off") << "\n";
  os << indent << "ComputeVolume: " << (this->ComputeVolume ? "On" : "Off") << "\n";
  os << indent << "ComputeSeedPoints: " << (this->ComputeSeedPoints ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "UseAnalyticField: " << (this->UseAnalyticField ? "On" : "Off") << "\n";
  os << indent << "SlabThickness: " << this->SlabThickness << "\n";
  os << indent << "VolumeType: "
     << (this->VolumeType == FLOW_VOLUME
            ? "FLOW_VOLUME"
            : (this->VolumeType == PATH_VOLUME ? "PATH_VOLUME" : "STREAK_VOLUME"))
     << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  this->Time->PrintSelf(os, indent);
  const fv::StreakVolume* streak = this->Streak->Session.Get();
  os << indent << "Streak volume kept: "
     << (streak ? "at t = " + std::to_string(streak->GetTime()) : std::string("none"))
     << ", rebuilds " << this->Streak->Session.GetRebuilds() << ", frames " << this->Streak->Frames
     << "\n";
}
