// Which sanitizer this file is compiled under, the same with GCC (__SANITIZE_ADDRESS__,
// __SANITIZE_THREAD__) and clang (__has_feature): UNDERACT_TEST_ASAN, UNDERACT_TEST_TSAN.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define UNDERACT_TEST_ASAN 1
#endif
#if defined(__SANITIZE_THREAD__)
#define UNDERACT_TEST_TSAN 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer) && !defined(UNDERACT_TEST_ASAN)
#define UNDERACT_TEST_ASAN 1
#endif
#if __has_feature(thread_sanitizer) && !defined(UNDERACT_TEST_TSAN)
#define UNDERACT_TEST_TSAN 1
#endif
#endif
