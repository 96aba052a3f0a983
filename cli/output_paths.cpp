#include "output_paths.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <csignal>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "paths.h"
#include "pipeline.h"

namespace hbcli {
namespace {

// Every file name the tool makes from a prefix (outputs.cpp, main.cpp).
const char *const kSuffixes[] = {".msh", "_hex.vtk", "_blocks.vtk", "_rejected.vtk", "_field.vtk",
                                 "_graph.vtk", ".png", ".json"};

bool same_file(const std::string &a, const std::string &b) {
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool is_directory(const std::string &p) {
  struct stat s;
  return stat(p.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

bool exists(const std::string &p) {
  struct stat s;
  return lstat(p.c_str(), &s) == 0;
}

// The output among PREFIX's that is the input file, "" if none.
std::string clash_with_input(const std::string &input, const std::string &prefix) {
  for (const char *s : kSuffixes)
    if (same_file(input, prefix + s)) return prefix + s;
  return "";
}

bool starts_with(const std::string &s, const std::string &head) { return s.compare(0, head.size(), head) == 0; }

// The staged paths for the signal handler, built beforehand: it may only call async-signal-safe
// functions (unlink, signal, raise), so no string is built in it.
constexpr size_t kNumSuffixes = sizeof kSuffixes / sizeof kSuffixes[0];
char g_staged[kNumSuffixes][PATH_MAX];
volatile sig_atomic_t g_num_staged = 0;
struct sigaction g_before[2];  // SIGINT's and SIGTERM's actions before the guard

extern "C" void remove_staged_and_end(int sig) {
  for (sig_atomic_t i = 0; i < g_num_staged; ++i) unlink(g_staged[i]);
  signal(sig, SIG_DFL);
  raise(sig);  // delivered when the handler returns: the process ends by the signal
}

}  // namespace

std::string output_prefix(const std::string &input, const std::string &given, std::string &note) {
  std::string prefix = given.empty() ? default_prefix(input) : given;
  if (!given.empty() && (given.back() == '/' || is_directory(given)))
    prefix = given + (given.back() == '/' ? "" : "/") + default_prefix(input);
  const size_t slash = prefix.find_last_of('/');
  if (slash != std::string::npos && slash > 0 && !is_directory(prefix.substr(0, slash)))
    throw UsageError("-o " + given + ": the folder " + prefix.substr(0, slash) + " does not exist");
  const std::string clash = clash_with_input(input, prefix);
  if (clash.empty()) return prefix;
  if (!given.empty())
    throw UsageError("-o " + given + ": the output " + clash + " would overwrite the input " + input +
                     "; choose another prefix");
  // The default: the input's own name (box.msh -> box.msh); the first free BASE_hex[N].
  for (int k = 0; k < 100; ++k) {
    const std::string p = prefix + "_hex" + (k ? std::to_string(k) : "");
    if (!clash_with_input(input, p).empty()) continue;
    note = clash + " is the input: the outputs are " + p + ".* instead";
    return p;
  }
  throw UsageError("every output name beside " + input + " is the input itself; choose one with -o");
}

std::string staging_prefix(const std::string &prefix) {
  const size_t slash = prefix.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : prefix.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? prefix : prefix.substr(slash + 1);
  return dir + ".hexblocks-" + std::to_string(getpid()) + "-" + base;
}

void publish_outputs(Written &w, const std::string &staging, const std::string &prefix, const Options &o,
                     const std::string &input) {
  auto final_name = [&](const std::string &p) { return starts_with(p, staging) ? prefix + p.substr(staging.size()) : p; };
  std::vector<std::string> published;
  for (const std::string &staged : w.files) {
    const std::string target = final_name(staged);
    if (target != staged && std::rename(staged.c_str(), target.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      for (const std::string &s : w.files) std::remove(s.c_str());
      throw std::runtime_error("cannot move the finished " + staged + " to " + target + ": " + why);
    }
    published.push_back(target);
  }
  w.files = published;
  for (std::string *name : {&w.msh_file, &w.field_vtk, &w.graph_vtk, &w.hex_vtk, &w.blocks_vtk, &w.rejected_vtk})
    *name = final_name(*name);
  // What this run would have written with its options and did not: an earlier run's.
  std::vector<std::string> expected = {".msh", "_rejected.vtk"};
  if (o.vtk) expected.insert(expected.end(), {"_hex.vtk", "_blocks.vtk", "_field.vtk", "_graph.vtk"});
  for (const std::string &suffix : expected) {
    const std::string p = prefix + suffix;
    bool written = false;
    for (const std::string &f : w.files) written = written || f == p;
    if (!written && exists(p) && !same_file(p, input)) std::remove(p.c_str());
  }
}

void discard_staged(const std::string &staging) {
  for (const char *s : kSuffixes) std::remove((staging + s).c_str());
}

StagedFilesGuard::StagedFilesGuard(const std::string &staging) {
  sig_atomic_t n = 0;
  for (const char *suffix : kSuffixes) {
    const std::string p = staging + suffix;
    if (p.size() >= PATH_MAX) continue;  // no file of that name can be created either
    std::memcpy(g_staged[n], p.c_str(), p.size() + 1);
    ++n;
  }
  g_num_staged = n;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = remove_staged_and_end;
  sigemptyset(&sa.sa_mask);
  const int sigs[2] = {SIGINT, SIGTERM};
  for (int i = 0; i < 2; ++i) {
    sigaction(sigs[i], nullptr, &g_before[i]);
    if (g_before[i].sa_handler != SIG_IGN) sigaction(sigs[i], &sa, nullptr);
  }
}

StagedFilesGuard::~StagedFilesGuard() {
  sigaction(SIGINT, &g_before[0], nullptr);
  sigaction(SIGTERM, &g_before[1], nullptr);
  g_num_staged = 0;
}

void write_file_atomically(const std::string &path, const std::string &text) {
  const std::string staged = staging_prefix(path);
  {
    std::ofstream out(staged);
    out << text;
    out.close();
    if (!out) {
      std::remove(staged.c_str());
      throw std::runtime_error("cannot write '" + path + "'");
    }
  }
  if (std::rename(staged.c_str(), path.c_str()) != 0) {
    std::remove(staged.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
}

}  // namespace hbcli
