#pragma once
// Reading JSON (RFC 8259), strictly, for the small settings files the tools read: the whole text
// must be one value, objects may not repeat a key, and numbers keep their literal text so that a
// caller can tell 16 from 16.0 and refuse what does not fit instead of rounding it.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bvhlab {

class JsonValue {
 public:
  enum class Kind { null, boolean, number, string, array, object };

  JsonValue() = default;
  static JsonValue make(Kind kind, std::string text = {});

  Kind kind() const { return kind_; }
  /* A string's value, a number's literal text, "true" or "false", "null". */
  const std::string& text() const { return text_; }
  const std::vector<JsonValue>& items() const { return items_; }
  const std::vector<std::pair<std::string, JsonValue>>& members() const { return members_; }
  /* An object's member, or nullptr (also for a value that is not an object). */
  const JsonValue* find(std::string_view key) const;
  /* A number written as a whole number (no sign, fraction or exponent) that fits in 64 bits. */
  std::optional<uint64_t> as_uint64() const;
  /* The value as it would be quoted in a message: a number or a string as written, else the
     kind ("an object", "an array", "true", ...). */
  std::string describe() const;

 private:
  friend class JsonParser;
  Kind kind_ = Kind::null;
  std::string text_ = "null";
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/* Parses `text` whole. Throws JsonError "line L column C: <what was wrong>". */
JsonValue parse_json(std::string_view text);

}  // namespace bvhlab
