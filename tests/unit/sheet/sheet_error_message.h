// The message of a SheetError, for the sheet tests of bad input.
#pragma once

#include <string>
#include <utility>

#include "dem_fem/sheet/sheet_error.h"
#include "thrown_error.h"

namespace voidspan::dem::test {

/// The message of the SheetError f() throws ("" and a test failure when it returns).
template <class F>
std::string sheet_error(F&& f) {
  return voidspan::test::thrown_message<SheetError>(std::forward<F>(f));
}

}  // namespace voidspan::dem::test
