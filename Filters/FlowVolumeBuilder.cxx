// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeBuilder.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace flowvolumes
{
namespace
{
using Id = std::int64_t;
using Tri = std::array<int, 3>;
using Tet = std::array<Id, 4>;
using Vec3 = std::array<double, 3>;

inline double Dist2(const double* a, const double* b)
{
  const double x = b[0] - a[0], y = b[1] - a[1], z = b[2] - a[2];
  return x * x + y * y + z * z;
}

inline void Cross(const double u[3], const double v[3], double r[3])
{
  r[0] = u[1] * v[2] - u[2] * v[1];
  r[1] = u[2] * v[0] - u[0] * v[2];
  r[2] = u[0] * v[1] - u[1] * v[0];
}

/// 6 x signed volume of (p0, p1, p2, p3); positive for VTK's tetra ordering.
inline double Volume6(const double* p0, const double* p1, const double* p2, const double* p3)
{
  const double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double b[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double c[3] = { p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2] };
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// Whether triangle abc is degenerate (area below 1e-12 of its longest
/// edge squared), judged on edges scaled to their largest component so
/// that neither the squares nor the cross product overflow or underflow.
inline bool Degenerate(const double* a, const double* b, const double* c)
{
  double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double w[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
  double m = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    m = std::max({ m, std::abs(u[k]), std::abs(v[k]), std::abs(w[k]) });
  }
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return true;
  }
  for (int k = 0; k < 3; ++k)
  {
    u[k] /= m;
    v[k] /= m;
    w[k] /= m;
  }
  double n[3];
  Cross(u, v, n);
  const double zero[3] = { 0.0, 0.0, 0.0 };
  const double l2 = std::max({ Dist2(zero, u), Dist2(zero, v), Dist2(zero, w) });
  const double area2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  return !(area2 > 1e-24 * l2 * l2);
}

inline std::uint64_t EdgeKey(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

/// Sub-steps a particle takes in one round of threaded advection before it
/// yields (its state kept, the round ends): progress and abort are checked
/// between rounds, so one slow particle cannot hold a layer for minutes.
constexpr int RoundSubSteps = 256;
/// Particles advanced in one round at most.
constexpr std::size_t RoundParticles = 8192;

/// Thrown by the progress check when the caller aborts; Run returns Aborted.
struct AbortSignal
{
};

/// A particle still on its way to tEnd: its index in the id list and the
/// state of its advance (kept when it yields).
struct InFlight
{
  std::size_t Index;
  AdvanceState State;
  double T0; ///< its time when this advance began
};

/// Advance a round of particles toward tEnd, in parallel, one field cache
/// per thread: each takes at most RoundSubSteps sub-steps; those that yield
/// are collected (with their state) for the next round.
class AdvectFunctor
{
public:
  AdvectFunctor(const Field& f, const IntegratorOptions& o, std::vector<Particle>& p,
    const std::vector<int>& ids, std::vector<InFlight>& round, double tEnd)
    : F(f)
    , Opt(o)
    , P(p)
    , Ids(ids)
    , Round(round)
    , TEnd(tEnd)
  {
  }

  void Initialize()
  {
    this->Caches.Local() = std::shared_ptr<FieldCache>(this->F.NewCache());
    this->Counts.Local() = IntegratorCounters();
    this->Yielded.Local().clear();
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    FieldCache& cache = *this->Caches.Local();
    IntegratorCounters& counts = this->Counts.Local();
    std::vector<InFlight>& yielded = this->Yielded.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      InFlight& f = this->Round[i];
      f.State.Budget = RoundSubSteps;
      AdvanceResumable(this->F, cache, this->Opt, this->P[this->Ids[f.Index]], this->TEnd, counts,
        f.State);
      if (f.State.Yielded)
      {
        yielded.push_back(f);
      }
    }
  }

  void Reduce()
  {
    for (auto& c : this->Counts)
    {
      this->Total += c;
    }
    for (auto& y : this->Yielded)
    {
      this->Next.insert(this->Next.end(), y.begin(), y.end());
    }
    std::sort(this->Next.begin(), this->Next.end(),
      [](const InFlight& a, const InFlight& b) { return a.Index < b.Index; });
  }

  IntegratorCounters Total;
  std::vector<InFlight> Next; ///< the particles that yielded, in id-list order

private:
  const Field& F;
  const IntegratorOptions& Opt;
  std::vector<Particle>& P;
  const std::vector<int>& Ids;
  std::vector<InFlight>& Round;
  double TEnd;
  vtkSMPThreadLocal<std::shared_ptr<FieldCache>> Caches;
  vtkSMPThreadLocal<IntegratorCounters> Counts;
  vtkSMPThreadLocal<std::vector<InFlight>> Yielded;
};

/// The replayed samples of one particle in collective advection: the
/// answers fetched so far for its current trial step, the point it waits for.
struct ReplaySlot
{
  std::vector<double> V;             ///< velocities of the answers, 3 per sample
  std::vector<SampleStatus> S;       ///< their statuses
  std::size_t K = 0;                 ///< answers consumed by the replay in progress
  bool Resuming = false;             ///< the next BeginStep starts the replayed step
  bool Waiting = false;              ///< the particle waits for PendingX
  double PendingX[3] = { 0, 0, 0 };
  AdvanceState State;
  Particle Work;
};

/// The cache of ReplayField: the slot of the particle being replayed.
struct ReplayCache : public FieldCache
{
  ReplaySlot* Slot = nullptr;
  void BeginStep() override
  {
    ReplaySlot& s = *this->Slot;
    s.K = 0;
    if (s.Resuming)
    {
      s.Resuming = false; // replay the stored answers of this step
    }
    else
    {
      s.V.clear(); // a new step: the stored answers were for the last one
      s.S.clear();
    }
  }
};

/// A field that answers from a slot's stored answers, and Pending past them.
class ReplayField : public Field
{
public:
  explicit ReplayField(const Field& f)
    : F(f)
  {
  }
  SampleStatus Sample(const double x[3], double v[3], FieldCache& cache) const override
  {
    ReplaySlot& s = *static_cast<ReplayCache&>(cache).Slot;
    if (s.K < s.S.size())
    {
      std::copy(&s.V[3 * s.K], &s.V[3 * s.K] + 3, v);
      return s.S[s.K++];
    }
    std::copy(x, x + 3, s.PendingX);
    s.Waiting = true;
    return SampleStatus::Pending;
  }
  void GetBounds(double bounds[6]) const override { this->F.GetBounds(bounds); }

private:
  const Field& F;
};

/// Advance particles P[ids] to tEnd in a collective field, in lockstep: every
/// particle runs the integrator until it needs a sample it does not have; the
/// pending samples of all particles are fetched in one collective SampleMany;
/// the integrators resume (replaying the current step). Every rank runs the
/// same rounds (the particles are replicated), and the answers are the serial
/// samples, so the particles end where the serial run puts them, with the
/// same counts.
void AdvanceCollective(const Field& f, FieldCache& fcache, const IntegratorOptions& opt,
  std::vector<Particle>& P, const std::vector<int>& ids, double tEnd,
  IntegratorCounters& counters, const std::function<void(double)>& progress)
{
  // Progress every this many rounds (the same rounds on every rank, so the
  // collective abort check inside progress stays in step).
  constexpr int roundsPerProgress = 64;
  int rounds = 0;
  const std::size_t n = ids.size();
  std::vector<ReplaySlot> slots(n);
  std::vector<int> active(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    slots[i].Work = P[ids[i]];
    active[i] = static_cast<int>(i);
  }
  const ReplayField replay(f);
  std::vector<double> x, v;
  std::vector<SampleStatus> status;
  std::vector<long long> hints;
  std::vector<int> pieces;
  vtkSMPThreadLocal<IntegratorCounters> localCounts;
  while (!active.empty())
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(active.size()), [&](vtkIdType b, vtkIdType e) {
      ReplayCache cache;
      IntegratorCounters& c = localCounts.Local();
      for (vtkIdType a = b; a < e; ++a)
      {
        ReplaySlot& s = slots[active[a]];
        cache.Slot = &s;
        // The stored answers are replayed: only the newest is new work.
        const std::int64_t replayed = s.S.empty() ? 0 : static_cast<std::int64_t>(s.S.size()) - 1;
        s.Resuming = !s.S.empty();
        s.Waiting = false;
        AdvanceResumable(replay, cache, opt, s.Work, tEnd, c, s.State);
        c.Evaluations -= replayed + (s.Waiting ? 1 : 0);
      }
    });
    // The particles still waiting, and their sample points (in slot order,
    // the same on every rank).
    std::size_t w = 0;
    x.clear();
    hints.clear();
    pieces.clear();
    for (int i : active)
    {
      if (slots[i].Waiting)
      {
        active[w++] = i;
        x.insert(x.end(), slots[i].PendingX, slots[i].PendingX + 3);
        hints.push_back(slots[i].Work.CellHint);
        pieces.push_back(slots[i].Work.Piece);
      }
      else
      {
        P[ids[i]] = slots[i].Work;
      }
    }
    active.resize(w);
    if (w == 0)
    {
      break;
    }
    if (++rounds % roundsPerProgress == 0)
    {
      progress(static_cast<double>(n - w) / static_cast<double>(n));
    }
    v.resize(3 * w);
    status.resize(w);
    // Each particle keeps its own last cell (this rank's cell ids: a hint
    // for speed that never changes an answer) and the rank that answered it
    // (the same on every rank: it is tried first next time).
    f.SampleMany(w, x.data(), v.data(), status.data(), fcache, hints.data(), pieces.data());
    for (std::size_t k = 0; k < w; ++k)
    {
      ReplaySlot& s = slots[active[k]];
      s.Work.CellHint = hints[k];
      s.Work.Piece = pieces[k];
      s.S.push_back(status[k]);
      s.V.insert(s.V.end(), &v[3 * k], &v[3 * k] + 3);
    }
  }
  for (auto& c : localCounts)
  {
    counters += c;
  }
}

