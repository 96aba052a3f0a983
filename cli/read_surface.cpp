// Small readers for surface triangulations. They read the whole file, check every count
// against what is there and never index out of range.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "input_mesh.h"
#include "surface.h"

namespace hbcli {
namespace {

std::string slurp(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A number read from a file, for a message: any double, even one no integer type holds.
std::string number_text(double v) {
  std::ostringstream ss;
  ss.precision(17);
  ss << v;
  return ss.str();
}

// Whitespace tokens of text with '#' comments removed, with line numbers for messages.
struct Tokens {
  std::vector<std::string> tok;
  std::vector<int> line;
  size_t pos = 0;
  std::string path;
  Tokens(const std::string &text, const std::string &p, bool hash_comments) : path(p) {
    std::istringstream in(text);
    std::string l;
    int n = 0;
    while (std::getline(in, l)) {
      ++n;
      if (hash_comments) {
        const size_t h = l.find('#');
        if (h != std::string::npos) l.resize(h);
      }
      std::istringstream ls(l);
      std::string t;
      while (ls >> t) {
        tok.push_back(t);
        line.push_back(n);
      }
    }
  }
  bool done() const { return pos >= tok.size(); }
  [[noreturn]] void fail(const std::string &what) const {
    if (done()) throw InputError("'" + path + "' is truncated: expected " + what + " at the end of the file");
    throw InputError("'" + path + "', line " + std::to_string(line[pos]) + ": expected " + what + ", found '" +
                     tok[pos] + "'");
  }
  const std::string &next(const std::string &what) {
    if (done()) fail(what);
    return tok[pos++];
  }
  double real(const std::string &what) {
    if (done()) fail(what);
    char *end = nullptr;
    const double v = std::strtod(tok[pos].c_str(), &end);
    if (!end || *end) fail(what);
    ++pos;
    return v;
  }
  long long integer(const std::string &what) {
    if (done()) fail(what);
    char *end = nullptr;
    const long long v = std::strtoll(tok[pos].c_str(), &end, 10);
    if (!end || *end) fail(what);
    ++pos;
    return v;
  }
  void expect(const char *word) {
    if (done() || tok[pos] != word) fail(std::string("'") + word + "'");
    ++pos;
  }
};

const long long kMaxCount = 1LL << 31;

void check_count(long long n, const char *what, const std::string &path) {
  if (n < 0 || n > kMaxCount) throw InputError("'" + path + "': impossible number of " + what + " (" + std::to_string(n) + ")");
}

// Adds polygon `poly` (0-based) as a fan of triangles.
void add_polygon(Surface &s, const std::vector<int64_t> &poly, const std::string &path) {
  if (poly.size() < 3) throw InputError("'" + path + "': a face has fewer than 3 vertices");
  for (size_t k = 1; k + 1 < poly.size(); ++k) s.tris.insert(s.tris.end(), {poly[0], poly[k], poly[k + 1]});
}

}  // namespace

Surface read_stl(const std::string &path) {
  const std::string data = slurp(path);
  Surface s;
  // Binary: an 80-byte header, a uint32 count, 50 bytes per triangle.
  const bool looks_ascii = data.compare(0, 5, "solid") == 0 && data.find("facet") != std::string::npos;
  if (!looks_ascii) {
    if (data.compare(0, 5, "solid") == 0 && data.size() < 84)
      throw InputError("'" + path + "' is an ASCII STL without any facet (truncated?)");
    if (data.size() < 84) throw InputError("'" + path + "' is truncated: a binary STL needs at least 84 bytes, it has " + std::to_string(data.size()));
    uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    const uint64_t need = 84 + 50ull * n;
    if (data.size() < need)
      throw InputError("'" + path + "' is truncated: " + std::to_string(n) + " triangles need " + std::to_string(need) +
                       " bytes, the file has " + std::to_string(data.size()));
    if (n == 0) throw InputError("'" + path + "' holds no triangle");
    for (uint32_t t = 0; t < n; ++t) {
      const char *p = data.data() + 84 + 50ull * t + 12;
      for (int v = 0; v < 3; ++v) {
        float c[3];
        std::memcpy(c, p + 12 * v, 12);
        for (float x : c) s.xyz.push_back(double(x));
        s.tris.push_back(int64_t(3 * t + uint32_t(v)));
      }
    }
    return s;
  }
  Tokens tk(data, path, false);
  tk.expect("solid");
  // The name may be several words: skip to the first "facet" or "endsolid".
  while (!tk.done() && tk.tok[tk.pos] != "facet" && tk.tok[tk.pos] != "endsolid") ++tk.pos;
  bool ended = false;
  while (!tk.done()) {
    const std::string &w = tk.next("'facet' or 'endsolid'");
    if (w == "endsolid") { ended = true; break; }
    if (w != "facet") { --tk.pos; tk.fail("'facet' or 'endsolid'"); }
    tk.expect("normal");
    for (int k = 0; k < 3; ++k) tk.real("a normal component");
    tk.expect("outer");
    tk.expect("loop");
    for (int v = 0; v < 3; ++v) {
      tk.expect("vertex");
      for (int k = 0; k < 3; ++k) s.xyz.push_back(tk.real("a vertex coordinate"));
      s.tris.push_back(int64_t(s.xyz.size() / 3 - 1));
    }
    tk.expect("endloop");
    tk.expect("endfacet");
  }
  if (!ended) throw InputError("'" + path + "' is truncated: no 'endsolid'");
  if (s.tris.empty()) throw InputError("'" + path + "' holds no triangle");
  return s;
}

Surface read_off(const std::string &path) {
  Tokens tk(slurp(path), path, true);
  if (tk.done()) throw InputError("'" + path + "' holds nothing (no OFF header)");
  const std::string head = tk.next("'OFF'");
  if (head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0 || head.find('4') != std::string::npos ||
      head.find("ST") != std::string::npos)
    throw InputError("'" + path + "': not an OFF file (header '" + head + "')");
  const bool colors = head.find('C') != std::string::npos, normals = head.find('N') != std::string::npos;
  const long long nv = tk.integer("the number of vertices"), nf = tk.integer("the number of faces");
  tk.integer("the number of edges");
  check_count(nv, "vertices", path);
  check_count(nf, "faces", path);
  if (nv == 0 || nf == 0) throw InputError("'" + path + "' holds no face");
  Surface s;
  s.xyz.reserve(size_t(3 * nv));
  for (long long i = 0; i < nv; ++i) {
    for (int k = 0; k < 3; ++k) s.xyz.push_back(tk.real("a vertex coordinate"));
    if (normals) for (int k = 0; k < 3; ++k) tk.real("a normal component");
    if (colors) for (int k = 0; k < 4; ++k) tk.real("a colour component");
  }
  for (long long f = 0; f < nf; ++f) {
    const size_t line_start = tk.pos;
    const long long k = tk.integer("a face's vertex count");
    if (k < 3 || k > 1000) throw InputError("'" + path + "', line " + std::to_string(tk.line[line_start]) + ": face with " + std::to_string(k) + " vertices");
    std::vector<int64_t> poly;
    for (long long j = 0; j < k; ++j) {
      const long long v = tk.integer("a vertex index");
      if (v < 0 || v >= nv) throw InputError("'" + path + "', line " + std::to_string(tk.line[tk.pos - 1]) + ": vertex index " + std::to_string(v) + " out of range");
      poly.push_back(v);
    }
    // Optional face colour: skip the rest of the line.
    while (!tk.done() && tk.line[tk.pos] == tk.line[line_start]) ++tk.pos;
    add_polygon(s, poly, path);
  }
  return s;
}

Surface read_ply(const std::string &path) {
  const std::string data = slurp(path);
  if (data.compare(0, 3, "ply") != 0) throw InputError("'" + path + "': not a PLY file (no 'ply' header)");
  const size_t end_header = data.find("end_header");
  if (end_header == std::string::npos) throw InputError("'" + path + "' is truncated: no 'end_header'");
  size_t body = data.find('\n', end_header);
  if (body == std::string::npos) throw InputError("'" + path + "' is truncated after its header");
  ++body;

  struct Prop { std::string name, type, count_type; bool list = false; };
  struct Elem { std::string name; long long count = 0; std::vector<Prop> props; };
  std::vector<Elem> elems;
  std::string format;
  std::istringstream hs(data.substr(0, end_header));
  std::string line;
  while (std::getline(hs, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "format") ls >> format;
    else if (w == "element") {
      Elem e;
      ls >> e.name >> e.count;
      if (!ls) throw InputError("'" + path + "': bad PLY element line '" + line + "'");
      check_count(e.count, "elements", path);
      elems.push_back(e);
    } else if (w == "property") {
      if (elems.empty()) throw InputError("'" + path + "': PLY property before any element");
      Prop p;
      ls >> p.type;
      if (p.type == "list") { p.list = true; ls >> p.count_type >> p.type; }
      ls >> p.name;
      if (!ls) throw InputError("'" + path + "': bad PLY property line '" + line + "'");
      elems.back().props.push_back(p);
    }
  }
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian") throw InputError("'" + path + "': unknown PLY format '" + format + "'");

  auto type_size = [&](const std::string &t) -> int {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    throw InputError("'" + path + "': unknown PLY type '" + t + "'");
  };
  Tokens tk(ascii ? data.substr(body) : std::string(), path, false);
  size_t off = body;
  auto value = [&](const std::string &t) -> double {
    if (ascii) return tk.real("a PLY value");
    const int n = type_size(t);
    if (off + size_t(n) > data.size()) throw InputError("'" + path + "' is truncated inside its binary data");
    unsigned char b[8];
    std::memcpy(b, data.data() + off, size_t(n));
    off += size_t(n);
    const bool host_little = [] { const uint16_t x = 1; unsigned char c; std::memcpy(&c, &x, 1); return c == 1; }();
    if (big == host_little) for (int i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    if (t == "char" || t == "int8") { int8_t v; std::memcpy(&v, b, 1); return v; }
    if (t == "uchar" || t == "uint8") return b[0];
    if (t == "short" || t == "int16") { int16_t v; std::memcpy(&v, b, 2); return v; }
    if (t == "ushort" || t == "uint16") { uint16_t v; std::memcpy(&v, b, 2); return v; }
    if (t == "int" || t == "int32") { int32_t v; std::memcpy(&v, b, 4); return v; }
    if (t == "uint" || t == "uint32") { uint32_t v; std::memcpy(&v, b, 4); return v; }
    if (t == "float" || t == "float32") { float v; std::memcpy(&v, b, 4); return double(v); }
    double v; std::memcpy(&v, b, 8); return v;
  };

  Surface s;
  long long nv = -1;
  bool faces_seen = false;
  for (const Elem &e : elems) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if (is_vertex) nv = e.count;
    // Nothing to read: a count of 2^31 would only spin. (Not for the vertices: those without
    // x, y, z are refused below -- skipping them let faces refer to vertices never read.)
    if (e.props.empty() && !is_vertex) continue;
    for (long long i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      int have = 0;
      for (const Prop &p : e.props) {
        if (p.list) {
          const double k = value(p.count_type);
          if (!(k >= 0 && k <= 1000)) throw InputError("'" + path + "': bad PLY list length");
          std::vector<int64_t> poly;
          for (int j = 0; j < int(k); ++j) {
            const double v = value(p.type);
            if (is_face && (p.name == "vertex_indices" || p.name == "vertex_index")) {
              if (!(v >= 0 && v < double(nv))) throw InputError("'" + path + "': PLY face refers to vertex " + number_text(v) + " out of range");
              poly.push_back(int64_t(v));
            }
          }
          if (!poly.empty()) { add_polygon(s, poly, path); faces_seen = true; }
        } else {
          const double v = value(p.type);
          if (is_vertex) {
            if (p.name == "x") { xyz[0] = v; have |= 1; }
            else if (p.name == "y") { xyz[1] = v; have |= 2; }
            else if (p.name == "z") { xyz[2] = v; have |= 4; }
          }
        }
      }
      if (is_vertex) {
        if (have != 7) throw InputError("'" + path + "': PLY vertices lack x, y or z");
        s.xyz.insert(s.xyz.end(), xyz, xyz + 3);
      }
    }
  }
  if (nv <= 0 || !faces_seen) throw InputError("'" + path + "' holds no face");
  return s;
}

Surface read_tetgen_plc(const std::string &path) {
  const bool smesh = path.size() > 6 && path.compare(path.size() - 6, 6, ".smesh") == 0;
  Tokens tk(slurp(path), path, true);
  if (tk.done()) throw InputError("'" + path + "' holds nothing");
  Surface s;
  long long np = tk.integer("the number of nodes");
  const long long dim = tk.integer("the dimension");
  const long long nattr = tk.integer("the number of attributes");
  const long long nmark = tk.integer("the number of boundary markers");
  if (dim != 3 && !(np == 0)) throw InputError("'" + path + "': dimension " + std::to_string(dim) + ", only 3 is supported");
  check_count(np, "nodes", path);
  long long base = -1;
  auto read_nodes = [&](Tokens &t, long long n, long long na, long long nm) {
    // (checked: na + 1 and base + i must not overflow -- found by tests/fuzz/fuzz_read_poly)
    check_count(na, "node attributes", t.path);
    check_count(nm, "boundary markers", t.path);
    for (long long i = 0; i < n; ++i) {
      const long long id = t.integer("a node index");
      if (base < 0) {
        if (id != 0 && id != 1) throw InputError("'" + t.path + "': the first node index must be 0 or 1 (found " + std::to_string(id) + ")");
        base = id;
      }
      if (id != base + i) throw InputError("'" + t.path + "': node indices must be consecutive (found " + std::to_string(id) + ")");
      for (int k = 0; k < 3; ++k) s.xyz.push_back(t.real("a node coordinate"));
      for (long long a = 0; a < na + (nm > 0 ? 1 : 0); ++a) t.real("a node attribute or marker");
    }
  };
  if (np == 0) {  // the nodes are in the .node file beside it
    const std::string node_path = path.substr(0, path.find_last_of('.')) + ".node";
    std::ifstream probe(node_path);
    if (!probe) throw InputError("'" + path + "' has its nodes in '" + node_path + "', which cannot be opened");
    Tokens nt(slurp(node_path), node_path, true);
    const long long n = nt.integer("the number of nodes");
    nt.integer("the dimension");
    const long long na = nt.integer("the number of attributes"), nm = nt.integer("the number of boundary markers");
    check_count(n, "nodes", node_path);
    read_nodes(nt, n, na, nm);
    np = n;
  } else {
    read_nodes(tk, np, nattr, nmark);
  }
  if (np == 0) throw InputError("'" + path + "' holds no node");
  const long long nf = tk.integer("the number of facets");
  const long long fmark = tk.integer("the facet boundary-marker flag");
  check_count(nf, "facets", path);
  if (nf == 0) throw InputError("'" + path + "' holds no facet");
  auto polygon = [&]() {
    const long long k = tk.integer("a polygon's vertex count");
    if (k < 1 || k > 100000) throw InputError("'" + path + "': polygon with " + std::to_string(k) + " vertices");
    std::vector<int64_t> poly;
    for (long long j = 0; j < k; ++j) {
      const long long v = tk.integer("a vertex index");
      if (v < base || v - base >= np) throw InputError("'" + path + "': vertex index out of range");
      poly.push_back(v - base);
    }
    return poly;
  };
  for (long long f = 0; f < nf; ++f) {
    if (smesh) {
      add_polygon(s, polygon(), path);
      if (fmark > 0 && !tk.done() && tk.line[tk.pos] == tk.line[tk.pos - 1]) tk.integer("a facet marker");
    } else {
      const size_t start = tk.pos;
      const long long npoly = tk.integer("a facet's polygon count");
      long long nholes = 0;
      if (!tk.done() && tk.line[tk.pos] == tk.line[start]) nholes = tk.integer("a facet's hole count");
      if (!tk.done() && tk.line[tk.pos] == tk.line[start]) tk.integer("a facet marker");
      if (npoly < 1 || npoly > 100000) throw InputError("'" + path + "': facet with " + std::to_string(npoly) + " polygons");
      if (nholes != 0) throw InputError("'" + path + "': facets with holes are not supported");
      for (long long p = 0; p < npoly; ++p) {
        std::vector<int64_t> poly = polygon();
        if (poly.size() >= 3) add_polygon(s, poly, path);  // segments (2 vertices) are no faces
      }
    }
  }
  // The hole list (points inside cavities TetGen must leave empty); region attributes after it
  // are not needed.
  const long long nholes = tk.done() ? 0 : tk.integer("the number of holes");
  check_count(nholes, "holes", path);
  for (long long h = 0; h < nholes; ++h) {
    tk.integer("a hole number");
    for (int k = 0; k < 3; ++k) s.holes.push_back(tk.real("a hole coordinate"));
  }
  return s;
}

void clean_and_validate(Surface &s, const std::string &path) {
  // The readers check their indices; this keeps the code below safe from any that does not.
  for (int64_t v : s.tris)
    if (v < 0 || v >= s.num_vertices())
      throw InputError("'" + path + "': a triangle refers to vertex " + std::to_string(v) + " of " +
                       std::to_string(s.num_vertices()));
  for (double c : s.xyz)
    if (!std::isfinite(c)) throw InputError("'" + path + "' has a non-finite coordinate");
  // Merge equal points, then drop unused ones.
  std::map<std::array<double, 3>, int64_t> where;
  std::vector<int64_t> map(s.xyz.size() / 3);
  std::vector<double> xyz;
  for (size_t i = 0; i < map.size(); ++i) {
    const std::array<double, 3> p{s.xyz[3 * i], s.xyz[3 * i + 1], s.xyz[3 * i + 2]};
    auto it = where.find(p);
    if (it == where.end()) {
      it = where.emplace(p, int64_t(xyz.size() / 3)).first;
      xyz.insert(xyz.end(), p.begin(), p.end());
    }
    map[i] = it->second;
  }
  for (int64_t &v : s.tris) v = map[size_t(v)];
  std::vector<int64_t> used(xyz.size() / 3, -1);
  int64_t next = 0;
  for (int64_t v : s.tris)
    if (used[size_t(v)] < 0) used[size_t(v)] = next++;
  s.xyz.assign(size_t(3 * next), 0.0);
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i] >= 0)
      for (int k = 0; k < 3; ++k) s.xyz[size_t(3 * used[i] + k)] = xyz[3 * i + size_t(k)];
  for (int64_t &v : s.tris) v = used[size_t(v)];

