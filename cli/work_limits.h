// The work a run asks for, estimated before it starts, against what the machine's memory holds:
// `--tets 1e12` or `--hex-size 0.001` on a unit cube would otherwise run for minutes and end in
// an allocation failure or the OOM killer. Refused with the estimate and --no-work-limit to go
// past it.
#pragma once
#include <string>

#include "input_mesh.h"
#include "options.h"

namespace hbcli {

// Bytes the whole run takes per tet and per hex (engine, CLI copies and writers). Per tet:
// examples/box.geo at --size 0.04 (35 176 tets) peaks at 78 MB, about 2.2 KB per tet with the
// program's own 30 MB. Per hex: the engine's node and hex arrays and the CLI's copies (int64
// connectivity, scaled Jacobians), about 300 bytes, rounded up.
inline constexpr double kBytesPerTet = 2000, kBytesPerHex = 400;

// "" when --tets fits; otherwise why not (the estimate and the limit).
std::string tets_over_limit(const Options &o);

// "" when the hexes of --hex-size on the read tets fit; otherwise why not.
std::string hexes_over_limit(const Options &o, const TetInput &input);

}  // namespace hbcli
