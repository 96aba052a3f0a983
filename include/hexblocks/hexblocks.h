/*
 * HexBlocks — block-structured all-hexahedral meshing through 3D frame fields.
 *
 * The public C ABI. It compiles as C99 and as C++; it holds no C++ type.
 *
 * Model (after SQLite and zstd):
 *   - one opaque handle, hb_context, per independent job; different threads may use
 *     different contexts at the same time, one context must not be used by two threads at once;
 *   - every call returns an hb_status; hb_last_error(ctx) holds a specific message;
 *   - parameters are keys of an enum with typed setters and getters, so new keys never
 *     break the ABI; results likewise are read by key (hb_get_result_*, hb_get_array_*);
 *   - no exception ever crosses this boundary; every pointer is checked.
 *
 * Pipeline (each call needs the previous one to have succeeded):
 *   hb_create -> hb_set_mesh (+ optional classification) -> hb_init_field -> hb_smooth
 *             -> hb_extract_graph -> hb_mesh_blocks -> hb_destroy
 * Re-running a stage (or hb_set_mesh) discards the results of every later stage.
 *
 * Ownership: arrays passed in are copied; the caller may free them after the call returns.
 * Arrays returned by hb_get_array_* are owned by the context and stay valid until the
 * next call that runs or re-runs the stage that produced them (or an earlier one),
 * hb_set_mesh, or hb_destroy.
 */
#ifndef HEXBLOCKS_HEXBLOCKS_H
#define HEXBLOCKS_HEXBLOCKS_H

#include <stdint.h>

#define HB_VERSION_MAJOR 0
#define HB_VERSION_MINOR 1
#define HB_VERSION_PATCH 0
#define HB_VERSION_NUMBER (HB_VERSION_MAJOR * 10000 + HB_VERSION_MINOR * 100 + HB_VERSION_PATCH)
/* The soname's number: raised only when an existing symbol or value changes meaning. */
#define HB_ABI_VERSION 1

#if defined(_WIN32)
#  if defined(HB_BUILDING_LIBRARY)
#    define HB_API __declspec(dllexport)
#  else
#    define HB_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__)
#  define HB_API __attribute__((visibility("default")))
#else
#  define HB_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* One independent job: parameters, the mesh and every stage's results. */
typedef struct hb_context hb_context;

/* ------------------------------------------------------------------ status */
/* Values are fixed forever; new ones are appended. */
typedef enum hb_status {
  HB_OK = 0,
  HB_ERR_NULL_ARGUMENT = 1,      /* a required pointer was NULL */
  HB_ERR_INVALID_ARGUMENT = 2,   /* a count or value makes no sense (negative size, ...) */
  HB_ERR_UNKNOWN_KEY = 3,        /* parameter or result key not known to this version */
  HB_ERR_WRONG_TYPE = 4,         /* key exists but holds another type (int vs double) */
  HB_ERR_OUT_OF_RANGE = 5,       /* parameter value outside its documented range */
  HB_ERR_STATE = 6,              /* stage called before its predecessor succeeded */
  HB_ERR_NOT_IMPLEMENTED = 7,    /* the stage or feature is not available in this build */
  HB_ERR_NO_RESULT = 8,          /* the result asked for has not been computed yet */
  HB_ERR_OUT_OF_MEMORY = 9,
  HB_ERR_CANCELLED = 10,         /* the progress callback asked to stop; context stays usable */
  HB_ERR_MESH_EMPTY = 11,        /* no node or no tetrahedron */
  HB_ERR_MESH_NONFINITE = 12,    /* NaN or infinite coordinate */
  HB_ERR_MESH_INDEX = 13,        /* node index negative or >= number of nodes */
  HB_ERR_MESH_DEGENERATE = 14,   /* tet with a repeated node or (near) zero volume */
  HB_ERR_MESH_NONMANIFOLD = 15,  /* a face shared by more than two tets, or a non-manifold boundary */
  HB_ERR_CLASSIFICATION = 16,    /* CAD classification inconsistent with the mesh */
  HB_ERR_SINGULARITY = 17,       /* the frame field has singularities no block structure can follow */
  HB_ERR_BLOCKS = 18,            /* the block structure built is not valid (see hb_last_error) */
  HB_ERR_NUMERICAL = 19,         /* a numerical method failed (non-finite energy, ...) */
  HB_ERR_INTERNAL = 20,          /* a bug: please report with the input */
  /* Not statuses: they make the enum span every int, so that any value a C caller passes is
   * a valid value of the type (answered with an error, never undefined behaviour). */
  HB_STATUS_ENUM_MIN_ = INT32_MIN,
  HB_STATUS_ENUM_MAX_ = INT32_MAX
} hb_status;

