#include "work_limits.h"

#include <cmath>
#include <cstdio>

#include "hex_quality.h"

namespace hbcli {
namespace {

std::string refusal(const char *option, double count, const char *things, double limit, const char *advice) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s asks for about %.3g %s; this machine's memory (%.0f GB) holds about %.3g: %s, or "
                "--no-work-limit to try anyway",
                option, count, things, 2 * memory_budget() / 1e9, limit, advice);
  return buf;
}

}  // namespace

std::string tets_over_limit(const Options &o) {
  if (o.no_work_limit || !o.tets) return "";
  const double limit = most_tets();
  if (double(*o.tets) <= limit) return "";
  return refusal("--tets", double(*o.tets), "tetrahedra", limit, "ask for fewer");
}

std::string hexes_over_limit(const Options &o, const TetInput &input) {
  if (o.no_work_limit || !o.hex_size || !(*o.hex_size > 0)) return "";
  double volume = 0;
  for (int64_t t = 0; t < input.num_tets(); ++t)
    volume += std::fabs(tet_volume(input.xyz.data(), &input.tets[size_t(4 * t)]));
  const double hexes = volume / std::pow(*o.hex_size, 3.0);
  const double limit = memory_budget() / kBytesPerHex;
  if (!(hexes > limit)) return "";
  return refusal("--hex-size", hexes, "hexahedra", limit, "choose a larger hex size");
}

}  // namespace hbcli
