// Minimal XML checks for the VTU/PVD writer tests: tag balance and attribute/array
// extraction. Enough to prove well-formedness of what our writers emit (no comments,
// no CDATA), without pulling an XML library into the test build.
#pragma once

#include <fstream>
#include <regex>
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
inline std::string xml_balance_error(const std::string& text) {
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([A-Za-z_][\w.-]*)([^<>]*?)(/?)>|<\?[^>]*\?>)");
  std::size_t last_end = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const std::string between = text.substr(last_end, static_cast<std::size_t>(m.position()) - last_end);
    if (between.find_first_of("<>") != std::string::npos) return "stray angle bracket before offset " + std::to_string(m.position());
    last_end = static_cast<std::size_t>(m.position() + m.length());
    if (m[2].length() == 0) continue;  // <?xml ...?>
    if (m[1] == "/") {
      if (stack.empty() || stack.back() != m[2]) return "unexpected </" + m[2].str() + ">";
      stack.pop_back();
    } else if (m[4] != "/") {
      stack.push_back(m[2]);
    }
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return {};
}

/// Values of `attr` over all elements named `element`, in document order.
inline std::vector<std::string> attributes(const std::string& text, const std::string& element, const std::string& attr) {
  std::vector<std::string> out;
  const std::regex re("<" + element + R"(\b[^>]*\b)" + attr + R"re(="([^"]*)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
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
