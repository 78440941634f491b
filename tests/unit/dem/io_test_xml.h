// Minimal XML checks for the VTU/PVD writer tests: tag balance and attribute/array
// extraction. Enough to prove well-formedness of what our writers emit (no comments,
// no CDATA), without pulling an XML library into the test build.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace voidspan::dem::io::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Empty string when every opened element is closed in order; else what went wrong.
/// (Plain scanning, not std::regex: GCC 12's regex trips -Wmaybe-uninitialized under ASan.)
inline std::string xml_balance_error(const std::string& text) {
  std::vector<std::string> stack;
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos) {
    const std::size_t end = text.find('>', pos);
    if (end == std::string::npos) return "unterminated tag at offset " + std::to_string(pos);
    const std::string tag = text.substr(pos + 1, end - pos - 1);
    const std::size_t next_open = text.find('<', pos + 1);
    if (next_open != std::string::npos && next_open < end) return "'<' inside a tag at offset " + std::to_string(pos);
    pos = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag.front() == '?') continue;  // <?xml ...?>
    const bool closing = tag.front() == '/';
    const bool self_closing = tag.back() == '/';
    const std::string body = closing ? tag.substr(1) : tag;
    const std::string name = body.substr(0, body.find_first_of(" \t\n/"));
    if (closing) {
      if (stack.empty() || stack.back() != name) return "unexpected </" + name + ">";
      stack.pop_back();
    } else if (!self_closing) {
      stack.push_back(name);
    }
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return {};
}

/// Values of `attr` over all elements named `element`, in document order.
inline std::vector<std::string> attributes(const std::string& text, const std::string& element, const std::string& attr) {
  std::vector<std::string> out;
  const std::string open = "<" + element, key = " " + attr + "=\"";
  for (std::size_t pos = 0; (pos = text.find(open, pos)) != std::string::npos; pos += open.size()) {
    const char after = text[pos + open.size()];
    if (after != ' ' && after != '>' && after != '/') continue;  // a longer element name
    const std::size_t end = text.find('>', pos);
    const std::size_t at = text.find(key, pos);
    if (at == std::string::npos || at > end) continue;
    const std::size_t value = at + key.size();
    out.push_back(text.substr(value, text.find('"', value) - value));
  }
  return out;
}

/// Whitespace-separated values of the DataArray with Name="name" (or the first unnamed one).
inline std::vector<double> data_array(const std::string& text, const std::string& name) {
  const std::string open = name.empty() ? "<DataArray type=\"Float64\" NumberOfComponents" : "Name=\"" + name + "\"";
  const auto at = text.find(open);
  if (at == std::string::npos) return {};
  const auto body = text.find('>', at) + 1;
  const auto end = text.find("</DataArray>", body);
  std::istringstream in(text.substr(body, end - body));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

}  // namespace voidspan::dem::io::testing
