// The JSON report of a run, and the short human summary on stdout.
#pragma once
#include <string>
#include <vector>

#include "engine.h"
#include "input_mesh.h"
#include "options.h"
#include "outputs.h"
#include "pipeline.h"

namespace hbcli {

struct RunSummary {
  std::string input_path;
  const TetInput *input = nullptr;
  const RunLog *log = nullptr;
  const Written *written = nullptr;
  std::vector<std::string> extra_files;  // the report itself, the picture
  double total_seconds = 0;
  int exit_code = 0;
};

// The whole report as JSON text.
std::string report_json(const Engine &e, const Options &o, const RunSummary &r);

// A few lines: input, stages with times, singularities, hexes, quality, files.
std::string summary_text(const Engine &e, const RunSummary &r);

}  // namespace hbcli
