/*
 * hexmesh: the whole HexBlocks pipeline through the public C ABI, in C99.
 *
 *   hexmesh input.msh output.msh [hex_size]
 *
 * Reads a tetrahedral mesh from a Gmsh MSH 4.1 ASCII file (for instance the output of
 * `gmsh -3 box.geo -format msh41 -o box.msh`), runs
 *   hb_set_mesh -> hb_init_field -> hb_smooth -> hb_extract_graph -> hb_mesh_blocks,
 * prints the sizes, the energies and the singular lines, and writes the hexahedra as a
 * MSH 4.1 ASCII file (element type 5, one volume entity).
 *
 * The reader (read_msh41) is deliberately small:
 *   - only MSH 4.1 ASCII ("$MeshFormat" "4.1 0 8"); MSH 2.x, 4.0, binary files and
 *     anything else are rejected with a message;
 *   - only the $Nodes and $Elements sections are read; every other section ($Entities,
 *     $PhysicalNames, $Periodic, $NodeData, ...) is skipped up to its $End line;
 *   - node tags may be any positive integers (sparse or not); parametric nodes are accepted
 *     (their u, v, w are ignored);
 *   - of the elements, only the 4-node tetrahedra (type 4) are kept; points, lines and
 *     triangles (what Gmsh writes next to the tets) are skipped; second-order tets (type 11)
 *     or any other 3D element make the reader fail, rather than silently mesh a part;
 *   - nodes that no tetrahedron uses (geometry points, ...) are dropped.
 *
 * Exit status: 0 on success; 0 as well when hb_mesh_blocks answers HB_ERR_NOT_IMPLEMENTED
 * (this build meshes only domains whose frame field has no singularity, such as a box or an
 * L-shape): the program then says so and writes NO output file; 1 on any other error;
 * 2 on a usage error.
 *
 * Build: see examples/CMakeLists.txt (find_package(hexblocks)) or examples/Makefile.pkgconfig
 * (cc hexmesh.c $(pkg-config --cflags --libs hexblocks)).
 */
#include <hexblocks/hexblocks.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------ the reader */

typedef struct tet_mesh {
  int64_t num_nodes, num_tets;
  double *xyz;   /* [3 * num_nodes] */
  int64_t *tets; /* [4 * num_tets], 0-based */
} tet_mesh;

typedef struct reader {
  FILE *f;
  const char *path;
  long line_no;
  char line[4096];
} reader;

/* Reads the next line into r->line (without its end of line); 0 at the end of the file. */
static int next_line(reader *r) {
  size_t n;
  if (!fgets(r->line, (int)sizeof r->line, r->f)) return 0;
  ++r->line_no;
  n = strlen(r->line);
  if (n == sizeof r->line - 1 && r->line[n - 1] != '\n') {
    fprintf(stderr, "%s:%ld: line too long\n", r->path, r->line_no);
    return 0;
  }
  while (n > 0 && (r->line[n - 1] == '\n' || r->line[n - 1] == '\r')) r->line[--n] = '\0';
  return 1;
}

static int fail(const reader *r, const char *what) {
  fprintf(stderr, "%s:%ld: %s\n", r->path, r->line_no, what);
  return 0;
}

/* Parses exactly `count` integers from r->line (trailing blanks allowed). */
static int parse_ints(const reader *r, long long *out, int count, int allow_more) {
  const char *p = r->line;
  int i;
  for (i = 0; i < count; ++i) {
    char *end;
    errno = 0;
    out[i] = strtoll(p, &end, 10);
    if (end == p || errno != 0) return fail(r, "expected an integer");
    p = end;
  }
  while (*p == ' ' || *p == '\t') ++p;
  if (*p != '\0' && !allow_more) return fail(r, "unexpected text after the numbers");
  return 1;
}

static int parse_doubles(const reader *r, double *out, int count) {
  const char *p = r->line;
  int i;
  for (i = 0; i < count; ++i) {
    char *end;
    out[i] = strtod(p, &end);
    if (end == p) return fail(r, "expected a number");
    p = end;
  }
  return 1; /* parametric coordinates may follow: ignored */
}

typedef struct tag_index {
  long long tag;
  int64_t index;
} tag_index;

static int compare_tags(const void *a, const void *b) {
  const long long x = ((const tag_index *)a)->tag, y = ((const tag_index *)b)->tag;
  return (x > y) - (x < y);
}

