/* Built by check_install.sh against the INSTALLED header and library only (C99, strict). */
#include <hexblocks/hexblocks.h>
#include <stdio.h>
#include <string.h>

#define CHECK(call, want)                                                                     \
  do {                                                                                        \
    const hb_status s_ = (call);                                                              \
    if (s_ != (want)) {                                                                       \
      fprintf(stderr, "%s: %s (%s), expected %s\n", #call, hb_status_string(s_),              \
              hb_last_error(ctx), hb_status_string(want));                                    \
      hb_destroy(ctx);                                                                        \
      return 1;                                                                               \
    }                                                                                         \
  } while (0)

int main(void) {
  /* the unit cube: 8 nodes, 6 tets around the diagonal 0-7 */
  static const double xyz[24] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1};
  static const int64_t tets[24] = {0, 1, 3, 7, 0, 1, 5, 7, 0, 2, 3, 7, 0, 2, 6, 7, 0, 4, 5, 7, 0, 4, 6, 7};
  hb_context *ctx = NULL;
  const double *frames = NULL;
  int64_t count = 0, n = 0, reoriented = -1;
  if (hb_version_number() != HB_VERSION_NUMBER) {
    fprintf(stderr, "library %s (%d) but header %d\n", hb_version(), hb_version_number(), HB_VERSION_NUMBER);
    return 1;
  }
  CHECK(hb_create(&ctx), HB_OK);
  CHECK(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1), HB_OK);
  CHECK(hb_set_param_double(ctx, HB_PARAM_FEATURE_ANGLE, 200.0), HB_ERR_OUT_OF_RANGE);
  CHECK(hb_set_mesh(ctx, 8, xyz, 6, tets), HB_OK);
  CHECK(hb_get_result_int(ctx, HB_RESULT_NUM_NODES, &n), HB_OK);
  CHECK(hb_get_result_int(ctx, HB_RESULT_NUM_REORIENTED_TETS, &reoriented), HB_OK);
  CHECK(hb_init_field(ctx), HB_OK);
  CHECK(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &frames, &count), HB_OK);
  if (n != 8 || count != 32 || !frames) {
    fprintf(stderr, "unexpected results: %ld nodes, %ld frame values\n", (long)n, (long)count);
    hb_destroy(ctx);
    return 1;
  }
  printf("C99 consumer: HexBlocks %s, %ld nodes, %ld tets reoriented, frame 0 = (%g, %g, %g, %g)\n", hb_version(),
         (long)n, (long)reoriented, frames[0], frames[1], frames[2], frames[3]);
  hb_destroy(ctx);
  return strcmp(hb_stage_name(HB_STAGE_FIELD), "field") != 0;
}