/* Constant English description of a status; never NULL. */
HB_API const char *hb_status_string(hb_status status);

/* The specific message of the last failed call on ctx, never NULL. Calls that change ctx clear it
 * on success; getters (hb_get_*) leave it as it was, except to explain a wrong-type request.
 * Valid until the next call on ctx. NULL ctx gives a constant message. */
HB_API const char *hb_last_error(const hb_context *ctx);

/* ----------------------------------------------------------------- version */
HB_API const char *hb_version(void);        /* "MAJOR.MINOR.PATCH" */
HB_API int hb_version_number(void);         /* HB_VERSION_NUMBER of the library */

/* --------------------------------------------------------------- lifecycle */

HB_API hb_status hb_create(hb_context **out);
/* Frees ctx and everything it holds; NULL is a no-op. ctx is invalid afterwards: passing it to
 * any call again, hb_destroy included, is undefined behaviour (a double free), as with
 * sqlite3_close or ZSTD_freeCCtx. Set your pointer to NULL after hb_destroy. */
HB_API void hb_destroy(hb_context *ctx);

/* ------------------------------------------------------------------ stages */
typedef enum hb_stage {
  HB_STAGE_NONE = 0,
  HB_STAGE_MESH = 1,    /* hb_set_mesh: validated topology, surfaces, curves, corners */
  HB_STAGE_FIELD = 2,   /* hb_init_field */
  HB_STAGE_SMOOTH = 3,  /* hb_smooth */
  HB_STAGE_GRAPH = 4,   /* hb_extract_graph */
  HB_STAGE_BLOCKS = 5,  /* hb_mesh_blocks */
  HB_STAGE_ENUM_MIN_ = INT32_MIN, /* not stages: see HB_STATUS_ENUM_MIN_ */
  HB_STAGE_ENUM_MAX_ = INT32_MAX
} hb_stage;

/* Last stage that completed successfully on ctx (HB_STAGE_NONE after hb_create). */
HB_API hb_status hb_get_stage(const hb_context *ctx, hb_stage *out);
HB_API const char *hb_stage_name(hb_stage stage); /* "field", "smooth", ...; never NULL */

/* ------------------------------------------------------------- mesh input */
/* Nodes: xyz[3*num_nodes]. Tetrahedra: tets[4*num_tets], 0-based node indices.
 * Inverted tetrahedra are reoriented (counted in HB_RESULT_NUM_REORIENTED_TETS). A zero-volume
 * tetrahedron between two boundary faces (a flat sliver on a planar patch, common in Gmsh's
 * meshes) is removed when the boundary stays a manifold (HB_RESULT_NUM_REMOVED_SLIVERS,
 * HB_ARRAY_REMOVED_TETS): per-tet results then count the other tets, in input order, and a
 * classification given for the input boundary passes to the faces the sliver exposed. Any
 * other zero-volume tetrahedron is refused (HB_ERR_MESH_DEGENERATE).
 * Discards any previous mesh, classification and result, even when the new mesh is rejected;
 * only a call refused before reading its arrays (NULL pointer, negative count) changes nothing. */
HB_API hb_status hb_set_mesh(hb_context *ctx, int64_t num_nodes, const double *xyz,
                             int64_t num_tets, const int64_t *tets);

