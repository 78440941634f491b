// What a call throws, for the tests of bad input and run-time failures: the exception
// itself (a calibration error's field), its message, and the parts a message must hold.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace voidspan::test {

/// The E that f() throws; a test failure and nullopt when f() returns instead. Any other
/// exception goes through (and fails the test as uncaught).
template <class E, class F>
std::optional<E> thrown(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e;
  }
  ADD_FAILURE() << "expected an exception, the call returned";
  return std::nullopt;
}

/// The message of the E that f() throws; "" (and a test failure) when f() returns.
template <class E, class F>
std::string thrown_message(F&& f) {
  const std::optional<E> e = thrown<E>(std::forward<F>(f));
  return e ? e->what() : "";
}

/// The field() of the E that f() throws (a calibration input error's "targets.nu.weight");
/// "" (and a test failure) when f() returns.
template <class E, class F>
std::string thrown_field(F&& f) {
  const std::optional<E> e = thrown<E>(std::forward<F>(f));
  return e ? e->field() : "";
}

/// Success when `text` holds every one of `parts`; else a failure naming the first
/// part missing, with the text. Use as EXPECT_TRUE(contains_all(message, {...})).
inline ::testing::AssertionResult contains_all(const std::string& text, std::initializer_list<std::string_view> parts) {
  for (std::string_view p : parts)
    if (text.find(p) == std::string::npos)
      return ::testing::AssertionFailure() << "\"" << p << "\" is not in \"" << text << "\"";
  return ::testing::AssertionSuccess();
}

}  // namespace voidspan::test
