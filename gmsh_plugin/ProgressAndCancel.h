// The engine's progress callback mapped to Gmsh's progress meter and status bar, and Ctrl-C
// (SIGINT) mapped to a cancellation of the running stage: Gmsh 4.8.4 has no abort signal of its
// own that a plugin could see (see README.md, "Cancelling").
#pragma once

#include <csignal>
#include <thread>

#include "HexBlocksAbi.h"

namespace hbgmsh {

// Installs the SIGINT handler for the engine run and restores the previous disposition after it.
// SA_RESETHAND: a second Ctrl-C gets the default action (ends the process) if a stage does not
// report progress soon enough. A host that ignores SIGINT (a background job) keeps ignoring it.
class SigintCancel {
public:
  SigintCancel();
  ~SigintCancel();
  SigintCancel(const SigintCancel &) = delete;
  SigintCancel &operator=(const SigintCancel &) = delete;

private:
  struct sigaction _old = {};
  bool _installed = false;
};

// True once SIGINT arrived during the current SigintCancel's lifetime.
bool sigintSeen();

struct ProgressState {
  std::thread::id owner = std::this_thread::get_id();  // Msg's meters: this thread only
  int lastPercent = -1;
};

// Makes the engine report its progress through Msg and stop when SIGINT was seen.
void setProgressCallback(hb_context *ctx, ProgressState &ps);

}  // namespace hbgmsh
