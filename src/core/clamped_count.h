// A count (intervals, layers, trace steps) from a ratio of lengths. int(x) is undefined
// behaviour when x does not fit an int, and a degenerate input reaches that: a huge box and a
// tiny mean edge or hex size (the ABI fuzzer found 9e152 trace steps). The count is kept in
// [lo, hi], lo for a NaN; callers round first (std::round for lround, std::ceil).
#pragma once

namespace hb {

// More intervals than this on one block edge means a hex size that is no size for this mesh;
// the allocations it asks for then fail as out of memory, through the ABI, not as a crash.
inline constexpr int kMaxCount = 1 << 24;

inline int clamped_count(double x, int lo, int hi = kMaxCount) {
  if (!(x >= double(lo))) return lo;
  if (x >= double(hi)) return hi;
  return int(x);
}

}  // namespace hb
