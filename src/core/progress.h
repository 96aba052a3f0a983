// Progress reporting and cooperative cancellation for one stage. Call report() only from the
// thread that runs the stage (never inside an OpenMP region): it throws Error(Cancelled) when
// the user's callback asks to stop.
#pragma once
#include <functional>
#include <string>

#include "core/error.h"

namespace hb {

class Progress {
 public:
  // Returns true to go on, false to cancel.
  using Callback = std::function<bool(int stage, double fraction, const char *message)>;

  Progress() = default;
  Progress(Callback cb, int stage) : cb_(std::move(cb)), stage_(stage) {}

  void report(double fraction, const char *message = nullptr) const {
    if (cb_ && !cb_(stage_, fraction, message))
      fail(Status::Cancelled, std::string("cancelled by the progress callback") +
                                  (message ? std::string(" during '") + message + "'" : std::string()));
  }
  // Cheap periodic check for long loops: reports every `every` calls.
  void tick(long long i, long long n, long long every, const char *message = nullptr) const {
    if (cb_ && n > 0 && i % every == 0) report(double(i) / double(n), message);
  }

 private:
  Callback cb_;
  int stage_ = 0;
};

}  // namespace hb
