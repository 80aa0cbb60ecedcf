#pragma once
// A flat JSON object written key by key, for the tools' one-line reports.

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

namespace bvhlab {

class JsonObject {
 public:
  JsonObject& add(std::string_view key, std::string_view value) { return raw(key, quoted(value)); }
  JsonObject& add(std::string_view key, const char* value) {
    return add(key, std::string_view(value));
  }
  JsonObject& add(std::string_view key, uint64_t value) { return raw(key, std::to_string(value)); }
  JsonObject& add(std::string_view key, int value) { return raw(key, std::to_string(value)); }
  JsonObject& add(std::string_view key, double value) {
    if (!std::isfinite(value)) return raw(key, "null");
    std::ostringstream out;
    out.precision(9);
    out << value;
    return raw(key, out.str());
  }
  JsonObject& null(std::string_view key) { return raw(key, "null"); }
  std::string str() const { return "{" + body_ + "}"; }

  static std::string quoted(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        out += ' ';
      } else {
        out += c;
      }
    }
    return out + "\"";
  }

 private:
  JsonObject& raw(std::string_view key, const std::string& value) {
    if (!body_.empty()) body_ += ", ";
    body_ += quoted(key) + ": " + value;
    return *this;
  }
  std::string body_;
};

}  // namespace bvhlab