/* Optional CAD classification, after hb_set_mesh and before hb_init_field.
 * For each node, the dimension (0 point, 1 curve, 2 surface, 3 volume) and the tag of the
 * CAD entity it lies on (tags are any integers, unique per dimension). */
HB_API hb_status hb_set_node_classification(hb_context *ctx, const int32_t *dim, const int32_t *tag);
/* Optional: the boundary triangles tri[3*n] with the tag of their CAD surface. Every boundary
 * face of the tet mesh must be listed exactly once. */
HB_API hb_status hb_set_boundary_triangles(hb_context *ctx, int64_t num_triangles,
                                           const int64_t *tri, const int32_t *surface_tag);
/* Optional: the feature segments seg[2*n] (mesh edges on CAD curves) with their curve tag. */
HB_API hb_status hb_set_feature_segments(hb_context *ctx, int64_t num_segments,
                                         const int64_t *seg, const int32_t *curve_tag);

/* Optional: the volume each tetrahedron belongs to, volume_tag[num_tets] in the input order of
 * hb_set_mesh (entries of removed slivers are ignored); tags are any integers. After hb_set_mesh,
 * before hb_mesh_blocks (it discards the blocks stage's results). With two or more tags the hex
 * mesh keeps every block inside one volume: the faces between tets of different volumes (the
 * interfaces) are block faces, their hex nodes shared by both sides, placed on the smooth
 * surface through the tets' interface and held there while the others move, and
 * HB_ARRAY_HEX_VOLUME gives each hex its volume. Only the
 * tet split lays blocks out that way: in the auto mode the blocks stage uses it alone, and a
 * block_method forcing another method is refused (HB_ERR_NOT_IMPLEMENTED) saying so. */
HB_API hb_status hb_set_tet_volumes(hb_context *ctx, const int32_t *volume_tag);

/* -------------------------------------------------------------- parameters */
/* Keys are fixed forever; new ones are appended. Ranges and defaults in docs/parameters.md. */
typedef enum hb_param {
  HB_PARAM_NUM_THREADS = 1,          /* int, 0 = all cores (default 0), 0..1024; at most the cores */
  HB_PARAM_FEATURE_ANGLE = 2,        /* double, degrees, dihedral deviation that makes a feature
                                        edge when no classification is given; default 30, (0,180) */
  HB_PARAM_INIT_METHOD = 3,          /* int, hb_init_method; default HB_INIT_ADVANCING_FRONT */
  HB_PARAM_SMOOTH_MAX_ITERATIONS = 4,/* int, L-BFGS iteration limit; default 200, 0..1000000 */
  HB_PARAM_SMOOTH_TOLERANCE = 5,     /* double, stop when |grad| < tol*|grad0| or E falls by less
                                        than tol*E over 5 iterations; default 1e-5, (0,1) */
  HB_PARAM_HEX_SIZE = 6,             /* double, target hex edge length; 0 = the mean tet edge length (default) */
  HB_PARAM_SMOOTH_VARIABLES = 7,     /* int, hb_smooth_variables; default HB_SMOOTH_RELATIVE_EULER */
  HB_PARAM_FRONT_RADIUS = 8,         /* double, ball radius of the steadiness integral (Eq. 3) in units
                                        of the mean edge length; default 3, [0.5, 1000] */
  HB_PARAM_RECONNECT_DISTANCE = 9,   /* double, boundary line reconnection distance in units of the
                                        hex size; default 1, (0, 10] */
  HB_PARAM_SURFACES_FIRST = 10,      /* int 0/1, fill all surface nodes before the volume; default 1 */
  HB_PARAM_SMOOTH_SURFACE_NODES = 11,/* int 0/1, let surface frames turn about the normal; default 1 */
  HB_PARAM_INTERVALS_PER_TURN = 12,  /* int, a boundary block edge gets at least turning/(2 pi/N)
                                        intervals; 0 = no curvature bound (the hex size alone
                                        decides); default 48, 0..1000 */
  HB_PARAM_BLOCK_METHOD = 13,        /* int, 0 = auto (the first hb_block_method, in the engine's order,
                                        that fits; the boundary polycube and the tet split, which
                                        fits every mesh, compete; default), else the one
                                        hb_block_method to use: when it does not fit,
                                        hb_mesh_blocks gives HB_ERR_NOT_IMPLEMENTED with its
                                        reason, when its hexes stay inverted HB_ERR_BLOCKS */
  HB_PARAM_ENUM_MIN_ = INT32_MIN,    /* not keys: see HB_STATUS_ENUM_MIN_ */
  HB_PARAM_ENUM_MAX_ = INT32_MAX
} hb_param;

