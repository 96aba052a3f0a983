// Built by check_install.sh against the INSTALLED header and library only (C++, strict).
#include <hexblocks/hexblocks.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {
struct Destroy {
  void operator()(hb_context *c) const { hb_destroy(c); }
};
using Context = std::unique_ptr<hb_context, Destroy>;
}  // namespace

int main() {
  hb_context *raw = nullptr;
  if (hb_create(&raw) != HB_OK) return 1;
  Context ctx(raw);
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<int64_t> tet = {0, 2, 1, 3};  // inverted on purpose
  hb_status s = hb_set_mesh(ctx.get(), 4, xyz.data(), 1, tet.data());
  if (s != HB_OK) {
    std::fprintf(stderr, "hb_set_mesh: %s: %s\n", hb_status_string(s), hb_last_error(ctx.get()));
    return 1;
  }
  int64_t reoriented = 0;
  if (hb_get_result_int(ctx.get(), HB_RESULT_NUM_REORIENTED_TETS, &reoriented) != HB_OK || reoriented != 1) return 1;
  int64_t value = 0;
  if (hb_get_param_int(ctx.get(), HB_PARAM_SMOOTH_MAX_ITERATIONS, &value) != HB_OK) return 1;
  const std::string name = hb_param_name(HB_PARAM_SMOOTH_MAX_ITERATIONS);
  std::printf("C++ consumer: HexBlocks %s, %s = %lld, 1 tet reoriented\n", hb_version(), name.c_str(),
              static_cast<long long>(value));
  return hb_version_number() == HB_VERSION_NUMBER ? 0 : 1;
}
