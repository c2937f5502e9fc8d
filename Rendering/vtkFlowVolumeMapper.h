// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeMapper
 * @brief Draws a flow volume's tetrahedra as unsorted smoke of one colour
 * (Max, Becker, Crawfis 1993): Shirley-Tuchman projected tetrahedra, done per
 * fragment on the GPU.
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA (vtkFlowVolumeFilter's output).
 * The input is validated in one pass before anything is prepared: cells
 * that are not VTK_TETRA, tetra without exactly 4 point ids, point ids out
 * of range, cells using a NaN/Inf point, and (when used) negative or
 * non-finite density scales or non-finite layer indices are not drawn,
 * with one warning giving the count of each cause (an error when nothing is
 * left). Degenerate (zero-volume) tets cover no pixel and are dropped; a
 * grid of only degenerate tets is a warning saying so. Points spanning more
 * than the float range are an error. Running out of host memory while
 * preparing the buffers is an error naming the bytes needed (nothing is
 * drawn, nothing leaks); see EstimateHostBytes. Each message comes once per
 * upload (not at every render of the same input), and again when a new
 * upload meets the same problem. No scalars are needed:
 * the smoke colour (SmokeColor) and the differential opacity Tau, per unit
 * length, are the mapper's own properties (the vtkVolumeProperty is not
 * used). Optional cell arrays: the density scale (DensityArrayName, used when
 * Compressible is on) and the layer index (StepArrayName, used by Puffs);
 * optional point array: the release time (TimeArrayName, used by Growth).
 *
 * Rendering: the geometry is uploaded once (and again only when the data
 * change): points as floats relative to the data's centre, per tet its four
 * outward faces and its four face planes (a texture buffer). Classification
 * per view happens on the GPU, with no CPU pass over the cells when only the
 * camera moves: front faces are culled, so each pixel of a tet's projection
 * gets one fragment on its back face (also with the camera inside it), and
 * the fragment intersects its pixel's ray with the tet's planes: the exact,
 * perspective-correct thickness l, clipped by the near plane and by the
 * opaque geometry's depth (blitted from the framebuffer). Because the smoke
 * has one colour, compositing is order-independent (the paper's eq. 2):
 * nothing is sorted.
 *
 * CompositeMode:
 *  - LINEAR_ALPHA: the paper's untextured method: alpha 1 - exp(-tau l) at
 *    the thick vertex (the thickest point of the projection, found per view
 *    in a geometry shader), interpolated linearly to 0 at the silhouette;
 *    composited in 8 bits. Kept so its artifacts can be measured.
 *  - EXP_TEXTURE: the paper's method: alpha = 1 - exp(-tau l) per pixel from
 *    a 1D texture, composited in 8 bits (round-off accumulates with many
 *    thin layers).
 *  - EXACT (default): g = sum(s l), the lengths l of the ray in the tets
 *    times their density scales s (at most 1), is accumulated additively in
 *    a 32-bit float target (g is the optical depth over tau, so it cannot
 *    overflow whatever tau is) and resolved once as C (1 - exp(-tau g)) over
 *    the scene: exact up to float precision and one final 8-bit rounding.
 *
 * Growing smoke (Growth): only the part of each tet where the linear
 * interpolation of its vertices' |Time| is <= GrowthTime is drawn, a
 * half-space of the tet (the growth front is the plane where the time
 * crosses GrowthTime). EXACT: the jump faces are clipped per fragment and
 * the fronts inside the tets are drawn as extra faces (a geometry shader
 * cuts each tet at the growth time), so the optical depth is exact; the
 * other modes clip each fragment's segment exactly and apply their own
 * approximation to the clipped length. Changing GrowthTime only changes a
 * uniform: no upload.
 *
 * Depth: the smoke is drawn after opaque geometry, never writes depth, and
 * is clipped per pixel where an opaque surface lies inside a tet.
 * Translucent geometry (surfaces with opacity < 1, widget representations)
 * is interleaved with the smoke by depth in every depth-peeling setting
 * (vtkFlowVolumePeelingSplit): inside VTK's dual depth peeling of volumes,
 * and after VTK's translucent pass, where the mapper draws the translucent
 * props again (vtkFlowVolumeTranslucentProps) for their nearest depth and
 * their colour; the smoke's optical depth is clipped at the nearest
 * translucent surface as at an opaque one. Exact for one translucent layer
 * on a ray; smoke between two layers is drawn under both.
 *
 * Implementation (private helpers of this module): vtkFlowVolumeTetMesh
 * prepares an upload on the CPU (validation, oriented tets, face pairing,
 * host buffers; no OpenGL), vtkFlowVolumeMeshBuffers holds it on the GPU,
 * vtkFlowVolumeSmokeProgram picks the shader variant and sets its
 * uniforms, vtkFlowVolumeCompositor copies the scene's depth and runs
 * Exact mode's accumulation and resolve, vtkFlowVolumePeelingSplit and
 * vtkFlowVolumeTranslucentProps composite with translucent geometry.
 * Render is: upload (only when the input, its arrays or the settings the
 * buffers depend on changed), depth copy, program, uniforms and textures,
 * the draw of the mode (once, or split in two layers), resolve.
 *
 * @sa vtkFlowVolumeFilter vtkFlowVolumeRayIntegrator vtkProjectedTetrahedraMapper
 */
#ifndef vtkFlowVolumeMapper_h
#define vtkFlowVolumeMapper_h

#include "FlowVolumesRenderingModule.h" // for export macro
#include "vtkUnstructuredGridVolumeMapper.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkDataArray;
class vtkFlowVolumeTetMesh;
class vtkOpenGLCamera;
class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkShaderProgram;

class FLOWVOLUMESRENDERING_EXPORT vtkFlowVolumeMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static vtkFlowVolumeMapper* New();
  vtkTypeMacro(vtkFlowVolumeMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CompositeModes
  {
    LINEAR_ALPHA = 0,
    EXP_TEXTURE = 1,
    EXACT = 2
  };

  ///@{
  /**
   * How fragments are composited (see the class description); another value
   * is refused with an error (the mode stays). Default: EXACT.
   */
  void SetCompositeMode(int mode);
  vtkGetMacro(CompositeMode, int);
  void SetCompositeModeToLinearAlpha() { this->SetCompositeMode(LINEAR_ALPHA); }
  void SetCompositeModeToExpTexture() { this->SetCompositeMode(EXP_TEXTURE); }
  void SetCompositeModeToExact() { this->SetCompositeMode(EXACT); }
  ///@}

  ///@{
  /**
   * The smoke colour C (RGB in [0, 1]; components outside are clamped with
   * a warning, NaN is refused with an error). Default: (1, 1, 1).
   */
  void SetSmokeColor(double r, double g, double b);
  void SetSmokeColor(const double c[3]) { this->SetSmokeColor(c[0], c[1], c[2]); }
  vtkGetVector3Macro(SmokeColor, double);
  ///@}

  ///@{
  /**
   * Differential opacity tau per unit length (world units): a ray through a
   * thickness l of smoke keeps exp(-tau l) of the light behind it. 0 draws
   * nothing; a negative value is clamped to 0 with a warning; NaN is refused
   * with an error (the value stays). Tau (times the largest density scale
   * when Compressible) above the largest float, +Inf included, is clamped
   * to it when drawn, with a warning once: fully opaque smoke. Default: 1.
   */
  void SetTau(double tau);
  vtkGetMacro(Tau, double);
  ///@}

  ///@{
  /**
   * Compressible flow: tau of each tet is multiplied by the cell array
   * DensityArrayName (vtkFlowVolumeFilter's "DensityScale"). Default: off.
   */
  vtkSetMacro(Compressible, vtkTypeBool);
  vtkGetMacro(Compressible, vtkTypeBool);
  vtkBooleanMacro(Compressible, vtkTypeBool);
  vtkSetStringMacro(DensityArrayName);
  vtkGetStringMacro(DensityArrayName);
  ///@}

  ///@{
  /**
   * Smoke puffs: a tet of layer n (cell array StepArrayName) is drawn when
   * fract((n - PuffPhase) / PuffPeriod) < PuffDutyCycle. Changing the phase
   * only changes a uniform: no upload. Defaults: off, period 10 layers,
   * duty cycle 0.5, phase 0, array "StepIndex". A period outside the normal
   * float range (1.2e-38 .. 3.4e38), a NaN duty cycle and a non-finite phase
   * are refused with an error (the value stays); a duty cycle outside
   * [0, 1] is clamped with a warning. The phase is taken modulo the period
   * (in double), so any finite phase keeps its fraction.
   */
  vtkSetMacro(Puffs, vtkTypeBool);
  vtkGetMacro(Puffs, vtkTypeBool);
  vtkBooleanMacro(Puffs, vtkTypeBool);
  void SetPuffPeriod(double period);
  vtkGetMacro(PuffPeriod, double);
  void SetPuffDutyCycle(double duty);
  vtkGetMacro(PuffDutyCycle, double);
  void SetPuffPhase(double phase);
  vtkGetMacro(PuffPhase, double);
  vtkSetStringMacro(StepArrayName);
  vtkGetStringMacro(StepArrayName);
  ///@}

  ///@{
  /**
   * Growing smoke: only the part of the flow volume whose release time,
   * the absolute value of the point array TimeArrayName (the filter's
   * "Time": the time since the vertex left the seed; negative upstream,
   * hence the absolute value), linear inside each tet, is <= GrowthTime is
   * drawn. Combines with Puffs and Compressible. Changing GrowthTime only
   * changes a uniform: no upload. Defaults: off, GrowthTime 0 (in the
   * Time array's units), array "Time". A NaN GrowthTime is refused with an
   * error (the value stays); +-Inf and values beyond the float range draw
   * everything or nothing. A missing Time array is a warning: every vertex
   * is taken at time 0. Cells using a point whose time is not finite are
   * not drawn (counted in the invalid-cells warning).
   */
  vtkSetMacro(Growth, vtkTypeBool);
  vtkGetMacro(Growth, vtkTypeBool);
  vtkBooleanMacro(Growth, vtkTypeBool);
  void SetGrowthTime(double time);
  vtkGetMacro(GrowthTime, double);
  vtkSetStringMacro(TimeArrayName);
  vtkGetStringMacro(TimeArrayName);
  ///@}

  ///@{
  /**
   * Draw no smoke during interactive renders (the render window's
   * DesiredUpdateRate above 1 frame/s, as VTK's interactors and ParaView set
   * it while the camera or a widget moves), as the paper offers for faster
   * interaction; the smoke comes back with the next still render. Default:
   * off.
   */
  vtkSetMacro(SuspendWhileInteracting, vtkTypeBool);
  vtkGetMacro(SuspendWhileInteracting, vtkTypeBool);
  vtkBooleanMacro(SuspendWhileInteracting, vtkTypeBool);
  ///@}

  /**
   * Whether the context of renWin has what the mapper needs (OpenGL 3.2:
   * geometry shaders, float render targets, texture buffers). Tests skip
   * (return 125) when it has not.
   */
  static bool IsSupported(vtkRenderWindow* renWin);

  /**
   * Number of tetrahedra currently uploaded (0 when the last input was
   * rejected or empty).
   */
  vtkGetMacro(NumberOfUploadedTets, vtkIdType);

  /**
   * How many times geometry was uploaded to the GPU so far (camera moves,
   * colour, tau, puff phase and growth time changes do not upload).
   */
  vtkGetMacro(NumberOfUploads, int);

  ///@{
  /**
   * Largest texture buffer (in texels) the mapper will use; 0 (the default):
   * the context's GL_MAX_TEXTURE_BUFFER_SIZE. A mesh whose per-tet buffers
   * (4 texels per tet for the face planes) need more is not drawn, with an
   * error saying so. Lower it to test that path without a huge mesh.
   */
  vtkSetClampMacro(MaximumTextureBufferTexels, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumTextureBufferTexels, vtkIdType);
  ///@}

  ///@{
  /**
   * Most host memory (bytes) the mapper's own buffers may take while an
   * upload prepares them; 0 (the default): no limit but the system's.
   * Exceeding it is handled as a failed allocation: an error naming the
   * bytes, nothing drawn. Lower it to test that path without a huge mesh.
   */
  vtkSetClampMacro(MaximumHostBytes, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumHostBytes, vtkIdType);
  ///@}

  /**
   * Upper bound of the host memory (bytes) the mapper's buffers take at
   * once while uploading `tets` cells over `points` points in `mode`
   * (`cellData`: Compressible or Puffs; `growth`: Growth), besides the
   * input itself. Exact mode: 64 bytes per tet plus 44 per face where tau
   * jumps (at most 4 per tet); the other modes: 16 per tet plus the largest
   * of 12 per point and (ExpTexture) 64 per tet; cell data: 4 more per tet;
   * growth: the time planes (16 per tet) and in Exact mode 16 more per tet.
   */
  static vtkIdType EstimateHostBytes(
    vtkIdType points, vtkIdType tets, int mode, bool cellData, bool growth = false);

  ///@{
  /**
   * The last upload: seconds taken by the validation pass, and (when it
   * succeeded) by the preparation and upload of the buffers after it; the
   * peak bytes the mapper's host buffers held.
   */
  vtkGetMacro(LastValidationSeconds, double);
  vtkGetMacro(LastPreparationSeconds, double);
  vtkGetMacro(LastHostPeakBytes, vtkIdType);
  ///@}

  /**
   * The bounds of the input's finite points (a NaN or Inf point, whose
   * cells are not drawn, would make the prop's bounds useless and get it
   * culled).
   */
  double* GetBounds() override;
  using Superclass::GetBounds;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* win) override;

protected:
  vtkFlowVolumeMapper();
  ~vtkFlowVolumeMapper() override;

  int CompositeMode = EXACT;
  double SmokeColor[3] = { 1.0, 1.0, 1.0 };
  double Tau = 1.0;
  vtkTypeBool Compressible = 0;
  char* DensityArrayName = nullptr;
  vtkTypeBool Puffs = 0;
  double PuffPeriod = 10.0;
  double PuffDutyCycle = 0.5;
  double PuffPhase = 0.0;
  char* StepArrayName = nullptr;
  vtkTypeBool Growth = 0;
  double GrowthTime = 0.0;
  char* TimeArrayName = nullptr;
  vtkIdType NumberOfUploadedTets = 0;
  int NumberOfUploads = 0;
  vtkTypeBool SuspendWhileInteracting = 0;
  vtkIdType MaximumTextureBufferTexels = 0;
  vtkIdType MaximumHostBytes = 0;
  double LastValidationSeconds = 0.0;
  double LastPreparationSeconds = 0.0;
  vtkIdType LastHostPeakBytes = 0;

private:
  // Messages: each once per upload (see the class description).
  void Report(const std::string& msg, bool error);
  bool Refuse(const char* name, double value, const char* rule);
  void ReleaseGeometry(vtkWindow* win);
  double EffectiveTau();
  // Upload, only when the input or what the buffers hold changed; true when
  // something is uploaded to draw.
  bool UpdateUpload(vtkOpenGLRenderWindow* renWin);
  bool FitsLimits(vtkUnstructuredGridBase* input);
  vtkDataArray* InputArray(vtkUnstructuredGridBase* input, bool used, bool points, const char* name,
    const char* property, const char* fallback);
  bool PrepareAndUpload(vtkOpenGLRenderWindow* renWin, vtkUnstructuredGridBase* input);
  bool UploadGeometry(vtkOpenGLRenderWindow* renWin, vtkFlowVolumeTetMesh& mesh);
  // The steps of a render besides the upload.
  bool CheckDrawSettings();
  void DrawSmoke(vtkOpenGLRenderWindow* renWin, vtkOpenGLCamera* cam, vtkShaderProgram* prog,
    int x0, int y0, int w, int h, float tau);
  void DrawDirect(vtkOpenGLRenderWindow* renWin, vtkShaderProgram* prog, int x0, int y0);
  bool DrawExact(vtkOpenGLRenderWindow* renWin, vtkOpenGLCamera* cam, vtkShaderProgram* prog,
    int x0, int y0, int w, int h, float tau);
  struct Internals;
  std::unique_ptr<Internals> Internal;

  vtkFlowVolumeMapper(const vtkFlowVolumeMapper&) = delete;
  void operator=(const vtkFlowVolumeMapper&) = delete;
};

#endif
