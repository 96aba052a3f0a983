// The tool's view of one hb_context: ownership and typed, optional result queries.
#pragma once
#include <hexblocks/hexblocks.h>

#include <cstdint>
#include <optional>
#include <string>

namespace hbcli {

class Engine {
 public:
  Engine();  // throws std::runtime_error if hb_create fails
  ~Engine() { hb_destroy(ctx_); }
  Engine(const Engine &) = delete;
  Engine &operator=(const Engine &) = delete;

  hb_context *get() const { return ctx_; }
  std::string last_error() const { return hb_last_error(ctx_); }
  // "<status string>: <last error>" (or the status alone).
  std::string describe(hb_status s) const;

  std::optional<int64_t> result_int(hb_result key) const;
  std::optional<double> result_double(hb_result key) const;
  template <class T>
  struct Array {
    const T *data = nullptr;
    int64_t count = 0;
    explicit operator bool() const { return data != nullptr && count > 0; }
  };
  Array<double> array_double(hb_array key) const;
  Array<int32_t> array_int32(hb_array key) const;
  Array<int64_t> array_int64(hb_array key) const;
  hb_stage stage() const;

 private:
  hb_context *ctx_ = nullptr;
};

// Our own stage names, so that messages never depend on the library's.
const char *stage_label(hb_stage s);

}  // namespace hbcli
