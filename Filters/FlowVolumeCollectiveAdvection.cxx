// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCollectiveAdvection.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cstdint>

namespace flowvolumes
{
namespace
{
/**
 * The replayed samples of one particle in collective advection: the answers
 * fetched so far for its current trial step, the point it waits for.
 */
struct ReplaySlot
{
  std::vector<double> Velocities;     ///< velocities of the answers, 3 per sample
  std::vector<SampleStatus> Statuses; ///< their statuses
  std::size_t Consumed = 0;           ///< answers consumed by the replay in progress
  bool Resuming = false;              ///< the next BeginStep starts the replayed step
  bool Waiting = false;               ///< the particle waits for PendingPoint
  double PendingPoint[3] = { 0, 0, 0 };
  double PendingTime = 0.0; ///< the time of PendingPoint
  AdvanceState State;
  Particle Work;
};

/**
 * The cache of ReplayField: the slot of the particle being replayed. Each
 * trial step replays the stored answers when it resumes the step they were
 * fetched for, and starts afresh otherwise.
 */
struct ReplayCache : public FieldCache
{
  ReplaySlot* Slot = nullptr;
  void BeginStep() override
  {
    ReplaySlot& s = *this->Slot;
    s.Consumed = 0;
    if (s.Resuming)
    {
      s.Resuming = false; // replay the stored answers of this step
    }
    else
    {
      s.Velocities.clear(); // a new step: the stored answers were for the last one
      s.Statuses.clear();
    }
  }
};

/**
 * A field that answers from a slot's stored answers, and Pending past them
 * (remembering the point asked for).
 */
class ReplayField : public Field
{
public:
  explicit ReplayField(const Field& field)
    : Source(field)
  {
  }
  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache& cache) const override
  {
    ReplaySlot& s = *static_cast<ReplayCache&>(cache).Slot;
    if (s.Consumed < s.Statuses.size())
    {
      std::copy(&s.Velocities[3 * s.Consumed], &s.Velocities[3 * s.Consumed] + 3, v);
      return s.Statuses[s.Consumed++];
    }
    std::copy(x, x + 3, s.PendingPoint);
    s.PendingTime = t;
    s.Waiting = true;
    return SampleStatus::Pending;
  }
  void GetBounds(double bounds[6]) const override { this->Source.GetBounds(bounds); }

private:
  const Field& Source;
};
} // namespace

//------------------------------------------------------------------------------
void AdvanceCollective(const Field& field, FieldCache& fieldCache, const IntegratorOptions& options,
  std::vector<Particle>& particles, const std::vector<int>& ids, double tEnd, double horizon,
  IntegratorCounters& counters, const std::function<void(double)>& progress)
{
  // Progress every this many rounds (the same rounds on every rank, so the
  // collective abort check inside progress stays in step).
  constexpr int roundsPerProgress = 64;
  int rounds = 0;
  const std::size_t n = ids.size();
  std::vector<ReplaySlot> slots(n);
  std::vector<int> active(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    slots[i].Work = particles[ids[i]];
    slots[i].State.Horizon = horizon;
    active[i] = static_cast<int>(i);
  }
  const ReplayField replay(field);
  std::vector<double> x, times, v;
  std::vector<SampleStatus> status;
  std::vector<long long> hints;
  std::vector<int> pieces;
  vtkSMPThreadLocal<IntegratorCounters> localCounts;
  while (!active.empty())
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(active.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        ReplayCache cache;
        IntegratorCounters& c = localCounts.Local();
        for (vtkIdType a = b; a < e; ++a)
        {
          ReplaySlot& s = slots[active[a]];
          cache.Slot = &s;
          // The stored answers are replayed: only the newest is new work.
          const std::int64_t replayed =
            s.Statuses.empty() ? 0 : static_cast<std::int64_t>(s.Statuses.size()) - 1;
          s.Resuming = !s.Statuses.empty();
          s.Waiting = false;
          AdvanceResumable(replay, cache, options, s.Work, tEnd, c, s.State);
          c.Evaluations -= replayed + (s.Waiting ? 1 : 0);
        }
      });
    // The particles still waiting, and their sample points (in slot order,
    // the same on every rank).
    std::size_t w = 0;
    x.clear();
    times.clear();
    hints.clear();
    pieces.clear();
    for (int i : active)
    {
      if (slots[i].Waiting)
      {
        active[w++] = i;
        x.insert(x.end(), slots[i].PendingPoint, slots[i].PendingPoint + 3);
        times.push_back(slots[i].PendingTime);
        hints.push_back(slots[i].Work.CellHint);
        pieces.push_back(slots[i].Work.Piece);
      }
      else
      {
        particles[ids[i]] = std::move(slots[i].Work); // done with: its step moves
      }
    }
    active.resize(w);
    if (w == 0)
    {
      break;
    }
    if (++rounds % roundsPerProgress == 0)
    {
      progress(static_cast<double>(n - w) / static_cast<double>(n));
    }
    v.resize(3 * w);
    status.resize(w);
    // Each particle keeps its own last cell (this rank's cell ids: a hint
    // for speed that never changes an answer) and the rank that answered it
    // (the same on every rank: it is tried first next time).
    field.SampleMany(
      w, x.data(), times.data(), v.data(), status.data(), fieldCache, hints.data(), pieces.data());
    for (std::size_t k = 0; k < w; ++k)
    {
      ReplaySlot& s = slots[active[k]];
      s.Work.CellHint = hints[k];
      s.Work.Piece = pieces[k];
      s.Statuses.push_back(status[k]);
      s.Velocities.insert(s.Velocities.end(), &v[3 * k], &v[3 * k] + 3);
    }
  }
  for (auto& c : localCounts)
  {
    counters += c;
  }
}

} // namespace flowvolumes
