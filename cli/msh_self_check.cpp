#include "msh_self_check.h"

#include <fstream>
#include <sstream>
#include <unordered_map>

#include "input_mesh.h"

namespace hbcli {
namespace {

class Lines {
 public:
  Lines(std::ifstream &in, const std::string &path) : in_(in), path_(path) {}
  bool next(std::string &line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  long number() const { return number_; }
  [[noreturn]] void refuse(const std::string &what) const {
    throw InputError("'" + path_ + "' line " + std::to_string(number_) + ": " + what);
  }

 private:
  std::ifstream &in_;
  const std::string &path_;
  long number_ = 0;
};

bool is_end(const std::string &line, const char *section) { return line.rfind(section, 0) == 0; }

// Numbers of one line, at most n of them.
int read_numbers(const std::string &line, long long *out, int n) {
  std::istringstream s(line);
  int k = 0;
  while (k < n && s >> out[k]) ++k;
  return k;
}

// Node ids seen so far: the line of each, to name both lines of a duplicate.
struct NodeIds {
  std::unordered_map<long long, long> line_of;
  void add(long long id, const Lines &lines) {
    const auto ins = line_of.emplace(id, lines.number());
    if (!ins.second)
      lines.refuse("node " + std::to_string(id) + " is defined twice (first at line " +
                   std::to_string(ins.first->second) + "); Gmsh would keep the last one silently");
  }
};

// The section's element/node lines up to its $End line; refuses a count that differs from them.
void count_up_to_end(Lines &lines, const char *end, long long expected, const char *what) {
  std::string line;
  long long seen = 0;
  while (lines.next(line) && !is_end(line, end)) ++seen;
  if (seen != expected)
    lines.refuse(std::string(what) + ": the count says " + std::to_string(expected) + ", " + std::to_string(seen) +
                 " lines follow");
}

void msh2_nodes(Lines &lines, NodeIds &ids) {
  std::string line;
  long long n = 0;
  if (!lines.next(line) || read_numbers(line, &n, 1) != 1) return;
  long long seen = 0;
  while (lines.next(line) && !is_end(line, "$EndNodes")) {
    long long id = 0;
    if (read_numbers(line, &id, 1) == 1) ids.add(id, lines);
    ++seen;
  }
  if (seen != n)
    lines.refuse("$Nodes: the count says " + std::to_string(n) + ", " + std::to_string(seen) + " lines follow");
}

void msh2_elements(Lines &lines) {
  std::string line;
  long long n = 0;
  if (!lines.next(line) || read_numbers(line, &n, 1) != 1) return;
  count_up_to_end(lines, "$EndElements", n, "$Elements");
}

// 4.1: header "blocks total min max", then per block "dim tag (parametric|type) count" and its
// lines (nodes: count tag lines, then count coordinate lines).
void msh41_section(Lines &lines, NodeIds *ids, const char *end, const char *what) {
  std::string line;
  long long h[4] = {0, 0, 0, 0};
  if (!lines.next(line) || read_numbers(line, h, 4) < 2) return;
  long long total = 0;
  for (long long b = 0; b < h[0]; ++b) {
    long long bh[4] = {0, 0, 0, 0};
    if (!lines.next(line) || is_end(line, end)) lines.refuse(std::string(what) + ": fewer entity blocks than the " + std::to_string(h[0]) + " announced");
    if (read_numbers(line, bh, 4) != 4 || bh[3] < 0) return;  // Gmsh reports malformed headers itself
    total += bh[3];
    if (ids) {
      for (long long k = 0; k < bh[3]; ++k) {
        if (!lines.next(line) || is_end(line, end)) lines.refuse(std::string(what) + ": a block has fewer lines than its count");
        long long id = 0;
        if (read_numbers(line, &id, 1) == 1) ids->add(id, lines);
      }
    }
    for (long long k = 0; k < bh[3]; ++k)
      if (!lines.next(line) || is_end(line, end)) lines.refuse(std::string(what) + ": a block has fewer lines than its count");
  }
  if (total != h[1])
    lines.refuse(std::string(what) + ": the header says " + std::to_string(h[1]) + ", its blocks hold " + std::to_string(total));
  long long extra = 0;
  while (lines.next(line) && !is_end(line, end)) ++extra;
  if (extra != 0)
    lines.refuse(std::string(what) + ": " + std::to_string(extra) + " lines follow the last of its " + std::to_string(h[0]) +
                 " blocks, beyond the blocks' counts");
}

}  // namespace

void check_msh_self_consistency(const std::string &path) {
  std::ifstream in(path);
  if (!in) return;
  Lines lines(in, path);
  std::string line;
  if (!lines.next(line) || !is_end(line, "$MeshFormat") || !lines.next(line)) return;
  double version = 0;
  int file_type = -1;
  std::istringstream(line) >> version >> file_type;
  const bool v2 = version >= 2.0 && version < 3.0, v41 = version >= 4.1 && version < 4.2;
  if (file_type != 0 || !(v2 || v41)) return;
  NodeIds ids;
  while (lines.next(line)) {
    if (is_end(line, "$Nodes")) {
      if (v2) msh2_nodes(lines, ids);
      else msh41_section(lines, &ids, "$EndNodes", "$Nodes");
    } else if (is_end(line, "$Elements")) {
      if (v2) msh2_elements(lines);
      else msh41_section(lines, nullptr, "$EndElements", "$Elements");
    }
  }
}

}  // namespace hbcli