struct EdgeRec
{
  int A, B;   // vertex ids
  int Mid;    // midpoint particle (-1 without refinement)
  int T0, T1; // adjacent front triangles (-1: none)
  bool NonManifold;
};

void ClearOutput(BuilderOutput& out)
{
  out.Points.clear();
  out.PointTime.clear();
  out.PointStep.clear();
  out.PointState.clear();
  out.SeedPoints.clear();
  out.Connectivity.clear();
  out.Connectivity32.clear();
  out.CellStep.clear();
  out.Volume.clear();
  out.Density.clear();
  out.Counters = BuilderCounters();
}

class Impl
{
public:
  Impl(const Field& f, const BuilderOptions& o, BuilderOutput& out, std::string& msg)
    : F(f)
    , Opt(o)
    , Out(out)
    , Msg(msg)
    , Ref(o.Refinement)
  {
    this->Refine = this->Ref.Enabled &&
      (this->Ref.MaximumEdgeLength > 0.0 || this->Ref.MaximumAngle > 0.0);
    this->CosAngle = this->Ref.MaximumAngle > 0.0
      ? std::cos(std::min(180.0, this->Ref.MaximumAngle) * 3.14159265358979323846 / 180.0)
      : -2.0;
    this->MaxLength2 = this->Ref.MaximumEdgeLength > 0.0
      ? this->Ref.MaximumEdgeLength * this->Ref.MaximumEdgeLength * (1.0 + 1e-8) // round-off slack
      : HUGE_VAL;
    this->IOpt = o.Integrator;
    this->IOpt.LayerTime = o.TimeStep;
    this->Cache = f.NewCache();
  }

  Builder::Result Run(const SeedSurface& seed, const Builder::ProgressFunction& progress);

  /// The caller's progress function (may be empty) and the part of the run
  /// the advection in progress stands for.
  Builder::ProgressFunction Progress;
  double ProgressFrom = 0.0;
  double ProgressTo = 0.0;

private:
  // ---- particles
  int NewParticle(const double x[3], double t, const double seed[3])
  {
    int id;
    if (!this->FreeParticles.empty())
    {
      id = this->FreeParticles.back();
      this->FreeParticles.pop_back();
    }
    else
    {
      id = static_cast<int>(this->P.size());
      this->P.emplace_back();
      this->PSeed.emplace_back();
      this->PAlive.push_back(0);
      if (this->Opt.ComputeDensity)
      {
        this->PImg1.emplace_back();
        this->PHasImg1.push_back(0);
      }
    }
    Particle& p = this->P[id];
    p = Particle();
    for (int i = 0; i < 3; ++i)
    {
      p.X[i] = x[i];
      this->PSeed[id][i] = seed[i];
    }
    p.T = t;
    this->PAlive[id] = 1;
    if (this->Opt.ComputeDensity)
    {
      this->PHasImg1[id] = 0;
    }
    return id;
  }

  void FreeParticle(int id)
  {
    this->PAlive[id] = 0;
    this->FreeParticles.push_back(id);
  }

  const double* X(int vertex) const { return this->P[this->VParticle[vertex]].X; }

  void AdvectParticles(const std::vector<int>& ids, double tEnd)
  {
    if (ids.empty())
    {
      return;
    }
    this->AdvectList(this->P, ids, tEnd);
  }

