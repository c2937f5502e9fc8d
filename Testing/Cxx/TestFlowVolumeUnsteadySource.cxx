// SPDX-License-Identifier: BSD-3-Clause
// vtkAnalyticFlowSource's unsteady flows and their closed forms:
//  - the time steps advertised (TIME_STEPS, TIME_RANGE) for an unsteady flow,
//    none for a steady one (also after switching from an unsteady one);
//  - the vectors sampled at several requested times (time steps and times
//    between or outside them: no snapping) equal to the formulas written
//    out here again, independently of FlowVolumeAnalyticFlows.h; the
//    output's DATA_TIME_STEP and its "AnalyticFlow" marker;
//  - UseAnalyticField's field (PreparedField with analytic on): unsteady
//    (IsSteady false), v(x, t) at any t equal to the formulas; a steady flow
//    gives a steady field;
//  - the flows are divergence-free (central differences) and the two
//    closed-form flow maps solve dx/dt = v(x, t) (differences in t);
//  - a TimeInterval with min > max: an error naming it and an empty output.
#include "vtkAnalyticFlowSource.h"

#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumePreparedField.h"
#include "FlowVolumeTestUtilities.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace
{
namespace fv = flowvolumes;
constexpr double Pi = 3.14159265358979323846;

// Test parameters (not the defaults).
constexpr double Omega = 1.3, Eps = 0.4, Freq = 2.0 * Pi * 0.7, Axial = 0.6, Strain = 0.8,
                 Gyre = 0.15;

/// The unsteady flows written out again from their documented formulas.
void Formula(int type, const double p[3], double t, double v[3])
{
  const double x = p[0], y = p[1], z = p[2];
  switch (type)
  {
    case vtkAnalyticFlowSource::UNSTEADY_ROTATION:
    {
      const double w = Omega * (1.0 + Eps * std::sin(Freq * t));
      v[0] = -w * y;
      v[1] = w * x;
      v[2] = Axial * (1.0 + Eps * std::cos(Freq * t));
      return;
    }
    case vtkAnalyticFlowSource::UNSTEADY_STRAIN:
    {
      const double s = Strain * (1.0 + Eps * std::sin(Freq * t));
      v[0] = s * x;
      v[1] = -s * y;
      v[2] = 0.0;
      return;
    }
    case vtkAnalyticFlowSource::DOUBLE_GYRE_3D:
    {
      // psi = A sin(pi f1) sin(pi y), phi = A/2 sin(pi f2) sin(pi z),
      // v = (-psi_y - phi_z, psi_x, phi_x).
      const double a1 = Eps * std::sin(Freq * t), a2 = Eps * std::cos(Freq * t);
      const double f1 = a1 * x * x + (1 - 2 * a1) * x, f2 = a2 * x * x + (1 - 2 * a2) * x;
      const double A = Gyre, B = Gyre / 2;
      v[0] = -A * std::sin(Pi * f1) * Pi * std::cos(Pi * y) -
        B * std::sin(Pi * f2) * Pi * std::cos(Pi * z);
      v[1] = A * Pi * std::cos(Pi * f1) * (2 * a1 * x + 1 - 2 * a1) * std::sin(Pi * y);
      v[2] = B * Pi * std::cos(Pi * f2) * (2 * a2 * x + 1 - 2 * a2) * std::sin(Pi * z);
      return;
    }
    default:
    {
      const double A = std::sqrt(3.0) * (1.0 + Eps * std::sin(Freq * t)), B = std::sqrt(2.0),
                   C = 1.0;
      v[0] = A * std::sin(z) + C * std::cos(y);
      v[1] = B * std::sin(x) + A * std::cos(z);
      v[2] = C * std::sin(y) + B * std::cos(x);
      return;
    }
  }
}

double Diff(const double a[3], const double b[3])
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void Configure(vtkAnalyticFlowSource* src, int type)
{
  src->SetFlowType(type);
  src->SetOmega(Omega);
  src->SetAmplitude(Eps);
  src->SetFrequency(Freq);
  src->SetAxialSpeed(Axial);
  src->SetStrainRate(Strain);
  src->SetGyreAmplitude(Gyre);
  src->SetTimeInterval(0.2, 1.2);
  src->SetNumberOfTimeSteps(11);
  src->SetDimensions(6, 5, 4);
  if (type == vtkAnalyticFlowSource::DOUBLE_GYRE_3D)
  {
    src->SetModelBounds(0, 2, 0, 1, 0, 1);
  }
  else
  {
    src->SetModelBounds(-1, 1, -0.5, 1.5, -1, 0.7);
  }
}

/// The sampled vectors, data time and marker at time t (asked through the
/// pipeline), and UseAnalyticField's field at t and at other times.
int CheckAtTime(vtkAnalyticFlowSource* src, int type, double t)
{
  src->UpdateTimeStep(t);
  vtkImageData* img = src->GetOutput();
  vtkDataArray* vel = img->GetPointData()->GetArray("Velocity");
  FV_CHECK(vel && vel->GetNumberOfTuples() == 120, "type %d: velocity", type);
  double worst = 0.0;
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i)
  {
    double p[3], v[3], e[3];
    img->GetPoint(i, p);
    vel->GetTuple(i, v);
    Formula(type, p, t, e);
    worst = std::max(worst, Diff(v, e));
  }
  FV_CHECK(
    worst <= 1e-14, "type %d at t %g: sampled vectors off the formula by %g", type, t, worst);
  FV_CHECK(img->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()) &&
      img->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == t,
    "type %d: data time", type);
  vtkDataArray* marker = img->GetFieldData()->GetArray("AnalyticFlow");
  FV_CHECK(marker && marker->GetNumberOfTuples() == fv::flows::NumberOfUnsteadyParameters &&
      marker->GetComponent(0, 0) == type && marker->GetComponent(21, 0) == t,
    "type %d: marker", type);
  // UseAnalyticField: the closed form at any time, not only at t.
  fv::PreparedField prepared;
  vtkNew<vtkInformation> arrays;
  bool hasPiece = false;
  const std::string error = prepared.Prepare(
    img, [](vtkDataSet*, int&) -> vtkDataArray* { return nullptr; }, arrays, true, hasPiece);
  FV_CHECK(error.empty() && prepared.GetField(), "type %d: %s", type, error.c_str());
  const fv::Field& field = *prepared.GetField();
  FV_CHECK(!field.IsSteady(), "type %d: UseAnalyticField gives a steady field", type);
  auto cache = field.NewCache();
  std::mt19937 random(type);
  double b[6];
  img->GetBounds(b);
  double worstField = 0.0;
  for (int k = 0; k < 200; ++k)
  {
    double p[3], v[3], e[3];
    for (int d = 0; d < 3; ++d)
    {
      p[d] = b[2 * d] + (b[2 * d + 1] - b[2 * d]) * std::uniform_real_distribution<>(0, 1)(random);
    }
    const double s = -1.0 + 4.0 * std::uniform_real_distribution<>(0, 1)(random);
    FV_CHECK(field.Sample(p, s, v, *cache) == fv::SampleStatus::Ok, "type %d: sample", type);
    Formula(type, p, s, e);
    worstField = std::max(worstField, Diff(v, e));
  }
  std::printf("type %d at t = %g: sampled vectors off by %.3g, UseAnalyticField's v(x, t) at 200 "
              "random (x, t) off by %.3g\n",
    type, t, worst, worstField);
  FV_CHECK(worstField <= 1e-14, "type %d: analytic field off by %g", type, worstField);
  return EXIT_SUCCESS;
}

