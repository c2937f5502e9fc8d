// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeParticlePool.h"

#include "FlowVolumeCollectiveAdvection.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>

namespace flowvolumes
{
namespace
{
/// Sub-steps a particle takes in one round of threaded advection before it
/// yields (its state kept, the round ends): progress and abort are checked
/// between rounds, so one slow particle cannot hold a layer for minutes.
constexpr int RoundSubSteps = 256;
/// Particles advanced in one round at most.
constexpr std::size_t RoundParticles = 8192;

/// A particle still on its way to tEnd: its index in the id list and the
/// state of its advance (kept when it yields).
struct InFlight
{
  std::size_t Index;
  AdvanceState State;
  double StartTime; ///< its time when this advance began
};

/**
 * Advance a round of particles toward tEnd, in parallel, one field cache
 * per thread: each takes at most RoundSubSteps sub-steps; those that yield
 * are collected (with their state) for the next round.
 */
class AdvectFunctor
{
public:
  AdvectFunctor(const Field& field, const IntegratorOptions& options,
    std::vector<Particle>& particles, const std::vector<int>& ids, std::vector<InFlight>& round,
    double tEnd)
    : Source(field)
    , Options(options)
    , Particles(particles)
    , Ids(ids)
    , Round(round)
    , EndTime(tEnd)
  {
  }

  void Initialize()
  {
    this->Caches.Local() = std::shared_ptr<FieldCache>(this->Source.NewCache());
    this->Counts.Local() = IntegratorCounters();
    this->Yielded.Local().clear();
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    FieldCache& cache = *this->Caches.Local();
    IntegratorCounters& counts = this->Counts.Local();
    std::vector<InFlight>& yielded = this->Yielded.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      InFlight& f = this->Round[i];
      f.State.Budget = RoundSubSteps;
      AdvanceResumable(this->Source, cache, this->Options, this->Particles[this->Ids[f.Index]],
        this->EndTime, counts, f.State);
      if (f.State.Yielded)
      {
        yielded.push_back(f);
      }
    }
  }

  void Reduce()
  {
    for (auto& c : this->Counts)
    {
      this->Total += c;
    }
    for (auto& y : this->Yielded)
    {
      this->Next.insert(this->Next.end(), y.begin(), y.end());
    }
    std::sort(this->Next.begin(), this->Next.end(),
      [](const InFlight& a, const InFlight& b) { return a.Index < b.Index; });
  }

  IntegratorCounters Total;
  std::vector<InFlight> Next; ///< the particles that yielded, in id-list order

private:
  const Field& Source;
  const IntegratorOptions& Options;
  std::vector<Particle>& Particles;
  const std::vector<int>& Ids;
  std::vector<InFlight>& Round;
  double EndTime;
  vtkSMPThreadLocal<std::shared_ptr<FieldCache>> Caches;
  vtkSMPThreadLocal<IntegratorCounters> Counts;
  vtkSMPThreadLocal<std::vector<InFlight>> Yielded;
};
} // namespace

//------------------------------------------------------------------------------
ParticlePool::ParticlePool(const Field& field, const IntegratorOptions& options, bool keepImages,
  IntegratorCounters& counters)
  : Source(field)
  , Options(options)
  , KeepImages(keepImages)
  , Counters(counters)
  , Cache(field.NewCache())
{
}

//------------------------------------------------------------------------------
int ParticlePool::New(const double x[3], double t, const double seed[3])
{
  int id;
  if (!this->FreeIds.empty())
  {
    id = this->FreeIds.back();
    this->FreeIds.pop_back();
  }
  else
  {
    id = static_cast<int>(this->Particles.size());
    this->Particles.emplace_back();
    this->Seeds.emplace_back();
    this->Alive.push_back(0);
    if (this->KeepImages)
    {
      this->Images.emplace_back();
      this->HasImage.push_back(0);
    }
  }
  Particle& p = this->Particles[id];
  p = Particle();
  for (int i = 0; i < 3; ++i)
  {
    p.X[i] = x[i];
    this->Seeds[id][i] = seed[i];
  }
  p.T = t;
  this->Alive[id] = 1;
  if (this->KeepImages)
  {
    this->HasImage[id] = 0;
  }
  return id;
}

//------------------------------------------------------------------------------
void ParticlePool::Free(int id)
{
  this->Alive[id] = 0;
  this->FreeIds.push_back(id);
}

//------------------------------------------------------------------------------
void ParticlePool::Advect(const std::vector<int>& ids, double tEnd)
{
  if (ids.empty())
  {
    return;
  }
  this->AdvectList(this->Particles, ids, tEnd);
}

