// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeDirection.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace flowvolumes
{

namespace
{

/// Appends the values of b to a.
template <typename T>
void Append(Buffer<T>& a, const Buffer<T>& b)
{
  if (!b.empty())
  {
    std::memcpy(a.grow(b.size()), b.data(), b.size() * sizeof(T));
  }
}

/// Appends b's point ids to a, shifted by offset.
template <typename T>
void AppendIds(Buffer<T>& a, const Buffer<T>& b, std::int64_t offset)
{
  T* to = b.empty() ? nullptr : a.grow(b.size());
  for (std::size_t i = 0; i < b.size(); ++i)
  {
    to[i] = static_cast<T>(b[i] + offset);
  }
}

void AddCounters(BuilderCounters& a, const BuilderCounters& b)
{
  a.Integration += b.Integration;
  a.Splits += b.Splits;
  a.SplitsRefusedByCap += b.SplitsRefusedByCap;
  if (b.CapReachedAtStep >= 0)
  {
    a.CapReachedAtStep = a.CapReachedAtStep >= 0 ? std::min(a.CapReachedAtStep, b.CapReachedAtStep)
                                                 : b.CapReachedAtStep;
  }
  a.TetBudgetReachedAtStep = std::max(a.TetBudgetReachedAtStep, b.TetBudgetReachedAtStep);
  a.VerticesLeftDomain += b.VerticesLeftDomain;
  a.VerticesInvalidVelocity += b.VerticesInvalidVelocity;
  a.VerticesStalled += b.VerticesStalled;
  a.DroppedTets += b.DroppedTets;
  a.InvertedTets += b.InvertedTets;
  a.FoldedPrisms += b.FoldedPrisms;
  a.FoldedTets += b.FoldedTets;
  a.FoldedVolume += b.FoldedVolume;
  a.FoldedNetVolume += b.FoldedNetVolume;
  a.WrittenVolume += b.WrittenVolume;
  // The seed is the same in both directions: its counts once.
  a.DegenerateSeedTriangles = std::max(a.DegenerateSeedTriangles, b.DegenerateSeedTriangles);
  a.SeedVerticesOutside = std::max(a.SeedVerticesOutside, b.SeedVerticesOutside);
  a.SeedTrianglesOutside = std::max(a.SeedTrianglesOutside, b.SeedTrianglesOutside);
}

} // namespace

//------------------------------------------------------------------------------
SampleStatus ReversedField::Sample(
  const double x[3], double t, double v[3], FieldCache& cache) const
{
  const SampleStatus s = this->Forward.Sample(x, this->ForwardTime(t), v, cache);
  v[0] = -v[0];
  v[1] = -v[1];
  v[2] = -v[2];
  return s;
}

//------------------------------------------------------------------------------
void ReversedField::SampleMany(std::size_t n, const double* x, const double* t, double* v,
  SampleStatus* status, FieldCache& cache, long long* hints, int* pieces) const
{
  if (this->Forward.IsSteady())
  {
    // No time to mirror: a steady field ignores it.
    this->Forward.SampleMany(n, x, t, v, status, cache, hints, pieces);
  }
  else
  {
    std::vector<double> forward(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      forward[i] = this->ForwardTime(t ? t[i] : 0.0);
    }
    this->Forward.SampleMany(n, x, forward.data(), v, status, cache, hints, pieces);
  }
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    v[i] = -v[i];
  }
}

//------------------------------------------------------------------------------
void MakeUpstream(BuilderOutput& out)
{
  for (std::size_t i = 0; i < out.PointTime.size(); ++i)
  {
    out.PointTime[i] = 0.0 - out.PointTime[i]; // S0 keeps time +0
  }
  for (std::size_t i = 0; i < out.PointStep.size(); ++i)
  {
    out.PointStep[i] = -out.PointStep[i];
  }
  for (std::size_t i = 0; i < out.CellStep.size(); ++i)
  {
    out.CellStep[i] = -out.CellStep[i];
  }
}

//------------------------------------------------------------------------------
bool AppendOutput(BuilderOutput& out, const BuilderOutput& more)
{
  const std::int64_t offset = out.GetNumberOfPoints();
  const bool use32 = !out.Connectivity32.empty() || !more.Connectivity32.empty();
  if (use32 && offset + more.GetNumberOfPoints() > 0x7fffffff)
  {
    return false;
  }
  Append(out.Points, more.Points);
  Append(out.PointTime, more.PointTime);
  Append(out.PointStep, more.PointStep);
  Append(out.PointState, more.PointState);
  Append(out.SeedPoints, more.SeedPoints);
  AppendIds(out.Connectivity, more.Connectivity, offset);
  AppendIds(out.Connectivity32, more.Connectivity32, offset);
  Append(out.CellStep, more.CellStep);
  Append(out.Volume, more.Volume);
  Append(out.DensityScale, more.DensityScale);
  AddCounters(out.Counters, more.Counters);
  return true;
}

} // namespace flowvolumes