  /// Advance particles[ids] to tEnd: threaded, or in lockstep rounds when the
  /// field is collective (a parallel run). Threaded, the work goes in rounds
  /// of at most RoundParticles particles and RoundSubSteps sub-steps each,
  /// with progress (and abort) between rounds: the arithmetic of every
  /// particle is the same as in one go.
  void AdvectList(std::vector<Particle>& particles, const std::vector<int>& ids, double tEnd)
  {
    const std::size_t n = ids.size();
    if (this->F.IsCollective())
    {
      AdvanceCollective(this->F, *this->Cache, this->IOpt, particles, ids, tEnd,
        this->Out.Counters.Integration,
        [this](double done) { this->CheckProgress(done); });
      return;
    }
    std::vector<InFlight> waiting; // yielded particles, in id-list order
    std::size_t next = 0;          // the first particle not started yet
    std::vector<InFlight> round;
    while (next < n || !waiting.empty())
    {
      round.clear();
      const std::size_t resumed = std::min(waiting.size(), RoundParticles);
      round.insert(round.end(), waiting.begin(), waiting.begin() + resumed);
      waiting.erase(waiting.begin(), waiting.begin() + resumed);
      while (round.size() < RoundParticles && next < n)
      {
        round.push_back({ next, AdvanceState(), particles[ids[next]].T });
        ++next;
      }
      AdvectFunctor fn(this->F, this->IOpt, particles, ids, round, tEnd);
      vtkSMPTools::For(0, static_cast<vtkIdType>(round.size()), fn);
      this->Out.Counters.Integration += fn.Total;
      waiting.insert(waiting.end(), fn.Next.begin(), fn.Next.end());
      // Done: the particles at tEnd, and the time made by those on the way.
      double done = static_cast<double>(next - waiting.size());
      for (const InFlight& w : waiting)
      {
        const double span = tEnd - w.T0;
        done += span > 0.0 ? (particles[ids[w.Index]].T - w.T0) / span : 0.0;
      }
      this->CheckProgress(n > 0 ? done / static_cast<double>(n) : 1.0);
    }
  }

  /// Report progress inside the current part of a layer (done: the fraction
  /// of its particles at their end time); throws AbortSignal when the caller
  /// asks to abort.
  void CheckProgress(double done)
  {
    if (!this->Progress)
    {
      return;
    }
    const double f = this->ProgressFrom + (this->ProgressTo - this->ProgressFrom) * done;
    if (!this->Progress(std::min(1.0, std::max(0.0, f))))
    {
      throw AbortSignal();
    }
  }

  /// The part of the whole run that the advection calls to come stand for.
  void SetProgressRange(double from, double to)
  {
    this->ProgressFrom = from;
    this->ProgressTo = to;
  }

  /// Velocity at the particles of vertices [first, last), sampled at once
  /// (one exchange in a parallel run), counted; their statuses.
  std::vector<SampleStatus> SampleVertices(int first, int last)
  {
    const std::size_t n = static_cast<std::size_t>(std::max(0, last - first));
    std::vector<double> xs(3 * n), vs(3 * n);
    std::vector<SampleStatus> ss(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      std::copy(this->X(first + static_cast<int>(i)), this->X(first + static_cast<int>(i)) + 3,
        &xs[3 * i]);
    }
    this->F.SampleMany(n, xs.data(), vs.data(), ss.data(), *this->Cache);
    for (std::size_t i = 0; i < n; ++i)
    {
      Particle& p = this->P[this->VParticle[first + static_cast<int>(i)]];
      std::copy(&vs[3 * i], &vs[3 * i] + 3, p.V);
    }
    this->Out.Counters.Integration.Evaluations += static_cast<std::int64_t>(n);
    return ss;
  }

  /// Positions at t = dt of the pre-images of particles lacking one.
  void ComputeImages(const std::vector<int>& ids)
  {
    std::vector<int> tmp;
    for (int id : ids)
    {
      if (!this->PHasImg1[id])
      {
        tmp.push_back(id);
      }
    }
    if (tmp.empty())
    {
      return;
    }
    // Integrate copies started on S0, then store their positions.
    std::vector<Particle> copies(tmp.size());
    std::vector<int> idx(tmp.size());
    for (std::size_t i = 0; i < tmp.size(); ++i)
    {
      Particle q;
      for (int k = 0; k < 3; ++k)
      {
        q.X[k] = this->PSeed[tmp[i]][k];
      }
      q.T = 0.0;
      copies[i] = q;
      idx[i] = static_cast<int>(i);
    }
    this->AdvectList(copies, idx, this->Opt.TimeStep);
    for (std::size_t i = 0; i < tmp.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->PImg1[tmp[i]][k] = copies[i].X[k];
      }
      this->PHasImg1[tmp[i]] = 1;
    }
  }

  // ---- output
  Id EmitPoint(int particle, int step)
  {
    const Particle& p = this->P[particle];
    double* x = this->Out.Points.grow(3);
    x[0] = p.X[0];
    x[1] = p.X[1];
    x[2] = p.X[2];
    this->Out.PointTime.push_back(p.T);
    this->Out.PointStep.push_back(step);
    this->Out.PointState.push_back(static_cast<unsigned char>(p.State));
    if (this->Opt.ComputeSeedPoints)
    {
      double* s = this->Out.SeedPoints.grow(3);
      for (int k = 0; k < 3; ++k)
      {
        s[k] = this->PSeed[particle][k];
      }
    }
    if (this->Opt.ComputeDensity)
    {
      this->OutParticle.push_back(particle);
    }
    return static_cast<Id>(this->Out.PointTime.size()) - 1;
  }

  bool SetupSeed(const SeedSurface& seed);
  void BuildEdges(double tNow, std::vector<int>* readvect);
  std::vector<int> ChooseSplits(int step);
  void Split(const std::vector<int>& splits, int step, bool withTets);
  void BuildPrisms(const std::vector<Id>& bottom);
  void FinishLayer(int step);

  const Field& F;
  const BuilderOptions& Opt;
  BuilderOutput& Out;
  std::string& Msg;
  const RefinementOptions& Ref;
  IntegratorOptions IOpt;
  std::unique_ptr<FieldCache> Cache;
  bool Refine;
  double CosAngle;
  double MaxLength2;
  /// Longest seed edge, squared, and the squared length below which geometry
  /// is collapsed (a sink): 1e-9 seed edge, or 10x the DOPRI5 absolute
  /// tolerance (positions below it are integration noise) but at most 1e-3
  /// seed edge. Such edges are not split, such tetrahedra are dropped.
  double SeedEdge2 = 0.0;
  double Collapsed2 = 0.0;
  bool CapWarned = false;

  std::vector<Particle> P;
  std::vector<Vec3> PSeed;
  std::vector<Vec3> PImg1;
  std::vector<char> PHasImg1;
  std::vector<char> PAlive;
  std::vector<int> FreeParticles;

  std::vector<int> VParticle; // vertex id -> particle
  std::vector<Id> VOut;       // vertex id -> current output point
  std::vector<char> VDone;    // vertex stopped and its last point is out
  int FirstNewVertex = 0;
  std::vector<std::array<int, 2>> NewParents; // endpoints of the edge a new vertex split

  std::vector<Tri> Front;
  std::vector<EdgeRec> Edges;
  std::unordered_map<std::uint64_t, int> EdgeMap;

  // Per step: children of each front triangle and tets of each prism, as
  // singly linked lists into flat arrays.
  std::vector<Tri> CT;
  std::vector<int> CTNext, TriHead;
  std::vector<Tet> LT;
  std::vector<int> LTNext, PrismHead;
  std::vector<char> TriDead;

  std::vector<int> OutParticle; // output point -> particle (density only)

  // Per-layer scratch of FinishLayer.
  std::vector<double> TetVolume6, TetDensity;
  std::vector<unsigned char> TetFlag;
};

