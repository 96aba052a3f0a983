/*
 * HBT_SANITIZED: 1 in an ASan/TSan/MSan build, whose shadow memory takes terabytes of address
 * space, so that tests bounding the address space (RLIMIT_AS) skip there; 0 otherwise.
 */
#ifndef HB_TESTS_C_SUPPORT_SANITIZED_H
#define HB_TESTS_C_SUPPORT_SANITIZED_H

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#  define HBT_SANITIZED 1
#elif defined(__has_feature)
#  if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#    define HBT_SANITIZED 1
#  endif
#endif
#ifndef HBT_SANITIZED
#  define HBT_SANITIZED 0
#endif

#endif
