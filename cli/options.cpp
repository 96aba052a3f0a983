// Parsing of the command line (no external library): --name value, --name=value, -o value.
#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cctype>
#include <cstring>

namespace hbcli {
namespace {

bool parse_double(const std::string &s, double &out) {
  if (s.empty()) return false;
  errno = 0;
  char *end = nullptr;
  out = std::strtod(s.c_str(), &end);
  // ERANGE with a non-zero finite result is a subnormal (1e-320): a number, whose own checks
  // (the hex size's) say what is wrong with it; underflow to 0 or overflow to inf is refused.
  return (errno == 0 || (errno == ERANGE && out != 0)) && end && *end == '\0' && std::isfinite(out);
}

bool parse_int(const std::string &s, long long &out) {
  if (s.empty()) return false;
  errno = 0;
  char *end = nullptr;
  out = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}

// --block-method names, the hb_block_method values they stand for (0: auto).
struct BlockMethodName {
  const char *name;
  int value;
};
const BlockMethodName kBlockMethods[] = {
    {"auto", 0},  {"sweep", 1},    {"ring", 2},     {"graph-cells", 3},
    {"stepped", 4}, {"polycube", 5}, {"boundary-polycube", 6}, {"tet-split", 7},
};

bool parse_block_method(const std::string &s, long long &out) {
  for (const BlockMethodName &m : kBlockMethods)
    if (s == m.name) {
      out = m.value;
      return true;
    }
  return false;
}

std::string block_method_names() {
  std::string all;
  for (const BlockMethodName &m : kBlockMethods) all += (all.empty() ? "" : ", ") + std::string(m.name);
  return all;
}

bool parse_bool01(const std::string &s, int &out) {
  if (s == "1" || s == "on" || s == "yes" || s == "true") { out = 1; return true; }
  if (s == "0" || s == "off" || s == "no" || s == "false") { out = 0; return true; }
  return false;
}

}  // namespace

std::string help_text(const char *program) {
  std::string p = program ? program : "hexblocks";
  return
      "Usage: " + p + " [options] [INPUT]\n"
      "\n"
      "Turns a volume into a block-structured all-hex mesh through a 3D frame field.\n"
      "Without INPUT, meshes the bundled example cylinder.geo with --vtk --json and\n"
      "says what it wrote.\n"
      "\n"
      "INPUT is one of\n"
      "  CAD (meshed to tets by Gmsh, CAD classification kept): .geo .step .stp .brep .iges .igs\n"
      "  tet meshes read by Gmsh: .msh .mesh .vtk\n"
      "  closed surface triangulations (tetrahedralized by TetGen, features from\n"
      "  the dihedral angle): .stl .off .ply .smesh .poly\n"
      "\n"
      "Pipeline:\n"
      "  --stage S            stop after stage S: field, smooth, graph or blocks (default blocks)\n"
      "  --init M             frame initialisation: advancing-front, nearest-boundary or\n"
      "                       quadratic (default advancing-front)\n"
      "  --feature-angle D    dihedral deviation in degrees making a feature edge when the input\n"
      "                       has no CAD classification, (0,180) (default 30)\n"
      "  --iterations N       L-BFGS iteration limit of the smoothing, 0..1000000 (default 200)\n"
      "  --tolerance T        smoothing stops when |grad| < T*|grad0| or E falls by\n"
      "                       less than T*E over 5 iterations, (0,1) (default 1e-5)\n"
      "  --smooth-vars V      relative or absolute Euler angles (default relative)\n"
      "  --front-radius R     ball radius of the steadiness integral in mean edge lengths,\n"
      "                       [0.5,1000] (default 3)\n"
      "  --reconnect-distance D  boundary line reconnection distance in hex sizes, (0,10]\n"
      "                       (default 1)\n"
      "  --surfaces-first B   fill all surface frames before the volume, 0 or 1 (default 1)\n"
      "  --smooth-surface-nodes B  let surface frames turn about the normal, 0 or 1 (default 1)\n"
      "  --hex-size H         target hex edge length; 0 = the mean tet edge length (default 0)\n"
      "  --intervals-per-turn N  a curved boundary block edge gets at least N intervals per\n"
      "                       full turn; 0 = the hex size alone decides, 0..1000 (default 48)\n"
      "  --block-method M     block method: auto (the first that fits, in the engine's order) or\n"
      "                       one of sweep, ring, graph-cells, stepped, polycube,\n"
      "                       boundary-polycube, tet-split, which must fit or the blocks\n"
      "                       stage fails saying why (default auto)\n"
      "  --threads N          threads of the engine, 0 = all cores (default 0)\n"
      "  --no-work-limit      run even when the estimated tets or hexes exceed what memory holds\n"
      "\n"
      "Tetrahedral mesh of the input (CAD and surface inputs):\n"
      "  --size H             target tet edge length (default for CAD: sizes from the part's\n"
      "                       curvature and shortest curves, 3.5k-30k tets, or a .geo file's own\n"
      "                       sizes when they give 3k-60k; see the README; for surfaces the\n"
      "                       mean surface edge length, at most the size that gives about\n"
      "                       5000 tets)\n"
      "  --tets N             target number of tets instead of --size (one remesh at most)\n"
      "\n"
      "Outputs (PREFIX defaults to the input's base name, in the current directory):\n"
      "  -o, --output PREFIX  prefix of every file written (default: input base name);\n"
      "                       -o NAME.msh is the same as -o NAME\n"
      "                       PREFIX.msh        hex mesh, Gmsh 4.1 ASCII, whenever hexes exist:\n"
      "                                         hexes per input volume, boundary quads per input\n"
      "                                         surface, in the input's physical groups\n"
      "                                         (or one group each when it has none)\n"
      "  --vtk                PREFIX_field.vtk  frames (axis1/2/3) and node kind on the tets\n"
      "                       PREFIX_graph.vtk  singular lines and points\n"
      "                       PREFIX_hex.vtk    hexes with their scaled Jacobian (default off)\n"
      "  --json               PREFIX.json       report: sizes, seconds, memory, energies,\n"
      "                       singularities, blocks, quality (default off)\n"
      "  --png                PREFIX.png        picture rendered by gmsh under xvfb-run (default off)\n"
      "  --per-block          one physical group per block in PREFIX.msh (default: per input volume)\n"
      "  --quiet              no progress bar, no summary, no warnings (default off)\n"
      "  --verbose            Gmsh and TetGen messages on the terminal (default off)\n"
      "  -h, --help           this text\n"
      "  --version            versions of the tool and of the library\n"
      "\n"
      "A stage the library cannot do for this input: the tool says \"no hex mesh: the X stage\n"
      "cannot handle this model yet (stopped after Y); try ...\", writes what exists and exits 3\n"
      "(with --stage, only when X is the stage asked for or one before it).\n"
      "\n"
      "Exit status: 0 the hex mesh (or the stage given with --stage) was made, 1 error (input,\n"
      "meshing, engine, or an output asked for, such as --png, not made), 2 bad command line, 3 no hex mesh (or not the stage given with\n"
      "--stage): a stage the library cannot do for this input, 130 interrupted\n"
      "(Ctrl-C cancels the running stage and still writes what the earlier stages made).\n";
}

ParseResult parse_options(int argc, char **argv, Options &opt, std::string &error) {
  bool have_input = false;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-' && !(arg.size() > 1 && (std::isdigit((unsigned char)arg[1]) || arg[1] == '.'))) {
      std::string name = arg, value;
      bool has_inline = false;
      const size_t eq = arg.find('=');
      if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        has_inline = true;
      }
      auto flag = [&](bool &target) -> bool {
        if (has_inline) {
          error = "option " + name + " takes no value";
          return false;
        }
        target = true;
        return true;
      };
      auto take = [&]() -> bool {
        if (has_inline) return true;
        if (i + 1 >= argc) {
          error = "option " + name + " needs a value (see --help)";
          return false;
        }
        value = argv[++i];
        return true;
      };
      auto bad = [&](const char *what) {
        error = "option " + name + ": '" + value + "' is not " + what;
        return ParseResult::Error;
      };
      double d = 0;
      long long n = 0;
      int b = 0;
      if (name == "-h" || name == "--help") return ParseResult::Help;
      if (name == "--version") return ParseResult::Version;
      if (name == "--vtk") { if (!flag(opt.vtk)) return ParseResult::Error; continue; }
      if (name == "--json") { if (!flag(opt.json)) return ParseResult::Error; continue; }
      if (name == "--png") { if (!flag(opt.png)) return ParseResult::Error; continue; }
      if (name == "--per-block") { if (!flag(opt.per_block)) return ParseResult::Error; continue; }
      if (name == "--quiet" || name == "-q") { if (!flag(opt.quiet)) return ParseResult::Error; continue; }
      if (name == "--verbose" || name == "-v") { if (!flag(opt.verbose)) return ParseResult::Error; continue; }
      if (name == "--no-work-limit") { if (!flag(opt.no_work_limit)) return ParseResult::Error; continue; }

