// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeParticlePool.h
 * @brief The particles of a flow-volume build: the vertices of the surfaces
 * and the midpoints of their edges, with the pre-image of each on S0 (and its
 * image at t = dt, for the density scale), advected together.
 */
#ifndef FlowVolumeParticlePool_h
#define FlowVolumeParticlePool_h

#include "FlowVolumeField.h"
#include "FlowVolumeIntegrator.h"

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace flowvolumes
{

/// Thrown by ParticlePool::CheckProgress when the caller aborts; the builder
/// returns Builder::Aborted.
struct AbortSignal
{
};

/**
 * @class ParticlePool
 * @brief Particles with ids that are reused: New takes a freed id first.
 *
 * Each particle keeps its pre-image on S0 (where it started, or the point of
 * S0 it stands for) and, when images are kept, the image of that pre-image
 * at t = dt (the top of the first layer: the density scale maps every tet
 * back to layer 0). Advect moves a list of particles to a common end time,
 * threaded (in rounds, with progress and abort between them) or, when the
 * field is collective, in lockstep over the ranks (FlowVolumeCollectiveAdvection.h).
 * The pool owns the field cache of the serial samples and adds every sample
 * and step to the counters it was given.
 */
class ParticlePool
{
public:
  /// field, options (TimeStep is dt) and counters must outlive the pool.
  /// keepImages: store the images at t = dt (ComputeDensityScale).
  ParticlePool(const Field& field, const IntegratorOptions& options, bool keepImages,
    IntegratorCounters& counters);

  /// A new particle at x, time t, standing for the point seed of S0; its id.
  int New(const double x[3], double t, const double seed[3]);
  /// Give id back (its particle is no longer advected).
  void Free(int id);

  /// The particle id.
  Particle& Get(int id) { return this->Particles[id]; }
  const Particle& Get(int id) const { return this->Particles[id]; }
  /// Its position.
  const double* X(int id) const { return this->Particles[id].X; }
  /// The release time t0 of S0 (IntegratorOptions::StartTime).
  double GetStartTime() const { return this->Options.StartTime; }
  /// Its pre-image on S0.
  const double* Seed(int id) const { return this->Seeds[id].data(); }
  /// The image of its pre-image at t0 + dt (keepImages only).
  const double* Image(int id) const { return this->Images[id].data(); }
  /// Ids handed out so far (free ones included).
  int Size() const { return static_cast<int>(this->Particles.size()); }
  /// Whether id is in use.
  bool IsAlive(int id) const { return this->Alive[id] != 0; }

  /// Advance the particles ids to tEnd (threaded, or collective).
  void Advect(const std::vector<int>& ids, double tEnd);
  /// DOPRI5: the latest time a step may reach (AdvanceState::Horizon): the
  /// end of the run, or of the time window the field answers in; at or
  /// below an advance's end time, each advance lands on it. Default: no
  /// limit.
  void SetHorizon(double horizon) { this->Horizon = horizon; }
  double GetHorizon() const { return this->Horizon; }
  /// Sample the velocity at the particles ids at once (one exchange in a
  /// parallel run) into their V, counted; their statuses.
  std::vector<SampleStatus> SampleVelocities(const std::vector<int>& ids);
  /// Store the current position of each particle ids as its image at t0 + dt.
  void StoreImages(const std::vector<int>& ids);
  /// Store the current position of every particle in use as its image.
  void StoreAllImages();
  /// Compute the images of the particles ids lacking one, by advecting
  /// copies of their pre-images from t0 to t0 + dt.
  void ComputeImages(const std::vector<int>& ids);
  /// Whether id has its image (keepImages only).
  bool HasImageOf(int id) const { return this->HasImage[id] != 0; }
  /// Set the image of id (an estimate, when its history is gone).
  void SetImage(int id, const double x[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Images[id][k] = x[k];
    }
    this->HasImage[id] = 1;
  }

  /// The caller's progress function (may be empty): called with the
  /// fraction of the whole run done; false aborts.
  void SetProgress(const std::function<bool(double)>& progress) { this->Progress = progress; }
  /// The part of the whole run that the advection calls to come stand for.
  void SetProgressRange(double from, double to)
  {
    this->ProgressFrom = from;
    this->ProgressTo = to;
  }

  /// The field and the cache of the serial samples.
  const Field& GetField() const { return this->Source; }
  FieldCache& GetCache() { return *this->Cache; }
  /// The integrator counters every sample and step adds to.
  IntegratorCounters& GetCounters() { return this->Counters; }

private:
  void AdvectList(std::vector<Particle>& particles, const std::vector<int>& ids, double tEnd);
  void CheckProgress(double done);

  const Field& Source;
  const IntegratorOptions& Options;
  const bool KeepImages;
  IntegratorCounters& Counters;
  std::unique_ptr<FieldCache> Cache;

  std::vector<Particle> Particles;
  std::vector<std::array<double, 3>> Seeds;
  std::vector<std::array<double, 3>> Images;
  std::vector<char> HasImage;
  std::vector<char> Alive;
  std::vector<int> FreeIds;

  double Horizon = HUGE_VAL;

  std::function<bool(double)> Progress;
  double ProgressFrom = 0.0;
  double ProgressTo = 0.0;
};

} // namespace flowvolumes

#endif
