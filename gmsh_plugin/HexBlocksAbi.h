// The public C ABI as every plugin file includes it.
#pragma once

// Early versions of hexblocks.h name hb_context in hb_last_error() before its typedef; declaring
// it first is valid C++ (a repeated identical typedef) and harmless once the header is fixed.
struct hb_context;
typedef struct hb_context hb_context;
#include "hexblocks/hexblocks.h"
