// The progress bar on stderr, fed by hb_set_progress_callback; also turns Ctrl-C into a
// cancellation of the running stage.
#pragma once
#include <hexblocks/hexblocks.h>

namespace hbcli {

class ProgressBar {
 public:
  // Shown only when `enabled` (stderr is a terminal and not --quiet).
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void attach(hb_context *ctx);  // installs the callback and the SIGINT handler
  void finish();                 // ends the current bar line, if any
  static bool interrupted();
  static bool stderr_is_terminal();

 private:
  static int callback(void *user, hb_stage stage, double fraction, const char *message);
  bool enabled_;
  bool drawn_ = false;
  int last_permille_ = -1;
  hb_stage last_stage_ = HB_STAGE_NONE;
};

}  // namespace hbcli
