// Command-line options of the hexblocks tool: the values, their defaults, and the parser.
#pragma once
#include <optional>
#include <string>

namespace hbcli {

// Stage to stop after; the numbers follow hb_stage of the C ABI.
enum class StopStage { Field = 2, Smooth = 3, Graph = 4, Blocks = 5 };

struct Options {
  std::string input;                 // empty: the bundled example
  bool demo = false;                 // no input given: the bundled example, --vtk --json on

  StopStage stage = StopStage::Blocks;
  bool stage_explicit = false;       // --stage was given

  // Engine parameters: unset means "the library's default".
  std::optional<int> init_method;    // hb_init_method
  std::optional<double> feature_angle;
  std::optional<long long> iterations;
  std::optional<double> tolerance;
  std::optional<double> hex_size;
  std::optional<long long> threads;
  std::optional<double> front_radius;
  std::optional<int> smooth_vars;    // hb_smooth_variables
  std::optional<double> reconnect_distance;
  std::optional<int> surfaces_first;
  std::optional<int> smooth_surface_nodes;
  std::optional<long long> intervals_per_turn;
  std::optional<long long> block_method;  // 0: auto; else an hb_block_method

  // Tetrahedral meshing of the input.
  std::optional<double> size;        // target tet edge length
  std::optional<long long> tets;     // target number of tets

  // Outputs.
  std::string output;                // prefix; empty: the input's base name in the cwd
  bool vtk = false, json = false, png = false, per_block = false;
  bool quiet = false, verbose = false;
  bool no_work_limit = false;        // --no-work-limit: past the estimate's refusal (work_limits.h)
};

enum class ParseResult { Run, Help, Version, Error };

// Parses argv. On Error, `error` holds one line (without the program name).
ParseResult parse_options(int argc, char **argv, Options &opt, std::string &error);

// The --help text: every option with its default.
std::string help_text(const char *program);

}  // namespace hbcli
