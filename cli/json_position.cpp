#include "json_position.h"

#include <vector>

#include "config_reader.h"

namespace voidspan::cli {
namespace {

/// SAX handler that only tracks the JSON pointer of the value being parsed.
class PointerTracker : public nlohmann::json_sax<Json> {
 public:
  JsonErrorSite site;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception&) override {
    // An object frame without a key: the error sits between members, name the object.
    for (const auto& f : stack_)
      if (f.array || !f.key.empty()) site.pointer += "/" + (f.array ? std::to_string(f.index) : f.key);
    site.token = last_token;
    site.position = position;
    return false;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    std::size_t index;
  };
  bool value() {
    if (stack_.empty()) return true;
    if (stack_.back().array) ++stack_.back().index;
    else stack_.back().key.clear();
    return true;
  }
  bool open(bool array) {
    stack_.push_back({array, "", 0});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  std::vector<Frame> stack_;
};

}  // namespace

std::string line_col(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

JsonErrorSite locate_json_error(const std::string& text) {
  PointerTracker tracker;
  Json::sax_parse(text, &tracker);
  return tracker.site;
}

}  // namespace voidspan::cli
