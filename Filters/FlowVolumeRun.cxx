// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeRun.h"

#include "FlowVolumeDirection.h"

#include <vtkSMPTools.h>

#include <cstdlib>
#include <sstream>

namespace flowvolumes
{

namespace
{

/// Calls run with vtkSMPTools configured for threads (see RunBuild).
template <typename F>
void RunThreaded(int threads, F&& run)
{
  std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "Sequential";
  if (threads == 1)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1, backend, false }, run);
  }
  else
  {
    if (backend == "Sequential" && !std::getenv("VTK_SMP_BACKEND_IN_USE"))
    {
      backend = "STDThread";
    }
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, backend, false }, run);
  }
}

} // namespace

//------------------------------------------------------------------------------
Builder::Result RunBuild(const Field& field, const SeedSurface& seed, const BuilderOptions& options,
  Direction direction, int threads, const Builder::ProgressFunction& progress, BuilderOutput& out,
  std::string& message)
{
  const bool both = direction == Direction::Both;
  double done = 0.0;
  auto share = [&](double f) { return progress ? progress(both ? 0.5 * (done + f) : f) : true; };
  auto run = [&](const Field& f, BuilderOutput& result, std::string& text)
  {
    Builder::Result r = Builder::Failure;
    RunThreaded(threads, [&]() { r = Builder::Run(f, seed, options, result, text, share); });
    return r;
  };
  Builder::Result result = Builder::Success;
  if (direction != Direction::Backward)
  {
    result = run(field, out, message);
    done = 1.0;
  }
  if (result != Builder::Success || direction == Direction::Forward)
  {
    return result;
  }
  // Upstream: the reversed field forward in time, then negative times.
  const ReversedField reversed(field, options.StartTime);
  BuilderOutput upstream;
  std::string upstreamMessage;
  BuilderOutput& target = both ? upstream : out;
  result = run(reversed, target, both ? upstreamMessage : message);
  if (result != Builder::Success)
  {
    message = both ? "upstream: " + upstreamMessage : message;
    return result;
  }
  MakeUpstream(target);
  if (both)
  {
    std::istringstream lines(upstreamMessage);
    for (std::string line; std::getline(lines, line);)
    {
      message += line.empty() ? std::string() : "upstream: " + line + "\n";
    }
    if (!AppendOutput(out, upstream))
    {
      message = "the two directions together have more than 2^31 points";
      return Builder::Failure;
    }
  }
  return Builder::Success;
}

} // namespace flowvolumes
