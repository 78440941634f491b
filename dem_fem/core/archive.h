// The byte archive of the checkpoint. One routine per store describes its part for both
// directions (StateSection::describe), so writer and reader can never disagree on the
// order of fields.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "dem_fem/def/errors.h"

namespace voidspan::dem {

class Archive {
 public:
  /// Writes into `out` (appending).
  explicit Archive(std::string* out) : out_(out) {}
  /// Reads `n` bytes from `in`; `what` names the source in error messages.
  Archive(const char* in, std::size_t n, std::string what) : in_(in), n_(n), what_(std::move(what)) {}

  bool reading() const { return in_ != nullptr; }
  template <class T>
  void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = v.size();
    value(n);
    if (in_) {
      if (n > (n_ - pos_) / std::max<std::size_t>(sizeof(T), 1)) fail();
      v.resize(n);
    }
    if (n) bytes(v.data(), n * sizeof(T));
  }
  void str(std::string& v) {
    std::uint64_t n = v.size();
    value(n);
    if (in_) {
      if (n > n_ - pos_) fail();
      v.resize(n);
    }
    if (n) bytes(v.data(), n);
  }
  /// Reading: moves past n bytes (a section read later by its own archive).
  void skip(std::uint64_t n) {
    if (n > n_ - pos_) fail();
    pos_ += static_cast<std::size_t>(n);
  }
  std::size_t position() const { return out_ ? out_->size() : pos_; }
  bool done() const { return pos_ == n_; }
  const std::string& what() const { return what_; }
  [[noreturn]] void fail() const { throw SceneError(what_ + ": checkpoint payload is truncated or corrupt"); }

 private:
  void bytes(void* p, std::size_t n) {
    if (out_) {
      out_->append(static_cast<const char*>(p), n);
      return;
    }
    if (n > n_ - pos_) fail();
    std::memcpy(p, in_ + pos_, n);
    pos_ += n;
  }

  std::string* out_ = nullptr;
  const char* in_ = nullptr;
  std::size_t n_ = 0, pos_ = 0;
  std::string what_;
};

}  // namespace voidspan::dem
