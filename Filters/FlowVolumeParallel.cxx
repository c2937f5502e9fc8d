// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeParallel.h"

#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <vector>

namespace flowvolumes
{

int ControllerCommunicator::GetRank() const
{
  return this->Controller->GetLocalProcessId();
}

int ControllerCommunicator::GetSize() const
{
  return this->Controller->GetNumberOfProcesses();
}

void ControllerCommunicator::AllReduceMin(int* values, std::size_t n)
{
  if (n > 0)
  {
    std::vector<int> in(values, values + n);
    this->Controller->AllReduce(
      in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP);
  }
}

void ControllerCommunicator::AllReduceMin(double* values, std::size_t n)
{
  if (n > 0)
  {
    std::vector<double> in(values, values + n);
    this->Controller->AllReduce(
      in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP);
  }
}

void ControllerCommunicator::AllReduceSum(double* values, std::size_t n)
{
  if (n > 0)
  {
    std::vector<double> in(values, values + n);
    this->Controller->AllReduce(
      in.data(), values, static_cast<vtkIdType>(n), vtkCommunicator::SUM_OP);
  }
}

namespace
{

/// FNV-1a over the bytes of the seed's points and triangles.
std::uint64_t Hash(const SeedSurface& seed)
{
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&h](const void* data, std::size_t bytes)
  {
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

//------------------------------------------------------------------------------
ParallelContext::ParallelContext(vtkMultiProcessController* controller)
  : Controller(controller)
  , Communicator(controller)
{
}

bool ParallelContext::IsParallel() const
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

int ParallelContext::GetRank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

int ParallelContext::GetSize() const
{
  return this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
}

std::string ParallelContext::AgreeOnError(const std::string& mine) const
{
  if (!this->IsParallel())
  {
    return mine;
  }
  vtkMultiProcessController* ctrl = this->Controller;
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

int ParallelContext::Count(bool mine) const
{
  if (!this->IsParallel())
  {
    return mine ? 1 : 0;
  }
  int local = mine ? 1 : 0, all = 0;
  this->Controller->AllReduce(&local, &all, 1, vtkCommunicator::SUM_OP);
  return all;
}

bool ParallelContext::Any(bool mine) const
{
  if (!this->IsParallel())
  {
    return mine;
  }
  int local = mine ? 1 : 0, any = 0;
  this->Controller->AllReduce(&local, &any, 1, vtkCommunicator::MAX_OP);
  return any != 0;
}

DataSetFieldInfo ParallelContext::WholeFieldInfo(const DataSetFieldInfo& piece) const
{
  DataSetFieldInfo whole = piece;
  if (!this->IsParallel())
  {
    return whole;
  }
  const double counts[4] = { static_cast<double>(piece.Vectors),
    static_cast<double>(piece.NonFiniteVectors), static_cast<double>(piece.FlatBlocks),
    static_cast<double>(piece.DisagreeingBlockPairs) };
  double all[4] = { 0, 0, 0, 0 };
  this->Controller->AllReduce(counts, all, 4, vtkCommunicator::SUM_OP);
  whole.Vectors = static_cast<vtkIdType>(all[0]);
  whole.NonFiniteVectors = static_cast<vtkIdType>(all[1]);
  whole.FlatBlocks = static_cast<long long>(all[2]);
  whole.DisagreeingBlockPairs = static_cast<long long>(all[3]);
  return whole;
}

std::unique_ptr<CollectiveField> ParallelContext::SampleCollectively(const Field* piece)
{
  // A rank without a piece adds an empty box.
  double b[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  if (piece)
  {
    piece->GetBounds(b);
  }
  double lo[6], hi[6];
  this->AllMinMax(b, 6, lo, hi); // the least minimum, the largest maximum
  const double bounds[6] = { lo[0], hi[1], lo[2], hi[3], lo[4], hi[5] };
  // Steady only when every piece is (a rank without one counts as steady).
  const bool steady = !this->Any(piece && !piece->IsSteady());
  return std::make_unique<CollectiveField>(piece, this->Communicator, bounds, steady);
}

void ParallelContext::AllMinMax(const double* values, int n, double* lo, double* hi) const
{
  if (!this->IsParallel())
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
  this->Controller->AllReduce(mine.data(), all.data(), 2 * n, vtkCommunicator::MIN_OP);
  for (int i = 0; i < n; ++i)
  {
    lo[i] = all[i];
    hi[i] = -all[n + i];
  }
}

bool ParallelContext::MakeSeedWhole(SeedSurface& seed) const
{
  if (!this->IsParallel())
  {
    return false;
  }
  vtkMultiProcessController* ctrl = this->Controller;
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
  ctrl->AllGatherV(
    seed.Points.data(), points.data(), counts[0], pointLengths.data(), pointOffsets.data());
  ctrl->AllGatherV(myTris.data(), tris.data(), counts[1], triLengths.data(), triOffsets.data());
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