bool Impl::SetupSeed(const SeedSurface& seed)
{
  const Id nPts = static_cast<Id>(seed.Points.size() / 3);
  const std::size_t nTris = seed.Triangles.size() / 3;
  std::vector<int> vertexOf(static_cast<std::size_t>(nPts), -1);
  std::vector<std::array<Id, 3>> tris;
  tris.reserve(nTris);
  for (std::size_t t = 0; t < nTris; ++t)
  {
    const Id* ids = &seed.Triangles[3 * t];
    bool ok = true;
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= nPts)
      {
        std::ostringstream s;
        s << "seed triangle " << t << " refers to point " << ids[k] << " of " << nPts;
        this->Msg = s.str();
        return false;
      }
      const double* x = &seed.Points[3 * ids[k]];
      ok = ok && std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    }
    if (ok)
    {
      const double* a = &seed.Points[3 * ids[0]];
      const double* b = &seed.Points[3 * ids[1]];
      const double* c = &seed.Points[3 * ids[2]];
      const double l2 = std::max({ Dist2(a, b), Dist2(b, c), Dist2(c, a) });
      this->SeedEdge2 = std::max(this->SeedEdge2, l2);
      ok = ids[0] != ids[1] && ids[1] != ids[2] && ids[2] != ids[0] && l2 > 0.0 &&
        !Degenerate(a, b, c);
    }
    if (!ok)
    {
      ++this->Out.Counters.DegenerateSeedTriangles;
      continue;
    }
    tris.push_back({ ids[0], ids[1], ids[2] });
    for (int k = 0; k < 3; ++k)
    {
      vertexOf[ids[k]] = 0;
    }
  }
  if (tris.empty())
  {
    this->Msg = "the seed has no non-degenerate polygon";
    return false;
  }
  // Vertex ids follow point ids: a deterministic global order.
  int nv = 0;
  for (Id i = 0; i < nPts; ++i)
  {
    if (vertexOf[i] == 0)
    {
      vertexOf[i] = nv++;
      const double* x = &seed.Points[3 * i];
      this->VParticle.push_back(this->NewParticle(x, 0.0, x));
    }
  }
  // Velocity at every seed vertex; those outside the field stop right away.
  std::int64_t inside = 0;
  const std::vector<SampleStatus> vertexStatus = this->SampleVertices(0, nv);
  for (int v = 0; v < nv; ++v)
  {
    Particle& p = this->P[this->VParticle[v]];
    const SampleStatus s = vertexStatus[v];
    if (s == SampleStatus::Ok)
    {
      p.HasV = true;
      ++inside;
    }
    else
    {
      p.State = s == SampleStatus::Outside ? ParticleState::LeftDomain
                                           : ParticleState::InvalidVelocity;
      ++this->Out.Counters.SeedVerticesOutside;
    }
  }
  if (inside == 0)
  {
    this->Msg = "the seed lies entirely outside the field (or where its velocity is not finite)";
    return false;
  }
  // Orient each triangle so that its normal points along the flow (the
  // velocity at its centroid, all sampled at once).
  const std::size_t ntri = tris.size();
  std::vector<double> xs(3 * ntri), vs(3 * ntri);
  std::vector<SampleStatus> ss(ntri);
  for (std::size_t i = 0; i < ntri; ++i)
  {
    const auto& t = tris[i];
    for (int k = 0; k < 3; ++k)
    {
      xs[3 * i + k] = (this->X(vertexOf[t[0]])[k] + this->X(vertexOf[t[1]])[k] +
                        this->X(vertexOf[t[2]])[k]) /
        3.0;
    }
  }
  this->F.SampleMany(ntri, xs.data(), vs.data(), ss.data(), *this->Cache);
  for (std::size_t i = 0; i < ntri; ++i)
  {
    const auto& t = tris[i];
    Tri tri = { vertexOf[t[0]], vertexOf[t[1]], vertexOf[t[2]] };
    const double* a = this->X(tri[0]);
    const double* b = this->X(tri[1]);
    const double* c = this->X(tri[2]);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3];
    Cross(u, w, n);
    double vel[3] = { vs[3 * i], vs[3 * i + 1], vs[3 * i + 2] };
    ++this->Out.Counters.Integration.Evaluations;
    if (ss[i] != SampleStatus::Ok)
    {
      vel[0] = vel[1] = vel[2] = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const Particle& p = this->P[this->VParticle[tri[k]]];
        if (p.HasV)
        {
          for (int j = 0; j < 3; ++j)
          {
            vel[j] += p.V[j];
          }
        }
      }
    }
    // The sign of n . v, scaled so that neither product overflows nor
    // underflows (|v| from 1e-300 to 1e300).
    const double vm = std::max({ std::abs(vel[0]), std::abs(vel[1]), std::abs(vel[2]) });
    const double nm = std::max({ std::abs(n[0]), std::abs(n[1]), std::abs(n[2]) });
    const double dot = vm > 0.0 && nm > 0.0 && std::isfinite(vm) && std::isfinite(nm)
      ? (n[0] / nm) * (vel[0] / vm) + (n[1] / nm) * (vel[1] / vm) + (n[2] / nm) * (vel[2] / vm)
      : n[0] * vel[0] + n[1] * vel[1] + n[2] * vel[2];
    if (dot < 0.0)
    {
      std::swap(tri[1], tri[2]);
    }
    this->Front.push_back(tri);
  }
  return true;
}