typedef enum hb_init_method {
  HB_INIT_ADVANCING_FRONT = 0,       /* the paper's Section 3.1, with a bounded ball and a heap */
  HB_INIT_NEAREST_BOUNDARY = 1,      /* the simple method of the paper's Fig. 5 */
  HB_INIT_ADVANCING_FRONT_QUADRATIC = 2 /* literal O(n^2) selection; reference for benchmarks */
} hb_init_method;

typedef enum hb_smooth_variables {
  HB_SMOOTH_ABSOLUTE_EULER = 0,      /* the paper: M = Rx(a) Ry(b) Rz(c) */
  HB_SMOOTH_RELATIVE_EULER = 1       /* M = M0 Rx(a) Ry(b) Rz(c), M0 re-centred on restarts */
} hb_smooth_variables;

HB_API hb_status hb_set_param_int(hb_context *ctx, hb_param key, int64_t value);
HB_API hb_status hb_set_param_double(hb_context *ctx, hb_param key, double value);
HB_API hb_status hb_get_param_int(const hb_context *ctx, hb_param key, int64_t *value);
HB_API hb_status hb_get_param_double(const hb_context *ctx, hb_param key, double *value);
/* Name of a key ("num_threads", ...) or NULL for an unknown key. */
HB_API const char *hb_param_name(hb_param key);

/* ---------------------------------------------------- progress, cancelling */
/* Called from the thread that runs the stage. fraction in [0,1] of the stage; message may be
 * NULL. Return 0 to go on, non-zero to cancel: the stage then returns HB_ERR_CANCELLED, its
 * results are discarded and earlier stages' results are kept. */
typedef int (*hb_progress_fn)(void *user, hb_stage stage, double fraction, const char *message);
HB_API hb_status hb_set_progress_callback(hb_context *ctx, hb_progress_fn fn, void *user);

/* ------------------------------------------------------------- the stages */
HB_API hb_status hb_init_field(hb_context *ctx);
HB_API hb_status hb_smooth(hb_context *ctx);
HB_API hb_status hb_extract_graph(hb_context *ctx);
HB_API hb_status hb_mesh_blocks(hb_context *ctx);

/* After hb_mesh_blocks: the hex nodes moved to xyz (3 doubles per hex node, the layout of
 * HB_ARRAY_HEX_NODE_XYZ), for a caller that puts the boundary nodes on its exact CAD, which the
 * engine, knowing only the tets' facets, cannot. The boundary nodes (HB_HEX_NODE_SURFACE, _CURVE,
 * _CORNER) and the nodes between volumes stay where xyz puts them; the nodes inside start there
 * and move to raise the hexes' shapes as the last passes of hb_mesh_blocks do (untangled first
 * where a hex is inverted at xyz). HB_ARRAY_HEX_NODE_XYZ (in place: a pointer to it stays
 * valid) and the scaled Jacobian results are updated; every other array and result stays. HB_ERR_BLOCKS when a hex stays inverted,
 * HB_ERR_INVALID_ARGUMENT for a NaN or infinite coordinate, HB_ERR_CANCELLED from the progress
 * callback (stage HB_STAGE_BLOCKS): in each case nothing changes. */
