// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeParallel.h"

#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <vector>

namespace flowvolumes
{

int ControllerCommunicator::GetRank() const
{
  return this->C->GetLocalProcessId();
}

int ControllerCommunicator::GetSize() const
{
  return this->C->GetNumberOfProcesses();
}

void ControllerCommunicator::AllReduceMin(int* values, std::size_t n)
{
  if (n > 0)
  {
    std::vector<int> in(values, values + n);
    this->C->AllReduce(in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP);
  }
}

void ControllerCommunicator::AllReduceMin(double* values, std::size_t n)
{
  if (n > 0)
  {
    std::vector<double> in(values, values + n);
    this->C->AllReduce(in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP);
  }
}

void ControllerCommunicator::AllReduceSum(double* values, std::size_t n)
{
  if (n > 0)
  {
    std::vector<double> in(values, values + n);
    this->C->AllReduce(in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::SUM_OP);
  }
}

bool IsParallel(vtkMultiProcessController* ctrl)
{
  return ctrl && ctrl->GetNumberOfProcesses() > 1;
}

std::string AgreeOnError(vtkMultiProcessController* ctrl, const std::string& mine)
{
  if (!IsParallel(ctrl))
  {
    return mine;
  }
  const int size = ctrl->GetNumberOfProcesses();
  const int rank = ctrl->GetLocalProcessId();
  // One all-reduce (MAX): the lowest failing rank (the largest -rank) and
  // whether any rank did not fail.
  const int local[2] = { mine.empty() ? -size : -rank, mine.empty() ? 1 : 0 };
  int all[2] = { 0, 0 };
  ctrl->AllReduce(local, all, 2, vtkCommunicator::MAX_OP);
  const int first = -all[0];
  const bool everyRankFailed = all[1] == 0;
  if (first == size)
  {
    return std::string();
  }
  long long length = rank == first ? static_cast<long long>(mine.size()) : 0;
  ctrl->Broadcast(&length, 1, first);
  std::vector<char> text(static_cast<std::size_t>(length) + 1, '\0');
  if (rank == first)
  {
    std::copy(mine.begin(), mine.end(), text.begin());
  }
  if (length > 0)
  {
    ctrl->Broadcast(text.data(), static_cast<vtkIdType>(length), first);
  }
  // Said by every rank: no need to name one.
  const std::string message(text.data());
  return everyRankFailed ? message : "rank " + std::to_string(first) + ": " + message;
}

int CountRanks(vtkMultiProcessController* ctrl, bool mine)
{
  if (!IsParallel(ctrl))
  {
    return mine ? 1 : 0;
  }
  int local = mine ? 1 : 0, all = 0;
  ctrl->AllReduce(&local, &all, 1, vtkCommunicator::SUM_OP);
  return all;
}

void AllMinMax(vtkMultiProcessController* ctrl, const double* values, int n, double* lo, double* hi)
{
  if (!IsParallel(ctrl))
  {
    std::copy(values, values + n, lo);
    std::copy(values, values + n, hi);
    return;
  }
  std::vector<double> mine(2 * n), all(2 * n);
  for (int i = 0; i < n; ++i)
  {
    mine[i] = values[i];
    mine[n + i] = -values[i];
  }
  ctrl->AllReduce(mine.data(), all.data(), 2 * n, vtkCommunicator::MIN_OP);
  for (int i = 0; i < n; ++i)
  {
    lo[i] = all[i];
    hi[i] = -all[n + i];
  }
}

namespace
{

/// FNV-1a over the bytes of the seed's points and triangles.
std::uint64_t Hash(const SeedSurface& seed)
{
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&h](const void* data, std::size_t bytes) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i)
    {
      h = (h ^ p[i]) * 1099511628211ULL;
    }
  };
  const std::uint64_t sizes[2] = { seed.Points.size(), seed.Triangles.size() };
  add(sizes, sizeof(sizes));
  add(seed.Points.data(), seed.Points.size() * sizeof(double));
  add(seed.Triangles.data(), seed.Triangles.size() * sizeof(std::int64_t));
  return h;
}

