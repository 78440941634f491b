// Helpers shared by the bitwise restart/determinism regressions.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace voidspan::dem::test {

inline std::string temp_path(const char* name) { return std::string(::testing::TempDir()) + name; }

/// Bitwise equality of two arrays (NaN-safe, -0 != +0): restart must reproduce bits.
template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace voidspan::dem::test
