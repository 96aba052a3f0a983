#include "msh2_check.h"

#include <fstream>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "input_mesh.h"

namespace hbcli {

void check_msh2_node_references(const std::string &path) {
  std::ifstream in(path);
  if (!in) return;  // the reader reports unreadable files itself
  std::string line;
  if (!std::getline(in, line) || line.rfind("$MeshFormat", 0) != 0) return;
  double version = 0;
  int file_type = -1;
  {
    if (!std::getline(in, line)) return;
    std::istringstream f(line);
    // Gmsh reads any file type but 0 as binary: on a text file it then takes characters for
    // counts and dies of an uncaught std::bad_alloc (tests/fuzz/fuzz_read_gmsh found it).
    if (f >> version >> file_type && file_type != 0 && file_type != 1)
      throw InputError("'" + path + "': $MeshFormat gives file type " + std::to_string(file_type) +
                       "; only 0 (ASCII) and 1 (binary) exist");
  }
  if (!(version >= 2.0 && version < 3.0) || file_type != 0) return;
  std::unordered_set<long long> nodes;
  while (std::getline(in, line)) {
    if (line.rfind("$Nodes", 0) == 0) {
      long long n = 0;
      if (!(in >> n)) return;
      for (long long i = 0; i < n; ++i) {
        long long tag;
        double x, y, z;
        if (!(in >> tag >> x >> y >> z)) return;  // truncated: Gmsh says so without crashing
        nodes.insert(tag);
      }
    } else if (line.rfind("$Elements", 0) == 0) {
      long long n = 0;
      if (!(in >> n)) return;
      std::getline(in, line);
      for (long long i = 0; i < n && std::getline(in, line); ++i) {
        std::istringstream e(line);
        long long tag = 0, type = 0, ntags = 0, v = 0;
        if (!(e >> tag >> type >> ntags) || ntags < 0) return;
        for (long long k = 0; k < ntags; ++k) e >> v;
        while (e >> v)
          if (!nodes.count(v))
            throw InputError("'" + path + "': element " + std::to_string(tag) + " refers to node " +
                             std::to_string(v) + ", which the file does not define");
      }
      return;
    }
  }
}

}  // namespace hbcli
