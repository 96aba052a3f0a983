// Runs the engine's stages on the input, up to the stage asked for, and records what
// happened to each.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine.h"
#include "input_mesh.h"
#include "options.h"
#include "progress.h"

namespace hbcli {

// A parameter value the library refused: a command-line error (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StageRecord {
  hb_stage stage = HB_STAGE_NONE;
  std::string status;                  // "ok", or the status string
  double seconds = 0;                  // wall time of the call, measured by the tool
  std::optional<double> seconds_engine;// HB_RESULT_SECONDS_* when the library reports it
  double peak_rss_mb = 0;              // getrusage high-water mark after the stage
};

enum class StopReason { Completed, NotImplemented, Failed, Cancelled };

struct RunLog {
  std::vector<StageRecord> stages;
  hb_stage last_done = HB_STAGE_NONE;    // last stage that succeeded
  StopReason stop = StopReason::Completed;
  hb_stage stop_stage = HB_STAGE_NONE;   // the stage that was not implemented / failed
  std::string message;                   // the line to print about the stop: what, and what to try
  std::string detail;                    // the library's own reason (shown with --verbose)
  bool classification_used = false;
  double peak_rss_mb_input = 0;          // after reading and tetrahedralizing
  std::vector<std::string> warnings;
};

double peak_rss_mb();

// Sets the engine parameters given on the command line; UsageError on a refused value,
// a warning for keys this library version does not know.
void apply_parameters(Engine &engine, const Options &opt, std::vector<std::string> &warnings);

// Sets the mesh and its classification, then runs the stages up to opt.stage.
RunLog run_pipeline(Engine &engine, TetInput &input, const Options &opt, ProgressBar &bar);

}  // namespace hbcli