HB_API hb_status hb_refit_hex_nodes(hb_context *ctx, const double *xyz);

/* ---------------------------------------------------------------- results */
/* Scalar results. Keys are fixed forever; new ones are appended. */
typedef enum hb_result {
  HB_RESULT_NUM_NODES = 1,            /* int   mesh */
  HB_RESULT_NUM_TETS = 2,             /* int   mesh */
  HB_RESULT_NUM_EDGES = 3,            /* int   mesh */
  HB_RESULT_NUM_BOUNDARY_TRIANGLES = 4,/* int  mesh */
  HB_RESULT_NUM_SURFACES = 5,         /* int   mesh */
  HB_RESULT_NUM_CURVES = 6,           /* int   mesh */
  HB_RESULT_NUM_CORNERS = 7,          /* int   mesh */
  HB_RESULT_NUM_REORIENTED_TETS = 8,  /* int   mesh */
  HB_RESULT_NUM_COMPONENTS = 9,       /* int   mesh, connected components */
  HB_RESULT_MEAN_EDGE_LENGTH = 10,    /* double mesh */
  HB_RESULT_ENERGY_INIT = 11,         /* double field: Eq. 5 after hb_init_field */
  HB_RESULT_ENERGY_SMOOTH = 12,       /* double smooth: Eq. 5 after hb_smooth */
  HB_RESULT_SMOOTH_ITERATIONS = 13,   /* int   smooth */
  HB_RESULT_NUM_SINGULAR_FACES = 14,  /* int   graph */
  HB_RESULT_NUM_IMPROPER_FACES = 15,  /* int   graph, faces whose holonomy is no quarter turn */
  HB_RESULT_NUM_SINGULAR_TETS = 16,   /* int   graph */
  HB_RESULT_NUM_SINGULAR_POINTS = 17, /* int   graph, inner meeting points */
  HB_RESULT_NUM_LINES = 18,           /* int   graph, inner singular lines */
  HB_RESULT_NUM_LINES_VALENCE3 = 19,  /* int   graph */
  HB_RESULT_NUM_LINES_VALENCE5 = 20,  /* int   graph */
  HB_RESULT_NUM_DANGLING_ENDS = 21,   /* int   graph, lines ending inside the volume */
  HB_RESULT_NUM_BOUNDARY_LINES = 22,  /* int   graph */
  HB_RESULT_NUM_BLOCKS = 23,          /* int   blocks */
  HB_RESULT_NUM_HEXES = 24,           /* int   blocks */
  HB_RESULT_HEX_MIN_SCALED_JACOBIAN = 25, /* double blocks */
  HB_RESULT_HEX_MEAN_SCALED_JACOBIAN = 26,/* double blocks */
  HB_RESULT_SECONDS_FIELD = 27,       /* double */
  HB_RESULT_SECONDS_SMOOTH = 28,      /* double */
  HB_RESULT_SECONDS_GRAPH = 29,       /* double */
  HB_RESULT_SECONDS_BLOCKS = 30,      /* double */
  HB_RESULT_SECONDS_MESH = 31,        /* double */
  HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS = 32, /* int graph */
  HB_RESULT_NUM_IGNORED_LINES = 33,   /* int   blocks: lines the block structure does not
                                         follow (valence-3/5 pairs between two side points of a
                                         sweep, a field the smoothing left short of its minimum;
                                         every inner line of a sweep that follows none; boundary
                                         traces the graph cells leave out or replace by chords) */
  HB_RESULT_NUM_TURNING_POINTS = 34,  /* int   graph: inner points where a line changes valence */
  HB_RESULT_NUM_IMPROPER_FACES_IN_POINTS = 35, /* int graph: improper faces inside singular
                                         points (counted apart from HB_RESULT_NUM_IMPROPER_FACES) */
  HB_RESULT_NUM_BLOCK_FACES = 36,     /* int   blocks: distinct block faces (a face between two
                                         blocks counted once), HB_ARRAY_BLOCK_FACE_CORNERS */
  HB_RESULT_NUM_BLOCK_EDGES = 37,     /* int   blocks: distinct block edges, HB_ARRAY_BLOCK_EDGE_CORNERS */
  HB_RESULT_NUM_BLOCK_VERTICES = 38,  /* int   blocks: distinct block corners, HB_ARRAY_BLOCK_VERTICES */
  HB_RESULT_NUM_REJECTED_BLOCKS = 39, /* int   the blocks of the rejected structure (see
                                         HB_ARRAY_REJECTED_HEXES); HB_ERR_NO_RESULT when there is none */
  HB_RESULT_BLOCK_METHOD = 40,        /* int   blocks: the hb_block_method that built the structure */
  HB_RESULT_NUM_REMOVED_SLIVERS = 50, /* int   mesh: zero-volume input tets removed (hb_set_mesh) */
  HB_RESULT_NUM_VOLUMES = 51,         /* int   mesh: distinct tags of hb_set_tet_volumes (1 without) */
  HB_RESULT_ENUM_MIN_ = INT32_MIN,    /* not keys: see HB_STATUS_ENUM_MIN_ */
  HB_RESULT_ENUM_MAX_ = INT32_MAX
} hb_result;