void Impl::BuildEdges(double tNow, std::vector<int>* readvect)
{
  std::vector<EdgeRec> edges;
  std::unordered_map<std::uint64_t, int> map;
  edges.reserve(this->Front.size() * 3 / 2 + 16);
  map.reserve(this->Front.size() * 2 + 16);
  for (int t = 0; t < static_cast<int>(this->Front.size()); ++t)
  {
    const Tri& tri = this->Front[t];
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      auto ins = map.emplace(EdgeKey(a, b), static_cast<int>(edges.size()));
      if (ins.second)
      {
        edges.push_back({ std::min(a, b), std::max(a, b), -1, t, -1, false });
      }
      else
      {
        EdgeRec& e = edges[ins.first->second];
        if (e.T1 < 0)
        {
          e.T1 = t;
        }
        else
        {
          e.NonManifold = true;
        }
      }
    }
  }
  // Carry midpoints of edges that survive; free those of edges that vanished
  // (split edges handed theirs to the new vertex already: Mid == -1).
  for (auto& old : this->Edges)
  {
    if (old.Mid < 0)
    {
      continue;
    }
    auto it = map.find(EdgeKey(old.A, old.B));
    if (it != map.end())
    {
      edges[it->second].Mid = old.Mid;
    }
    else
    {
      this->FreeParticle(old.Mid);
    }
  }
  // New edges: a midpoint particle, estimated or re-advected.
  for (auto& e : edges)
  {
    if (e.Mid >= 0)
    {
      continue;
    }
    const int pa = this->VParticle[e.A], pb = this->VParticle[e.B];
    double seed[3], x[3];
    for (int k = 0; k < 3; ++k)
    {
      seed[k] = 0.5 * (this->PSeed[pa][k] + this->PSeed[pb][k]);
    }
    if (readvect)
    {
      e.Mid = this->NewParticle(seed, 0.0, seed);
      readvect->push_back(e.Mid);
      continue;
    }
    // Is this edge half of an edge split at this step? Then a parabola
    // through A, D (the new vertex) and B; otherwise a straight midpoint.
    int m = -1, other = -1, far = -1;
    for (int side = 0; side < 2 && m < 0; ++side)
    {
      const int cand = side ? e.B : e.A, end = side ? e.A : e.B;
      if (cand >= this->FirstNewVertex &&
        cand - this->FirstNewVertex < static_cast<int>(this->NewParents.size()))
      {
        const auto& par = this->NewParents[cand - this->FirstNewVertex];
        if (par[0] == end || par[1] == end)
        {
          m = cand;
          other = end;
          far = par[0] == end ? par[1] : par[0];
        }
      }
    }
    if (m >= 0)
    {
      const double* A = this->X(other);
      const double* D = this->X(m);
      const double* B = this->X(far);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = 0.375 * A[k] + 0.75 * D[k] - 0.125 * B[k];
      }
    }
    else
    {
      const double* A = this->X(e.A);
      const double* B = this->X(e.B);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = 0.5 * (A[k] + B[k]);
      }
    }
    e.Mid = this->NewParticle(x, tNow, seed);
  }
  this->Edges.swap(edges);
  this->EdgeMap.swap(map);
}

std::vector<int> Impl::ChooseSplits(int step)
{
  std::vector<int> splits;
  for (int e = 0; e < static_cast<int>(this->Edges.size()); ++e)
  {
    const EdgeRec& r = this->Edges[e];
    if (r.NonManifold || r.Mid < 0)
    {
      continue;
    }
    const Particle& a = this->P[this->VParticle[r.A]];
    const Particle& b = this->P[this->VParticle[r.B]];
    const Particle& d = this->P[r.Mid];
    if (a.State != ParticleState::Active || b.State != ParticleState::Active ||
      d.State != ParticleState::Active)
    {
      continue;
    }
    const double ab2 = Dist2(a.X, b.X);
    if (ab2 < this->Collapsed2)
    {
      continue;
    }
    bool split = ab2 > this->MaxLength2;
    if (!split && this->CosAngle > -1.5)
    {
      const double u[3] = { d.X[0] - a.X[0], d.X[1] - a.X[1], d.X[2] - a.X[2] };
      const double w[3] = { b.X[0] - d.X[0], b.X[1] - d.X[1], b.X[2] - d.X[2] };
      const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      if (nu > 0.0 && nw > 0.0)
      {
        split = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) < this->CosAngle * nu * nw;
      }
    }
    if (split)
    {
      splits.push_back(e);
    }
  }
  // Longest first (ties by vertex ids): one order for every cell.
  std::vector<double> len(this->Edges.size(), 0.0);
  for (int e : splits)
  {
    len[e] = Dist2(this->X(this->Edges[e].A), this->X(this->Edges[e].B));
  }
  std::sort(splits.begin(), splits.end(), [&](int i, int j) {
    if (len[i] != len[j])
    {
      return len[i] > len[j];
    }
    return EdgeKey(this->Edges[i].A, this->Edges[i].B) < EdgeKey(this->Edges[j].A, this->Edges[j].B);
  });
  const std::int64_t room = std::max<std::int64_t>(0,
    this->Ref.MaximumNumberOfVertices - static_cast<std::int64_t>(this->VParticle.size()));
  if (static_cast<std::int64_t>(splits.size()) > room)
  {
    this->Out.Counters.SplitsRefusedByCap += static_cast<std::int64_t>(splits.size()) - room;
    if (this->Out.Counters.CapReachedAtStep < 0)
    {
      this->Out.Counters.CapReachedAtStep = step;
    }
    splits.resize(static_cast<std::size_t>(room));
  }
  return splits;
}

void Impl::Split(const std::vector<int>& splits, int step, bool withTets)
{
  this->FirstNewVertex = static_cast<int>(this->VParticle.size());
  this->NewParents.clear();
  for (int e : splits)
  {
    EdgeRec& r = this->Edges[e];
    const int vm = static_cast<int>(this->VParticle.size());
    const int mid = r.Mid;
    r.Mid = -1; // the particle now belongs to the vertex
    this->VParticle.push_back(mid);
    this->VOut.push_back(withTets ? this->EmitPoint(mid, step) : -1);
    this->VDone.push_back(0);
    this->NewParents.push_back({ r.A, r.B });
    ++this->Out.Counters.Splits;
    const Id oa = withTets ? this->VOut[r.A] : -1;
    const Id ob = withTets ? this->VOut[r.B] : -1;
    const Id om = withTets ? this->VOut[vm] : -1;
    for (int t : { r.T0, r.T1 })
    {
      if (t < 0)
      {
        continue;
      }
      for (int c = this->TriHead[t]; c >= 0; c = this->CTNext[c])
      {
        Tri& tri = this->CT[c];
        int i = -1;
        for (int k = 0; k < 3; ++k)
        {
          const int x = tri[k], y = tri[(k + 1) % 3];
          if ((x == r.A && y == r.B) || (x == r.B && y == r.A))
          {
            i = k;
          }
        }
        if (i < 0)
        {
          continue;
        }
        // (p0, p1, p2) with the edge p0-p1 -> (p0, m, p2) and (m, p1, p2).
        const int p0 = tri[i], p1 = tri[(i + 1) % 3], p2 = tri[(i + 2) % 3];
        tri = { p0, vm, p2 };
        this->CT.push_back({ vm, p1, p2 });
        this->CTNext.push_back(this->CTNext[c]);
        this->CTNext[c] = static_cast<int>(this->CT.size()) - 1;
        c = this->CTNext[c]; // skip the child just added
      }
      if (!withTets)
      {
        continue;
      }
      for (int k = this->PrismHead[t]; k >= 0; k = this->LTNext[k])
      {
        Tet& tet = this->LT[k];
        int ia = -1, ib = -1;
        for (int j = 0; j < 4; ++j)
        {
          ia = tet[j] == oa ? j : ia;
          ib = tet[j] == ob ? j : ib;
        }
        if (ia < 0 || ib < 0)
        {
          continue;
        }
        Tet other = tet;
        tet[ib] = om;
        other[ia] = om;
        this->LT.push_back(other);
        this->LTNext.push_back(this->LTNext[k]);
        this->LTNext[k] = static_cast<int>(this->LT.size()) - 1;
        k = this->LTNext[k];
      }
    }
  }
}

