// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkAnalyticFlowSource
 * @brief Samples an analytic flow, steady or unsteady, on image data (point
 * vectors "Velocity").
 *
 * The built-in fields of FlowVolumes, for demos, tests and benchmarks:
 *  - Tornado: Roger Crawfis' procedural tornado (the paper's "simulated
 *    tornado") on the unit cube; not divergence-free, with a jump in magnitude;
 *  - Rotation: solid-body rotation about z, v = (0, 0, Omega) x x;
 *  - Linear: v = A x for a 3x3 matrix A (row-major), exact under trilinear
 *    interpolation, flow map exp(A t);
 *  - ABC: Arnold-Beltrami-Childress flow, divergence-free and chaotic;
 *  - Hill: Hill's spherical vortex of radius 1 in its own frame;
 *  - Uniform: a constant vector;
 *
 * and the unsteady ones v(x, t) (all divergence-free; f = Frequency,
 * eps = Amplitude; formulas in FlowVolumeAnalyticFlows.h):
 *  - UnsteadyRotation: v = Omega (1 + eps sin f t) (-y, x, 0) +
 *    (0, 0, AxialSpeed (1 + eps cos f t)); its flow map is a rigid motion in
 *    closed form (flowvolumes::flows::UnsteadyRotationMap);
 *  - UnsteadyStrain: v = StrainRate (1 + eps sin f t) (x, -y, 0), flow map
 *    in closed form (UnsteadyStrainMap, determinant 1);
 *  - DoubleGyre3D: Shadden's time-periodic double gyre in x-y with a second
 *    gyre in x-z, a quarter period behind, on [0, 2] x [0, 1] x [0, 1]
 *    (set ModelBounds to it), gyre amplitude GyreAmplitude, eps = Amplitude,
 *    angular frequency Frequency;
 *  - UnsteadyABC: the ABC flow with A(t) = sqrt(3) (1 + eps sin f t).
 *
 * Time. A steady flow (Tornado included: TornadoTime is a property, not the
 * pipeline's time) advertises no time steps. An unsteady flow advertises
 * NumberOfTimeSteps times evenly spread over TimeInterval (TIME_STEPS and
 * TIME_RANGE; ParaView's animation shows them) and samples v at exactly the
 * UPDATE_TIME_STEP requested, any time, not snapped to a step (no request:
 * the start of TimeInterval); the output's DATA_TIME_STEP is that time.
 *
 * The grid covers ModelBounds with Dimensions points. Point data also carry
 * "Speed" (the magnitude). Field data carry the closed form ("AnalyticFlow",
 * see GetParameters) and the geometry it was sampled on
 * ("AnalyticFlowGeometry": origin, spacing, direction matrix, whole extent;
 * see flowvolumes::flows::PackGeometry), so that a consumer can tell a moved
 * image from the original. For an unsteady flow "AnalyticFlow" has
 * flowvolumes::flows::NumberOfUnsteadyParameters values (GetUnsteadyParameters):
 * vtkFlowVolumeFilter's UseAnalyticField then evaluates v(x, t) at any t.
 *
 * Bad properties give an error naming them and an empty output: ModelBounds
 * with min >= max on an axis, a property that is not finite (NaN or Inf),
 * Dimensions whose point count cannot be addressed or allocated, an
 * unsteady flow whose TimeInterval has min > max, or min = max with more
 * than one time step.
 *
 * @sa vtkFlowVolumeFilter
 */
#ifndef vtkAnalyticFlowSource_h
#define vtkAnalyticFlowSource_h

#include "FlowVolumesFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for CheckProperties
#include <vector> // for GetTimeSteps

class FLOWVOLUMESFILTERS_EXPORT vtkAnalyticFlowSource : public vtkImageAlgorithm
{
public:
  static vtkAnalyticFlowSource* New();
  vtkTypeMacro(vtkAnalyticFlowSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FlowTypes
  {
    TORNADO = 0,
    ROTATION = 1,
    LINEAR = 2,
    ABC = 3,
    HILL = 4,
    UNIFORM = 5,
    UNSTEADY_ROTATION = 6,
    UNSTEADY_STRAIN = 7,
    DOUBLE_GYRE_3D = 8,
    UNSTEADY_ABC = 9
  };

  ///@{
  /**
   * Which flow to sample. Default: TORNADO.
   */
  vtkSetClampMacro(FlowType, int, TORNADO, UNSTEADY_ABC);
  vtkGetMacro(FlowType, int);
  void SetFlowTypeToTornado() { this->SetFlowType(TORNADO); }
  void SetFlowTypeToRotation() { this->SetFlowType(ROTATION); }
  void SetFlowTypeToLinear() { this->SetFlowType(LINEAR); }
  void SetFlowTypeToABC() { this->SetFlowType(ABC); }
  void SetFlowTypeToHill() { this->SetFlowType(HILL); }
  void SetFlowTypeToUniform() { this->SetFlowType(UNIFORM); }
  void SetFlowTypeToUnsteadyRotation() { this->SetFlowType(UNSTEADY_ROTATION); }
  void SetFlowTypeToUnsteadyStrain() { this->SetFlowType(UNSTEADY_STRAIN); }
  void SetFlowTypeToDoubleGyre3D() { this->SetFlowType(DOUBLE_GYRE_3D); }
  void SetFlowTypeToUnsteadyABC() { this->SetFlowType(UNSTEADY_ABC); }
  ///@}

  /// Whether the current flow depends on time (types UNSTEADY_ROTATION to
  /// UNSTEADY_ABC).
  bool IsUnsteady() const { return this->FlowType >= UNSTEADY_ROTATION; }

  ///@{
  /**
   * Number of grid points along x, y and z. Values below 2 are taken as 2; a
   * grid too large to allocate is an error (empty output). Default: 32 32 32.
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Box sampled (xmin, xmax, ymin, ymax, zmin, zmax); min < max on every axis
   * (else an error, empty output). Default: the unit cube, the tornado's
   * domain.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  ///@{
  /**
   * Tornado: the time argument of Crawfis' function (the funnel drifts with
   * it). Default: 0.
   */
  vtkSetMacro(TornadoTime, double);
  vtkGetMacro(TornadoTime, double);
  ///@}

  ///@{
  /**
   * Rotation and UnsteadyRotation: (mean) angular velocity about z.
   * Default: 1.
   */
  vtkSetMacro(Omega, double);
  vtkGetMacro(Omega, double);
  ///@}

  ///@{
  /**
   * Linear: the matrix A of v = A x, row-major. Default: identity times 0.1.
   */
  vtkSetVectorMacro(Matrix, double, 9);
  vtkGetVectorMacro(Matrix, double, 9);
  void SetMatrix(double a00, double a01, double a02, double a10, double a11, double a12, double a20,
    double a21, double a22)
  {
    const double m[9] = { a00, a01, a02, a10, a11, a12, a20, a21, a22 };
    this->SetMatrix(m);
  }
  ///@}

  ///@{
  /**
   * Uniform: the constant vector. Default: (1, 0, 0).
   */
  vtkSetVector3Macro(UniformVector, double);
  vtkGetVector3Macro(UniformVector, double);
  ///@}

  ///@{
  /**
   * Unsteady flows: the relative amplitude eps of the modulation (of the
   * rotation rate, the axial speed, the strain rate, ABC's A) and the double
   * gyre's eps. Default: 0.25.
   */
  vtkSetMacro(Amplitude, double);
  vtkGetMacro(Amplitude, double);
  ///@}

  ///@{
  /**
   * Unsteady flows: the angular frequency f of the modulation (period
   * 2 pi / f). Default: 2 pi (period 1, the default TimeInterval).
   */
  vtkSetMacro(Frequency, double);
  vtkGetMacro(Frequency, double);
  ///@}

  ///@{
  /**
   * UnsteadyRotation: the mean axial speed W. Default: 0.5.
   */
  vtkSetMacro(AxialSpeed, double);
  vtkGetMacro(AxialSpeed, double);
  ///@}

  ///@{
  /**
   * UnsteadyStrain: the mean strain rate S. Default: 1.
   */
  vtkSetMacro(StrainRate, double);
  vtkGetMacro(StrainRate, double);
  ///@}

  ///@{
  /**
   * DoubleGyre3D: the amplitude A of the x-y gyre's stream function (the
   * x-z gyre has A / 2). Default: 0.1 (Shadden's).
   */
  vtkSetMacro(GyreAmplitude, double);
  vtkGetMacro(GyreAmplitude, double);
  ///@}

  ///@{
  /**
   * Unsteady flows: the time steps advertised are NumberOfTimeSteps values
   * evenly spread from TimeInterval[0] to TimeInterval[1] (one value:
   * TimeInterval[0]). Steady flows advertise none. Defaults: 0 1 and 21.
   * (Not named TimeRange: ParaView's time keeper reads a source's
   * "TimeRange" property as its time range, steady or not.)
   */
  vtkSetVector2Macro(TimeInterval, double);
  vtkGetVector2Macro(TimeInterval, double);
  vtkSetClampMacro(NumberOfTimeSteps, int, 1, 1000000);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  /**
   * Evaluate the current flow at x (no sampling): v(x); an unsteady flow at
   * t = 0.
   */
  void Evaluate(const double x[3], double v[3]) const;

  /**
   * Evaluate the current flow at x and time t (no sampling): v(x, t). A
   * steady flow ignores t.
   */
  void Evaluate(const double x[3], double t, double v[3]) const;

  /**
   * The current flow as 16 numbers (type, tornado time, omega, matrix,
   * uniform vector, 0): the field-data array "AnalyticFlow" of the output of
   * a steady flow.
   */
  void GetParameters(double params[16]) const;

  /**
   * The current flow as 24 numbers: those of GetParameters, then Amplitude,
   * Frequency, AxialSpeed, StrainRate, GyreAmplitude, `time`, 0, 0: the
   * field-data array "AnalyticFlow" of the output of an unsteady flow
   * sampled at `time` (see flowvolumes::flows::NumberOfParameters).
   */
  void GetUnsteadyParameters(double params[24], double time) const;

  /**
   * The time steps advertised (empty for a steady flow): NumberOfTimeSteps
   * values from TimeInterval[0] to TimeInterval[1].
   */
  std::vector<double> GetTimeSteps() const;

protected:
  vtkAnalyticFlowSource();
  ~vtkAnalyticFlowSource() override = default;

  /// False (and why) when a property cannot give a grid.
  bool CheckProperties(std::string& why) const;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int FlowType = TORNADO;
  int Dimensions[3] = { 32, 32, 32 };
  double ModelBounds[6] = { 0, 1, 0, 1, 0, 1 };
  double TornadoTime = 0.0;
  double Omega = 1.0;
  double Matrix[9] = { 0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1 };
  double UniformVector[3] = { 1, 0, 0 };
  double Amplitude = 0.25;
  double Frequency = 6.283185307179586;
  double AxialSpeed = 0.5;
  double StrainRate = 1.0;
  double GyreAmplitude = 0.1;
  double TimeInterval[2] = { 0.0, 1.0 };
  int NumberOfTimeSteps = 21;

private:
  vtkAnalyticFlowSource(const vtkAnalyticFlowSource&) = delete;
  void operator=(const vtkAnalyticFlowSource&) = delete;
};

#endif
