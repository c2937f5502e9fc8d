// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeVectorNames
 * @brief What a vector array's name says it is: a velocity, something else
 * (a momentum, normals, a vorticity, ...) or nothing either way.
 *
 * The rule the flow volume filter (vtkFlowVolumeFilter, when it picks the
 * vectors itself) and ParaView's Vectors property (its default) share to
 * prefer a velocity, and by which the filter warns when the vectors it
 * follows are named as something else.
 *
 * A name is cut into words at every character that is not a letter or a
 * digit and where a lower-case letter is followed by an upper-case one
 * ("rhoU" is "rho" "U"; "MeanVelocity" is "Mean" "Velocity"); the words are
 * compared without case.
 *  - NOT_VELOCITY: a word names another quantity: momentum (also "rho",
 *    "rhou", "rhouvw", "mom"), normal(s), vorticity, gradient(s), grad, curl,
 *    displacement(s), disp, force(s), traction, stress, acceleration, accel,
 *    tangent(s), coordinates, coords, position(s), tcoords, texture. It
 *    wins over a velocity word ("VelocityGradient").
 *  - VELOCITY: else a word is velocity, velocities, vel, velo, veloc, uvw or
 *    wind, or the whole name is one of u, v, U, V (alone or with a word
 *    mean, avg, average, ave, inst, cell, point, node).
 *  - NEUTRAL: any other name ("vectors", "Result", "BField").
 */
#ifndef vtkFlowVolumeVectorNames_h
#define vtkFlowVolumeVectorNames_h

#include "FlowVolumesFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class FLOWVOLUMESFILTERS_EXPORT vtkFlowVolumeVectorNames : public vtkObject
{
public:
  static vtkFlowVolumeVectorNames* New();
  vtkTypeMacro(vtkFlowVolumeVectorNames, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What a name says; the order is the order of preference.
  enum Kinds
  {
    VELOCITY = 0,
    NEUTRAL = 1,
    NOT_VELOCITY = 2
  };

  /**
   * VELOCITY, NEUTRAL or NOT_VELOCITY (see the class description). nullptr
   * and "" are NEUTRAL.
   */
  static int Classify(const char* name);

  /**
   * For a NOT_VELOCITY name, what it names, as words for a message ("a
   * momentum", "normals", "a vorticity", ...); "" for the others.
   */
  static std::string Describe(const char* name);

protected:
  vtkFlowVolumeVectorNames() = default;
  ~vtkFlowVolumeVectorNames() override = default;

private:
  vtkFlowVolumeVectorNames(const vtkFlowVolumeVectorNames&) = delete;
  void operator=(const vtkFlowVolumeVectorNames&) = delete;
};

#endif
