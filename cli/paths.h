// Where the bundled example is, and the default output prefix.
#pragma once
#include <string>

namespace hbcli {

// The bundled cylinder.geo: where it is installed relative to the executable
// (bin/../share/hexblocks/examples)
// or in the source tree the executable was built from. "" if neither exists.
std::string bundled_example();

// The input's base name without extension, in the current directory.
std::string default_prefix(const std::string &input);

// For a .geo input, the notice that it is a program (Gmsh's System and SystemCall run shell
// commands with the user's rights; the tool does not turn them off): "" otherwise.
std::string script_input_notice(const std::string &input);

}  // namespace hbcli
