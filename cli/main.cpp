// hexblocks: the command-line tool. Reads the input, runs the library's stages through the
// public C ABI, writes the files and the report, prints a summary.
#include <hexblocks/hexblocks.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include "engine.h"
#include "input_mesh.h"
#include "isolated.h"
#include "options.h"
#include "output_paths.h"
#include "outputs.h"
#include "paths.h"
#include "pipeline.h"
#include "progress.h"
#include "render_png.h"
#include "report.h"
#include "work_limits.h"

namespace {

const char *kProgram = "hexblocks";

int fail(int code, const std::string &msg) {
  std::fprintf(stderr, "%s: error: %s\n", kProgram, msg.c_str());
  return code;
}

void warn(const hbcli::Options &o, const std::string &msg) {
  if (!o.quiet) std::fprintf(stderr, "%s: warning: %s\n", kProgram, msg.c_str());
}

// 0 when the product asked for (the hex mesh, or the stage given with --stage) was made; 3 when
// a stage before it is not implemented for this input; 1 on failure.
int exit_code_for(const hbcli::RunLog &log) {
  switch (log.stop) {
    case hbcli::StopReason::Completed: return 0;
    case hbcli::StopReason::NotImplemented: return 3;
    case hbcli::StopReason::Cancelled: return 130;
    case hbcli::StopReason::Failed: return 1;
  }
  return 1;
}

// PREFIX.png for --png: the hexes if any, else the tets, with the singular lines as segments gmsh
// can read. False, with why, when there is nothing to draw or the picture could not be rendered.
bool draw_png(const hbcli::Engine &engine, const hbcli::Written &written, const hbcli::TetInput &input,
              const hbcli::Options &opt, const std::string &prefix, std::string &why) {
  using namespace hbcli;
  std::vector<std::string> draw;
  if (!written.msh_file.empty()) draw.push_back(written.msh_file);
  else if (!written.field_vtk.empty()) draw.push_back(written.field_vtk);
  if (draw.empty()) {
    why = "no hex mesh yet (add --vtk to draw the tets)";
    return false;
  }
  char lines[] = "/tmp/hexblocks_lines_XXXXXX.vtk";
  bool have_lines = false;
  const GraphArrays g = graph_arrays(engine);
  if (g.num_lines > 0) {
    const int fd = mkstemps(lines, 4);
    if (fd >= 0) {
      close(fd);
      try {
        write_vtk_segments(lines, g);
        draw.push_back(lines);
        have_lines = true;
      } catch (const std::exception &) {
      }
    }
  }
  const bool drawn = render_png(draw, prefix + ".png", input.xyz, opt.verbose, why);
  if (have_lines) std::remove(lines);
  return drawn;
}

int run(int argc, char **argv) {
  using namespace hbcli;
  Options opt;
  std::string error;
  switch (parse_options(argc, argv, opt, error)) {
    case ParseResult::Help: std::fputs(help_text(kProgram).c_str(), stdout); return 0;
    case ParseResult::Version: std::printf("hexblocks tool, library %s\n", hb_version()); return 0;
    case ParseResult::Error: return fail(2, error);
    case ParseResult::Run: break;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.demo) {
    opt.input = bundled_example();
    if (opt.input.empty()) return fail(1, "no input given and the bundled example cylinder.geo was not found (see --help)");
    opt.vtk = opt.json = true;
    if (!opt.quiet) std::printf("No input given: meshing the bundled example %s\n", opt.input.c_str());
  }
  std::string prefix, prefix_note;
  try {
    prefix = output_prefix(opt.input, opt.output, prefix_note);  // never the input, never "dir/.msh"
  } catch (const UsageError &e) {
    return fail(2, e.what());
  }
  if (!prefix_note.empty()) warn(opt, prefix_note);

  // The engine first, so that a parameter it refuses stops us before the meshing.
  Engine engine;
  std::vector<std::string> param_warnings;
  try {
    apply_parameters(engine, opt, param_warnings);
  } catch (const UsageError &e) {
    return fail(2, e.what());
  }
  for (const auto &w : param_warnings) warn(opt, w);

  MeshingOptions mo;
  mo.size = opt.size.value_or(0);
  mo.tets = opt.tets.value_or(0);
  mo.verbose = opt.verbose;
  mo.no_work_limit = opt.no_work_limit;
  if (!tets_over_limit(opt).empty()) return fail(2, tets_over_limit(opt));
  set_isolation_heartbeat(!opt.quiet && ProgressBar::stderr_is_terminal());
  TetInput input;
  if (!opt.demo && !script_input_notice(opt.input).empty()) warn(opt, script_input_notice(opt.input));
  try {
    input = read_input(opt.input, mo);
  } catch (const InputError &e) {
    return fail(1, e.what());
  }
  for (const auto &w : input.warnings) warn(opt, w);
  if (!hexes_over_limit(opt, input).empty()) return fail(2, hexes_over_limit(opt, input));

  ProgressBar bar(!opt.quiet && ProgressBar::stderr_is_terminal());
  RunLog log;
  log = run_pipeline(engine, input, opt, bar);
  for (const auto &w : log.warnings) warn(opt, w);
  log.warnings.insert(log.warnings.begin(), param_warnings.begin(), param_warnings.end());
  int code = exit_code_for(log);
  if (!log.message.empty()) {
    if (log.stop == StopReason::Failed) std::fprintf(stderr, "%s: error: %s\n", kProgram, log.message.c_str());
    else if (code != 0) std::fprintf(stderr, "%s: %s\n", kProgram, log.message.c_str());
    // with exit code 0 the summary on stdout says it
  }
  if (opt.verbose && !log.detail.empty()) std::fprintf(stderr, "%s: the library's reason: %s\n", kProgram, log.detail.c_str());

  RunSummary summary;
  summary.input_path = opt.input;
  summary.input = &input;
  summary.log = &log;
  // From here on a SIGINT or SIGTERM removes the files being written before it ends the run.
  const StagedFilesGuard staged_guard(staging_prefix(prefix));
  Written written;
  try {
    const std::string staging = staging_prefix(prefix);  // then renamed: whole files or none
    written = write_outputs(engine, input, opt, staging);
    publish_outputs(written, staging, prefix, opt, opt.input);
  } catch (const std::exception &e) {
    discard_staged(staging_prefix(prefix));
    return fail(1, e.what());
  }
  summary.written = &written;
  if (!written.rejected_vtk.empty())
    std::fprintf(stderr, "%s: the rejected block structure (%lld blocks) is in %s\n", kProgram,
                 (long long)written.rejected_blocks, written.rejected_vtk.c_str());

  if (opt.png) {
    std::string why;
    if (draw_png(engine, written, input, opt, prefix, why)) {
      summary.extra_files.push_back(prefix + ".png");
    } else if (code == 0) {  // the run made what it was asked for but this picture
      std::fprintf(stderr, "%s: error: --png: no picture: %s\n", kProgram, why.c_str());
      code = 1;
    } else {
      warn(opt, "--png skipped: " + why);
    }
  }
  summary.exit_code = code;
  if (opt.json) {
    summary.extra_files.push_back(prefix + ".json");
    summary.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    try {
      write_file_atomically(prefix + ".json", report_json(engine, opt, summary));
    } catch (const std::exception &e) {
      return fail(1, e.what());
    }
  }
  if (!opt.quiet) std::fputs(summary_text(engine, summary).c_str(), stdout);
  return code;
}

}  // namespace

int main(int argc, char **argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception &e) {
    return fail(1, e.what());
  } catch (...) {
    return fail(1, "unexpected failure");
  }
}
