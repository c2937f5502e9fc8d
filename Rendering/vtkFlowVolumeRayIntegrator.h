// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeRayIntegrator
 * @brief Exact CPU reference for flow-volume smoke: per pixel, the optical
 * depth D = sum(tau_i l_i) over the ray's intersections with the tetrahedra.
 *
 * For each pixel centre of a renderer's viewport, the ray of the renderer's
 * active camera (parallel or perspective) through it is intersected with
 * every tetrahedron whose screen bounding box holds the pixel, in double
 * precision; the smoke colour over a background is then C (1 - exp(-D)) +
 * exp(-D) background. Used by the tests and benchmarks as the independent
 * reference of vtkFlowVolumeMapper.
 *
 * @sa vtkFlowVolumeMapper
 */
#ifndef vtkFlowVolumeRayIntegrator_h
#define vtkFlowVolumeRayIntegrator_h

#include "FlowVolumesRenderingModule.h" // for export macro
#include "vtkObject.h"

class vtkDoubleArray;
class vtkIntArray;
class vtkRenderer;
class vtkUnsignedCharArray;
class vtkUnstructuredGrid;

class FLOWVOLUMESRENDERING_EXPORT vtkFlowVolumeRayIntegrator : public vtkObject
{
public:
  static vtkFlowVolumeRayIntegrator* New();
  vtkTypeMacro(vtkFlowVolumeRayIntegrator, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Differential opacity per unit length. Default: 1.
   */
  vtkSetMacro(Tau, double);
  vtkGetMacro(Tau, double);
  ///@}

  ///@{
  /**
   * Cell array multiplying tau per tet (compressible smoke); nullptr: none.
   * Default: nullptr.
   */
  vtkSetStringMacro(ScaleArrayName);
  vtkGetStringMacro(ScaleArrayName);
  ///@}

  /**
   * Integrates only the part of each ray where (x - origin) . normal <= 0
   * (world coordinates): the smoke on one side of a plane, e.g. in front of
   * or behind a translucent plane. Default: no clip plane.
   */
  void SetClipPlane(const double origin[3], const double normal[3]);
  /// Integrates whole rays again (the default).
  void RemoveClipPlane() { this->UseClipPlane = false; }

  /**
   * Growing smoke: integrates only the part of each tet where the linear
   * interpolation of its vertices' |time| (the point array TimeArrayName)
   * is <= `time`, a half-space of the tet (computed in double, as
   * vtkFlowVolumeMapper's Growth draws it). Default: no growth (whole
   * tets). With growth, a grid without the point array is refused.
   */
  void SetGrowthTime(double time);
  /// Whole tets again (the default).
  void RemoveGrowth() { this->UseGrowth = false; }
  ///@{
  /// The point array of release times for SetGrowthTime(). Default: "Time".
  vtkSetStringMacro(TimeArrayName);
  vtkGetStringMacro(TimeArrayName);
  ///@}

  /**
   * Optical depth of every pixel of ren's viewport (width x height values,
   * row by row from the bottom) for the tetrahedra of grid. Returns false
   * when the grid has cells other than tetrahedra, or lacks the time array
   * with growth.
   */
  bool ComputeOpticalDepth(vtkUnstructuredGrid* grid, vtkRenderer* ren, vtkDoubleArray* depth);

  /**
   * The number of tetrahedra each pixel's ray crossed in the last
   * ComputeOpticalDepth (the fragments an 8-bit compositor rounds).
   */
  vtkIntArray* GetHitCounts();

  /**
   * RGB image (unsigned char, 3 components) of smoke colour c over a uniform
   * background from an optical depth, rounded as an 8-bit frame buffer would.
   */
  static void Composite(vtkDoubleArray* depth, const double c[3], const double background[3],
    vtkUnsignedCharArray* rgb);

protected:
  vtkFlowVolumeRayIntegrator();
  ~vtkFlowVolumeRayIntegrator() override;

  double Tau = 1.0;
  char* ScaleArrayName = nullptr;
  vtkIntArray* HitCounts = nullptr;
  bool UseClipPlane = false;
  double ClipPlane[4] = { 0.0, 0.0, 0.0, 0.0 }; // normal, normal . origin
  bool UseGrowth = false;
  double GrowthTime = 0.0;
  char* TimeArrayName = nullptr;

private:
  vtkFlowVolumeRayIntegrator(const vtkFlowVolumeRayIntegrator&) = delete;
  void operator=(const vtkFlowVolumeRayIntegrator&) = delete;
};

#endif
