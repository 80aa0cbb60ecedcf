#include "context.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>

#include "bvhlab/geom/camera.h"
#include "bvhlab/scene/scene.h"

namespace bvhlab::bench {

namespace {

/* The first line a shell command prints, or "" if it fails. */
std::string first_line_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::array<char, 256> buffer{};
  std::string out;
  if (fgets(buffer.data(), int(buffer.size()), pipe.get()) != nullptr) out = buffer.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string git_commit() {
  const std::string git = "git -C '" BVHLAB_SOURCE_DIR "' ";
  const std::string sha = first_line_of(git + "rev-parse HEAD 2>/dev/null");
  if (sha.empty()) return "unknown";
  // Changes to results and reports are what runs write; only the code makes a commit dirty.
  const std::string dirty = first_line_of(
      git + "status --porcelain --untracked-files=no -- . ':!results' ':!reports' 2>/dev/null");
  return dirty.empty() ? sha : sha + "-dirty";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

void add_context(std::string_view experiment) {
  const Camera camera;
  benchmark::AddCustomContext("bvhlab_experiment", std::string(experiment));
  benchmark::AddCustomContext("bvhlab_version", BVHLAB_VERSION);
  benchmark::AddCustomContext("bvhlab_schema", "1");
  benchmark::AddCustomContext("git_commit", git_commit());
  benchmark::AddCustomContext("compiler", "g++ " __VERSION__);
  benchmark::AddCustomContext("build_type", BVHLAB_BUILD_TYPE);
  benchmark::AddCustomContext("cxx_flags", BVHLAB_CXX_FLAGS);
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("scene", "uniform: N spheres, centres splitmix64 in [0,1)^3");
  benchmark::AddCustomContext("radius_rule", "r = 0.25 / cbrt(N)");
  benchmark::AddCustomContext("seed", std::to_string(kDefaultSeed));
  benchmark::AddCustomContext("image",
                              std::to_string(camera.width) + "x" + std::to_string(camera.height));
  benchmark::AddCustomContext("camera", "pinhole at (0.5, 0.5, -1.5) along +z, 40 degree fov");
}

}  // namespace bvhlab::bench
