// Gmsh 4.8's tet meshing fails on some inputs at one size or with one algorithm and succeeds at a
// neighbouring one (PLC errors "a segment and a facet intersect", overlapping facets, crashes):
// the CAD path tries a fixed list of (size factor, 2D algorithm, 3D algorithm) in turn.
#pragma once
#include <string>
#include <vector>

namespace hbcli {

struct MeshAttempt {
  double size_factor = 1;  // on every size the attempt chooses
  int algorithm_2d = 6;    // Gmsh's Mesh.Algorithm
  int algorithm_3d = 1;    // Gmsh's Mesh.Algorithm3D
};

// The attempts in their fixed order: the chosen size first, with every 2D and 3D algorithm this
// Gmsh build has (build_options: its General.BuildOptions, which say whether Netgen and Mmg are
// there for Frontal and MMG3D), then sizes 10% and 20% either side.
std::vector<MeshAttempt> mesh_attempt_plan(const std::string &build_options);

// "Frontal-Delaunay 2D, Delaunay 3D" (and ", size x0.9" when the factor is not 1).
std::string describe(const MeshAttempt &a);

}  // namespace hbcli

#include <cstddef>
#include <functional>

namespace hbcli {

// In the child: while alive, Gmsh's terminal output goes into the parent's log file (capture),
// so that its own error message survives a crash; meshing_starts() marks the point after which a
// failure is the mesher's (retried) rather than the reader's (not retried).
class GmshLog {
 public:
  GmshLog(int fd, bool capture);
  ~GmshLog();
  GmshLog(const GmshLog &) = delete;
  GmshLog &operator=(const GmshLog &) = delete;
  bool captures() const { return saved_[0] >= 0; }
  void meshing_starts() const;

 private:
  int fd_;
  int saved_[2] = {-1, -1};
};

// Text the child puts before a meshing failure it throws, so that the parent retries it.
extern const char *const kMeshingFailed;

struct AttemptsResult {
  std::string answer;     // the successful child's answer
  MeshAttempt attempt;
  std::size_t index = 0;  // 1-based
  std::string first_failure;  // what the first attempt's failure said, when index > 1
};

// Runs work(attempt, log_fd, answer) in a child process (run_isolated) for each attempt of the
// plan until one succeeds. A failure before meshing starts, or one that is not the mesher's, is
// thrown at once; when every attempt fails, InputError says so with Gmsh's own first message.
AttemptsResult run_mesh_attempts(const std::string &what, bool quiet,
                                 const std::function<void(const MeshAttempt &, int, std::string &)> &work);

}  // namespace hbcli
