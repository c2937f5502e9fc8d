// SPDX-License-Identifier: BSD-3-Clause
// The time sampling error of a path volume (issue 15, item 6): an unsteady
// analytic field given as N discrete time steps (N = 5 ... 200) and
// linearly interpolated in time between them, against the closed form.
//
// The snapshots are the closed form itself at the N times (no sampling in
// space), so the error measured is the time interpolation's alone: every
// vertex of S_n against the exact flow map of its seed point (closed form
// for the unsteady rotation, the independent reference RK4 of
// FlowVolumeUnsteadyFlows.h for the 3D double gyre). The interpolation is
// SnapshotField below: v(x, t) = (1 - s) v(x, t_a) + s v(x, t_b),
// s = (t - t_a) / (t_b - t_a) between consecutive snapshot times t_a <= t <=
// t_b: the same linear interpolation as flowvolumes::TemporalField (and
// vtkParticleTracerBase), with all N snapshots held (the builder runs the
// whole path volume at once; TemporalField holds at most three and needs
// a build that advances with its window).
//
// Checked: the error falls as (1/N)^2 (fitted order 1.8 .. 2.3 over
// N = 10 ... 200) and stays under the a priori bound of linear interpolation
// carried by Gronwall's lemma, (exp(L T) - 1) / L * M dtau^2 / 8 (dtau the
// snapshot spacing, M the largest |d2v/dt2|, L the largest |dv/dx|, both
// taken from the closed form on a lattice of the bounds and times); no
// sample outside the snapshots. With --report=FILE (and --repeats=R, default
// 1) it writes the table as JSON for Benchmarks/wp_time_sampling.py: per
// flow and N, the max vertex error and the run time (min, median, max of R
// builds) and evaluations, and the same for the closed form itself.
#include "FlowVolumeBuilder.h"
#include "FlowVolumeRun.h"
#include "FlowVolumeTestUtilities.h"
#include "FlowVolumeUnsteadyFlows.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace
{
namespace fv = flowvolumes;
using fvunsteady::Flow;

constexpr double T0 = 0.3, Dt = 0.05;
constexpr int Steps = 20; // T = 1: one period of the modulation

/// The closed form seen only at N snapshot times spread evenly over
/// [first, last], linearly interpolated in time between them.
class SnapshotField : public fv::Field
{
public:
  SnapshotField(const fv::Field& exact, double first, double last, int n)
    : Exact(exact)
    , First(first)
    , Spacing((last - first) / (n - 1))
    , N(n)
  {
  }
  fv::SampleStatus Sample(
    const double x[3], double t, double v[3], fv::FieldCache& cache) const override
  {
    const double u = (t - this->First) / this->Spacing;
    if (u < -1e-9 || u > this->N - 1 + 1e-9)
    {
      ++this->Outside;
    }
    const int a = std::min(this->N - 2, std::max(0, static_cast<int>(std::floor(u))));
    const double ta = this->First + a * this->Spacing, tb = this->First + (a + 1) * this->Spacing;
    const double s = (t - ta) / (tb - ta);
    double va[3], vb[3];
    const fv::SampleStatus sa = this->Exact.Sample(x, ta, va, cache);
    const fv::SampleStatus sb = this->Exact.Sample(x, tb, vb, cache);
    if (sa != fv::SampleStatus::Ok || sb != fv::SampleStatus::Ok)
    {
      return sa != fv::SampleStatus::Ok ? sa : sb;
    }
    for (int k = 0; k < 3; ++k)
    {
      v[k] = (1.0 - s) * va[k] + s * vb[k];
    }
    return fv::SampleStatus::Ok;
  }
  bool IsSteady() const override { return false; }
  void GetBounds(double b[6]) const override { this->Exact.GetBounds(b); }
  mutable std::atomic<long long> Outside{ 0 };

private:
  const fv::Field& Exact;
  double First, Spacing;
  int N;
};

struct Row
{
  int N = 0; ///< 0: the closed form itself
  double Error = 0.0, Bound = 0.0;
  double Min = 0.0, Median = 0.0, Max = 0.0; ///< seconds
  long long Evaluations = 0;
};

/// M = max |d2v/dt2| and L = max |dv/dx| (matrix 2-norm bounded by its
/// Frobenius norm) of the flow on a 12^3 lattice over the box the seed
/// moves in and 200 times over [T0, T0 + T], by central differences.
void Scales(const Flow& flow, const double box[6], double& M, double& L)
{
  M = L = 0.0;
  const double h = 1e-4;
  for (int it = 0; it <= 200; ++it)
  {
    const double t = T0 + Steps * Dt * it / 200.0;
    for (int i = 0; i < 12; ++i)
    {
      for (int j = 0; j < 12; ++j)
      {
        for (int k = 0; k < 12; ++k)
        {
          const double x[3] = { box[0] + (box[1] - box[0]) * i / 11.0,
            box[2] + (box[3] - box[2]) * j / 11.0, box[4] + (box[5] - box[4]) * k / 11.0 };
          double a[3], b[3], c[3];
          flow.V(x, t - h, a);
          flow.V(x, t, b);
          flow.V(x, t + h, c);
          double m2 = 0.0, f2 = 0.0;
          for (int d = 0; d < 3; ++d)
          {
            const double second = (a[d] - 2.0 * b[d] + c[d]) / (h * h);
            m2 += second * second;
            double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] }, vp[3], vm[3];
            xp[d] += h;
            xm[d] -= h;
            flow.V(xp, t, vp);
            flow.V(xm, t, vm);
            for (int r = 0; r < 3; ++r)
            {
              f2 += (vp[r] - vm[r]) * (vp[r] - vm[r]) / (4.0 * h * h);
            }
          }
          M = std::max(M, std::sqrt(m2));
          L = std::max(L, std::sqrt(f2));
        }
      }
    }
  }
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int Measure(const Flow& flow, int repeats, double tol, std::vector<Row>& rows)
{
  fv::FunctionField exact(fv::FunctionField::UnsteadyFunction(flow.V), flow.Bounds);
  const fv::SeedSurface seed = fvunsteady::Disk(flow, T0, 16);
  fv::BuilderOptions opt;
  opt.TimeStep = Dt;
  opt.StartTime = T0;
  opt.NumberOfSteps = Steps;
  opt.Integrator.AbsoluteTolerance = opt.Integrator.RelativeTolerance = tol;
  opt.Refinement.Enabled = false;
  opt.ComputeSeedPoints = true;
  opt.ComputeDensityScale = false;
  // The box the vertices move in (from the exact run), grown by the seed's
  // radius, for the a priori bound's M and L.
  double box[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  std::vector<double> exactPoints;
  for (const int n : { 0, 5, 10, 20, 50, 100, 200 })
  {
    std::unique_ptr<SnapshotField> snapshots;
    if (n > 0)
    {
      snapshots = std::make_unique<SnapshotField>(exact, T0, T0 + Steps * Dt, n);
    }
    const fv::Field& field = n > 0 ? static_cast<const fv::Field&>(*snapshots) : exact;
    std::vector<double> times;
    std::unique_ptr<fv::BuilderOutput> last;
    for (int r = 0; r < repeats; ++r)
    {
      last = std::make_unique<fv::BuilderOutput>();
      fv::BuilderOutput& out = *last;
      std::string msg;
      const auto start = std::chrono::steady_clock::now();
      const fv::Builder::Result res =
        fv::RunBuild(field, seed, opt, fv::Direction::Forward, 1, nullptr, out, msg);
      times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      FV_CHECK(res == fv::Builder::Success, "%s N %d: %s", flow.Name.c_str(), n, msg.c_str());
    }
    const fv::BuilderOutput& out = *last;
    if (exactPoints.empty())
    {
      exactPoints = fvunsteady::ExactPoints(flow, out, T0, Dt);
      for (std::size_t i = 0; i < exactPoints.size(); ++i)
      {
        const int d = static_cast<int>(i % 3);
        box[2 * d] = std::min(box[2 * d], exactPoints[i] - flow.Radius);
        box[2 * d + 1] = std::max(box[2 * d + 1], exactPoints[i] + flow.Radius);
      }
    }
    FV_CHECK(out.Points.size() == exactPoints.size(), "%s N %d: points", flow.Name.c_str(), n);
    Row row;
    row.N = n;
    for (std::size_t i = 0; i < out.Points.size(); i += 3)
    {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        d2 += (out.Points[i + k] - exactPoints[i + k]) * (out.Points[i + k] - exactPoints[i + k]);
      }
      row.Error = std::max(row.Error, std::sqrt(d2));
    }
    row.Min = *std::min_element(times.begin(), times.end());
    row.Max = *std::max_element(times.begin(), times.end());
    row.Median = Median(times);
    row.Evaluations = out.Counters.Integration.Evaluations;
    if (snapshots)
    {
      FV_CHECK(snapshots->Outside == 0, "%s N %d: %lld samples outside the snapshots",
        flow.Name.c_str(), n, snapshots->Outside.load());
    }
    rows.push_back(row);
  }
  double M, L;
  Scales(flow, box, M, L);
  const double T = Steps * Dt;
  for (Row& row : rows)
  {
    // The bound, plus the DOPRI5 error (tolerance x 1000: its steps).
    const double dtau = row.N > 0 ? T / (row.N - 1) : 0.0;
    row.Bound = (std::exp(L * T) - 1.0) / L * M * dtau * dtau / 8.0 + 1000.0 * tol;
    std::printf("%s, tol %g, N = %s: max vertex error %.3e (a priori bound %.3e), time %.4f s "
                "(median), %lld evaluations\n",
      flow.Name.c_str(), tol, row.N ? std::to_string(row.N).c_str() : "exact", row.Error, row.Bound,
      row.Median, row.Evaluations);
    FV_CHECK(row.Error <= row.Bound, "%s N %d: error %g > bound %g", flow.Name.c_str(), row.N,
      row.Error, row.Bound);
  }
  std::printf("%s: M = max |d2v/dt2| = %.3g, L = max |dv/dx| = %.3g\n", flow.Name.c_str(), M, L);
  // The fitted order over N >= 10 (the snapshot spacing T / (N - 1)).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (const Row& row : rows)
  {
    if (row.N >= 10)
    {
      const double x = std::log(Steps * Dt / (row.N - 1)), y = std::log(row.Error);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++k;
    }
  }
  const double order = (k * sxy - sx * sy) / (k * sxx - sx * sx);
  std::printf(
    "%s, tol %g: fitted order of the time interpolation %.3f\n", flow.Name.c_str(), tol, order);
  FV_CHECK(tol > 1e-10 || (order >= 1.8 && order <= 2.3), "%s: order %g", flow.Name.c_str(), order);
  rows.push_back(Row());
  rows.back().N = -1;
  rows.back().Error = order; // the fitted order, read by the report
  rows.back().Bound = M;
  rows.back().Min = L;
  return EXIT_SUCCESS;
}
} // namespace

