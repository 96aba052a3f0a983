// Sizes of the arrays whose length is a product of counts (fine-grid nodes, layers times cap
// nodes, a block's grid). The counts come from lengths divided by the hex size, so a huge part
// or a tiny hex size makes the product wrap in int64 or ask for more memory than the machine
// has; std::vector would then get a wrapped (small) size and the loops write past it, or the
// allocation succeeds on overcommit and the system kills the host process. The product is
// checked here instead, and refused as HB_ERR_OUT_OF_MEMORY with the count it would need.
#pragma once
#include <cstddef>
#include <cstdint>
#include <initializer_list>

namespace hb {

// At most this many entries per array: the entries are numbered by Index (int32).
inline constexpr int64_t kMaxEntries = INT32_MAX;

// The bytes the checked arrays may take together: half the machine's physical memory.
int64_t allocation_budget_bytes();

// The product of `factors` (each >= 0) as a size, when it is at most kMaxEntries and
// product * bytes_per_entry is at most allocation_budget_bytes(); otherwise fails with
// Status::OutOfMemory, naming `what` (e.g. "the hex grid's nodes"), the factors and the
// product it would have needed, and `hint` (what to change).
size_t checked_size(std::initializer_list<int64_t> factors, size_t bytes_per_entry, const char *what,
                    const char *hint);

}  // namespace hb
