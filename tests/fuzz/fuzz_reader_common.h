// What the CLI-reader fuzz targets share: the input bytes written to a file (the readers take a
// path), InputError as the expected outcome, and a count of the inputs on which a third-party
// reader crashed in its child process (rejected cleanly; listed at exit for docs/reliability.md).
#pragma once
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "input_mesh.h"
#include "isolated.h"

namespace hbfuzz {

struct Counts {
  long inputs = 0, accepted = 0, rejected = 0, child_crashes = 0;
};

inline Counts &counts() {
  static Counts c;
  return c;
}

// The directory the inputs are written to: one per process (libFuzzer's -jobs and -fork
// workers run side by side), of a fixed name length -- the path is in the readers' messages,
// and a path whose length changed from run to run (a pid) would change the coverage a little,
// so the fixed-seed runs would not repeat exactly.
inline std::string &input_dir() {
  static std::string d;
  return d;
}

inline std::string input_path(const char *ext) { return input_dir() + "/input" + ext; }

inline void at_exit() {
  const Counts &c = counts();
  std::fprintf(stderr, "reader fuzz: %ld inputs: %ld read, %ld rejected (of which %ld crashed a reader's child process)\n",
               c.inputs, c.accepted, c.rejected, c.child_crashes);
  if (input_dir().empty()) return;
  for (const char *ext : {".msh", ".mesh", ".vtk", ".stl", ".off", ".ply", ".poly", ".smesh"})
    unlink(input_path(ext).c_str());
  rmdir(input_dir().c_str());
}

// Once per process: the input directory (under /tmp) and a time limit for the readers' child
// processes.
inline void init() {
  char dir[] = "/tmp/hb_fuzz_XXXXXX";
  if (!mkdtemp(dir)) std::abort();
  input_dir() = dir;
  hbcli::set_isolation_time_limit(20);
  std::atexit(at_exit);
}

// Writes the input to input_path(ext) and returns that path.
inline std::string write_input(const uint8_t *data, size_t size, const char *ext) {
  const std::string path = input_path(ext);
  FILE *f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

// Runs read(); an InputError is the expected way to refuse an input. Anything else escapes
// (an uncaught exception, a sanitizer report): a finding.
template <class F>
void run(F &&read) {
  ++counts().inputs;
  const unsigned long deaths = hbcli::isolated_child_deaths();
  try {
    read();
    ++counts().accepted;
  } catch (const hbcli::InputError &e) {
    ++counts().rejected;
    if (hbcli::isolated_child_deaths() != deaths && ++counts().child_crashes <= 3)
      std::fprintf(stderr, "reader fuzz: %s\n", e.what());  // the first few, to see which kind
  }
}

}  // namespace hbfuzz
