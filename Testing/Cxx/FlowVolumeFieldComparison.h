// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFieldComparison.h
 * @brief Testing: a walking field (curvilinear, unstructured) against the
 * locator field it must equal, one sample at a time: status, vector, claim,
 * cell and hint, bit for bit.
 */
#ifndef FlowVolumeFieldComparison_h
#define FlowVolumeFieldComparison_h

#include "FlowVolumeDataSetFieldInternals.h"

#include <cstdio>
#include <cstring>

namespace flowvolumes
{
namespace testing
{

/// Samples compared, of which inside the field, of which differing.
struct Counts
{
  long long Samples = 0, Inside = 0, Differ = 0;
};

/// One sample of x by both fields with their caches; compares everything
/// and prints the first five differences (what: the case).
inline void Compare(const datasetfield::Leaf& fast, const datasetfield::Leaf& slow, FieldCache& cf,
  FieldCache& cs, const double x[3], Counts& n, const char* what)
{
  double vf[3] = { 0, 0, 0 }, vs[3] = { 0, 0, 0 };
  const SampleStatus sf = fast.Sample(x, 0.0, vf, cf);
  const SampleStatus ss = slow.Sample(x, 0.0, vs, cs);
  ++n.Samples;
  n.Inside += ss == SampleStatus::Ok;
  const bool same = sf == ss &&
    (ss == SampleStatus::Outside || std::memcmp(vf, vs, sizeof vf) == 0) &&
    (ss == SampleStatus::Outside || std::memcmp(&cf.Claim, &cs.Claim, sizeof(double)) == 0) &&
    fast.CellOf(x, cf) == slow.CellOf(x, cs) && cf.Hint == cs.Hint;
  if (!same)
  {
    if (n.Differ < 5)
    {
      std::printf("%s: x (%.17g %.17g %.17g): status %d/%d v (%.17g %.17g %.17g) / (%.17g %.17g "
                  "%.17g) cell %lld/%lld hint %lld/%lld claim %g/%g\n",
        what, x[0], x[1], x[2], int(sf), int(ss), vf[0], vf[1], vf[2], vs[0], vs[1], vs[2],
        fast.CellOf(x, cf), slow.CellOf(x, cs), cf.Hint, cs.Hint, cf.Claim, cs.Claim);
    }
    ++n.Differ;
  }
}

} // namespace testing
} // namespace flowvolumes

#endif
