#include "bvhlab/io/tuned.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "bvhlab/homework/partition.h"

namespace bvhlab {

std::filesystem::path tuned_path() {
  if (const char* env = std::getenv("BVHLAB_TUNED"); env != nullptr && *env != '\0') return env;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::string name = host;
  name = name.substr(0, name.find('.'));
  return std::filesystem::path(BVHLAB_SOURCE_DIR) / "results" / name / "tuned.json";
}

std::optional<TunedCutoff> tuned_cutoff() {
  const std::filesystem::path path = tuned_path();
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  static const std::regex field(R"re("cutoff"\s*:\s*([0-9]+))re");
  std::smatch match;
  const std::string s = text.str();
  if (!std::regex_search(s, match, field)) return std::nullopt;
  const unsigned long value = std::stoul(match[1].str());
  if (value < 1 || value > kMaxCutoff) return std::nullopt;
  return TunedCutoff{value, path};
}

}  // namespace bvhlab