HB_API hb_status hb_get_result_int(const hb_context *ctx, hb_result key, int64_t *value);
HB_API hb_status hb_get_result_double(const hb_context *ctx, hb_result key, double *value);

/* Array results, owned by the context (see Ownership above). *count is the number of scalar
 * values (not of items). A key of the wrong type gives HB_ERR_WRONG_TYPE; a result of a stage
 * not yet run gives HB_ERR_NO_RESULT. Keys are fixed forever; new ones are appended. */
typedef enum hb_array {
  HB_ARRAY_NODE_KIND = 1,         /* int32 [n]: 0 inner, 1 surface, 2 curve, 3 corner (mesh) */
  HB_ARRAY_NODE_NORMAL = 2,       /* double [3n]: unit normal on surface nodes, 0 elsewhere (mesh) */
  HB_ARRAY_FRAMES = 3,            /* double [4n]: unit quaternion (w,x,y,z) per node; the frame's
                                     axes are the columns of its rotation matrix (field/smooth) */
  HB_ARRAY_ENERGY_HISTORY = 4,    /* double [iterations+1]: Eq. 5 before and after each L-BFGS
                                     iteration (smooth) */
  HB_ARRAY_SINGULAR_TETS = 5,     /* int64 [k]: tets with >= 1 singular face (graph) */
  HB_ARRAY_POINT_XYZ = 6,         /* double [3p]: graph points (graph) */
  HB_ARRAY_POINT_KIND = 7,        /* int32 [p]: hb_point_kind (graph) */
  HB_ARRAY_LINE_OFFSETS = 8,      /* int64 [L+1]: line l has polyline vertices offsets[l]..offsets[l+1]-1 */
  HB_ARRAY_LINE_XYZ = 9,          /* double [3 * offsets[L]] */
  HB_ARRAY_LINE_VALENCE = 10,     /* int32 [L]: 3 or 5 (0 for feature-curve lines) */
  HB_ARRAY_LINE_KIND = 11,        /* int32 [L]: hb_line_kind */
  HB_ARRAY_LINE_ENDS = 12,        /* int64 [2L]: graph point index at each end, -1 for none (loop) */
  HB_ARRAY_HEX_NODE_XYZ = 13,     /* double [3m] (blocks) */
  HB_ARRAY_HEX_NODE_CLASS = 14,   /* int32 [m]: hb_hex_node_class (blocks) */
  HB_ARRAY_HEXES = 15,            /* int64 [8h]: Gmsh node order, positive volume (blocks) */
  HB_ARRAY_HEX_BLOCK = 16,        /* int32 [h]: block id of each hex (blocks) */
  HB_ARRAY_IMPROPER_FACE_XYZ = 17,/* double [3k]: centroid of each improper singular face (graph) */
  HB_ARRAY_DANGLING_XYZ = 18,     /* double [3k]: where lines end inside the volume (graph) */
  HB_ARRAY_HEX_NODE_ENTITY = 19,  /* int32 [m]: per hex node, the CAD tag of the entity its
                                     HB_ARRAY_HEX_NODE_CLASS puts it on: the surface tag of the nearest
                                     boundary triangle (HB_HEX_NODE_SURFACE), the curve tag of the
                                     nearest feature segment (CURVE), the point tag of the nearest
                                     corner node (CORNER); -1 for block interior/face nodes and where
                                     the entity has no tag given by the classification calls (all -1
                                     without any; without hb_set_node_classification, curves and
                                     corners are -1) (blocks) */
  HB_ARRAY_BLOCK_CORNERS = 20,    /* int64 [8b]: per block (HB_RESULT_NUM_BLOCKS of them, ids as in
                                     HB_ARRAY_HEX_BLOCK), its 8 corners as hex node indices in the
                                     Gmsh order of a hex, oriented like the block's hexes (blocks) */
  /* The block structure as a cell complex, derived from the hexes (whatever method built them)
   * and checked: every block a structured grid of hexes and a topological cube, every block face
   * on the boundary or the whole face of exactly one other block (no T-junction); a structure
   * that fails is refused with HB_ERR_BLOCKS. Corner and node ids are hex node indices. */
  HB_ARRAY_BLOCK_FACE_CORNERS = 21,/* int64 [4f]: per block face (HB_RESULT_NUM_BLOCK_FACES of them),
                                     its 4 corners in cyclic order, counter-clockwise seen from
                                     outside its first block (HB_ARRAY_BLOCK_FACE_BLOCKS) (blocks) */
  HB_ARRAY_BLOCK_FACE_BLOCKS = 22, /* int32 [2f]: the two blocks of each block face, the smaller id
                                     first; the second is -1 for a face on the boundary (blocks) */
  HB_ARRAY_BLOCK_EDGE_CORNERS = 23,/* int64 [2e]: per block edge (HB_RESULT_NUM_BLOCK_EDGES), its two
                                     end corners. Two edges may join the same two corners (around a
                                     ring): edges are told apart by their node chains (blocks) */
  HB_ARRAY_BLOCK_EDGE_OFFSETS = 24,/* int64 [e+1]: edge e runs along the hex nodes
                                     HB_ARRAY_BLOCK_EDGE_NODES[offsets[e] .. offsets[e+1]-1] (blocks) */
  HB_ARRAY_BLOCK_EDGE_NODES = 25,  /* int64 [offsets[e]]: the hex nodes along each edge, from its first
                                     corner to its second, both included (blocks) */
  HB_ARRAY_BLOCK_VERTICES = 26,    /* int64 [v]: the distinct block corners, ascending (blocks) */
  HB_ARRAY_TET_BLOCK = 27,         /* int32 [num tets]: per input tet, the block that covers it: the
                                     block of the hex holding the tet's centroid, else of the hex it
                                     lies least far outside of (near a curved boundary) (blocks) */
  /* The rejected structure: when hb_mesh_blocks fails with HB_ERR_BLOCKS (inverted hexes, or a
   * block structure the check above refuses), the hexes it refused, for inspection. The stage
   * does not advance (the arrays above stay HB_ERR_NO_RESULT); these hold until the next call
   * that runs hb_mesh_blocks or an earlier stage, hb_set_mesh or hb_destroy, and give
   * HB_ERR_NO_RESULT at any other time (after a success, or after another failure). */
  HB_ARRAY_REJECTED_HEX_NODE_XYZ = 28, /* double [3m] */
  HB_ARRAY_REJECTED_HEXES = 29,    /* int64 [8h]: Gmsh node order (may hold inverted hexes) */
  HB_ARRAY_REJECTED_HEX_BLOCK = 30,/* int32 [h]: block id of each hex */
  HB_ARRAY_REJECTED_BLOCK_CORNERS = 31, /* int64 [8b]: as HB_ARRAY_BLOCK_CORNERS */
  HB_ARRAY_REMOVED_TETS = 40,     /* int64 [k]: input numbers of the removed zero-volume tets,
                                     ascending (see hb_set_mesh) (mesh) */
  HB_ARRAY_HEX_VOLUME = 41,       /* int32 [h]: per hex, the hb_set_tet_volumes tag of the tets its
                                     block lies in (with one tag, that tag); 0 for every hex
                                     without that call (blocks) */
  HB_ARRAY_ENUM_MIN_ = INT32_MIN, /* not keys: see HB_STATUS_ENUM_MIN_ */
  HB_ARRAY_ENUM_MAX_ = INT32_MAX
} hb_array;