static int64_t find_tag(const tag_index *tags, int64_t n, long long tag) {
  int64_t lo = 0, hi = n - 1;
  while (lo <= hi) {
    const int64_t mid = lo + (hi - lo) / 2;
    if (tags[mid].tag == tag) return tags[mid].index;
    if (tags[mid].tag < tag) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}

/* Skips an unknown section ($PhysicalNames, $Entities, ...): up to the line "$End<name>". */
static int skip_section(reader *r) {
  char name[128];
  if (strlen(r->line + 1) >= sizeof name) return fail(r, "section name too long");
  strcpy(name, r->line + 1); /* r->line is overwritten by next_line */
  while (next_line(r))
    if (strncmp(r->line, "$End", 4) == 0 && strcmp(r->line + 4, name) == 0) return 1;
  fprintf(stderr, "%s: section $%s has no $End%s\n", r->path, name, name);
  return 0;
}

static int read_format(reader *r) {
  char version[32];
  int file_type = -1, data_size = 0;
  if (!next_line(r)) return fail(r, "$MeshFormat is empty");
  if (sscanf(r->line, "%31s %d %d", version, &file_type, &data_size) != 3)
    return fail(r, "cannot read the $MeshFormat line");
  if (strcmp(version, "4.1") != 0) {
    fprintf(stderr, "%s: MSH version %s: only MSH 4.1 ASCII is read (gmsh -format msh41)\n", r->path, version);
    return 0;
  }
  if (file_type != 0) {
    fprintf(stderr, "%s: binary MSH file: only MSH 4.1 ASCII is read (gmsh -format msh41, no -bin)\n", r->path);
    return 0;
  }
  if (!next_line(r) || strcmp(r->line, "$EndMeshFormat") != 0) return fail(r, "expected $EndMeshFormat");
  return 1;
}

/* $Nodes: numEntityBlocks numNodes minNodeTag maxNodeTag, then per block
 * "entityDim entityTag parametric numNodesInBlock", the block's tags (one a line),
 * then its coordinates (one node a line: x y z [u [v [w]]]). */
static int read_nodes(reader *r, tag_index **tags, double **xyz, int64_t *num_nodes) {
  long long head[4], block[4];
  int64_t done = 0, b;
  if (*tags) return fail(r, "a second $Nodes section");
  if (!next_line(r) || !parse_ints(r, head, 4, 0)) return 0;
  if (head[1] < 0 || head[0] < 0) return fail(r, "negative count");
  *num_nodes = (int64_t)head[1];
  *tags = malloc((size_t)(*num_nodes > 0 ? *num_nodes : 1) * sizeof **tags);
  *xyz = malloc((size_t)(*num_nodes > 0 ? *num_nodes : 1) * 3 * sizeof **xyz);
  if (!*tags || !*xyz) return fail(r, "out of memory");
  for (b = 0; b < head[0]; ++b) {
    int64_t i, first = done;
    if (!next_line(r) || !parse_ints(r, block, 4, 0)) return 0;
    if (block[3] < 0 || done + block[3] > *num_nodes) return fail(r, "more nodes than announced");
    for (i = 0; i < block[3]; ++i) {
      long long t;
      if (!next_line(r) || !parse_ints(r, &t, 1, 0)) return 0;
      if (t <= 0) return fail(r, "node tags must be positive");
      (*tags)[done + i].tag = t;
      (*tags)[done + i].index = done + i;
    }
    for (i = 0; i < block[3]; ++i)
      if (!next_line(r) || !parse_doubles(r, *xyz + 3 * (first + i), 3)) return 0;
    done += (int64_t)block[3];
  }
  if (done != *num_nodes) return fail(r, "fewer nodes than announced");
  if (!next_line(r) || strcmp(r->line, "$EndNodes") != 0) return fail(r, "expected $EndNodes");
  qsort(*tags, (size_t)*num_nodes, sizeof **tags, compare_tags);
  for (b = 1; b < *num_nodes; ++b)
    if ((*tags)[b].tag == (*tags)[b - 1].tag) return fail(r, "a node tag appears twice");
  return 1;
}

/* $Elements: numEntityBlocks numElements minTag maxTag, then per block
 * "entityDim entityTag elementType numElementsInBlock" and one element a line
 * (its tag, then its node tags). Keeps the type-4 tets, as node tags for now. */
static int read_elements(reader *r, long long **tet_tags, int64_t *num_tets) {
  long long head[4], block[4];
  int64_t b, cap = 0;
  if (!next_line(r) || !parse_ints(r, head, 4, 0)) return 0;
  for (b = 0; b < head[0]; ++b) {
    long long i;
    if (!next_line(r) || !parse_ints(r, block, 4, 0)) return 0;
    if (block[3] < 0) return fail(r, "negative count");
    if (block[2] == 4) {
      if (*num_tets + block[3] > cap) {
        long long *grown;
        cap = 2 * cap + block[3];
        grown = realloc(*tet_tags, (size_t)cap * 4 * sizeof *grown);
        if (!grown) return fail(r, "out of memory");
        *tet_tags = grown;
      }
      for (i = 0; i < block[3]; ++i) {
        long long e[5];
        if (!next_line(r) || !parse_ints(r, e, 5, 0)) return 0;
        memcpy(*tet_tags + 4 * *num_tets, e + 1, 4 * sizeof *e);
        ++*num_tets;
      }
    } else if (block[0] == 3) {
      fprintf(stderr, "%s:%ld: volume elements of type %lld: only 4-node tetrahedra (type 4) are read\n",
              r->path, r->line_no, block[2]);
      return 0;
    } else {
      for (i = 0; i < block[3]; ++i) /* points, lines, triangles, ...: skipped */
        if (!next_line(r)) return fail(r, "end of file inside $Elements");
    }
  }
  if (!next_line(r) || strcmp(r->line, "$EndElements") != 0) return fail(r, "expected $EndElements");
  return 1;
}

/* Reads path into *m (0-based, only the nodes used by tets). Returns 1 on success. */
static int read_msh41(const char *path, tet_mesh *m) {
  reader r;
  tag_index *tags = NULL;
  double *all_xyz = NULL;
  long long *tet_tags = NULL;
  int64_t num_all = 0, num_tets = 0, *new_index = NULL, i;
  int ok = 0, seen_format = 0, seen_elements = 0;

  memset(m, 0, sizeof *m);
  r.f = fopen(path, "r");
  r.path = path;
  r.line_no = 0;
  if (!r.f) {
    fprintf(stderr, "%s: cannot open: %s\n", path, strerror(errno));
    return 0;
  }
  while (next_line(&r)) {
    if (r.line[0] == '\0') continue;
    if (!seen_format && strcmp(r.line, "$MeshFormat") != 0) {
      fprintf(stderr, "%s: not a Gmsh MSH file (no $MeshFormat first)\n", path);
      goto done;
    }
    if (r.line[0] != '$') { fail(&r, "expected a section ($Name)"); goto done; }
    if (strcmp(r.line, "$MeshFormat") == 0) {
      if (!read_format(&r)) goto done;
      seen_format = 1;
    } else if (strcmp(r.line, "$Nodes") == 0) {
      if (!read_nodes(&r, &tags, &all_xyz, &num_all)) goto done;
    } else if (strcmp(r.line, "$Elements") == 0) {
      if (!read_elements(&r, &tet_tags, &num_tets)) goto done;
      seen_elements = 1;
    } else if (!skip_section(&r)) {
      goto done;
    }
  }
  if (ferror(r.f)) { fprintf(stderr, "%s: read error\n", path); goto done; }
  if (!seen_format) { fprintf(stderr, "%s: empty file\n", path); goto done; }
  if (!tags || !seen_elements) { fprintf(stderr, "%s: no $Nodes or no $Elements section\n", path); goto done; }
  if (num_tets == 0) { fprintf(stderr, "%s: no tetrahedron (type 4): mesh the volume (gmsh -3)\n", path); goto done; }

  /* Node tags -> 0-based indices, keeping only the nodes the tets use, in file order. */
  new_index = malloc((size_t)(num_all > 0 ? num_all : 1) * sizeof *new_index);
  m->tets = malloc((size_t)num_tets * 4 * sizeof *m->tets);
  if (!new_index || !m->tets) { fprintf(stderr, "%s: out of memory\n", path); goto done; }
  for (i = 0; i < num_all; ++i) new_index[i] = -1;
  for (i = 0; i < 4 * num_tets; ++i) {
    const int64_t k = find_tag(tags, num_all, tet_tags[i]);
    if (k < 0) {
      fprintf(stderr, "%s: tetrahedron %lld uses node %lld, which is not in $Nodes\n", path,
              (long long)(i / 4 + 1), tet_tags[i]);
      goto done;
    }
    if (new_index[k] < 0) new_index[k] = m->num_nodes++;
    m->tets[i] = new_index[k];
  }
  m->num_tets = num_tets;
  m->xyz = malloc((size_t)m->num_nodes * 3 * sizeof *m->xyz);
  if (!m->xyz) { fprintf(stderr, "%s: out of memory\n", path); goto done; }
  for (i = 0; i < num_all; ++i)
    if (new_index[i] >= 0) memcpy(m->xyz + 3 * new_index[i], all_xyz + 3 * i, 3 * sizeof *m->xyz);
  ok = 1;
done:
  fclose(r.f);
  free(tags);
  free(all_xyz);
  free(tet_tags);
  free(new_index);
  if (!ok) {
    free(m->xyz);
    free(m->tets);
    memset(m, 0, sizeof *m);
  }
  return ok;
}

/* ------------------------------------------------------------------ the writer */

/* The hexes as MSH 4.1 ASCII: one volume entity (tag 1), all nodes in one block, node and
 * element tags 1..n. Returns 1 on success. */
static int write_msh41(const char *path, const double *xyz, int64_t num_nodes, const int64_t *hexes,
                       int64_t num_hexes) {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  int64_t i;
  int k, ok;
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "%s: cannot write: %s\n", path, strerror(errno));
    return 0;
  }
  for (i = 0; i < num_nodes; ++i)
    for (k = 0; k < 3; ++k) {
      const double v = xyz[3 * i + k];
      if (i == 0 || v < lo[k]) lo[k] = v;
      if (i == 0 || v > hi[k]) hi[k] = v;
    }
  fprintf(f, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  fprintf(f, "$Entities\n0 0 0 1\n1 %.17g %.17g %.17g %.17g %.17g %.17g 0 0\n$EndEntities\n", lo[0], lo[1],
          lo[2], hi[0], hi[1], hi[2]);
  fprintf(f, "$Nodes\n1 %lld 1 %lld\n3 1 0 %lld\n", (long long)num_nodes, (long long)num_nodes,
          (long long)num_nodes);
  for (i = 1; i <= num_nodes; ++i) fprintf(f, "%lld\n", (long long)i);
  for (i = 0; i < num_nodes; ++i) fprintf(f, "%.17g %.17g %.17g\n", xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  fprintf(f, "$EndNodes\n");
  fprintf(f, "$Elements\n1 %lld 1 %lld\n3 1 5 %lld\n", (long long)num_hexes, (long long)num_hexes,
          (long long)num_hexes);
  for (i = 0; i < num_hexes; ++i) { /* HB_ARRAY_HEXES is already in Gmsh's node order */
    fprintf(f, "%lld", (long long)(i + 1));
    for (k = 0; k < 8; ++k) fprintf(f, " %lld", (long long)(hexes[8 * i + k] + 1));
    fputc('\n', f);
  }
  fprintf(f, "$EndElements\n");
  ok = !ferror(f);
  if (fclose(f) != 0) ok = 0;
  if (!ok) fprintf(stderr, "%s: error while writing (disk full?)\n", path);
  return ok;
}

/* ------------------------------------------------------------------ the pipeline */

static int check(hb_context *ctx, hb_status st, const char *call) {
  if (st == HB_OK) return 1;
  fprintf(stderr, "hexmesh: %s: %s: %s\n", call, hb_status_string(st), hb_last_error(ctx));
  return 0;
}

static int64_t result_int(const hb_context *ctx, hb_result key) {
  int64_t v = -1;
  (void)hb_get_result_int(ctx, key, &v);
  return v;
}

static double result_double(const hb_context *ctx, hb_result key) {
  double v = -1.0;
  (void)hb_get_result_double(ctx, key, &v);
  return v;
}

int main(int argc, char **argv) {
  tet_mesh mesh;
  hb_context *ctx = NULL;
  hb_status st;
  const double *hex_xyz = NULL;
  const int64_t *hexes = NULL;
  int64_t n_xyz = 0, n_hex = 0;
  int rc = 1;

  if (argc < 3 || argc > 4) {
    fprintf(stderr, "usage: %s input.msh output.msh [hex_size]\n"
                    "  input.msh:  tetrahedra, Gmsh MSH 4.1 ASCII (gmsh -3 x.geo -format msh41)\n"
                    "  output.msh: the hexahedra, MSH 4.1 ASCII\n", argv[0]);
    return 2;
  }
  printf("HexBlocks %s (header %d.%d.%d)\n", hb_version(), HB_VERSION_MAJOR, HB_VERSION_MINOR, HB_VERSION_PATCH);
  if (hb_version_number() / 100 != HB_VERSION_NUMBER / 100)
    fprintf(stderr, "hexmesh: warning: library %s, header %d.%d\n", hb_version(), HB_VERSION_MAJOR, HB_VERSION_MINOR);
  if (!read_msh41(argv[1], &mesh)) return 1;
  printf("read %s: %lld nodes, %lld tets\n", argv[1], (long long)mesh.num_nodes, (long long)mesh.num_tets);

  if (!check(NULL, hb_create(&ctx), "hb_create")) goto done;
  if (argc == 4) {
    char *end;
    const double h = strtod(argv[3], &end);
    if (end == argv[3] || *end != '\0') {
      fprintf(stderr, "hexmesh: hex_size '%s' is not a number\n", argv[3]);
      rc = 2;
      goto done;
    }
    if (!check(ctx, hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, h), "hb_set_param_double(HB_PARAM_HEX_SIZE)"))
      goto done;
  }
  if (!check(ctx, hb_set_mesh(ctx, mesh.num_nodes, mesh.xyz, mesh.num_tets, mesh.tets), "hb_set_mesh")) goto done;
  /* The ABI copied the mesh: ours can go. */
  free(mesh.xyz);
  free(mesh.tets);
  mesh.xyz = NULL;
  mesh.tets = NULL;
  printf("mesh:   %lld boundary triangles, %lld surfaces, %lld curves, %lld corners, mean edge %.4g\n",
         (long long)result_int(ctx, HB_RESULT_NUM_BOUNDARY_TRIANGLES), (long long)result_int(ctx, HB_RESULT_NUM_SURFACES),
         (long long)result_int(ctx, HB_RESULT_NUM_CURVES), (long long)result_int(ctx, HB_RESULT_NUM_CORNERS),
         result_double(ctx, HB_RESULT_MEAN_EDGE_LENGTH));

  if (!check(ctx, hb_init_field(ctx), "hb_init_field")) goto done;
  printf("field:  energy %.6g\n", result_double(ctx, HB_RESULT_ENERGY_INIT));
  if (!check(ctx, hb_smooth(ctx), "hb_smooth")) goto done;
  printf("smooth: energy %.6g after %lld iterations\n", result_double(ctx, HB_RESULT_ENERGY_SMOOTH),
         (long long)result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS));
  if (!check(ctx, hb_extract_graph(ctx), "hb_extract_graph")) goto done;
  printf("graph:  %lld singular lines (%lld valence 3, %lld valence 5), %lld boundary lines, "
         "%lld singular points, %lld improper faces\n",
         (long long)result_int(ctx, HB_RESULT_NUM_LINES), (long long)result_int(ctx, HB_RESULT_NUM_LINES_VALENCE3),
         (long long)result_int(ctx, HB_RESULT_NUM_LINES_VALENCE5), (long long)result_int(ctx, HB_RESULT_NUM_BOUNDARY_LINES),
         (long long)result_int(ctx, HB_RESULT_NUM_SINGULAR_POINTS), (long long)result_int(ctx, HB_RESULT_NUM_IMPROPER_FACES));

  st = hb_mesh_blocks(ctx);
  if (st == HB_ERR_NOT_IMPLEMENTED) {
    /* Not a failure of this program: this build of the library cannot mesh this domain. */
    printf("blocks: not implemented for this domain (%s); no output written\n", hb_last_error(ctx));
    rc = 0;
    goto done;
  }
  if (!check(ctx, st, "hb_mesh_blocks")) goto done;
  if (!check(ctx, hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &hex_xyz, &n_xyz), "HB_ARRAY_HEX_NODE_XYZ") ||
      !check(ctx, hb_get_array_int64(ctx, HB_ARRAY_HEXES, &hexes, &n_hex), "HB_ARRAY_HEXES"))
    goto done;
  printf("blocks: %lld blocks, %lld hexes, %lld nodes, scaled Jacobian min %.4g mean %.4g\n",
         (long long)result_int(ctx, HB_RESULT_NUM_BLOCKS), (long long)(n_hex / 8), (long long)(n_xyz / 3),
         result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN), result_double(ctx, HB_RESULT_HEX_MEAN_SCALED_JACOBIAN));
  if (!write_msh41(argv[2], hex_xyz, n_xyz / 3, hexes, n_hex / 8)) goto done;
  printf("wrote %s\n", argv[2]);
  rc = 0;
done:
  hb_destroy(ctx);
  free(mesh.xyz);
  free(mesh.tets);
  return rc;
}
