// How the plugin fails: a PluginError aborts run() before the model is changed, and run()
// reports its message as the plugin's one Msg::Error.
#pragma once

#include <stdexcept>
#include <string>

#include "HexBlocksAbi.h"

namespace hbgmsh {

// A failure that aborts the run before the model is changed.
struct PluginError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

// Throws a PluginError naming the call, the status and hb_last_error's message unless HB_OK.
void check(const hb_context *ctx, hb_status status, const char *call);

}  // namespace hbgmsh