/// Merge points with identical coordinates and drop repeated triangles (the
/// same three points in any order) and those with a repeated point.
void Merge(SeedSurface& seed)
{
  const std::size_t np = seed.Points.size() / 3;
  std::map<std::array<double, 3>, std::int64_t> index;
  std::vector<std::int64_t> map(np);
  std::vector<double> points;
  for (std::size_t i = 0; i < np; ++i)
  {
    const std::array<double, 3> p = { seed.Points[3 * i], seed.Points[3 * i + 1],
      seed.Points[3 * i + 2] };
    auto it = index.emplace(p, static_cast<std::int64_t>(points.size() / 3)).first;
    if (it->second == static_cast<std::int64_t>(points.size() / 3))
    {
      points.insert(points.end(), p.begin(), p.end());
    }
    map[i] = it->second;
  }
  std::set<std::array<std::int64_t, 3>> seen;
  std::vector<std::int64_t> tris;
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    std::array<std::int64_t, 3> ids;
    bool valid = true;
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t id = seed.Triangles[t + k];
      valid = valid && id >= 0 && id < static_cast<std::int64_t>(np);
      ids[k] = valid ? map[id] : -1;
    }
    if (!valid)
    {
      tris.insert(tris.end(), { -1, -1, -1 }); // kept: the builder counts it as degenerate
      continue;
    }
    std::array<std::int64_t, 3> key = ids;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
    {
      tris.insert(tris.end(), ids.begin(), ids.end());
    }
  }
  seed.Points.swap(points);
  seed.Triangles.swap(tris);
}

} // namespace

bool MakeSeedWhole(vtkMultiProcessController* ctrl, SeedSurface& seed)
{
  if (!IsParallel(ctrl))
  {
    return false;
  }
  // The same seed everywhere: min and max of the hash agree.
  const std::uint64_t h = Hash(seed);
  const unsigned long long mine[2] = { h, ~h };
  unsigned long long all[2] = { 0, 0 };
  ctrl->AllReduce(mine, all, 2, vtkCommunicator::MIN_OP);
  if (all[0] == ~all[1])
  {
    return false; // the least hash is the largest: every rank holds the same seed
  }
  // Gather the pieces in rank order; the triangles' ids move by the points
  // of the ranks before.
  const int size = ctrl->GetNumberOfProcesses();
  const long long counts[2] = { static_cast<long long>(seed.Points.size()),
    static_cast<long long>(seed.Triangles.size()) };
  std::vector<long long> allCounts(2 * size);
  ctrl->AllGather(counts, allCounts.data(), 2);
  std::vector<vtkIdType> pointLengths(size), pointOffsets(size), triLengths(size), triOffsets(size);
  vtkIdType np = 0, nt = 0;
  for (int r = 0; r < size; ++r)
  {
    pointLengths[r] = static_cast<vtkIdType>(allCounts[2 * r]);
    triLengths[r] = static_cast<vtkIdType>(allCounts[2 * r + 1]);
    pointOffsets[r] = np;
    triOffsets[r] = nt;
    np += pointLengths[r];
    nt += triLengths[r];
  }
  std::vector<double> points(static_cast<std::size_t>(np) + 1);
  std::vector<long long> tris(static_cast<std::size_t>(nt) + 1);
  std::vector<long long> myTris(seed.Triangles.begin(), seed.Triangles.end());
  myTris.push_back(0);
  seed.Points.push_back(0.0);
  ctrl->AllGatherV(seed.Points.data(), points.data(), counts[0], pointLengths.data(),
    pointOffsets.data());
  ctrl->AllGatherV(
    myTris.data(), tris.data(), counts[1], triLengths.data(), triOffsets.data());
  seed.Points.assign(points.begin(), points.begin() + np);
  seed.Triangles.resize(static_cast<std::size_t>(nt));
  for (int r = 0; r < size; ++r)
  {
    const long long shift = pointOffsets[r] / 3;
    const long long npr = pointLengths[r] / 3;
    for (vtkIdType t = triOffsets[r]; t < triOffsets[r] + triLengths[r]; ++t)
    {
      const long long id = tris[t];
      seed.Triangles[t] = id >= 0 && id < npr ? id + shift : -1;
    }
  }
  Merge(seed);
  return true;
}

} // namespace flowvolumes