  if (s.num_triangles() < 4 || s.num_vertices() < 4)
    throw InputError("'" + path + "' has " + std::to_string(s.num_triangles()) + " triangles: too few to close a volume");
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (size_t i = 0; i < s.xyz.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], s.xyz[i]);
    hi[i % 3] = std::max(hi[i % 3], s.xyz[i]);
  }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  std::map<std::pair<int64_t, int64_t>, int> edges;
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    const int64_t *v = &s.tris[size_t(3 * t)];
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      throw InputError("'" + path + "': triangle " + std::to_string(t) + " repeats a vertex (degenerate)");
    const double *a = &s.xyz[size_t(3 * v[0])], *b = &s.xyz[size_t(3 * v[1])], *c = &s.xyz[size_t(3 * v[2])];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if (std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) <= 1e-14 * diag * diag)
      throw InputError("'" + path + "': triangle " + std::to_string(t) + " has zero area");
    for (int k = 0; k < 3; ++k) {
      int64_t p = v[k], q = v[(k + 1) % 3];
      if (p > q) std::swap(p, q);
      ++edges[{p, q}];
    }
  }
  for (const auto &e : edges)
    if (e.second != 2)
      throw InputError("'" + path + "' is not a closed manifold surface: edge " + std::to_string(e.first.first) + "-" +
                       std::to_string(e.first.second) + " is shared by " + std::to_string(e.second) +
                       " triangle(s), not 2");
}

double enclosed_volume(const Surface &s) {
  double v = 0;
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    const double *a = &s.xyz[size_t(3 * s.tris[size_t(3 * t)])], *b = &s.xyz[size_t(3 * s.tris[size_t(3 * t + 1)])],
                 *c = &s.xyz[size_t(3 * s.tris[size_t(3 * t + 2)])];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return std::fabs(v) / 6.0;
}

double mean_edge_length(const Surface &s) {
  double sum = 0;
  for (int64_t t = 0; t < s.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const double *a = &s.xyz[size_t(3 * s.tris[size_t(3 * t + k)])], *b = &s.xyz[size_t(3 * s.tris[size_t(3 * t + (k + 1) % 3)])];
      sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  return s.num_triangles() ? sum / double(3 * s.num_triangles()) : 0.0;
}

}  // namespace hbcli
