// SPDX-License-Identifier: BSD-3-Clause
// flowvolumes::TemporalField: exact linear interpolation in time between
// snapshots, at most the capacity held (a process-wide counter), the errors
// of Add, the nearest snapshot outside the held times (counted), and a
// windowed BuildSession over snapshots added one by one equal to the same
// build over the closed form whose time dependence is linear between them.
#include "FlowVolumeBuilder.h"
#include "FlowVolumeField.h"
#include "FlowVolumeTemporalField.h"

#include <cmath>
#include <cstdio>
#include <memory>

namespace fv = flowvolumes;

namespace
{
int Failures = 0;
void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("FAILED: %s\n", what);
    ++Failures;
  }
}

const double Box[6] = { -2, 2, -2, 2, -2, 2 };

/// v(x) = w (-y, x, 0) + (0, 0, c): one snapshot of the rotation.
std::shared_ptr<const fv::Field> Snapshot(double w, double c)
{
  return std::make_shared<fv::FunctionField>(
    [w, c](const double x[3], double v[3])
    {
      v[0] = -w * x[1];
      v[1] = w * x[0];
      v[2] = c;
    },
    Box);
}

double Omega(double t)
{
  return 1.0 + 0.5 * t;
}
} // namespace

int TestFlowVolumeTemporalField(int, char*[])
{
  const int live0 = fv::TemporalField::GetLiveSnapshots();
  {
    fv::TemporalField field(3);
    Check(!field.IsSteady(), "a temporal field is unsteady");
    Check(field.Add(0.0, Snapshot(Omega(0.0), 0.1)).empty(), "first snapshot");
    Check(field.Add(1.0, Snapshot(Omega(1.0), 0.3)).empty(), "second snapshot");
    Check(!field.Add(1.0, Snapshot(1.0, 0.0)).empty(), "a repeated time is refused");
    Check(!field.Add(NAN, Snapshot(1.0, 0.0)).empty(), "a NaN time is refused");
    Check(!field.Add(5.0, nullptr).empty(), "an empty snapshot is refused");
    auto cache = field.NewCache();
    // Exact: v is linear in t between the snapshots.
    const double x[3] = { 0.3, -0.2, 0.1 };
    double maxErr = 0.0;
    for (double t = 0.0; t <= 1.0; t += 0.125)
    {
      double v[3];
      Check(field.Sample(x, t, v, *cache) == fv::SampleStatus::Ok, "sample inside");
      const double w = Omega(t);
      maxErr = std::max(maxErr,
        std::abs(v[0] + w * x[1]) + std::abs(v[1] - w * x[0]) + std::abs(v[2] - (0.1 + 0.2 * t)));
    }
    Check(maxErr < 1e-15, "linear interpolation in time is exact");
    Check(field.GetOutsideSamples() == 0, "no sample outside so far");
    double v[3];
    field.Sample(x, 1.5, v, *cache);
    Check(field.GetOutsideSamples() == 1 && std::abs(v[2] - 0.3) < 1e-15,
      "after the last time: the last snapshot, counted");
    const double out[3] = { 3, 0, 0 };
    Check(field.Sample(out, 0.5, v, *cache) == fv::SampleStatus::Outside, "outside in space");
    // Memory: never more than the capacity held.
    for (int k = 2; k < 10; ++k)
    {
      field.Add(k, Snapshot(Omega(k), 0.1));
      Check(field.GetNumberOfSnapshots() <= 3, "at most 3 snapshots held");
      Check(fv::TemporalField::GetLiveSnapshots() - live0 <= 3, "at most 3 alive (counter)");
    }
    Check(
      field.GetPeakSnapshots() == 3 && field.GetFirstTime() == 7.0 && field.GetLastTime() == 9.0,
      "the window moved to [7, 9]");
    Check(field.GetSnapshotsAdded() == 10, "10 snapshots added");
  }
  Check(fv::TemporalField::GetLiveSnapshots() == live0, "every snapshot released");

  // A windowed build over snapshots every 0.5, added one by one, against
  // the whole-history build over the closed form: the rotation rate is
  // linear in t, so the two fields are the same and so are the vertices
  // (within the integrator's error: the windowed build stops its sub-steps
  // at each snapshot time).
  fv::SeedSurface seed;
  seed.Points = { 0.5, 0, 0, 0.6, 0, 0, 0.5, 0, 0.1 };
  seed.Triangles = { 0, 1, 2 };
  fv::BuilderOptions opt;
  opt.TimeStep = 0.1;
  opt.NumberOfSteps = 12;
  opt.StartTime = 0.7;
  opt.Refinement.Enabled = false;
  const fv::FunctionField exact(
    [](const double x[3], double t, double v[3])
    {
      v[0] = -Omega(t) * x[1];
      v[1] = Omega(t) * x[0];
      v[2] = 0.2;
    },
    Box);
  fv::BuilderOutput whole;
  std::string message;
  Check(fv::Builder::Run(exact, seed, opt, whole, message) == fv::Builder::Success, "whole run");
  opt.Windowed = true;
  fv::TemporalField window(2);
  fv::BuilderOutput out;
  fv::BuildSession session(window, opt, out);
  window.Add(0.5, Snapshot(Omega(0.5), 0.2));
  window.Add(1.0, Snapshot(Omega(1.0), 0.2));
  Check(session.Start(seed, message) == fv::Builder::Success, "session start");
  for (double t = 1.0; !session.IsDone(); t += 0.5)
  {
    if (t > 1.0)
    {
      window.Add(t, Snapshot(Omega(t), 0.2));
    }
    Check(session.RunUntil(t, message) == fv::Builder::Success, "run until");
    Check(
      std::abs(session.GetTime() - std::min(t, 1.9)) < 1e-12, "the particles at the window's end");
  }
  Check(session.Finish(message) == fv::Builder::Success, "finish");
  Check(window.GetOutsideSamples() == 0, "the windowed build never asks outside the window");
  Check(out.Points.size() == whole.Points.size(), "the same points");
  double worst = 0.0;
  for (std::size_t i = 0; i < out.Points.size() && i < whole.Points.size(); ++i)
  {
    worst = std::max(worst, std::abs(out.Points[i] - whole.Points[i]));
  }
  std::printf(
    "windowed against whole history: %zu coordinates, worst %.3g\n", out.Points.size(), worst);
  Check(worst < 1e-6, "windowed build = whole-history build within the integrator error");
  return Failures == 0 ? 0 : 1;
}