typedef enum hb_point_kind {
  HB_POINT_INNER = 0,          /* meeting of inner singular lines */
  HB_POINT_BOUNDARY = 1,       /* an inner line reaching the boundary, or a surface cross-field singularity */
  HB_POINT_CORNER = 2,         /* a CAD corner */
  HB_POINT_CURVE = 3           /* a boundary line reaching a feature curve */
} hb_point_kind;

typedef enum hb_line_kind {
  HB_LINE_INNER = 0,
  HB_LINE_BOUNDARY = 1,
  HB_LINE_FEATURE = 2
} hb_line_kind;

typedef enum hb_hex_node_class {
  HB_HEX_NODE_BLOCK_INTERIOR = 0,
  HB_HEX_NODE_BLOCK_FACE = 1,
  HB_HEX_NODE_SURFACE = 2,
  HB_HEX_NODE_CURVE = 3,
  HB_HEX_NODE_CORNER = 4
} hb_hex_node_class;

/* How hb_mesh_blocks built its block structure: the first method, in this order, that can. The
   first five follow the frame field (its singular lines are block edges, or it has none); the
   sixth is the fallback for a field whose singularity graph none of them turns into blocks: a
   polycube of the boundary, whose blocks follow the boundary but not the inner singular lines.
   The last is the route of last resort, valid on every tet mesh: four convex blocks per tet,
   whose faces keep every surface, curve and corner of the mesh; it follows neither the field
   nor the boundary's axes, and its hexes are as good as the tets they come from. It runs where
   every other method refuses, and where the boundary polycube builds a mesh with a lower
   minimum scaled Jacobian than its own (the better of the two is kept). */
