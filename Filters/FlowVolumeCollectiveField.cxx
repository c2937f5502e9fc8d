// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCollectiveField.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

namespace flowvolumes
{

CollectiveField::CollectiveField(const Field* local, Communicator& comm, const double bounds[6])
  : Local(local)
  , Comm(comm)
{
  std::copy(bounds, bounds + 6, this->Bounds);
}

std::unique_ptr<FieldCache> CollectiveField::NewCache() const
{
  return this->Local ? this->Local->NewCache() : std::make_unique<FieldCache>();
}

SampleStatus CollectiveField::Sample(
  const double x[3], double t, double v[3], FieldCache& cache) const
{
  SampleStatus s;
  this->SampleMany(1, x, &t, v, &s, cache, nullptr, nullptr);
  return s;
}

void CollectiveField::SampleLocal(const std::vector<std::size_t>& ids, const double* x,
  const double* t, std::vector<double>& v, std::vector<SampleStatus>& status,
  std::vector<double>& claim, FieldCache& cache, long long* hints) const
{
  const std::size_t n = ids.size();
  v.assign(3 * n, 0.0);
  status.assign(n, SampleStatus::Outside);
  claim.assign(n, HUGE_VAL);
  if (!this->Local)
  {
    return;
  }
  auto range = [&](std::size_t b, std::size_t e, FieldCache& c)
  {
    for (std::size_t k = b; k < e; ++k)
    {
      const std::size_t i = ids[k];
      c.Claim = -HUGE_VAL;
      if (hints)
      {
        c.Hint = hints[i]; // this rank's own cell ids: speed only
      }
      status[k] = this->Local->Sample(x + 3 * i, t ? t[i] : 0.0, &v[3 * k], c);
      if (hints)
      {
        hints[i] = c.Hint;
      }
      claim[k] = status[k] == SampleStatus::Outside ? HUGE_VAL : c.Claim;
    }
  };
  if (n < 256)
  {
    range(0, n, cache);
    return;
  }
  vtkSMPThreadLocal<std::shared_ptr<FieldCache>> caches;
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType b, vtkIdType e)
    {
      auto& c = caches.Local();
      if (!c)
      {
        c = std::shared_ptr<FieldCache>(this->Local->NewCache());
      }
      range(static_cast<std::size_t>(b), static_cast<std::size_t>(e), *c);
    });
}

void CollectiveField::SampleMany(std::size_t n, const double* x, const double* t, double* v,
  SampleStatus* status, FieldCache& cache, long long* hints, int* pieces) const
{
  const int rank = this->Comm.GetRank();
  std::vector<std::size_t> ids;
  std::vector<double> lv, claim;
  std::vector<SampleStatus> ls;
  std::int64_t inside = 0;
  std::vector<std::size_t> open; // points not answered yet
  if (pieces)
  {
    // 1. Each point is tried first by the rank that answered it last (a
    // particle mostly stays in one piece). An answer from a cell that
    // clearly holds the point (claim -inf) is final: no other cell holds it.
    for (std::size_t i = 0; i < n; ++i)
    {
      if (pieces[i] == rank)
      {
        ids.push_back(i);
      }
    }
    this->SampleLocal(ids, x, t, lv, ls, claim, cache, hints);
    std::vector<double> buf(4 * n, 0.0);
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      inside += ls[k] != SampleStatus::Outside ? 1 : 0;
      if (ls[k] != SampleStatus::Outside && claim[k] == -HUGE_VAL)
      {
        const std::size_t i = ids[k];
        buf[4 * i] = 1.0 + static_cast<double>(ls[k]);
        std::copy(&lv[3 * k], &lv[3 * k] + 3, &buf[4 * i + 1]);
      }
    }
    this->Comm.AllReduceSum(buf.data(), buf.size());
    ++this->Counters.Reductions;
    this->Counters.Bytes += static_cast<std::int64_t>(buf.size() * sizeof(double));
    for (std::size_t i = 0; i < n; ++i)
    {
      if (buf[4 * i] > 0.0)
      {
        status[i] = static_cast<SampleStatus>(static_cast<int>(buf[4 * i]) - 1);
        std::copy(&buf[4 * i + 1], &buf[4 * i + 1] + 3, v + 3 * i);
      }
      else
      {
        open.push_back(i);
      }
    }
    this->Counters.FirstTry += static_cast<std::int64_t>(n - open.size());
  }
  else
  {
    open.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      open[i] = i;
    }
  }
  // 2. The rest: every rank samples them; the best claim over the ranks
  // (the cell the whole field would choose) answers, the lowest rank among
  // equal claims.
  const std::size_t m = open.size();
  if (m > 0)
  {
    this->SampleLocal(open, x, t, lv, ls, claim, cache, hints);
    std::vector<double> best(claim);
    this->Comm.AllReduceMin(best.data(), m);
    std::vector<int> owner(m);
    for (std::size_t k = 0; k < m; ++k)
    {
      const bool mine = ls[k] != SampleStatus::Outside;
      owner[k] = mine && claim[k] == best[k] ? rank : INT_MAX;
      inside += mine ? 1 : 0;
    }
    this->Comm.AllReduceMin(owner.data(), m);
    // The owner sends status and velocity; the others send zeros, so the
    // sum is the owner's answer exactly.
    std::vector<double> buf(4 * m, 0.0);
    for (std::size_t k = 0; k < m; ++k)
    {
      if (owner[k] == rank)
      {
        buf[4 * k] = static_cast<double>(ls[k]);
        std::copy(&lv[3 * k], &lv[3 * k] + 3, &buf[4 * k + 1]);
      }
    }
    this->Comm.AllReduceSum(buf.data(), buf.size());
    this->Counters.Reductions += 3;
    this->Counters.Bytes += static_cast<std::int64_t>(m * (sizeof(int) + 5 * sizeof(double)));
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t i = open[k];
      if (owner[k] == INT_MAX)
      {
        status[i] = SampleStatus::Outside;
        v[3 * i] = v[3 * i + 1] = v[3 * i + 2] = 0.0;
      }
      else
      {
        status[i] = static_cast<SampleStatus>(static_cast<int>(buf[4 * k]));
        std::copy(&buf[4 * k + 1], &buf[4 * k + 1] + 3, v + 3 * i);
      }
      if (pieces)
      {
        pieces[i] = owner[k] == INT_MAX ? -1 : owner[k];
      }
    }
  }
  ++this->Counters.Exchanges;
  this->Counters.Points += static_cast<std::int64_t>(n);
  this->Counters.LocalSamples += inside;
}

void CollectiveField::GetBounds(double bounds[6]) const
{
  std::copy(this->Bounds, this->Bounds + 6, bounds);
}

} // namespace flowvolumes
