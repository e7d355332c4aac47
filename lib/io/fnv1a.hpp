// FNV-1a, 64 bits: a fixed, documented hash for fingerprints that must
// outlive the process (checkpoints) or compare inputs byte for byte
// (std::hash may differ between library versions).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace eigenhand::io {

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  void add(const std::string& s) {  // length first, so that ("ab", "c") and ("a", "bc") differ
    const std::uint64_t n = s.size();
    add(&n, sizeof n);
    add(s.data(), s.size());
  }
  void add(double v) { add(&v, sizeof v); }
};

}  // namespace eigenhand::io
