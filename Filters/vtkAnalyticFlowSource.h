// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkAnalyticFlowSource
 * @brief Samples an analytic steady flow on image data (point vectors "Velocity").
 *
 * The built-in fields of FlowVolumes, for demos, tests and benchmarks:
 *  - Tornado: Roger Crawfis' procedural tornado (the paper's "simulated
 *    tornado") on the unit cube; not divergence-free, with a jump in magnitude;
 *  - Rotation: solid-body rotation about z, v = (0, 0, Omega) x x;
 *  - Linear: v = A x for a 3x3 matrix A (row-major), exact under trilinear
 *    interpolation, flow map exp(A t);
 *  - ABC: Arnold-Beltrami-Childress flow, divergence-free and chaotic;
 *  - Hill: Hill's spherical vortex of radius 1 in its own frame;
 *  - Uniform: a constant vector.
 *
 * The grid covers ModelBounds with Dimensions points. Point data also carry
 * "Speed" (the magnitude). Field data carry the closed form ("AnalyticFlow",
 * see GetParameters) and the geometry it was sampled on
 * ("AnalyticFlowGeometry": origin, spacing, direction matrix, whole extent;
 * see flowvolumes::flows::PackGeometry), so that a consumer can tell a moved
 * image from the original.
 *
 * Bad properties give an error naming them and an empty output: ModelBounds
 * with min >= max on an axis, a property that is not finite (NaN or Inf),
 * Dimensions whose point count cannot be addressed or allocated.
 *
 * @sa vtkFlowVolumeFilter
 */
#ifndef vtkAnalyticFlowSource_h
#define vtkAnalyticFlowSource_h

#include "FlowVolumesFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for CheckProperties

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
    UNIFORM = 5
  };

  ///@{
  /**
   * Which flow to sample. Default: TORNADO.
   */
  vtkSetClampMacro(FlowType, int, TORNADO, UNIFORM);
  vtkGetMacro(FlowType, int);
  void SetFlowTypeToTornado() { this->SetFlowType(TORNADO); }
  void SetFlowTypeToRotation() { this->SetFlowType(ROTATION); }
  void SetFlowTypeToLinear() { this->SetFlowType(LINEAR); }
  void SetFlowTypeToABC() { this->SetFlowType(ABC); }
  void SetFlowTypeToHill() { this->SetFlowType(HILL); }
  void SetFlowTypeToUniform() { this->SetFlowType(UNIFORM); }
  ///@}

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
   * Rotation: angular velocity about z. Default: 1.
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

  /**
   * Evaluate the current flow at x (no sampling): v(x).
   */
  void Evaluate(const double x[3], double v[3]) const;

  /**
   * The current flow as 16 numbers (type, tornado time, omega, matrix,
   * uniform vector, 0): the field-data array "AnalyticFlow" of the output.
   */
  void GetParameters(double params[16]) const;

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

private:
  vtkAnalyticFlowSource(const vtkAnalyticFlowSource&) = delete;
  void operator=(const vtkAnalyticFlowSource&) = delete;
};

#endif