/// Divergence (central differences, h = 1e-5: error ~ h^2 |v'''| ~ 1e-9)
/// at random points and times; for the two linear flows, the flow map's
/// time derivative against v at the mapped point (central differences in
/// t), and its determinant (1).
int CheckDivergenceAndMaps(int type)
{
  std::mt19937 random(17 + type);
  std::uniform_real_distribution<> u(0.05, 0.95);
  double worstDiv = 0.0, worstMap = 0.0, worstDet = 0.0;
  const double h = 1e-5;
  for (int k = 0; k < 200; ++k)
  {
    const double p[3] = { 2 * u(random), u(random), u(random) };
    const double t = 3.0 * u(random);
    double div = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      double a[3] = { p[0], p[1], p[2] }, c[3] = { p[0], p[1], p[2] }, va[3], vc[3];
      a[d] += h;
      c[d] -= h;
      Formula(type, a, t, va);
      Formula(type, c, t, vc);
      div += (va[d] - vc[d]) / (2 * h);
    }
    worstDiv = std::max(worstDiv, std::abs(div));
    if (type != vtkAnalyticFlowSource::UNSTEADY_ROTATION &&
      type != vtkAnalyticFlowSource::UNSTEADY_STRAIN)
    {
      continue;
    }
    auto map = [&](const double* x0, double t1, double* x)
    {
      if (type == vtkAnalyticFlowSource::UNSTEADY_ROTATION)
      {
        fv::flows::UnsteadyRotationMap(x0, 0.1, t1, x, Omega, Eps, Freq, Axial);
      }
      else
      {
        fv::flows::UnsteadyStrainMap(x0, 0.1, t1, x, Strain, Eps, Freq);
      }
    };
    double xa[3], xc[3], x[3], v[3];
    map(p, t + h, xa);
    map(p, t - h, xc);
    map(p, t, x);
    Formula(type, x, t, v);
    for (int d = 0; d < 3; ++d)
    {
      worstMap = std::max(worstMap, std::abs((xa[d] - xc[d]) / (2 * h) - v[d]));
    }
    // The Jacobian of the map by differences (linear: exact up to round-off).
    double J[3][3];
    for (int d = 0; d < 3; ++d)
    {
      double a[3] = { p[0], p[1], p[2] }, ya[3];
      a[d] += 1.0;
      map(a, t, ya);
      for (int r = 0; r < 3; ++r)
      {
        J[r][d] = ya[r] - x[r];
      }
    }
    const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
      J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
      J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    worstDet = std::max(worstDet, std::abs(det - 1.0));
  }
  const bool linear = type == vtkAnalyticFlowSource::UNSTEADY_ROTATION ||
    type == vtkAnalyticFlowSource::UNSTEADY_STRAIN;
  std::printf("type %d: |div v| <= %.3g", type, worstDiv);
  std::printf(linear ? "; flow map: |dphi/dt - v| <= %.3g, |det - 1| <= %.3g\n"
                     : " (no closed-form flow map)\n",
    worstMap, worstDet);
  FV_CHECK(worstDiv <= 1e-8, "type %d: divergence %g", type, worstDiv);
  FV_CHECK(worstMap <= 1e-8, "type %d: flow map derivative off by %g", type, worstMap);
  FV_CHECK(worstDet <= 1e-10, "type %d: flow map determinant off by %g", type, worstDet);
  return EXIT_SUCCESS;
}
} // namespace

