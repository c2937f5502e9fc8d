// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeStreakSession.h
 * @brief A streak volume kept between the filter's executions: ParaView's
 * animation moving forward advances it (FlowVolumeStreak.h: the releases
 * crossed and the view, O(particles) a frame); a jump back in time, another
 * seed or other options, or a new input, start it again from StartTime.
 *
 * Core (no VTK types): the filter gives the seed, the options, a key of its
 * input (anything that changes when the data changes other than by its
 * time: the input object and its modification time, the array chosen) and
 * the view time (UPDATE_TIME_STEP).
 */
#ifndef FlowVolumeStreakSession_h
#define FlowVolumeStreakSession_h

#include "FlowVolumeStreak.h"

#include <cstdint>
#include <memory>
#include <string>

namespace flowvolumes
{

/// Whether two option sets build the same streak volume (every setting that
/// changes the output; Notify is not compared).
FLOWVOLUMESFILTERS_EXPORT bool SameStreakOptions(const BuilderOptions& a, const BuilderOptions& b);

/**
 * @class StreakSession
 * @brief The filter's streak volume and when it is rebuilt.
 */
class FLOWVOLUMESFILTERS_EXPORT StreakSession
{
public:
  /// What the last Update did.
  enum Action
  {
    None = 0,     ///< nothing yet, or it failed
    Advanced = 1, ///< carried forward from the previous view time
    Rebuilt = 2,  ///< a new streak volume from StartTime
  };

  /**
   * Bring the streak volume to view time T: advanced when seed, options and
   * inputKey are those of the last Update and T is not earlier than its
   * time; else made anew from StartTime (a jump back, a change). history as
   * StreakVolume::AdvanceTo (a rebuild needs the field from StartTime on;
   * an advance without history only from GetRequiredStartTime()). Returns
   * the error ("" when none); after an error the session is empty, and the
   * next Update rebuilds.
   */
  std::string Update(const Field& field, const SeedSurface& seed, const BuilderOptions& options,
    std::uint64_t inputKey, double T, bool history);

  /// The earliest time the next Update samples when it only advances (the
  /// last release at or before the current time); StartTime when it would
  /// rebuild.
  double GetRequiredStartTime(
    const SeedSurface& seed, const BuilderOptions& options, std::uint64_t inputKey, double T) const;

  /// Whether Update would advance (not rebuild) with these arguments.
  bool WouldAdvance(
    const SeedSurface& seed, const BuilderOptions& options, std::uint64_t inputKey, double T) const;

  /// The streak volume (nullptr when empty).
  const StreakVolume* Get() const { return this->Volume.get(); }
  /// What the last Update did.
  Action GetLastAction() const { return this->Last; }
  /// Rebuilds since construction.
  std::int64_t GetRebuilds() const { return this->Rebuilds; }
  /// Forget the streak volume (the next Update rebuilds).
  void Clear();

private:
  std::unique_ptr<StreakVolume> Volume;
  SeedSurface Seed;
  BuilderOptions Options;
  std::uint64_t InputKey = 0;
  Action Last = None;
  std::int64_t Rebuilds = 0;
};

} // namespace flowvolumes

#endif
