#include "progress.h"

#include <unistd.h>

#include <signal.h>

#include <csignal>
#include <cstdio>
#include <cstring>

#include "engine.h"

namespace hbcli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_sigint(int) { g_interrupted = 1; }

}  // namespace

bool ProgressBar::interrupted() { return g_interrupted != 0; }
bool ProgressBar::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void ProgressBar::attach(hb_context *ctx) {
  // First Ctrl-C cancels the running stage (outputs of earlier stages are still written);
  // a second one ends the program as usual.
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_sigint;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  hb_set_progress_callback(ctx, &ProgressBar::callback, this);
}

void ProgressBar::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
  last_permille_ = -1;
}

int ProgressBar::callback(void *user, hb_stage stage, double fraction, const char *message) {
  auto *self = static_cast<ProgressBar *>(user);
  if (g_interrupted) return 1;
  if (!self->enabled_) return 0;
  if (stage != self->last_stage_) {
    self->finish();
    self->last_stage_ = stage;
  }
  if (!(fraction >= 0)) fraction = 0;
  if (fraction > 1) fraction = 1;
  const int permille = int(fraction * 1000);
  if (permille == self->last_permille_ && !message) return 0;
  self->last_permille_ = permille;
  const int width = 30, filled = int(fraction * width + 0.5);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
  bar[width] = '\0';
  char msg[41] = "";
  if (message) {
    std::strncpy(msg, message, sizeof msg - 1);
    msg[sizeof msg - 1] = '\0';
  }
  std::fprintf(stderr, "\r%-7s [%s] %5.1f%% %-40s", stage_label(stage), bar, fraction * 100.0, msg);
  std::fflush(stderr);
  self->drawn_ = true;
  return 0;
}

}  // namespace hbcli
