// Where in a JSON text something went wrong, for messages that name the field.
#pragma once

#include <cstddef>
#include <string>

namespace voidspan::cli {

/// Byte offset -> "line:column".
std::string line_col(const std::string& text, std::size_t byte);

struct JsonErrorSite {
  std::string pointer;       ///< JSON pointer of the value being read ("" = top level)
  std::string token;         ///< the offending token, e.g. "1e999"
  std::size_t position = 0;  ///< byte offset
};

/// Re-parses a text already known to be invalid and reports where parsing stopped.
/// nlohmann's DOM parser only gives a byte offset, and none at all for a number
/// overflow; a SAX pass that tracks the path can name the field.
JsonErrorSite locate_json_error(const std::string& text);

}  // namespace voidspan::cli
