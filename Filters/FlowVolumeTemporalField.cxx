// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeTemporalField.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace flowvolumes
{
namespace
{
std::atomic<int> LiveSnapshots{ 0 };
std::atomic<std::uint64_t> NextSnapshotId{ 1 };

/// One cache per snapshot, renewed when the snapshot it served is gone.
struct TemporalCache : FieldCache
{
  struct Sub
  {
    std::uint64_t Id = 0;
    std::unique_ptr<FieldCache> Cache;
  };
  Sub Subs[TemporalField::MaximumCapacity];

  FieldCache& For(std::uint64_t id, const Field& f)
  {
    for (Sub& s : this->Subs)
    {
      if (s.Id == id)
      {
        return *s.Cache;
      }
    }
    // Replace the cache of the oldest snapshot (the lowest id).
    Sub* oldest = &this->Subs[0];
    for (Sub& s : this->Subs)
    {
      if (s.Id < oldest->Id)
      {
        oldest = &s;
      }
    }
    oldest->Id = id;
    oldest->Cache = f.NewCache();
    return *oldest->Cache;
  }
};
} // namespace

//------------------------------------------------------------------------------
TemporalField::TemporalField(int capacity)
  : Capacity(std::min(std::max(capacity, 2), MaximumCapacity))
{
}

//------------------------------------------------------------------------------
TemporalField::~TemporalField()
{
  LiveSnapshots -= static_cast<int>(this->Snapshots.size());
}

//------------------------------------------------------------------------------
int TemporalField::GetLiveSnapshots()
{
  return LiveSnapshots.load();
}

//------------------------------------------------------------------------------
std::string TemporalField::Add(double t, std::shared_ptr<const Field> snapshot)
{
  std::ostringstream e;
  e.precision(17);
  if (!snapshot)
  {
    return "the time step's field is empty";
  }
  if (!snapshot->IsSteady())
  {
    return "a time step's field must be steady";
  }
  if (this->Added > 0 && snapshot->IsCollective() != this->Collective)
  {
    return "the time steps' fields must all be collective or all local";
  }
  if (!std::isfinite(t) || (!this->Snapshots.empty() && !(t > this->Snapshots.back().Time)))
  {
    e << "time steps must be finite and increasing (time " << t << " after "
      << (this->Snapshots.empty() ? 0.0 : this->Snapshots.back().Time) << ")";
    return e.str();
  }
  if (this->Snapshots.empty() && this->Added == 0)
  {
    snapshot->GetBounds(this->Bounds);
    this->Collective = snapshot->IsCollective();
  }
  while (static_cast<int>(this->Snapshots.size()) >= this->Capacity)
  {
    this->Snapshots.erase(this->Snapshots.begin());
    --LiveSnapshots;
  }
  this->Snapshots.push_back({ t, std::move(snapshot), NextSnapshotId++ });
  ++LiveSnapshots;
  ++this->Added;
  this->Peak = std::max(this->Peak, static_cast<int>(this->Snapshots.size()));
  return std::string();
}

//------------------------------------------------------------------------------
double TemporalField::GetFirstTime() const
{
  return this->Snapshots.empty() ? 0.0 : this->Snapshots.front().Time;
}

//------------------------------------------------------------------------------
double TemporalField::GetLastTime() const
{
  return this->Snapshots.empty() ? 0.0 : this->Snapshots.back().Time;
}

//------------------------------------------------------------------------------
std::unique_ptr<FieldCache> TemporalField::NewCache() const
{
  return std::make_unique<TemporalCache>();
}

//------------------------------------------------------------------------------
void TemporalField::GetBounds(double bounds[6]) const
{
  std::copy(this->Bounds, this->Bounds + 6, bounds);
}

//------------------------------------------------------------------------------
SampleStatus TemporalField::Sample(
  const double x[3], double t, double v[3], FieldCache& cache) const
{
  const std::size_t n = this->Snapshots.size();
  if (n == 0)
  {
    return SampleStatus::Outside;
  }
  if (!std::isfinite(t))
  {
    return SampleStatus::Invalid; // no time to interpolate at
  }
  auto& temporal = static_cast<TemporalCache&>(cache);
  // The interval [a, a + 1] holding t; outside the held times: the nearest
  // snapshot, counted.
  std::size_t a = 0;
  while (a + 2 < n && t > this->Snapshots[a + 1].Time)
  {
    ++a;
  }
  const Snapshot& sa = this->Snapshots[a];
  auto one = [&](const Snapshot& s, double* out)
  {
    FieldCache& sub = temporal.For(s.Id, *s.F);
    sub.Hint = cache.Hint;
    const SampleStatus status = s.F->Sample(x, s.Time, out, sub);
    cache.Hint = sub.Hint;
    cache.Claim = sub.Claim;
    return status;
  };
  const Snapshot& first = this->Snapshots.front();
  const Snapshot& last = this->Snapshots.back();
  if (t <= first.Time || t >= last.Time)
  {
    const bool early = t <= first.Time;
    if (early ? t < first.Time : t > last.Time)
    {
      ++this->Outside;
    }
    return one(early ? first : last, v);
  }
  const Snapshot& sb = this->Snapshots[a + 1];
  double vb[3];
  const SampleStatus statusA = one(sa, v);
  if (statusA != SampleStatus::Ok)
  {
    return statusA;
  }
  const long long hint = cache.Hint;
  const double claim = cache.Claim;
  const SampleStatus statusB = one(sb, vb);
  cache.Hint = hint; // the first snapshot's cell and claim answer for the point
  cache.Claim = std::max(claim, cache.Claim);
  if (statusB != SampleStatus::Ok)
  {
    return statusB;
  }
  const double s = (t - sa.Time) / (sb.Time - sa.Time);
  for (int k = 0; k < 3; ++k)
  {
    v[k] = (1.0 - s) * v[k] + s * vb[k];
  }
  return SampleStatus::Ok;
}

//------------------------------------------------------------------------------
void TemporalField::Interval(double t, std::size_t& a, std::size_t& b) const
{
  // As Sample: the interval [a, a + 1] holding t; outside the held times the
  // nearest snapshot alone, counted.
  const std::size_t n = this->Snapshots.size();
  a = 0;
  while (a + 2 < n && t > this->Snapshots[a + 1].Time)
  {
    ++a;
  }
  b = a + 1;
  if (t <= this->Snapshots.front().Time || t >= this->Snapshots.back().Time)
  {
    const bool early = t <= this->Snapshots.front().Time;
    if (early ? t < this->Snapshots.front().Time : t > this->Snapshots.back().Time)
    {
      ++this->Outside;
    }
    a = b = early ? 0 : n - 1;
  }
}

//------------------------------------------------------------------------------
void TemporalField::SampleMany(std::size_t n, const double* x, const double* t, double* v,
  SampleStatus* status, FieldCache& cache, long long* hints, int* pieces) const
{
  // A non-finite time (never asked for by the builder) is answered Invalid
  // point by point; every rank has the same times, so all take this way.
  const bool finite = !t || std::all_of(t, t + n, [](double ti) { return std::isfinite(ti); });
  if (!this->Collective || this->Snapshots.empty() || !finite)
  {
    this->Field::SampleMany(n, x, t, v, status, cache, hints, pieces);
    return;
  }
  // Every rank has the same points and times, so the same intervals and the
  // same collective calls, one per snapshot (in order). The first snapshot
  // of a point's interval keeps its hint and piece (as Sample does).
  std::vector<std::size_t> first(n), second(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->Interval(t ? t[i] : 0.0, first[i], second[i]);
  }
  auto& temporal = static_cast<TemporalCache&>(cache);
  std::vector<double> vb(3 * n, 0.0);
  std::vector<SampleStatus> sb(n, SampleStatus::Ok);
  std::vector<std::size_t> ids;
  std::vector<double> xs, ts, vs;
  std::vector<SampleStatus> ss;
  std::vector<long long> hs;
  std::vector<int> ps;
  for (std::size_t j = 0; j < this->Snapshots.size(); ++j)
  {
    const Snapshot& snap = this->Snapshots[j];
    ids.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
      if (first[i] == j || second[i] == j)
      {
        ids.push_back(i);
      }
    }
    const std::size_t m = ids.size();
    xs.resize(3 * m);
    ts.assign(m, snap.Time);
    vs.assign(3 * m, 0.0);
    ss.assign(m, SampleStatus::Outside);
    hs.assign(m, -1);
    ps.assign(m, -1);
    for (std::size_t k = 0; k < m; ++k)
    {
      std::copy(x + 3 * ids[k], x + 3 * ids[k] + 3, &xs[3 * k]);
      hs[k] = hints ? hints[ids[k]] : -1;
      ps[k] = pieces ? pieces[ids[k]] : -1;
    }
    snap.F->SampleMany(m, xs.data(), ts.data(), vs.data(), ss.data(),
      temporal.For(snap.Id, *snap.F), hints ? hs.data() : nullptr, pieces ? ps.data() : nullptr);
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t i = ids[k];
      const bool primary = first[i] == j;
      std::copy(&vs[3 * k], &vs[3 * k] + 3, primary ? v + 3 * i : &vb[3 * i]);
      (primary ? status[i] : sb[i]) = ss[k];
      if (primary && hints)
      {
        hints[i] = hs[k];
      }
      if (primary && pieces)
      {
        pieces[i] = ps[k];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (first[i] == second[i] || status[i] != SampleStatus::Ok)
    {
      continue;
    }
    if (sb[i] != SampleStatus::Ok)
    {
      status[i] = sb[i];
      continue;
    }
    const Snapshot& sa = this->Snapshots[first[i]];
    const Snapshot& sc = this->Snapshots[second[i]];
    const double s = ((t ? t[i] : 0.0) - sa.Time) / (sc.Time - sa.Time);
    for (int k = 0; k < 3; ++k)
    {
      v[3 * i + k] = (1.0 - s) * v[3 * i + k] + s * vb[3 * i + k];
    }
  }
}

} // namespace flowvolumes
