// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeCompositeField.h
 * @brief The field of a composite dataset: its non-empty leaves, the
 * particle's last block tried first, a canonical answer where blocks
 * overlap. Private to the module.
 */
#ifndef FlowVolumeCompositeField_h
#define FlowVolumeCompositeField_h

#include "FlowVolumeDataSetFieldInternals.h"

#include <array>
#include <memory>
#include <vector>

namespace flowvolumes
{
namespace datasetfield
{

struct CompositeCache;

/// One leaf of a composite field.
struct Block
{
  std::unique_ptr<Leaf> LeafField;
  std::array<double, 6> Bounds;
  int Level = 0;           ///< AMR level (0 outside AMR): finer levels answer first
  int Index = 0;           ///< position in the composite's traversal
  std::vector<int> Rivals; ///< overlapping blocks that answer before this one (set by the field)
};

/**
 * A field of several leaves. Where leaves overlap, the answer is canonical
 * (independent of the hint, the last block used and the thread schedule):
 * among the blocks that hold x, a cell not flagged REFINEDCELL or HIDDENCELL
 * first, then the finest AMR level, a valid vector, the lowest claim (see
 * FieldCache::Claim) and the first block in traversal order. The hint of a
 * sample (FieldCache::Hint) is (cell in block) * blocks + block.
 */
class CompositeField : public Field
{
public:
  /// blocks: each with its leaf, bounds, level and index set.
  explicit CompositeField(std::vector<Block>&& blocks);

  std::unique_ptr<FieldCache> NewCache() const override;
  SampleStatus Sample(const double x[3], double t, double v[3], FieldCache& base) const override;
  void GetBounds(double b[6]) const override;

  /// Pairs of blocks of one level whose domains overlap (with a volume), and
  /// of those the pairs whose vectors differ at a few points of the overlap.
  void CheckOverlaps(long long& pairs, long long& disagreeing) const;

private:
  /// One block's answer at x.
  struct Answer
  {
    int Block = -1; // -1: x is outside every block asked
    SampleStatus Status = SampleStatus::Outside;
    bool Flagged = false;
    double Claim = -HUGE_VAL;
    double V[3] = { 0, 0, 0 };
  };

  /// a answers before b where both hold x with equal flags, status and claim.
  static bool Before(const Block& a, const Block& b);

  /// Boxes a and b overlap (strict: with a volume).
  static bool Overlap(const std::array<double, 6>& a, const std::array<double, 6>& b, bool strict);

  /// Block b's answer at x.
  Answer Ask(int b, const double x[3], CompositeCache& c) const;

  /// a answers before b (both hold x).
  bool Better(const Answer& a, const Answer& b) const;

  /// A block that answers before block b holds x in its box.
  bool RivalHolds(int b, const double x[3]) const;

  /// Return a's answer (v, status) and keep its block, claim and hint in c.
  SampleStatus Take(const Answer& a, double v[3], CompositeCache& c) const;

  /// Sample a 3 x 3 x 3 lattice of the boxes' intersection in both blocks:
  /// true when a point both hold (unflagged, valid) has different vectors.
  /// shared: some point is held by both.
  static bool Disagree(const Block& a, const Block& b, bool& shared);

  std::vector<Block> Blocks;
  std::vector<int> Order; // canonical: finest level first, then traversal order
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
};

} // namespace datasetfield
} // namespace flowvolumes

#endif
