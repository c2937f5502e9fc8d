// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeCompositeField.h"

#include <vtkMath.h>

#include <algorithm>
#include <cmath>

namespace flowvolumes
{
namespace
{
/// The leaves are blocks of one time of a dataset: steady, any time will do.
constexpr double LeafTime = 0.0;
}
namespace datasetfield
{

/// The per-thread state of a CompositeField: one cache per block.
struct CompositeCache : public FieldCache
{
  std::vector<std::unique_ptr<FieldCache>> Leaves;
  int LastBlock = 0; ///< the block that answered the last sample
};

namespace
{

bool InBox(const std::array<double, 6>& b, const double x[3])
{
  return x[0] >= b[0] && x[0] <= b[1] && x[1] >= b[2] && x[1] <= b[3] && x[2] >= b[4] &&
    x[2] <= b[5];
}

} // namespace

CompositeField::CompositeField(std::vector<Block>&& blocks)
  : Blocks(std::move(blocks))
{
  const std::size_t n = this->Blocks.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto& bb = this->Blocks[i].Bounds;
      this->Bounds[2 * k] = i ? std::min(this->Bounds[2 * k], bb[2 * k]) : bb[2 * k];
      this->Bounds[2 * k + 1] =
        i ? std::max(this->Bounds[2 * k + 1], bb[2 * k + 1]) : bb[2 * k + 1];
    }
    this->Order.push_back(static_cast<int>(i));
  }
  // Canonical order: finest level first, then traversal order.
  std::stable_sort(this->Order.begin(), this->Order.end(),
    [this](int a, int b) { return this->Blocks[a].Level > this->Blocks[b].Level; });
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      if (i != j && Before(this->Blocks[j], this->Blocks[i]) &&
        Overlap(this->Blocks[i].Bounds, this->Blocks[j].Bounds, false))
      {
        this->Blocks[i].Rivals.push_back(static_cast<int>(j));
      }
    }
  }
}

std::unique_ptr<FieldCache> CompositeField::NewCache() const
{
  auto c = std::make_unique<CompositeCache>();
  for (const auto& b : this->Blocks)
  {
    c->Leaves.push_back(b.LeafField->NewCache());
  }
  return c;
}

SampleStatus CompositeField::Sample(
  const double x[3], double /*t*/, double v[3], FieldCache& base) const
{
  CompositeCache& c = static_cast<CompositeCache&>(base);
  const int n = static_cast<int>(this->Blocks.size());
  // The hint is (cell in block) * n + block: the particle's own last cell.
  int start = c.LastBlock;
  if (base.Hint >= 0)
  {
    start = static_cast<int>(base.Hint % n);
    c.Leaves[start]->Hint = base.Hint / n;
  }
  Answer first;
  if (InBox(this->Blocks[start].Bounds, x))
  {
    first = this->Ask(start, x, c);
    // Clearly inside an unflagged cell and no block that answers first
    // holds x: the canonical answer.
    if (first.Status == SampleStatus::Ok && !first.Flagged && first.Claim == -HUGE_VAL &&
      !this->RivalHolds(start, x))
    {
      return this->Take(first, v, c);
    }
  }
  // Every block that holds x, in canonical order.
  Answer best;
  for (int b : this->Order)
  {
    if (!InBox(this->Blocks[b].Bounds, x))
    {
      continue;
    }
    const Answer a = b == first.Block ? first : this->Ask(b, x, c);
    if (a.Block >= 0 && (best.Block < 0 || this->Better(a, best)))
    {
      best = a;
    }
    if (best.Block >= 0 && best.Status == SampleStatus::Ok && !best.Flagged &&
      best.Claim == -HUGE_VAL)
    {
      break; // no later block can answer before it
    }
  }
  if (best.Block < 0)
  {
    base.Claim = -HUGE_VAL;
    return SampleStatus::Outside;
  }
  return this->Take(best, v, c);
}

void CompositeField::GetBounds(double b[6]) const
{
  std::copy(this->Bounds, this->Bounds + 6, b);
}

