// Where the tool's files go, and how they get there: never over the input, never as hidden
// files of a folder, each written whole or not at all, and no file of an earlier run left
// beside this run's files as if it were one of them.
#pragma once
#include <string>

#include "options.h"
#include "outputs.h"

namespace hbcli {

// The prefix of every output file. `given` is the -o value ("" for the default, the input's
// base name in the current folder); "dir/" or an existing folder gets the input's base name
// inside it. When one of the outputs would be the input file itself (the same inode:
// `hexblocks box.msh` writes box.msh), the default prefix becomes BASE_hex, and a given one is
// refused (UsageError); `note` then says which name is used instead ("" otherwise).
std::string output_prefix(const std::string &input, const std::string &given, std::string &note);

// A prefix in the same folder as `prefix` for the files while they are written: hidden, and
// unique to this process. Renaming from it to the final name is atomic (same file system).
std::string staging_prefix(const std::string &prefix);

// Moves the files written under `staging` to the same names under `prefix` (each replaces an
// earlier file in one step: a reader sees the old file or the new one, never half of one), and
// rewrites the names held by `w`. Then removes what this run would have written with these
// options but did not (PREFIX.msh of a run that made no hexes, _graph.vtk of a run that stopped
// before the graph, an earlier _rejected.vtk), never the input. Throws std::runtime_error when
// a rename fails; the staged files are removed then.
void publish_outputs(Written &w, const std::string &staging, const std::string &prefix, const Options &o,
                     const std::string &input);

// Removes whatever files a failed write left under `staging`.
void discard_staged(const std::string &staging);

// While it lives, SIGINT and SIGTERM remove the files staged under `staging` (any of them that
// exists) and then end the process as they would have: a signal during a write leaves neither a
// half-written output nor a hidden .hexblocks-PID-* file. A signal that was ignored stays
// ignored (SIGINT of a background job). One guard at a time.
class StagedFilesGuard {
 public:
  explicit StagedFilesGuard(const std::string &staging);
  ~StagedFilesGuard();
  StagedFilesGuard(const StagedFilesGuard &) = delete;
  StagedFilesGuard &operator=(const StagedFilesGuard &) = delete;
};

// Writes `text` to `path` through a staged file and a rename; std::runtime_error on failure.
void write_file_atomically(const std::string &path, const std::string &text);

}  // namespace hbcli