      if (name == "--stage") {
        if (!take()) return ParseResult::Error;
        if (value == "field") opt.stage = StopStage::Field;
        else if (value == "smooth") opt.stage = StopStage::Smooth;
        else if (value == "graph") opt.stage = StopStage::Graph;
        else if (value == "blocks") opt.stage = StopStage::Blocks;
        else return bad("field, smooth, graph or blocks");
        opt.stage_explicit = true;
      } else if (name == "--init") {
        if (!take()) return ParseResult::Error;
        if (value == "advancing-front") opt.init_method = 0;
        else if (value == "nearest-boundary") opt.init_method = 1;
        else if (value == "quadratic") opt.init_method = 2;
        else return bad("advancing-front, nearest-boundary or quadratic");
      } else if (name == "--smooth-vars") {
        if (!take()) return ParseResult::Error;
        if (value == "absolute") opt.smooth_vars = 0;
        else if (value == "relative") opt.smooth_vars = 1;
        else return bad("relative or absolute");
      } else if (name == "--feature-angle") {
        if (!take()) return ParseResult::Error;
        if (!parse_double(value, d)) return bad("a number");
        opt.feature_angle = d;
      } else if (name == "--tolerance") {
        if (!take()) return ParseResult::Error;
        if (!parse_double(value, d)) return bad("a number");
        opt.tolerance = d;
      } else if (name == "--hex-size") {
        if (!take()) return ParseResult::Error;
        if (!parse_double(value, d)) return bad("a number");
        opt.hex_size = d;
      } else if (name == "--front-radius") {
        if (!take()) return ParseResult::Error;
        if (!parse_double(value, d)) return bad("a number");
        opt.front_radius = d;
      } else if (name == "--reconnect-distance") {
        if (!take()) return ParseResult::Error;
        if (!parse_double(value, d)) return bad("a number");
        opt.reconnect_distance = d;
      } else if (name == "--size") {
        if (!take()) return ParseResult::Error;
        if (!parse_double(value, d) || !(d > 0)) return bad("a positive number");
        opt.size = d;
      } else if (name == "--iterations") {
        if (!take()) return ParseResult::Error;
        if (!parse_int(value, n)) return bad("an integer");
        opt.iterations = n;
      } else if (name == "--intervals-per-turn") {
        if (!take()) return ParseResult::Error;
        if (!parse_int(value, n)) return bad("an integer");
        opt.intervals_per_turn = n;
      } else if (name == "--block-method") {
        if (!take()) return ParseResult::Error;
        if (!parse_block_method(value, n)) return bad(("one of " + block_method_names()).c_str());
        opt.block_method = n;
      } else if (name == "--threads") {
        if (!take()) return ParseResult::Error;
        if (!parse_int(value, n)) return bad("an integer");
        opt.threads = n;
      } else if (name == "--tets") {
        if (!take()) return ParseResult::Error;
        if (!parse_int(value, n) || n <= 0) return bad("a positive integer");
        opt.tets = n;
      } else if (name == "--surfaces-first") {
        if (!take()) return ParseResult::Error;
        if (!parse_bool01(value, b)) return bad("0 or 1");
        opt.surfaces_first = b;
      } else if (name == "--smooth-surface-nodes") {
        if (!take()) return ParseResult::Error;
        if (!parse_bool01(value, b)) return bad("0 or 1");
        opt.smooth_surface_nodes = b;
      } else if (name == "-o" || name == "--output") {
        if (!take()) return ParseResult::Error;
        if (value.empty()) return bad("a file prefix");
        opt.output = value;
        // "-o NAME.msh" names the mesh file: the prefix of every file is NAME.
        if (value.size() > 4 && value.compare(value.size() - 4, 4, ".msh") == 0) opt.output.resize(value.size() - 4);
      } else {
        error = "unknown option " + name + " (see --help)";
        return ParseResult::Error;
      }
    } else {
      if (have_input) {
        error = "more than one input file given ('" + opt.input + "' and '" + arg + "')";
        return ParseResult::Error;
      }
      opt.input = arg;
      have_input = true;
    }
  }
  if (opt.size && opt.tets) {
    error = "--size and --tets exclude each other";
    return ParseResult::Error;
  }
  if (opt.quiet && opt.verbose) {
    error = "--quiet and --verbose exclude each other";
    return ParseResult::Error;
  }
  opt.demo = !have_input;
  return ParseResult::Run;
}

}  // namespace hbcli
