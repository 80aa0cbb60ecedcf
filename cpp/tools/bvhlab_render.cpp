// bvhlab-render: builds a tree (the homework's, an explicit BVH, or Embree's) over one of the
// seeded scenes, traces one image and prints what it cost as one JSON object. A failure is one
// line on stderr and an exit status by its kind (cli/exit_code.h); no file is left half-written.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "accel.h"
#include "bvhlab/io/image.h"
#include "bvhlab/io/json.h"
#include "bvhlab/io/memory.h"
#include "bvhlab/trace/trace.h"
#include "cli/build_info.h"
#include "render_request.h"

namespace {

using namespace bvhlab;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void write_or_throw(const std::string& error) {
  if (!error.empty()) throw cli::Failure(cli::ExitCode::io, error);
}

int run(int argc, char** argv) {
  const uint64_t baseline_rss = current_rss_bytes().value_or(0);
  const std::unique_ptr<cli::Options> options = cli::render_options();
  const cli::Options& opt = *options;
  switch (options->parse(argc, argv)) {
    case cli::Options::Request::help:
      std::cout << opt.help();
      return 0;
    case cli::Options::Request::version:
      std::cout << "bvhlab-render " << cli::build_version() << "\ncommit " << cli::build_commit()
                << "\n";
      return 0;
    case cli::Options::Request::run:
      break;
  }
  if (opt.given("list")) {
    std::cout << cli::list_json() << "\n";
    return 0;
  }
  const cli::RenderRequest r = cli::render_request(opt);

  const std::unique_ptr<cli::Accel> accel = cli::build_accel(r);
  const auto trace_start = Clock::now();
  const Frame frame = accel->trace(r.camera, r.threads);
  const double trace_seconds = seconds_since(trace_start);

  FrameCost cost;
  if (r.counts) {
    Frame counted;
    accel->trace_counted(r.camera, r.threads, counted, cost);
    if (checksum(counted.hits) != checksum(frame.hits))
      throw cli::Failure(cli::ExitCode::verification,
                         "the counted trace disagrees with the timed one");
  }
  const std::span<const Sphere> leaf_spheres = accel->leaf_spheres();
  if (!r.out.empty()) write_or_throw(write_render(r.out, frame, leaf_spheres, r.camera));
  if (!r.hierarchy.empty())
    write_or_throw(write_hierarchy(r.hierarchy, frame, leaf_spheres, r.camera,
                                   accel->complete_tree()->nodes, r.levels));
  if (!r.heatmap.empty())
    write_or_throw(write_heatmap(r.heatmap, cost.box_tests, r.camera.width, r.camera.height));

  const double rays = double(frame.hits.size());
  const double none = std::numeric_limits<double>::quiet_NaN();  // written as null
  const uint64_t peak = peak_rss_bytes().value_or(0);
  JsonObject json;
  json.add("scene", r.scene->name).add("spheres", r.spheres).add("seed", r.seed);
  json.add("width", r.camera.width).add("height", r.camera.height);
  json.add("builder", r.builder_name).add("cutoff", uint64_t{r.config.cutoff});
  json.add("cutoff_from", r.cutoff_from);
  if (r.bvh_builder != nullptr) json.add("leaf_size", uint64_t{r.bvh_config.max_leaf_size});
  json.add("traversal", accel->traversal).add("slab", accel->slab).add("threads", r.threads);
  json.add("build_seconds", accel->build_seconds).add("trace_seconds", trace_seconds);
  json.add("checksum", checksum(frame.hits)).add("hit_pixels", hit_pixels(frame.hits));
  json.add("nodes", r.embree ? none : double(accel->nodes()));
  json.add("depth", accel->depth() < 0 ? none : double(accel->depth()));
  json.add("box_tests_per_ray", r.counts ? double(cost.total.box_tests) / rays : none);
  json.add("sphere_tests_per_ray", r.counts ? double(cost.total.sphere_tests) / rays : none);
  json.add("bytes", r.embree ? none : double(accel->bytes()));
  json.add("peak_rss_bytes", peak).add("baseline_rss_bytes", baseline_rss);
  json.add("peak_bytes_per_sphere",
           double(peak - std::min(peak, baseline_rss)) / double(r.spheres));
  json.add("commit", cli::build_commit());
  std::cout << json.str() << "\n" << std::flush;
  if (!std::cout) throw cli::Failure(cli::ExitCode::io, "cannot write the report to stdout");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const bvhlab::cli::Failure& e) {
    std::cerr << "bvhlab-render: " << e.what() << "\n";
    return int(e.code);
  } catch (const std::invalid_argument& e) {  // a request the structure it names cannot take
    std::cerr << "bvhlab-render: " << e.what() << "\n";
    return int(bvhlab::cli::ExitCode::usage);
  } catch (const std::bad_alloc&) {
    std::cerr << "bvhlab-render: out of memory\n";
    return int(bvhlab::cli::ExitCode::out_of_memory);
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "bvhlab-render: " << e.what() << "\n";
    return int(bvhlab::cli::ExitCode::io);
  } catch (const std::exception& e) {
    std::cerr << "bvhlab-render: " << e.what() << "\n";
    return int(bvhlab::cli::ExitCode::internal);
  }
}
