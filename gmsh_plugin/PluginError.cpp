// See PluginError.h.
#include "PluginError.h"

#include <cstdarg>
#include <cstdio>

namespace hbgmsh {

std::string format(const char *fmt, ...)
{
  char buf[2048];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

void check(const hb_context *ctx, hb_status status, const char *call)
{
  if(status == HB_OK) return;
  const char *detail = hb_last_error(ctx);
  throw PluginError(format("%s failed (%s): %s", call, hb_status_string(status),
                           (detail && *detail) ? detail : "no details"));
}

}  // namespace hbgmsh