//------------------------------------------------------------------------------
// Advance particles[ids] to tEnd: threaded, or in lockstep rounds when the
// field is collective (a parallel run). Threaded, the work goes in rounds
// of at most RoundParticles particles and RoundSubSteps sub-steps each,
// with progress (and abort) between rounds: the arithmetic of every
// particle is the same as in one go.
void ParticlePool::AdvectList(
  std::vector<Particle>& particles, const std::vector<int>& ids, double tEnd)
{
  const std::size_t n = ids.size();
  if (this->Source.IsCollective())
  {
    AdvanceCollective(this->Source, *this->Cache, this->Options, particles, ids, tEnd,
      this->Horizon, this->Counters, [this](double done) { this->CheckProgress(done); });
    return;
  }
  std::vector<InFlight> waiting; // yielded particles, in id-list order
  std::size_t next = 0;          // the first particle not started yet
  std::vector<InFlight> round;
  while (next < n || !waiting.empty())
  {
    round.clear();
    const std::size_t resumed = std::min(waiting.size(), RoundParticles);
    round.insert(round.end(), waiting.begin(), waiting.begin() + resumed);
    waiting.erase(waiting.begin(), waiting.begin() + resumed);
    while (round.size() < RoundParticles && next < n)
    {
      round.push_back({ next, AdvanceState(), particles[ids[next]].T });
      round.back().State.Horizon = this->Horizon;
      ++next;
    }
    AdvectFunctor fn(this->Source, this->Options, particles, ids, round, tEnd);
    vtkSMPTools::For(0, static_cast<vtkIdType>(round.size()), fn);
    this->Counters += fn.Total;
    waiting.insert(waiting.end(), fn.Next.begin(), fn.Next.end());
    // Done: the particles at tEnd, and the time made by those on the way.
    double done = static_cast<double>(next - waiting.size());
    for (const InFlight& w : waiting)
    {
      const double span = tEnd - w.StartTime;
      const double at = std::min(tEnd, IntegratedTime(particles[ids[w.Index]]));
      done += span > 0.0 ? (at - w.StartTime) / span : 0.0;
    }
    this->CheckProgress(n > 0 ? done / static_cast<double>(n) : 1.0);
  }
}

//------------------------------------------------------------------------------
// Report progress inside the current part of a layer (done: the fraction of
// its particles at their end time); throws AbortSignal when the caller asks
// to abort.
void ParticlePool::CheckProgress(double done)
{
  if (!this->Progress)
  {
    return;
  }
  const double f = this->ProgressFrom + (this->ProgressTo - this->ProgressFrom) * done;
  if (!this->Progress(std::min(1.0, std::max(0.0, f))))
  {
    throw AbortSignal();
  }
}

//------------------------------------------------------------------------------
std::vector<SampleStatus> ParticlePool::SampleVelocities(const std::vector<int>& ids)
{
  const std::size_t n = ids.size();
  std::vector<double> xs(3 * n), ts(n), vs(3 * n);
  std::vector<SampleStatus> ss(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::copy(this->X(ids[i]), this->X(ids[i]) + 3, &xs[3 * i]);
    ts[i] = this->Particles[ids[i]].T;
  }
  this->Source.SampleMany(n, xs.data(), ts.data(), vs.data(), ss.data(), *this->Cache);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::copy(&vs[3 * i], &vs[3 * i] + 3, this->Particles[ids[i]].V);
  }
  this->Counters.Evaluations += static_cast<std::int64_t>(n);
  return ss;
}

//------------------------------------------------------------------------------
void ParticlePool::StoreImages(const std::vector<int>& ids)
{
  for (int i : ids)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Images[i][k] = this->Particles[i].X[k];
    }
    this->HasImage[i] = 1;
  }
}

//------------------------------------------------------------------------------
void ParticlePool::StoreAllImages()
{
  for (int i = 0; i < static_cast<int>(this->Particles.size()); ++i)
  {
    if (this->Alive[i])
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Images[i][k] = this->Particles[i].X[k];
      }
      this->HasImage[i] = 1;
    }
  }
}

//------------------------------------------------------------------------------
void ParticlePool::ComputeImages(const std::vector<int>& ids)
{
  std::vector<int> lacking;
  for (int id : ids)
  {
    if (!this->HasImage[id])
    {
      lacking.push_back(id);
    }
  }
  if (lacking.empty())
  {
    return;
  }
  // Integrate copies started on S0, then store their positions.
  std::vector<Particle> copies(lacking.size());
  std::vector<int> index(lacking.size());
  for (std::size_t i = 0; i < lacking.size(); ++i)
  {
    Particle q;
    for (int k = 0; k < 3; ++k)
    {
      q.X[k] = this->Seeds[lacking[i]][k];
    }
    q.T = this->Options.StartTime;
    copies[i] = q;
    index[i] = static_cast<int>(i);
  }
  this->AdvectList(copies, index, this->Options.StartTime + this->Options.TimeStep);
  for (std::size_t i = 0; i < lacking.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Images[lacking[i]][k] = copies[i].X[k];
    }
    this->HasImage[lacking[i]] = 1;
  }
}

} // namespace flowvolumes
