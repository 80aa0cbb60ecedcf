#include "bvhlab/io/tuned.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "bvhlab/homework/partition.h"
#include "bvhlab/io/json_reader.h"

namespace bvhlab {

std::filesystem::path tuned_path() {
  if (const char* env = std::getenv("BVHLAB_TUNED"); env != nullptr && *env != '\0') return env;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::string name = host;
  name = name.substr(0, name.find('.'));
  return std::filesystem::path(BVHLAB_SOURCE_DIR) / "results" / name / "tuned.json";
}

std::optional<TunedCutoff> tuned_cutoff(const std::filesystem::path& path, std::size_t max_cutoff) {
  const std::string name = "tuned file " + path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return std::nullopt;
  if (ec) throw TunedFileError(name + ": " + ec.message(), true);
  if (std::filesystem::is_directory(status))
    throw TunedFileError(name + ": is a directory, not a file", true);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TunedFileError(name + ": cannot be read: " + std::strerror(errno), true);
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw TunedFileError(name + ": cannot be read", true);
  JsonValue json;
  try {
    json = parse_json(text.str());
  } catch (const JsonError& e) {
    throw TunedFileError(name + ": not valid JSON: " + e.what(), false);
  }
  if (json.kind() != JsonValue::Kind::object)
    throw TunedFileError(name + ": must hold a JSON object, not " + json.describe(), false);
  const JsonValue* field = json.find("cutoff");
  if (field == nullptr) throw TunedFileError(name + ": field 'cutoff' is missing", false);
  const std::optional<uint64_t> value = field->as_uint64();
  if (!value || *value < 1 || *value > max_cutoff)
    throw TunedFileError(name + ": field 'cutoff' must be a whole number from 1 to " +
                             std::to_string(max_cutoff) + ", got " + field->describe(),
                         false);
  return TunedCutoff{std::size_t(*value), path};
}

std::optional<TunedCutoff> tuned_cutoff() {
  return tuned_cutoff(tuned_path(), kMaxCutoff);
}

}  // namespace bvhlab
