// tests/support/bytes.hpp: "left untouched" means bit for bit. Byte comparisons of objects for the
// bad-input tests (a failing call must not write its output, padding included).
#pragma once

#include <cstring>

namespace liedyn {
namespace test {

/// True when a and b hold the same bytes.
template <typename T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(static_cast<const void*>(&a), static_cast<const void*>(&b), sizeof(T)) == 0;
}

/// The bytes of an object, padding included (a copy need not copy padding).
template <typename T>
class Snapshot {
 public:
  explicit Snapshot(const T& x) { std::memcpy(bytes_, static_cast<const void*>(&x), sizeof(T)); }
  bool same(const T& x) const {
    return std::memcmp(bytes_, static_cast<const void*>(&x), sizeof(T)) == 0;
  }

 private:
  unsigned char bytes_[sizeof(T)];
};

}  // namespace test
}  // namespace liedyn
