// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeTimeWalk.h
 * @brief The input's time steps as the filter walks them for a path volume
 * (FlowVolumeFilterTime.cxx): which step to ask for next, the fields of the
 * steps, and the last path volume, reused while only the view time changes.
 *
 * The walk (vtkParticleTracerBase's pattern): RequestUpdateExtent asks the
 * input for one time step; RequestData adds its field to a
 * flowvolumes::TemporalField, lets the build go on as far as that step
 * (BuildSession::RunUntil) and sets CONTINUE_EXECUTING while the build
 * needs the next step, so the executive runs the input again at that time.
 * The steps asked for are those from the one at or before StartTime to the
 * first at or after the last surface's time (or the last step), in order,
 * each once.
 *
 * A hook for streak volumes: the same walk, started at the previous
 * frame's time instead of StartTime and ended at the new view time (Begin
 * takes any start time; FindFirstStep gives the step to ask for first).
 * Not wrapped.
 */
#ifndef FlowVolumeTimeWalk_h
#define FlowVolumeTimeWalk_h

#include "FlowVolumePreparedField.h"

#include <vtkIndent.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <algorithm>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

class vtkDataObject;
class vtkInformation;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace flowvolumes
{

/// One time step of the input as a steady field: a shallow copy of it (the
/// input's data object is reused by the next step) and its preparation.
struct TimeStepField
{
  vtkSmartPointer<vtkDataObject> Copy;
  PreparedField Prepared;
};

class TimeWalk
{
public:
  enum Phases
  {
    Idle = 0,     ///< no walk: the next request starts one (or reuses the last result)
    Starting = 1, ///< waiting for the first step
    Running = 2   ///< the build goes on step by step
  };

  /// The input's TIME_STEPS (none: empty), from its pipeline information.
  void ReadTimeSteps(vtkInformation* inInfo);
  const std::vector<double>& GetTimes() const { return this->Times; }
  /// Two different times or more: a time series to walk (one step, or
  /// steps all at one time as ForceTime gives, is one field: steady).
  bool HasTimeSteps() const
  {
    return std::adjacent_find(this->Times.begin(), this->Times.end(),
             std::not_equal_to<double>()) != this->Times.end();
  }
  /// The step k whose interval [T_k, T_k+1) holds t (name: the property's,
  /// for the error); an error when t is outside [T_0, T_last).
  std::string FindFirstStep(const char* name, double t, int& k) const;

  /// Start a walk at the step holding t (Phase Starting).
  std::string Begin(const char* name, double t);
  /// Back to Idle (after the last pass, an error or an abort).
  void Reset();
  /// Whether input is the step asked for (its DATA_TIME_STEP; none: yes).
  bool Delivered(vtkDataObject* input) const;
  /// More passes than steps: the input does not deliver what is asked.
  bool TooManyPasses() const { return this->Passes > static_cast<int>(this->Times.size()) + 2; }
  /// The time of the step the next pass asks for.
  double NextTime() const { return this->Times[this->Next]; }

  int Phase = Idle;
  int Next = 0;          ///< the step the next pass reads
  int Passes = 0;        ///< passes of this walk
  int Read = 0;          ///< steps read by this walk
  std::string ArrayName; ///< the vectors of the first step with a piece here (later: the same)
  vtkIdType Points = 0;  ///< points and cells of the first step (this rank's piece; later
  vtkIdType Cells = 0;   ///< steps may differ: each is sampled on its own mesh)

  // The last path volume, reused while neither the filter nor its input
  // changed (playing the animation re-requests it at every frame).
  /// Whether the last result can be given again.
  bool Reusable(vtkMTimeType filterTime, vtkDataObject* input) const;
  void Keep(
    vtkMTimeType filterTime, vtkDataObject* input, vtkUnstructuredGrid* output, vtkPolyData* seed);
  void Restore(vtkUnstructuredGrid* output, vtkPolyData* seed) const;
  void Forget();
  /// The time the last walk ended at (what the input holds now).
  double GetLastTime() const { return this->LastTime; }
  vtkMTimeType GetResultFilterTime() const { return this->Result ? this->FilterTime : 0; }

  void PrintSelf(std::ostream& os, vtkIndent indent) const;

private:
  std::vector<double> Times;
  vtkSmartPointer<vtkUnstructuredGrid> Result;
  vtkSmartPointer<vtkPolyData> ResultSeed;
  vtkMTimeType FilterTime = 0;
  vtkDataObject* Input = nullptr;
  vtkMTimeType InputTime = 0;
  double LastTime = 0.0;
};

/// Counts of points and cells of a data object's datasets (the checks
/// between time steps).
void CountPointsAndCells(vtkDataObject* input, vtkIdType& points, vtkIdType& cells);

} // namespace flowvolumes

#endif
