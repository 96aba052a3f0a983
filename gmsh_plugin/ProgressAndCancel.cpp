// See ProgressAndCancel.h.
#include "GmshConfig.h"

#include "ProgressAndCancel.h"

#include <algorithm>
#include <cmath>

#include "GmshMessage.h"
#include "PluginError.h"

namespace hbgmsh {

namespace {

// The handler only sets this flag; the progress callback, which the engine calls from its own
// thread, turns it into a cancellation.
volatile std::sig_atomic_t sigintFlag = 0;
extern "C" void hexblocksOnSigint(int) { sigintFlag = 1; }

extern "C" int hexblocksProgress(void *user, hb_stage stage, double fraction, const char *message)
{
  if(sigintFlag) return 1;
  try {
    auto *ps = static_cast<ProgressState *>(user);
    // Msg's progress and status bar are for the main thread only.
    if(!ps || std::this_thread::get_id() != ps->owner || !std::isfinite(fraction)) return 0;
    const int percent = (int)std::lround(100. * std::min(1., std::max(0., fraction)));
    if(percent == ps->lastPercent) return 0;
    ps->lastPercent = percent;
    const char *what = (message && *message) ? message : "running";
    Msg::ProgressMeter(percent, true, "HexBlocks %s: %s", hb_stage_name(stage), what);
    Msg::StatusBar(false, "HexBlocks %s %d%%: %s", hb_stage_name(stage), percent, what);
  } catch(...) {
    // nothing may cross back into the C library
  }
  return 0;
}

}  // namespace

SigintCancel::SigintCancel()
{
  sigintFlag = 0;
  if(sigaction(SIGINT, nullptr, &_old) != 0 || _old.sa_handler == SIG_IGN) return;
  struct sigaction sa = {};
  sa.sa_handler = hexblocksOnSigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  _installed = sigaction(SIGINT, &sa, nullptr) == 0;
}

SigintCancel::~SigintCancel()
{
  if(_installed) sigaction(SIGINT, &_old, nullptr);
}

bool sigintSeen() { return sigintFlag != 0; }

void setProgressCallback(hb_context *ctx, ProgressState &ps)
{
  check(ctx, hb_set_progress_callback(ctx, hexblocksProgress, &ps), "hb_set_progress_callback");
}

}  // namespace hbgmsh
