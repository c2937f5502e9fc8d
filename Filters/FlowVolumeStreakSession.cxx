// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeStreakSession.h"

#include <algorithm>
#include <cmath>

namespace flowvolumes
{

//------------------------------------------------------------------------------
bool SameStreakOptions(const BuilderOptions& a, const BuilderOptions& b)
{
  const IntegratorOptions &ia = a.Integrator, &ib = b.Integrator;
  const RefinementOptions &ra = a.Refinement, &rb = b.Refinement;
  return a.TimeStep == b.TimeStep && a.StartTime == b.StartTime &&
    a.NumberOfSteps == b.NumberOfSteps && ia.Method == ib.Method && ia.SubSteps == ib.SubSteps &&
    ia.AbsoluteTolerance == ib.AbsoluteTolerance && ia.RelativeTolerance == ib.RelativeTolerance &&
    std::equal(ia.Center, ia.Center + 3, ib.Center) && ia.MinimumStep == ib.MinimumStep &&
    ia.MaximumStep == ib.MaximumStep && ia.MaximumSubStepsPerLayer == ib.MaximumSubStepsPerLayer &&
    ia.LengthScale == ib.LengthScale && ia.DenseOutput == ib.DenseOutput &&
    ra.Enabled == rb.Enabled && ra.MaximumEdgeLength == rb.MaximumEdgeLength &&
    ra.MaximumAngle == rb.MaximumAngle && ra.Midpoints == rb.Midpoints &&
    ra.MaximumNumberOfVertices == rb.MaximumNumberOfVertices &&
    a.ComputeDensityScale == b.ComputeDensityScale && a.ComputeVolume == b.ComputeVolume &&
    a.ComputeSeedPoints == b.ComputeSeedPoints &&
    a.DegenerateVolumeTolerance == b.DegenerateVolumeTolerance &&
    a.MaximumNumberOfTets == b.MaximumNumberOfTets && a.Use32BitIds == b.Use32BitIds &&
    a.DropFoldedPrisms == b.DropFoldedPrisms;
}

//------------------------------------------------------------------------------
bool StreakSession::WouldAdvance(
  const SeedSurface& seed, const BuilderOptions& options, std::uint64_t inputKey, double T) const
{
  return this->Volume && this->Volume->IsStarted() && inputKey == this->InputKey &&
    T >= this->Volume->GetTime() && SameStreakOptions(options, this->Options) &&
    seed.Points == this->Seed.Points && seed.Triangles == this->Seed.Triangles;
}

//------------------------------------------------------------------------------
double StreakSession::GetRequiredStartTime(
  const SeedSurface& seed, const BuilderOptions& options, std::uint64_t inputKey, double T) const
{
  return this->WouldAdvance(seed, options, inputKey, T) ? this->Volume->GetStateTime()
                                                        : options.StartTime;
}

//------------------------------------------------------------------------------
std::string StreakSession::Update(const Field& field, const SeedSurface& seed,
  const BuilderOptions& options, std::uint64_t inputKey, double T, bool history)
{
  this->Last = None;
  if (!std::isfinite(T))
  {
    return "the view time of a streak volume must be finite";
  }
  if (!this->WouldAdvance(seed, options, inputKey, T))
  {
    this->Volume.reset(new StreakVolume(seed, options));
    this->Seed = seed;
    this->Options = options;
    this->Options.Notify = nullptr;
    this->InputKey = inputKey;
    this->Last = Rebuilt;
    ++this->Rebuilds;
  }
  else
  {
    this->Last = Advanced;
  }
  const std::string error = this->Volume->AdvanceTo(field, T, history);
  if (!error.empty() && !this->Volume->IsStarted())
  {
    this->Clear(); // a failed start or a failure on the way: rebuild next time
  }
  return error;
}

//------------------------------------------------------------------------------
void StreakSession::Clear()
{
  this->Volume.reset();
  this->Seed = SeedSurface();
  this->Last = None;
}

} // namespace flowvolumes
