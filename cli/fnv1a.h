// FNV-1a, 64-bit: the hash behind the bench signatures (bench physics, bench planner).
#pragma once

#include <cstddef>
#include <cstdint>

namespace ghostball::cli {

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= b[k];
      h *= 1099511628211ull;
    }
  }
  template <class T>
  void addValue(const T& value) {
    add(&value, sizeof value);
  }
};

}  // namespace ghostball::cli
