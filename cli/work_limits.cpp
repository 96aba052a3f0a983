#include "work_limits.h"

#include <cmath>
#include <cstdio>

#include "hex_quality.h"

namespace hbcli {
namespace {

// A count given by its power of ten: one beyond a double's range (a subnormal hex size cubed
// gives inf) still reads as a number, 1e+960, not "inf".
std::string count_text(double log10_count) {
  char buf[64];
  if (log10_count < 300) std::snprintf(buf, sizeof buf, "%.3g", std::pow(10.0, log10_count));
  else std::snprintf(buf, sizeof buf, "%.3ge+%.0f", std::pow(10.0, log10_count - std::floor(log10_count)),
                     std::floor(log10_count));
  return buf;
}

std::string refusal(const char *option, double log10_count, const char *things, double limit, const char *advice) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s asks for about %s %s; this machine's memory (%.0f GB) holds about %.3g: %s, or "
                "--no-work-limit to try anyway",
                option, count_text(log10_count).c_str(), things, 2 * memory_budget() / 1e9, limit, advice);
  return buf;
}

}  // namespace

std::string tets_over_limit(const Options &o) {
  if (o.no_work_limit || !o.tets) return "";
  const double limit = most_tets();
  if (double(*o.tets) <= limit) return "";
  return refusal("--tets", std::log10(double(*o.tets)), "tetrahedra", limit, "ask for fewer");
}

std::string hexes_over_limit(const Options &o, const TetInput &input) {
  if (o.no_work_limit || !o.hex_size || !(*o.hex_size > 0)) return "";
  double volume = 0;
  for (int64_t t = 0; t < input.num_tets(); ++t)
    volume += std::fabs(tet_volume(input.xyz.data(), &input.tets[size_t(4 * t)]));
  // In powers of ten: the volume over the hex size cubed overflows for a subnormal hex size.
  const double log10_hexes = std::log10(volume) - 3 * std::log10(*o.hex_size);
  const double limit = memory_budget() / kBytesPerHex;
  if (!(log10_hexes > std::log10(limit))) return "";
  return refusal("--hex-size", log10_hexes, "hexahedra", limit, "choose a larger hex size");
}

}  // namespace hbcli
