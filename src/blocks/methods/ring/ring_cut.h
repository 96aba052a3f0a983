// Ring slice, step 1: a closed ring (a solid torus, or one with tori taken out) cut open
// along one planar cross-section, so that it becomes a sweep between two planar caps that lie
// on top of each other. A first plane comes from the domain alone: two geodesically farthest
// seeds split the tets into two halves (the one nearer each seed), the interface between them
// is two discs across the ring, and the larger disc's best-fitting plane is the section (a few
// degrees off a true cross-section: sweep_ring.cpp refines it). Only the connected piece of the
// plane's section around its origin is cut (a plane through a ring's axis meets it twice); tets
// crossing it are split, and the nodes on it are doubled.
#pragma once
#include <string>
#include <vector>

#include "mesh/mesh_input.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct RingCut {
  MeshInput input;                 // the cut tets (no classification: surfaces by dihedral angle)
  std::vector<Index> source_node;  // per cut node: the mesh node it copies or the nearer end of
                                   // the edge it splits (for carrying the frames over)
  std::vector<Index> twin;         // per cut node: its copy on the other side of the cut, or -1
  Vec3 origin = Vec3::Zero(), normal = Vec3::UnitZ();  // the section plane
};

// Whether every connected piece of the boundary is a closed surface of genus 1 (V - E + F = 0):
// a solid torus, or one with tori taken out (a ring whose section has holes).
bool is_ring(const TetMesh &mesh);

// The first plane (origin on it, unit normal). Empty string on success, else why not.
std::string rough_section(const TetMesh &mesh, Vec3 &origin, Vec3 &normal);

// Cuts along the piece of the plane (origin, normal) around origin. Empty string on success,
// else why the ring cannot be cut there.
std::string cut_ring(const TetMesh &mesh, const Vec3 &origin, const Vec3 &normal, RingCut &out);

}  // namespace hb