void CompositeField::CheckOverlaps(long long& pairs, long long& disagreeing) const
{
  pairs = disagreeing = 0;
  const std::size_t n = this->Blocks.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const Block& a = this->Blocks[i];
      const Block& b = this->Blocks[j];
      if (a.Level != b.Level || !Overlap(a.Bounds, b.Bounds, true))
      {
        continue;
      }
      bool shared = false;
      if (this->Disagree(a, b, shared))
      {
        ++disagreeing;
      }
      pairs += shared ? 1 : 0;
    }
  }
}

bool CompositeField::Before(const Block& a, const Block& b)
{
  return a.Level > b.Level || (a.Level == b.Level && a.Index < b.Index);
}

bool CompositeField::Overlap(
  const std::array<double, 6>& a, const std::array<double, 6>& b, bool strict)
{
  for (int k = 0; k < 3; ++k)
  {
    const double lo = std::max(a[2 * k], b[2 * k]), hi = std::min(a[2 * k + 1], b[2 * k + 1]);
    if (strict ? !(lo < hi) : !(lo <= hi))
    {
      return false;
    }
  }
  return true;
}

CompositeField::Answer CompositeField::Ask(int b, const double x[3], CompositeCache& c) const
{
  Answer a;
  FieldCache& sub = *c.Leaves[b];
  a.Status = this->Blocks[b].LeafField->Sample(x, LeafTime, a.V, sub);
  if (a.Status == SampleStatus::Outside)
  {
    return a;
  }
  a.Block = b;
  a.Claim = sub.Claim;
  a.Flagged = this->Blocks[b].LeafField->Flagged(x, sub);
  return a;
}

bool CompositeField::Better(const Answer& a, const Answer& b) const
{
  if (a.Flagged != b.Flagged)
  {
    return !a.Flagged;
  }
  const Block& ba = this->Blocks[a.Block];
  const Block& bb = this->Blocks[b.Block];
  if (ba.Level != bb.Level)
  {
    return ba.Level > bb.Level;
  }
  if (a.Status != b.Status)
  {
    return a.Status == SampleStatus::Ok;
  }
  if (a.Claim != b.Claim)
  {
    return a.Claim < b.Claim;
  }
  return ba.Index < bb.Index;
}

bool CompositeField::RivalHolds(int b, const double x[3]) const
{
  for (int r : this->Blocks[b].Rivals)
  {
    if (InBox(this->Blocks[r].Bounds, x))
    {
      return true;
    }
  }
  return false;
}

SampleStatus CompositeField::Take(const Answer& a, double v[3], CompositeCache& c) const
{
  const int n = static_cast<int>(this->Blocks.size());
  v[0] = a.V[0];
  v[1] = a.V[1];
  v[2] = a.V[2];
  c.LastBlock = a.Block;
  c.Claim = a.Claim;
  const long long h = c.Leaves[a.Block]->Hint;
  c.Hint = h >= 0 ? h * n + a.Block : -1;
  return a.Status;
}

bool CompositeField::Disagree(const Block& a, const Block& b, bool& shared)
{
  auto ca = a.LeafField->NewCache();
  auto cb = b.LeafField->NewCache();
  bool differ = false;
  for (int p = 0; p < 27; ++p)
  {
    const int ijk[3] = { p % 3, (p / 3) % 3, p / 9 };
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      const double lo = std::max(a.Bounds[2 * k], b.Bounds[2 * k]);
      const double hi = std::min(a.Bounds[2 * k + 1], b.Bounds[2 * k + 1]);
      x[k] = lo + (hi - lo) * (ijk[k] + 0.5) / 3.0;
    }
    double va[3], vb[3];
    if (a.LeafField->Sample(x, LeafTime, va, *ca) != SampleStatus::Ok ||
      b.LeafField->Sample(x, LeafTime, vb, *cb) != SampleStatus::Ok ||
      a.LeafField->Flagged(x, *ca) || b.LeafField->Flagged(x, *cb))
    {
      continue;
    }
    shared = true;
    const double scale = std::max(vtkMath::Norm(va), vtkMath::Norm(vb));
    if (std::sqrt(vtkMath::Distance2BetweenPoints(va, vb)) > 1e-5 * scale)
    {
      differ = true;
    }
  }
  return differ;
}

} // namespace datasetfield
} // namespace flowvolumes
