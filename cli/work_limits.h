// The work a run asks for, estimated before it starts, against what the machine's memory holds:
// `--tets 1e12` or `--hex-size 0.001` on a unit cube would otherwise run for minutes and end in
// an allocation failure or the OOM killer. Refused with the estimate and --no-work-limit to go
// past it.
#pragma once
#include <unistd.h>

#include <string>

#include "input_mesh.h"
#include "options.h"

namespace hbcli {

// Bytes the whole run takes per tet and per hex (engine, CLI copies and writers). Per tet:
// examples/box.geo at --size 0.04 (35 176 tets) peaks at 78 MB, about 2.2 KB per tet with the
// program's own 30 MB. Per hex: the engine's node and hex arrays and the CLI's copies (int64
// connectivity, scaled Jacobians), about 300 bytes, rounded up.
inline constexpr double kBytesPerTet = 2000, kBytesPerHex = 400;

// Half the physical memory, in bytes: what a run may take (4 GB when the system does not say).
inline double memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? 0.5 * double(pages) * double(page) : 4e9;
}

// The most tets a run may ask for: the one limit of --tets, --size and the part's default sizes.
inline double most_tets() { return memory_budget() / kBytesPerTet; }

// "" when --tets fits; otherwise why not (the estimate and the limit).
std::string tets_over_limit(const Options &o);

// "" when the hexes of --hex-size on the read tets fit; otherwise why not.
std::string hexes_over_limit(const Options &o, const TetInput &input);

}  // namespace hbcli
