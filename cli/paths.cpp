#include "paths.h"

#include "input_mesh.h"

#include <unistd.h>

#include <climits>

namespace hbcli {
namespace {

bool readable(const std::string &p) { return access(p.c_str(), R_OK) == 0; }

std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string p(buf, size_t(n));
  const size_t slash = p.find_last_of('/');
  return slash == std::string::npos ? "" : p.substr(0, slash);
}

}  // namespace

std::string bundled_example() {
  const std::string name = "cylinder.geo";
  const std::string dir = executable_dir();
  if (!dir.empty()) {
#ifdef HB_CLI_EXAMPLES_FROM_BIN
    const std::string installed = dir + "/" HB_CLI_EXAMPLES_FROM_BIN "/" + name;
    if (readable(installed)) return installed;
#endif
  }
#ifdef HB_CLI_SOURCE_EXAMPLES
  const std::string source = std::string(HB_CLI_SOURCE_EXAMPLES) + "/" + name;
  if (readable(source)) return source;
#endif
  return "";
}

std::string default_prefix(const std::string &input) {
  const size_t slash = input.find_last_of('/');
  std::string base = slash == std::string::npos ? input : input.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base.empty() ? "hexblocks" : base;
}

std::string script_input_notice(const std::string &input) {
  // file_extension() lower-cases, as the reader dispatch does: x.GEO runs as a script too.
  if (file_extension(input) != ".geo") return "";
  return input + " is a Gmsh script: it runs as a program with your rights (System and SystemCall run shell "
                 "commands); read only .geo files you trust, and .step, .brep, .msh or .stl files from others";
}

}  // namespace hbcli
