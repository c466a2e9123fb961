#pragma once
// Whether this test binary runs under AddressSanitizer (the asan preset). The sanitizers make the code 3–10×
// slower; the few tests whose cost is their case count (property tests, whole default studies) run fewer cases
// there, so the sanitized suite checks every code path within CI's time, while the release suite keeps the full
// count.

namespace seareq::test {

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#elif defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

// `release` cases in the release build, `sanitized` under the sanitizers.
inline constexpr int case_count(int release, int sanitized) { return kSanitized ? sanitized : release; }

}  // namespace seareq::test