void Impl::BuildPrisms(const std::vector<Id>& bottom)
{
  const int nt = static_cast<int>(this->Front.size());
  this->CT.assign(this->Front.begin(), this->Front.end());
  this->CTNext.assign(nt, -1);
  this->TriHead.resize(nt);
  this->PrismHead.resize(nt);
  this->TriDead.resize(nt);
  // Three slots per prism, chained 3t -> 3t+1 -> 3t+2; bisection appends.
  this->LT.resize(3 * static_cast<std::size_t>(nt));
  this->LTNext.resize(3 * static_cast<std::size_t>(nt));
  vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType ti = begin; ti < end; ++ti)
    {
      const int t = static_cast<int>(ti);
      this->TriHead[t] = t;
      this->CTNext[t] = -1;
      const Tri& tri = this->Front[t];
      Tet* tets = &this->LT[3 * t];
      int* next = &this->LTNext[3 * t];
      this->PrismHead[t] = 3 * t;
      next[0] = 3 * t + 1;
      next[1] = 3 * t + 2;
      next[2] = -1;
      if (bottom[tri[0]] == this->VOut[tri[0]] && bottom[tri[1]] == this->VOut[tri[1]] &&
        bottom[tri[2]] == this->VOut[tri[2]])
      {
        // All three stopped before this layer: nothing moves any more.
        this->TriDead[t] = 1;
        this->PrismHead[t] = -1;
        for (int k = 0; k < 3; ++k)
        {
          tets[k] = { -1, -1, -1, -1 };
        }
        continue;
      }
      this->TriDead[t] = 0;
      // Sort by vertex id: p < q < r; even permutations keep the orientation.
      int s[3] = { tri[0], tri[1], tri[2] };
      std::sort(s, s + 3);
      const bool even = (s[0] == tri[0] && s[1] == tri[1]) ||
        (s[0] == tri[1] && s[1] == tri[2]) || (s[0] == tri[2] && s[1] == tri[0]);
      const Id bp = bottom[s[0]], bq = bottom[s[1]], br = bottom[s[2]];
      const Id tp = this->VOut[s[0]], tq = this->VOut[s[1]], tr = this->VOut[s[2]];
      tets[0] = { bp, bq, br, tp };
      tets[1] = { bq, br, tp, tq };
      tets[2] = { br, tp, tq, tr };
      if (!even)
      {
        for (int k = 0; k < 3; ++k)
        {
          std::swap(tets[k][0], tets[k][1]);
        }
      }
    }
  });
}

void Impl::FinishLayer(int step)
{
  // Geometry of every tet in parallel, then a serial append of those kept.
  const double tol = this->Opt.DegenerateVolumeTolerance;
  const double* pts = this->Out.Points.data();
  const std::size_t n = this->LT.size();
  this->TetVolume6.resize(n);
  this->TetDensity.resize(this->Opt.ComputeDensity ? n : 0);
  this->TetFlag.resize(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const Tet& tet = this->LT[i];
      if (tet[0] < 0)
      {
        this->TetFlag[i] = 0; // slot of a dead prism
        continue;
      }
      if (tet[0] == tet[1] || tet[0] == tet[2] || tet[0] == tet[3] || tet[1] == tet[2] ||
        tet[1] == tet[3] || tet[2] == tet[3])
      {
        this->TetFlag[i] = 1; // collapsed on a stopped vertex
        continue;
      }
      const double* p[4] = { pts + 3 * tet[0], pts + 3 * tet[1], pts + 3 * tet[2],
        pts + 3 * tet[3] };
      double l2 = 0.0;
      for (int a = 0; a < 4; ++a)
      {
        for (int b = a + 1; b < 4; ++b)
        {
          l2 = std::max(l2, Dist2(p[a], p[b]));
        }
      }
      const double v6 = Volume6(p[0], p[1], p[2], p[3]);
      if (!(std::abs(v6) > tol * l2 * std::sqrt(l2)) || l2 < this->Collapsed2)
      {
        this->TetFlag[i] = 1;
        continue;
      }
      this->TetFlag[i] = v6 < 0.0 ? 3 : 2;
      this->TetVolume6[i] = v6;
      if (this->Opt.ComputeDensity)
      {
        // Pre-image in the first layer: bottom points map to their seed on
        // S0, top points to the image of that seed at t = dt.
        const double* q[4];
        for (int k = 0; k < 4; ++k)
        {
          const int part = this->OutParticle[tet[k]];
          q[k] = this->Out.PointStep[tet[k]] > step ? this->PImg1[part].data()
                                                     : this->PSeed[part].data();
        }
        const double d = std::abs(Volume6(q[0], q[1], q[2], q[3]) / v6);
        this->TetDensity[i] = std::isfinite(d) ? d : 0.0;
      }
    }
  });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    kept += this->TetFlag[i] >= 2;
    this->Out.Counters.DroppedTets += this->TetFlag[i] == 1;
    this->Out.Counters.InvertedTets += this->TetFlag[i] == 3;
  }
  if (this->Opt.Use32BitIds && this->Out.GetNumberOfPoints() > 0x7fffffff)
  {
    throw std::overflow_error("more than 2^31 points with 32-bit ids");
  }
  Id* c = this->Opt.Use32BitIds ? nullptr : this->Out.Connectivity.grow(4 * kept);
  std::int32_t* c32 = this->Opt.Use32BitIds ? this->Out.Connectivity32.grow(4 * kept) : nullptr;
  int* cs = this->Out.CellStep.grow(kept);
  double* vol = this->Opt.ComputeVolume ? this->Out.Volume.grow(kept) : nullptr;
  double* den = this->Opt.ComputeDensity ? this->Out.Density.grow(kept) : nullptr;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (this->TetFlag[i] < 2)
    {
      continue;
    }
    const Tet& tet = this->LT[i];
    if (c32)
    {
      c32[0] = static_cast<std::int32_t>(tet[0]);
      c32[1] = static_cast<std::int32_t>(tet[1]);
      c32[2] = static_cast<std::int32_t>(tet[2]);
      c32[3] = static_cast<std::int32_t>(tet[3]);
      c32 += 4;
    }
    else
    {
      c[0] = tet[0];
      c[1] = tet[1];
      c[2] = tet[2];
      c[3] = tet[3];
      c += 4;
    }
    *cs++ = step;
    if (vol)
    {
      *vol++ = std::abs(this->TetVolume6[i]) / 6.0;
    }
    if (den)
    {
      *den++ = this->TetDensity[i];
    }
  }
}

