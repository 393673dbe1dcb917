#pragma once
// 64-bit FNV-1a, the one byte hash of the project: keys of cached evaluations and study
// runs, checkpoint checksums, the engine's state hash. The same bits on every compiler
// and standard library (std::hash is neither specified nor stable across them).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tbmdem::models {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ull;

/// Continues hash `h` over `bytes` bytes at `data` (start with an offset basis).
inline std::uint64_t fnv1a_64(const void* data, std::size_t bytes, std::uint64_t h = kFnv1aOffsetBasis) {
  const auto* c = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) {
    h ^= c[k];
    h *= kFnv1aPrime;
  }
  return h;
}

inline std::uint64_t fnv1a_64(std::string_view text, std::uint64_t h = kFnv1aOffsetBasis) {
  return fnv1a_64(text.data(), text.size(), h);
}

/// FNV-1a of `text` as 16 lower-case hex digits: the keys and checksums files hold.
inline std::string fnv1a_hex(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::uint64_t h = fnv1a_64(text);
  std::string out(16, '0');
  for (int k = 15; k >= 0; --k, h >>= 4) out[std::size_t(k)] = kHex[h & 15u];
  return out;
}

}  // namespace tbmdem::models
