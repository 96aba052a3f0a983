#include "gmsh_attempts.h"

#include <csignal>

#include <gmsh.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "isolated.h"

namespace hbcli {
namespace {

const char *name_2d(int a) {
  switch (a) {
    case 1: return "MeshAdapt";
    case 5: return "Delaunay";
    case 6: return "Frontal-Delaunay";
    default: return "?";
  }
}

const char *name_3d(int a) {
  switch (a) {
    case 1: return "Delaunay";
    case 4: return "Frontal";
    case 7: return "MMG3D";
    case 10: return "HXT";
    default: return "?";
  }
}

}  // namespace

std::vector<MeshAttempt> mesh_attempt_plan(const std::string &build_options) {
  std::vector<int> algorithms_3d = {1, 10};
  if (build_options.find("Netgen") != std::string::npos) algorithms_3d.push_back(4);
  if (build_options.find("Mmg") != std::string::npos) algorithms_3d.push_back(7);
  std::vector<MeshAttempt> plan;
  // Near sizes with every 2D algorithm; farther ones with the two usual 2D algorithms only, so that
  // a file nothing meshes is given up after a bounded number of tries.
  for (double f : {1.0, 0.9, 1.1})
    for (int a2 : {6, 5, 1})
      for (int a3 : algorithms_3d) plan.push_back({f, a2, a3});
  for (double f : {0.8, 1.25})
    for (int a2 : {6, 5})
      for (int a3 : algorithms_3d) plan.push_back({f, a2, a3});
  return plan;
}

std::string describe(const MeshAttempt &a) {
  std::string s = std::string(name_2d(a.algorithm_2d)) + " 2D, " + name_3d(a.algorithm_3d) + " 3D";
  if (a.size_factor != 1) {
    char buf[32];
    std::snprintf(buf, sizeof buf, ", size x%g", a.size_factor);
    s += buf;
  }
  return s;
}

const char *const kMeshingFailed = "Gmsh could not tet-mesh it";

namespace {

const char kMeshingMark[] = "@@hexblocks: meshing starts\n";

std::string read_all(FILE *f) {
  std::string s;
  std::rewind(f);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

// The last "Error   : ..." line Gmsh printed, without its prefix; "" if none.
std::string last_gmsh_error(const std::string &log) {
  const std::string tag = "Error   : ";
  const size_t at = log.rfind(tag);
  if (at == std::string::npos) return "";
  const size_t from = at + tag.size();
  return log.substr(from, log.find('\n', from) - from);
}

// What Gmsh said, without the "'file': Gmsh could not tet-mesh it: " before it.
std::string own_words(const std::string &msg) {
  const size_t at = msg.find(kMeshingFailed);
  return at == std::string::npos ? msg : msg.substr(std::min(msg.size(), at + std::strlen(kMeshingFailed) + 2));
}

std::string build_options() {
  std::string opts;
  try {
    Unpacker(run_isolated("Gmsh's build options", "Gmsh", true, [](std::string &out) {
      gmsh::initialize(0, nullptr, false);
      std::string s;
      gmsh::option::getString("General.BuildOptions", s);
      Packer(out).put(s);
    })).get(opts);
  } catch (const InputError &) {
  }
  return opts;
}

// A temporary file the children write to; closed (and so removed) when it goes.
struct LogFile {
  LogFile() : f(std::tmpfile()) {}
  ~LogFile() {
    if (f) std::fclose(f);
  }
  LogFile(const LogFile &) = delete;
  LogFile &operator=(const LogFile &) = delete;
  FILE *f;
};

}  // namespace

GmshLog::GmshLog(int fd, bool capture) : fd_(fd) {
  if (!capture || fd < 0) return;
  std::fflush(stdout);
  std::fflush(stderr);
  saved_[0] = dup(1);
  saved_[1] = dup(2);
  dup2(fd, 1);
  dup2(fd, 2);
}

GmshLog::~GmshLog() {
  if (!captures()) return;
  std::fflush(nullptr);  // Gmsh's lines into the log before the terminal comes back
  dup2(saved_[0], STDOUT_FILENO);
  dup2(saved_[1], STDERR_FILENO);
  close(saved_[0]);
  close(saved_[1]);
}

void GmshLog::meshing_starts() const {
  std::fflush(stdout);
  if (fd_ >= 0 && write(fd_, kMeshingMark, sizeof kMeshingMark - 1) < 0) {
  }
}

AttemptsResult run_mesh_attempts(const std::string &what, bool quiet,
                                 const std::function<void(const MeshAttempt &, int, std::string &)> &work) {
  std::vector<MeshAttempt> plan = {MeshAttempt{}};  // the rest once the first has failed
  std::string first_error, last_error;
  AttemptsResult r;
  for (size_t i = 0; i < plan.size(); ++i) {
    LogFile log;
    const int fd = log.f ? fileno(log.f) : -1;
    try {
      r.answer = run_isolated(what, "Gmsh", quiet, [&](std::string &out) { work(plan[i], fd, out); });
      r.attempt = plan[i];
      r.index = i + 1;
      return r;
    } catch (const InputError &e) {
      const std::string text = log.f ? read_all(log.f) : std::string();
      std::string msg = e.what();
      const bool crashed = msg.find("crashed on it") != std::string::npos;
      const bool mesher = msg.find(kMeshingFailed) != std::string::npos ||
                          (crashed && text.find(kMeshingMark) != std::string::npos);
      // A child killed (by the user, or by this process's own SIGINT/SIGTERM handler, while
      // SIGINT is ignored as in a background job) is no failure another attempt can mend.
      const bool killed = msg.find("(signal " + std::to_string(SIGKILL) + ",") != std::string::npos;
      if (!mesher || killed) throw;
      const std::string said = last_gmsh_error(text);
      if (crashed && !said.empty()) msg += "; Gmsh's last error: " + said;
      if (i == 0) {
        first_error = msg;
        std::vector<MeshAttempt> full = mesh_attempt_plan(build_options());
        plan.insert(plan.end(), full.begin() + 1, full.end());
      }
      last_error = msg;
      if (i == 0) r.first_failure = last_gmsh_error(text).empty() ? msg : last_gmsh_error(text);
    }
  }
  const std::string last = own_words(last_error);
  throw InputError(first_error + " (nor with the other " + std::to_string(plan.size() - 1) +
                   " choices of Gmsh's algorithms and sizes tried" +
                   (last != own_words(first_error) ? "; the last said: " + last : std::string()) + ")");
}

}  // namespace hbcli