Builder::Result Impl::Run(const SeedSurface& seed, const Builder::ProgressFunction& progress)
{
  const double dt = this->Opt.TimeStep;
  const int nSteps = this->Opt.NumberOfSteps;
  if (!(dt > 0.0) || !std::isfinite(dt))
  {
    this->Msg = "TimeStep must be positive and finite";
    return Builder::Failure;
  }
  if (nSteps < 1)
  {
    this->Msg = "NumberOfSteps must be at least 1";
    return Builder::Failure;
  }
  if (!this->SetupSeed(seed))
  {
    return Builder::Failure;
  }
  {
    const double noise = this->IOpt.Method == IntegratorOptions::DOPRI5
      ? 10.0 * this->IOpt.AbsoluteTolerance
      : 0.0;
    // The noise scale counts only up to 1e-3 of the seed's edge: a loose
    // tolerance must not drop a flow volume that is merely small.
    this->Collapsed2 = std::max(1e-18 * this->SeedEdge2, std::min(noise * noise, 1e-6 * this->SeedEdge2));
  }

  this->FirstNewVertex = static_cast<int>(this->VParticle.size());

  // Refine S0 itself to the length limit (it is its own pre-image, so
  // midpoints are exact).
  if (this->Refine && this->Ref.MaximumEdgeLength > 0.0)
  {
    for (int pass = 0; pass < 64; ++pass)
    {
      this->BuildEdges(0.0, nullptr); // midpoints at the exact edge midpoints
      // Only the length test applies on the flat seed.
      std::vector<int> splits = this->ChooseSplits(0);
      splits.erase(std::remove_if(splits.begin(), splits.end(),
                     [&](int e) {
                       return Dist2(this->X(this->Edges[e].A), this->X(this->Edges[e].B)) <=
                         this->MaxLength2;
                     }),
        splits.end());
      if (splits.empty())
      {
        break;
      }
      const int nt = static_cast<int>(this->Front.size());
      this->CT.assign(this->Front.begin(), this->Front.end());
      this->CTNext.assign(nt, -1);
      this->TriHead.resize(nt);
      for (int t = 0; t < nt; ++t)
      {
        this->TriHead[t] = t;
      }
      this->Split(splits, 0, false);
      this->Front.assign(this->CT.begin(), this->CT.end());
      const int first = this->FirstNewVertex;
      const std::vector<SampleStatus> ss =
        this->SampleVertices(first, static_cast<int>(this->VParticle.size()));
      for (int v = first; v < static_cast<int>(this->VParticle.size()); ++v)
      {
        Particle& p = this->P[this->VParticle[v]];
        const SampleStatus s = ss[v - first];
        p.HasV = s == SampleStatus::Ok;
        if (!p.HasV)
        {
          p.State = s == SampleStatus::Outside ? ParticleState::LeftDomain
                                               : ParticleState::InvalidVelocity;
        }
      }
    }
    for (auto& e : this->Edges)
    {
      if (e.Mid >= 0)
      {
        this->FreeParticle(e.Mid);
      }
    }
    this->Edges.clear();
    this->EdgeMap.clear();
    this->FirstNewVertex = static_cast<int>(this->VParticle.size());
  }
  if (this->Refine)
  {
    this->FirstNewVertex = static_cast<int>(this->VParticle.size());
    this->BuildEdges(0.0, nullptr); // exact midpoints on S0
  }

  // S0.
  const int nv0 = static_cast<int>(this->VParticle.size());
  this->VOut.resize(nv0);
  this->VDone.resize(nv0);
  for (int v = 0; v < nv0; ++v)
  {
    this->VOut[v] = this->EmitPoint(this->VParticle[v], 0);
    this->VDone[v] = this->P[this->VParticle[v]].State != ParticleState::Active;
  }

  // Without refinement the sizes are known; with it they are a lower bound.
  {
    const std::size_t nt = this->Front.size(), nv = this->VParticle.size();
    const std::size_t tets = 3 * nt * static_cast<std::size_t>(nSteps);
    const std::size_t pts = nv * static_cast<std::size_t>(nSteps + 1);
    this->Out.Points.reserve(3 * pts);
    this->Out.PointTime.reserve(pts);
    this->Out.PointStep.reserve(pts);
    this->Out.PointState.reserve(pts);
    if (this->Opt.Use32BitIds)
    {
      this->Out.Connectivity32.reserve(4 * tets);
    }
    else
    {
      this->Out.Connectivity.reserve(4 * tets);
    }
    this->Out.CellStep.reserve(tets);
    if (this->Opt.ComputeVolume)
    {
      this->Out.Volume.reserve(tets);
    }
    if (this->Opt.ComputeDensity)
    {
      this->Out.Density.reserve(tets);
      this->OutParticle.reserve(pts);
    }
    if (this->Opt.ComputeSeedPoints)
    {
      this->Out.SeedPoints.reserve(3 * pts);
    }
  }
  std::vector<Id> bottom;
  std::vector<int> active;
  std::vector<int> readvect;
  for (int n = 0; n < nSteps; ++n)
  {
    const double tNext = (n + 1) * dt;
    bottom = this->VOut;

    // 1. Advect every live particle (vertices and midpoints) to t_n+1.
    active.clear();
    for (int i = 0; i < static_cast<int>(this->P.size()); ++i)
    {
      if (this->PAlive[i] && this->P[i].State == ParticleState::Active)
      {
        active.push_back(i);
      }
    }
    this->SetProgressRange(static_cast<double>(n) / nSteps, (n + 0.9) / nSteps);
    this->AdvectParticles(active, tNext);
    this->SetProgressRange((n + 0.9) / nSteps, (n + 1.0) / nSteps);
    if (n == 0 && this->Opt.ComputeDensity)
    {
      for (int i = 0; i < static_cast<int>(this->P.size()); ++i)
      {
        if (this->PAlive[i])
        {
          for (int k = 0; k < 3; ++k)
          {
            this->PImg1[i][k] = this->P[i].X[k];
          }
          this->PHasImg1[i] = 1;
        }
      }
    }

    // 2. Points of S_n+1: moving vertices and those that stopped in this layer.
    for (int v = 0; v < static_cast<int>(this->VParticle.size()); ++v)
    {
      if (this->VDone[v])
      {
        continue;
      }
      const int part = this->VParticle[v];
      const Particle& p = this->P[part];
      if (p.State != ParticleState::Active)
      {
        const double* last = &this->Out.Points[3 * this->VOut[v]];
        if (p.X[0] == last[0] && p.X[1] == last[1] && p.X[2] == last[2])
        {
          // It stopped without moving: its last point is where the front ends.
          this->Out.PointState[this->VOut[v]] = static_cast<unsigned char>(p.State);
          this->VDone[v] = 1;
          continue;
        }
      }
      this->VOut[v] = this->EmitPoint(part, n + 1);
      this->VDone[v] = p.State != ParticleState::Active;
    }

    // 3. Prisms of layer n, three tets each.
    this->BuildPrisms(bottom);

    // 4. Refinement on S_n+1, bisecting layer n to stay conforming.
    std::vector<int> splits;
    if (this->Refine)
    {
      splits = this->ChooseSplits(n + 1);
      this->Split(splits, n + 1, true);
      if (this->Opt.ComputeDensity)
      {
        std::vector<int> fresh;
        for (int v = this->FirstNewVertex; v < static_cast<int>(this->VParticle.size()); ++v)
        {
          fresh.push_back(this->VParticle[v]);
        }
        this->ComputeImages(fresh);
      }
    }
    else
    {
      this->FirstNewVertex = static_cast<int>(this->VParticle.size());
      this->NewParents.clear();
    }

    // 5. Emit layer n.
    this->FinishLayer(n);

    // 6. The next front: children of the triangles that still move.
    bool dead = false;
    std::vector<Tri> front;
    front.reserve(this->CT.size());
    for (int t = 0; t < static_cast<int>(this->Front.size()); ++t)
    {
      if (this->TriDead[t])
      {
        dead = true;
        continue;
      }
      for (int c = this->TriHead[t]; c >= 0; c = this->CTNext[c])
      {
        front.push_back(this->CT[c]);
      }
    }
    this->Front.swap(front);
    if (this->Refine && (dead || !splits.empty()))
    {
      readvect.clear();
      const bool exact = this->Ref.Midpoints == RefinementOptions::Readvect;
      this->BuildEdges(tNext, exact ? &readvect : nullptr);
      if (exact && !readvect.empty())
      {
        if (this->Opt.ComputeDensity)
        {
          this->AdvectParticles(readvect, dt);
          for (int i : readvect)
          {
            for (int k = 0; k < 3; ++k)
            {
              this->PImg1[i][k] = this->P[i].X[k];
            }
            this->PHasImg1[i] = 1;
          }
        }
        this->AdvectParticles(readvect, tNext);
      }
    }

    if (progress && !progress(static_cast<double>(n + 1) / nSteps))
    {
      return Builder::Aborted;
    }
    if (this->Front.empty())
    {
      break; // everything stopped
    }
  }

  // Why vertices stopped.
  for (int part : this->VParticle)
  {
    switch (this->P[part].State)
    {
      case ParticleState::LeftDomain:
        ++this->Out.Counters.VerticesLeftDomain;
        break;
      case ParticleState::InvalidVelocity:
        ++this->Out.Counters.VerticesInvalidVelocity;
        break;
      case ParticleState::Stalled:
        ++this->Out.Counters.VerticesStalled;
        break;
      default:
        break;
    }
  }
  std::ostringstream w;
  if (this->Out.Counters.CapReachedAtStep >= 0)
  {
    w << "the vertex cap (" << this->Ref.MaximumNumberOfVertices << ") was reached at step "
      << this->Out.Counters.CapReachedAtStep << "; " << this->Out.Counters.SplitsRefusedByCap
      << " edge splits were refused\n";
  }
  if (this->Out.Counters.VerticesStalled > 0)
  {
    w << this->Out.Counters.VerticesStalled
      << " vertices stopped: the sub-step cap per layer was reached\n";
  }
  if (this->Out.Counters.Integration.StabilityLimited > 0)
  {
    w << this->Out.Counters.Integration.StabilityLimited
      << " RK4 sub-steps were beyond the stability limit of the field (stiff): the step was "
         "shortened; DOPRI5 or a smaller time step is cheaper\n";
  }
  if (this->Out.Counters.Integration.ForcedMinimum > 0)
  {
    w << this->Out.Counters.Integration.ForcedMinimum
      << " sub-steps were accepted at the minimum step size above the tolerance\n";
  }
  if (this->Out.Counters.DegenerateSeedTriangles > 0)
  {
    w << this->Out.Counters.DegenerateSeedTriangles << " degenerate seed triangles were skipped\n";
  }
  if (this->Out.Counters.SeedVerticesOutside > 0)
  {
    w << this->Out.Counters.SeedVerticesOutside
      << " seed vertices lie outside the field (or at non-finite velocities)\n";
  }
  const std::int64_t nTets = this->Out.GetNumberOfTets();
  if (nTets > 0 && this->Out.Counters.InvertedTets * 100 > nTets)
  {
    w << this->Out.Counters.InvertedTets << " of " << nTets
      << " tetrahedra are inverted: the flow turns or shears too much within one time step "
         "for the resolution of the surfaces; a smaller time step or seed helps\n";
  }
  if (nTets == 0)
  {
    w << "the flow volume is empty: no tetrahedron has a positive volume";
    if (this->Out.Counters.DroppedTets > 0)
    {
      w << " (" << this->Out.Counters.DroppedTets
        << " were dropped as flat: |6 V| below 1e-12 of their longest edge cubed; a seed "
           "that lies along the flow, or one much smaller than the distance the flow moves it in "
           "one TimeStep (needles), makes only such tets: turn the seed across the flow, or use "
           "a larger seed or a smaller TimeStep)";
    }
    w << "\n";
  }
  this->Msg = w.str();
  return Builder::Success;
}

} // namespace

Builder::Result Builder::Run(const Field& field, const SeedSurface& seed,
  const BuilderOptions& options, BuilderOutput& out, std::string& message,
  const ProgressFunction& progress)
{
  ClearOutput(out);
  message.clear();
  Result r;
  try
  {
    Impl impl(field, options, out, message);
    impl.Progress = progress;
    r = impl.Run(seed, progress);
  }
  catch (const AbortSignal&)
  {
    r = Aborted;
  }
  catch (const std::bad_alloc&)
  {
    message = "out of memory";
    r = Failure;
  }
  catch (const std::overflow_error& e)
  {
    message = e.what();
    r = Failure;
  }
  if (r != Success)
  {
    const BuilderCounters keep = out.Counters;
    ClearOutput(out);
    out.Counters = keep;
  }
  return r;
}

} // namespace flowvolumes
