#include "core/checked_size.h"

#include <unistd.h>

#include <cstdio>
#include <string>

#include "core/error.h"

namespace hb {

int64_t allocation_budget_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return int64_t(1) << 32;  // unknown: 4 GiB
  return int64_t(pages) / 2 * int64_t(page);
}

namespace {

std::string count_text(double x) {
  char buf[64];
  if (x < 1e15) std::snprintf(buf, sizeof buf, "%.0f", x);
  else std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

size_t checked_size(std::initializer_list<int64_t> factors, size_t bytes_per_entry, const char *what,
                    const char *hint) {
  int64_t product = 1;
  bool wraps = false;
  double approx = 1.0;  // the product in floating point, for the message when it wraps
  std::string shape;
  for (int64_t f : factors) {
    if (f < 0) fail(Status::Internal, std::string(what) + ": negative count " + std::to_string(f));
    approx *= double(f);
    wraps = wraps || __builtin_mul_overflow(product, f, &product);
    shape += (shape.empty() ? "" : " x ") + std::to_string(f);
  }
  const int64_t budget = allocation_budget_bytes();
  const int64_t per = int64_t(bytes_per_entry > 0 ? bytes_per_entry : 1);
  if (!wraps && product <= kMaxEntries && product <= budget / per) return size_t(product);
  std::string limit = product > kMaxEntries || wraps
                          ? "more than the limit of 2^31-1 entries"
                          : "about " + count_text(approx * double(per) / 1e9) + " GB, more than half this machine's memory (" +
                                count_text(double(budget) * 2 / 1e9) + " GB)";
  fail(Status::OutOfMemory, std::string(what) + " would need " + count_text(approx) + " entries (" + shape + "), " +
                                limit + "; " + hint);
}

}  // namespace hb