int TestFlowVolumeUnsteadySource(int, char*[])
{
  for (int type = vtkAnalyticFlowSource::UNSTEADY_ROTATION;
       type <= vtkAnalyticFlowSource::UNSTEADY_ABC; ++type)
  {
    vtkNew<vtkAnalyticFlowSource> src;
    Configure(src, type);
    FV_CHECK(src->IsUnsteady(), "type %d not unsteady", type);
    src->UpdateInformation();
    vtkInformation* info = src->GetOutputInformation(0);
    FV_CHECK(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) &&
        info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 11,
      "type %d: time steps", type);
    const double* times = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    for (int i = 0; i < 11; ++i)
    {
      FV_CHECK(
        std::abs(times[i] - (0.2 + 0.1 * i)) <= 1e-15, "type %d: step %d = %g", type, i, times[i]);
    }
    FV_CHECK(times[10] == 1.2, "type %d: last step %.17g", type, times[10]);
    const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    FV_CHECK(range && range[0] == 0.2 && range[1] == 1.2, "type %d: time range", type);
    // A time step, a time between steps (not snapped), the last step, a time
    // outside the interval (the closed form holds there too).
    for (const double t : { 0.2, 0.537, 1.2, 3.7 })
    {
      if (CheckAtTime(src, type, t) != EXIT_SUCCESS)
      {
        return EXIT_FAILURE;
      }
    }
    if (CheckDivergenceAndMaps(type) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    // Back to a steady flow: no time steps, a 16-value marker, a steady
    // field, no data time.
    src->SetFlowTypeToABC();
    src->UpdateTimeStep(0.5);
    FV_CHECK(!src->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) &&
        !src->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()),
      "steady after type %d: time steps advertised", type);
    vtkImageData* img = src->GetOutput();
    FV_CHECK(img->GetFieldData()->GetArray("AnalyticFlow")->GetNumberOfTuples() ==
        fv::flows::NumberOfParameters,
      "steady marker");
    fv::PreparedField prepared;
    vtkNew<vtkInformation> arrays;
    bool hasPiece = false;
    const std::string error = prepared.Prepare(
      img, [](vtkDataSet*, int&) -> vtkDataArray* { return nullptr; }, arrays, true, hasPiece);
    FV_CHECK(error.empty() && prepared.GetField() && prepared.GetField()->IsSteady(),
      "steady analytic field: %s", error.c_str());
  }
  // A steady flow advertises nothing from the start.
  vtkNew<vtkAnalyticFlowSource> steady;
  steady->UpdateInformation();
  FV_CHECK(!steady->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    "tornado advertises time steps");
  // A bad TimeInterval: an error naming it, an empty output.
  vtkNew<vtkAnalyticFlowSource> bad;
  bad->SetFlowTypeToDoubleGyre3D();
  bad->SetTimeInterval(1.0, 0.0);
  vtkNew<fvtest::Messages> messages;
  messages->Watch(bad);
  bad->Update();
  std::printf("bad TimeInterval: %s", messages->All.c_str());
  FV_CHECK(messages->Errors == 1 && messages->Text.find("TimeInterval") != std::string::npos,
    "bad TimeInterval: %d errors", messages->Errors);
  FV_CHECK(bad->GetOutput()->GetNumberOfPoints() == 0, "bad TimeInterval: output not empty");
  return EXIT_SUCCESS;
}
