#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>

namespace ssosil_learning {
namespace detail {

// FNV-1a, 64 bit: tiny, stable across builds and platforms (integers are fed
// little-endian), and good enough to notice a changed dataset; not a cryptographic hash.
class Fnv1a64 {
 public:
  void addBytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      state_ ^= p[i];
      state_ *= 0x100000001b3ULL;
    }
  }
  // Length-prefixed, so ("ab", "c") and ("a", "bc") differ.
  void addString(const std::string& s) {
    addValue(static_cast<std::uint64_t>(s.size()));
    addBytes(s.data(), s.size());
  }
  template <typename T>
  void addValue(T v) {
    static_assert(std::is_integral<T>::value, "integers only");
    using U = typename std::make_unsigned<T>::type;
    U u = static_cast<U>(v);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      const unsigned char b = static_cast<unsigned char>(u & 0xff);
      addBytes(&b, 1);
      u = static_cast<U>(u >> 8);
    }
  }
  std::uint64_t value() const { return state_; }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(state_));
    return buf;
  }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace detail
}  // namespace ssosil_learning
