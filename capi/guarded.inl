// Implementation of hbc::guarded (included by context.h).
#include <new>

namespace hbc {

template <class F>
hb_status guarded(hb_context *ctx, F &&f) {
  try {
    f();
    if (ctx) ctx->last_error.clear();
    return HB_OK;
  } catch (const hb::Error &e) {
    return set_error(ctx, static_cast<hb_status>(e.status()), e.what());
  } catch (const std::bad_alloc &) {
    return set_error(ctx, HB_ERR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception &e) {
    return set_error(ctx, HB_ERR_INTERNAL, std::string("internal error: ") + e.what());
  } catch (...) {
    return set_error(ctx, HB_ERR_INTERNAL, "internal error: unknown exception");
  }
}

}  // namespace hbc