int TestFlowVolumeTimeSampling(int argc, char* argv[])
{
  std::string report;
  int repeats = 1;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strncmp(argv[i], "--report=", 9) == 0)
    {
      report = argv[i] + 9;
    }
    else if (std::strncmp(argv[i], "--repeats=", 10) == 0)
    {
      repeats = std::max(1, std::atoi(argv[i] + 10));
    }
  }
  const std::vector<Flow> all = fvunsteady::Flows();
  std::string json = "{\"t0\": " + std::to_string(T0) + ", \"dt\": " + std::to_string(Dt) +
    ", \"steps\": " + std::to_string(Steps) + ", \"repeats\": " + std::to_string(repeats) +
    ", \"flows\": [";
  bool first = true;
  // The test: DOPRI5 at 1e-12 (the time interpolation's error alone); the
  // report adds the filter's default tolerance, 1e-6.
  std::vector<double> tolerances = { 1e-12 };
  if (!report.empty())
  {
    tolerances.push_back(1e-6);
  }
  for (const double tol : tolerances)
    for (const Flow& flow : all)
    {
      if (flow.Name != "unsteady rotation" && flow.Name != "3D double gyre")
      {
        continue;
      }
      std::vector<Row> rows;
      if (Measure(flow, repeats, tol, rows) != EXIT_SUCCESS)
      {
        return EXIT_FAILURE;
      }
      char buf[512];
      std::snprintf(buf, sizeof(buf), "%g", tol);
      json += std::string(first ? "" : ", ") + "{\"name\": \"" + flow.Name +
        "\", \"tolerance\": " + std::string(buf) +
        ", \"order\": " + std::to_string(rows.back().Error) +
        ", \"M\": " + std::to_string(rows.back().Bound) +
        ", \"L\": " + std::to_string(rows.back().Min) + ", \"rows\": [";
      for (std::size_t i = 0; i + 1 < rows.size(); ++i)
      {
        const Row& r = rows[i];
        std::snprintf(buf, sizeof(buf),
          "%s{\"N\": %d, \"error\": %.6e, \"bound\": %.6e, \"min\": %.6e, \"median\": %.6e, "
          "\"max\": %.6e, \"evaluations\": %lld}",
          i ? ", " : "", r.N, r.Error, r.Bound, r.Min, r.Median, r.Max, r.Evaluations);
        json += buf;
      }
      json += "]}";
      first = false;
    }
  json += "]}\n";
  if (!report.empty())
  {
    std::ofstream(report) << json;
  }
  return EXIT_SUCCESS;
}