typedef enum hb_block_method {
  HB_BLOCKS_SWEEP = 1,             /* a sweep between two caps along the field's lines */
  HB_BLOCKS_RING = 2,              /* a sweep around a closed ring (a solid torus) */
  HB_BLOCKS_GRAPH_CELLS = 3,       /* the cells of the singularity graph (a cubed sphere) */
  HB_BLOCKS_STEPPED = 4,           /* a stepped extrusion: slabs between level planes */
  HB_BLOCKS_POLYCUBE = 5,          /* a singularity-free field integrated into a polycube map */
  HB_BLOCKS_BOUNDARY_POLYCUBE = 6, /* the fallback: the boundary labelled with one frame */
  HB_BLOCKS_TET_SPLIT = 7          /* the last resort: every tet split into four hex blocks */
} hb_block_method;
/* "sweep", "ring", "graph cells", "stepped extrusion", "polycube", "boundary polycube", "tet split";
   "unknown" for any other value; never NULL. */
HB_API const char *hb_block_method_name(int method);

HB_API hb_status hb_get_array_double(const hb_context *ctx, hb_array key, const double **data, int64_t *count);
HB_API hb_status hb_get_array_int32(const hb_context *ctx, hb_array key, const int32_t **data, int64_t *count);
HB_API hb_status hb_get_array_int64(const hb_context *ctx, hb_array key, const int64_t **data, int64_t *count);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* HEXBLOCKS_HEXBLOCKS_H */
