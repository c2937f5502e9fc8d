// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeAutomatic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flowvolumes
{
namespace
{
double Norm(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// The median of values (reordered); 0 when empty.
double Median(std::vector<double>& values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

/// |v| at x, or -1 where the field does not hold x or v is zero or not finite;
/// the unit velocity into u.
double SpeedAt(const Field& field, FieldCache& cache, const double x[3], double u[3], double time)
{
  double v[3];
  if (field.Sample(x, time, v, cache) != SampleStatus::Ok)
  {
    return -1.0;
  }
  const double s = Norm(v);
  if (!(s > 0.0) || !std::isfinite(s))
  {
    return -1.0;
  }
  for (int k = 0; k < 3; ++k)
  {
    u[k] = v[k] / s;
  }
  return s;
}

/// The speeds along one probe path from x0 (sign +1 downstream, -1 upstream).
void ProbePath(const Field& field, const double x0[3], double h, int steps, double sign,
  double time, std::vector<double>& speeds)
{
  auto cache = field.NewCache();
  double x[3] = { x0[0], x0[1], x0[2] }, u[3], um[3], xm[3];
  for (int i = 0; i < steps; ++i)
  {
    const double s = SpeedAt(field, *cache, x, u, time);
    if (s < 0.0)
    {
      return;
    }
    if (i > 0)
    {
      speeds.push_back(s); // x0 is the seed's centre: the seed's points speak for it
    }
    for (int k = 0; k < 3; ++k)
    {
      xm[k] = x[k] + 0.5 * h * sign * u[k];
    }
    const double sm = SpeedAt(field, *cache, xm, um, time);
    if (sm < 0.0)
    {
      return;
    }
    speeds.push_back(sm);
    for (int k = 0; k < 3; ++k)
    {
      x[k] += h * sign * um[k];
    }
  }
}

/// n times `time` for SampleMany, or none (nullptr: all at 0) at time 0, the
/// call made before fields had a time.
const double* Times(std::vector<double>& times, std::size_t n, double time)
{
  if (time == 0.0)
  {
    return nullptr;
  }
  times.assign(n, time);
  return times.data();
}
} // namespace

//------------------------------------------------------------------------------
FieldSurvey SurveyField(const Field& field, int n, double time)
{
  double b[6];
  field.GetBounds(b);
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  std::vector<double> xs(3 * count), vs(3 * count);
  std::vector<SampleStatus> status(count);
  std::size_t p = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++p)
      {
        const int ijk[3] = { i, j, k };
        for (int d = 0; d < 3; ++d)
        {
          xs[3 * p + d] = b[2 * d] + (ijk[d] + 0.5) / n * (b[2 * d + 1] - b[2 * d]);
        }
      }
    }
  }
  auto cache = field.NewCache();
  std::vector<double> times;
  field.SampleMany(count, xs.data(), Times(times, count, time), vs.data(), status.data(), *cache);
  FieldSurvey survey;
  for (std::size_t q = 0; q < count; ++q)
  {
    const double s = Norm(&vs[3 * q]);
    if (status[q] == SampleStatus::Ok && std::isfinite(s))
    {
      survey.Points.insert(survey.Points.end(), &xs[3 * q], &xs[3 * q] + 3);
      survey.Speeds.push_back(s);
    }
  }
  // The percentile of the moving samples: a field mostly at rest (vessels
  // in an image of the body, a room) has its scale where it flows.
  std::vector<double> sorted;
  for (double s : survey.Speeds)
  {
    if (s > 0.0)
    {
      sorted.push_back(s);
    }
  }
  if (!sorted.empty())
  {
    const std::size_t at = (sorted.size() - 1) * 9 / 10;
    std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
    survey.Speed90 = sorted[at];
  }
  return survey;
}

//------------------------------------------------------------------------------
bool InFlow(const Field& field, const double x[3], double minimumSpeed, double& speed, double time)
{
  auto cache = field.NewCache();
  double u[3];
  speed = SpeedAt(field, *cache, x, u, time);
  return speed >= 0.0 && speed >= minimumSpeed;
}

//------------------------------------------------------------------------------
bool PlaceInFlow(const Field& field, const FieldSurvey& survey, const double centre[3],
  double minimumSpeed, double placed[3], double time)
{
  double speed;
  std::copy(centre, centre + 3, placed);
  if (InFlow(field, centre, minimumSpeed, speed, time))
  {
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t q = 0; q < survey.Speeds.size(); ++q)
  {
    if (!(survey.Speeds[q] >= minimumSpeed && survey.Speeds[q] > 0.0))
    {
      continue;
    }
    const double* x = &survey.Points[3 * q];
    const double d2 = (x[0] - centre[0]) * (x[0] - centre[0]) +
      (x[1] - centre[1]) * (x[1] - centre[1]) + (x[2] - centre[2]) * (x[2] - centre[2]);
    if (d2 < best)
    {
      best = d2;
      std::copy(x, x + 3, placed);
    }
  }
  return best < std::numeric_limits<double>::infinity();
}

