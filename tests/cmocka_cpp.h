// CMocka for the C++ test suites: include this LAST. cmocka.h has no extern "C" guard and
// defines a fail() macro that clashes with C++ headers (std::ios::fail, hb::fail), so the
// macro is dropped (use assert_true(false) / fail_msg instead).
#pragma once
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
extern "C" {
#include <cmocka.h>
}
#undef fail