//------------------------------------------------------------------------------
std::string MoveIntoFlow(const Field& field, double centre[3], double time)
{
  const FieldSurvey survey = SurveyField(field, 24, time);
  const double still = 0.01 * survey.Speed90;
  double placed[3], speed = 0.0;
  if (InFlow(field, centre, still, speed, time) ||
    !PlaceInFlow(field, survey, centre, still, placed, time))
  {
    return std::string();
  }
  std::ostringstream w;
  w << "The seed centre (" << centre[0] << ", " << centre[1] << ", " << centre[2] << ") is ";
  if (speed < 0.0)
  {
    w << "outside the field (or where the velocity is zero or not finite)";
  }
  else
  {
    w << "in still flow (speed " << speed << ", under 1% of the field's typical speed "
      << survey.Speed90 << ")";
  }
  w << ": the seed starts at (" << placed[0] << ", " << placed[1] << ", " << placed[2]
    << "), the nearest point in the flow (MoveSeedIntoFlow off keeps it where it is).";
  std::copy(placed, placed + 3, centre);
  return w.str();
}

//------------------------------------------------------------------------------
double ProbeSpeed(const Field& field, const SeedSurface& seed, const double x0[3], double h,
  int steps, Direction direction, int& samples, double time)
{
  std::vector<double> speeds;
  // The seed's points, evenly strided (one SampleMany call).
  const std::size_t np = seed.Points.size() / 3;
  const std::size_t stride = std::max<std::size_t>(1, (np + 4095) / 4096);
  std::vector<double> xs;
  for (std::size_t i = 0; i < np; i += stride)
  {
    xs.insert(xs.end(), &seed.Points[3 * i], &seed.Points[3 * i] + 3);
  }
  const std::size_t n = xs.size() / 3;
  std::vector<double> vs(3 * n);
  std::vector<SampleStatus> status(n);
  auto cache = field.NewCache();
  std::vector<double> times;
  field.SampleMany(n, xs.data(), Times(times, n, time), vs.data(), status.data(), *cache);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double s = Norm(&vs[3 * i]);
    if (status[i] == SampleStatus::Ok && s > 0.0 && std::isfinite(s))
    {
      speeds.push_back(s);
    }
  }
  if (direction != Direction::Backward)
  {
    ProbePath(field, x0, h, steps, 1.0, time, speeds);
  }
  if (direction != Direction::Forward)
  {
    ProbePath(field, x0, h, steps, -1.0, time, speeds);
  }
  samples = static_cast<int>(speeds.size());
  return Median(speeds);
}

//------------------------------------------------------------------------------
std::string ChooseScales(const Field& field, const SeedSurface& seed, const double fallback[3],
  double diagonal, double fraction, Direction direction, AutomaticScales& scales, double time)
{
  if (scales.TimeStep > 0.0 && scales.NumberOfSteps > 0)
  {
    return std::string();
  }
  double x0[3];
  if (!SeedCentroid(seed, x0))
  {
    std::copy(fallback, fallback + 3, x0);
  }
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
  {
    return "cannot choose the time scale automatically: the field's bounds have no size; set "
           "TimeStep and NumberOfSteps";
  }
  scales.Speed =
    ProbeSpeed(field, seed, x0, 0.25 * fraction * diagonal, 40, direction, scales.Samples, time);
  if (!(scales.Speed > 0.0) || !std::isfinite(scales.Speed))
  {
    return "cannot choose the time scale automatically: the velocity is zero or not finite at "
           "every point sampled near the seed; move the seed into the flow, or set TimeStep and "
           "NumberOfSteps";
  }
  if (!(scales.TimeStep > 0.0))
  {
    scales.TimeStep = fraction * diagonal / scales.Speed;
    if (!std::isfinite(scales.TimeStep) || !(scales.TimeStep > 0.0))
    {
      return "cannot choose the time step automatically: the field's speed near the seed (" +
        std::to_string(scales.Speed) + ") and its size (" + std::to_string(diagonal) +
        ") give no finite time step; set TimeStep";
    }
  }
  if (scales.NumberOfSteps <= 0)
  {
    const double n = std::ceil(diagonal / (scales.Speed * scales.TimeStep) * (1.0 - 1e-12));
    scales.NumberOfSteps =
      static_cast<int>(std::min(std::max(n, 1.0), static_cast<double>(MaximumAutomaticSteps)));
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string TinySeedWarning(const IntegratorOptions& io, double seedEdge)
{
  const double scale = io.LengthScale;
  const double atSeed = io.AbsoluteTolerance + io.RelativeTolerance * 0.5 * scale;
  if (io.Method == IntegratorOptions::RK4 || !(seedEdge > 0.0) || !(atSeed > 0.01 * seedEdge))
  {
    return std::string();
  }
  std::ostringstream text;
  text << "The seed (edge " << seedEdge << ") is tiny against the field (diagonal " << scale
       << "): the DOPRI5 tolerance there (" << atSeed
       << ") is over 1% of the seed's edge, so the flow volume may be integration noise "
          "(inverted tetrahedra). Lower AbsoluteTolerance and RelativeTolerance, use RK4 (its "
          "errors are alike for neighbouring vertices), or use a larger seed.";
  return text.str();
}

//------------------------------------------------------------------------------
bool SeedCentroid(const SeedSurface& seed, double centroid[3])
{
  double sum[3] = { 0, 0, 0 }, area = 0.0;
  const std::size_t np = seed.Points.size() / 3;
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    const std::int64_t* id = &seed.Triangles[t];
    if (id[0] < 0 || id[1] < 0 || id[2] < 0 || static_cast<std::size_t>(id[0]) >= np ||
      static_cast<std::size_t>(id[1]) >= np || static_cast<std::size_t>(id[2]) >= np)
    {
      continue;
    }
    const double* a = &seed.Points[3 * id[0]];
    const double* b = &seed.Points[3 * id[1]];
    const double* c = &seed.Points[3 * id[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
      u[0] * w[1] - u[1] * w[0] };
    const double ta = 0.5 * Norm(n);
    if (!std::isfinite(ta))
    {
      continue;
    }
    area += ta;
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += ta * (a[k] + b[k] + c[k]) / 3.0;
    }
  }
  if (area > 0.0)
  {
    for (int k = 0; k < 3; ++k)
    {
      centroid[k] = sum[k] / area;
    }
    return true;
  }
  if (np == 0)
  {
    return false;
  }
  std::fill(centroid, centroid + 3, 0.0);
  for (std::size_t i = 0; i < np; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      centroid[k] += seed.Points[3 * i + k] / static_cast<double>(np);
    }
  }
  return std::isfinite(centroid[0] + centroid[1] + centroid[2]);
}

//------------------------------------------------------------------------------
double SeedExtent(const SeedSurface& seed)
{
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i + 2 < seed.Points.size(); i += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (std::isfinite(seed.Points[i + k]))
      {
        lo[k] = std::min(lo[k], seed.Points[i + k]);
        hi[k] = std::max(hi[k], seed.Points[i + k]);
      }
    }
  }
  double extent = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    if (hi[k] >= lo[k])
    {
      extent = std::max(extent, hi[k] - lo[k]);
    }
  }
  return extent;
}

//------------------------------------------------------------------------------
std::string FitScalesToTime(
  AutomaticScales& scales, bool timeStepChosen, bool stepsChosen, double span)
{
  const double end = scales.NumberOfSteps * scales.TimeStep;
  if (!(span > 0.0) || !std::isfinite(span) || !(end > span * (1.0 + 1e-12)) ||
    !(timeStepChosen || stepsChosen))
  {
    return std::string();
  }
  std::ostringstream note;
  note.precision(6);
  note << "the automatic ";
  if (timeStepChosen)
  {
    const double chosen = scales.TimeStep;
    scales.TimeStep = span / scales.NumberOfSteps;
    note << "Time Step (" << chosen << ") is shortened to " << scales.TimeStep;
  }
  else
  {
    const int chosen = scales.NumberOfSteps;
    scales.NumberOfSteps =
      std::max(1, static_cast<int>(std::floor(span / scales.TimeStep * (1.0 + 1e-12))));
    note << "Number Of Steps (" << chosen << ") is lowered to " << scales.NumberOfSteps;
  }
  note << " so that the path volume ends within the input's times (" << span
       << " after Start Time)";
  return note.str();
}

//------------------------------------------------------------------------------
std::string TimeResolutionError(const AutomaticScales& scales, double startTime)
{
  const double dt = scales.TimeStep;
  const double end = startTime + static_cast<double>(scales.NumberOfSteps) * dt;
  const double largest = std::max(std::abs(startTime), std::abs(end));
  if (!(dt > 0.0) || dt >= 1e-12 * largest)
  {
    return std::string();
  }
  std::ostringstream e;
  e.precision(6);
  e << "The time step " << dt << " is too small for times near " << largest
    << ": below 1e-12 of them, double precision loses the integration's steps to round-off "
       "(StartTime + TimeStep is StartTime, or nearly). Raise TimeStep, or measure times from "
       "a nearer origin (for a time series, shift its times, e.g. with Temporal Shift Scale)";
  return e.str();
}

} // namespace flowvolumes
