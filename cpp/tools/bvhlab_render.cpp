// bvhlab-render: builds a tree (the homework's, an explicit BVH, the P-k-d tree, or Embree's)
// over one of the seeded scenes, traces one image (and, if asked, diffuse rays from its hits)
// and prints what it cost as one JSON object. A failure is one line on stderr and an exit status by
// its kind (cli/exit_code.h); no file is left half-written.

#include <signal.h>

#include <filesystem>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "accel.h"
#include "bvhlab/io/atomic_file.h"
#include "bvhlab/io/file_sink.h"
#include "bvhlab/io/image.h"
#include "bvhlab/io/json.h"
#include "bvhlab/io/memory.h"
#include "bvhlab/trace/frame_diff.h"
#include "bvhlab/trace/trace.h"
#include "cli/build_info.h"
#include "clock.h"
#include "render_request.h"
#include "secondary_trace.h"

namespace {

using namespace bvhlab;
using cli::Clock;
using cli::seconds_since;

/* `text` on stdout in full, or a Failure naming what was lost. */
void print(const std::string& what, const std::string& text) {
  if (const std::string error = write_stdout(text); !error.empty())
    throw cli::Failure(cli::ExitCode::io, "cannot write " + what + " to stdout: " + error);
}

/* Writes every output's temporary; OutputFiles removes them all if one fails. */
void write_outputs(OutputFiles& files, const cli::RenderRequest& r, const cli::Accel& accel,
                   const Frame& frame, const FrameCost& cost,
                   const cli::SecondaryResult& secondary) {
  const LeafSpheres leaf_spheres = accel.leaf_spheres();
  for (std::size_t i = 0; i < files.outputs().size(); ++i) {
    const OutputRequest& o = files.outputs()[i];
    files.write(i, [&](FileSink& sink) {
      if (o.label == "--out") write_render(sink, o.path, frame, leaf_spheres, r.camera);
      if (o.label == "--hierarchy")
        write_hierarchy(sink, o.path, frame, leaf_spheres, r.camera, accel.complete_tree()->nodes,
                        r.levels);
      if (o.label == "--heatmap")
        write_heatmap(sink, o.path, cost.box_tests, r.camera.width, r.camera.height);
      if (o.label == "--ao")
        write_occlusion(sink, o.path, secondary.unoccluded, r.camera.width, r.camera.height);
      if (o.label == "--secondary-heatmap")
        write_heatmap(sink, o.path, secondary.box_tests, r.camera.width, r.camera.height);
    });
  }
}

int run(int argc, char** argv) {
  const uint64_t baseline_rss = current_rss_bytes().value_or(0);
  const std::unique_ptr<cli::Options> options = cli::render_options();
  const cli::Options& opt = *options;
  switch (options->parse(argc, argv)) {
    case cli::Options::Request::help:
      print("the help", opt.help());
      return 0;
    case cli::Options::Request::version:
      print("the version", "bvhlab-render " + std::string(cli::build_version()) + "\ncommit " +
                               std::string(cli::build_commit()) + "\n");
      return 0;
    case cli::Options::Request::run:
      break;
  }
  if (opt.given("list")) {
    print("the list", cli::list_json() + "\n");
    return 0;
  }
  const cli::RenderRequest r = cli::render_request(opt);
  OutputFiles files = [&] {
    try {
      return OutputFiles(cli::render_outputs(r));
    } catch (const OutputError& e) {  // checked by render_request already, unless it changed
      throw cli::Failure(e.usage ? cli::ExitCode::usage : cli::ExitCode::io, e.what());
    }
  }();

  const std::unique_ptr<cli::Accel> accel = cli::build_accel(r);
  const auto trace_start = Clock::now();
  const Frame frame = accel->trace(r.camera, r.threads);
  const double trace_seconds = seconds_since(trace_start);

  FrameCost cost;
  if (r.counts) {
    Frame counted;
    accel->trace_counted(r.camera, r.threads, counted, cost);
    // The counting instantiation of the same traversal: the same image bit for bit.
    if (const FrameDiff diff = diff_frames(frame, counted); !diff.same())
      throw cli::Failure(cli::ExitCode::verification,
                         "the counted trace disagrees with the timed one: " + diff.summary());
  }
  const cli::SecondaryResult secondary =
      r.secondary.any() ? cli::trace_secondary(r, *accel, frame) : cli::SecondaryResult{};
  try {
    write_outputs(files, r, *accel, frame, cost, secondary);
  } catch (const OutputError& e) {
    throw cli::Failure(cli::ExitCode::io, e.what());
  }

  const double rays = double(frame.hits.size());
  const double none = std::numeric_limits<double>::quiet_NaN();  // written as null
  const uint64_t peak = peak_rss_bytes().value_or(0);
  JsonObject json;
  json.add("scene", r.scene->name).add("spheres", r.spheres).add("seed", r.seed);
  json.add("width", r.camera.width).add("height", r.camera.height);
  json.add("builder", r.builder_name).add("cutoff", uint64_t{r.config.cutoff});
  json.add("cutoff_from", r.cutoff_from);
  if (r.bvh_builder != nullptr) {
    const uint32_t fixed = r.bvh_builder->fixed_leaf_size;
    json.add("leaf_size", uint64_t{fixed != 0 ? fixed : r.bvh_config.max_leaf_size});
  }
  json.add("traversal", accel->traversal).add("slab", accel->slab).add("threads", r.threads);
  json.add("build_seconds", accel->build_seconds).add("trace_seconds", trace_seconds);
  json.add("checksum", checksum(frame.hits)).add("hit_pixels", hit_pixels(frame.hits));
  json.add("nodes", r.embree ? none : double(accel->nodes()));
  json.add("depth", accel->depth() < 0 ? none : double(accel->depth()));
  json.add("box_tests_per_ray", r.counts ? double(cost.total.box_tests) / rays : none);
  json.add("sphere_tests_per_ray", r.counts ? double(cost.total.sphere_tests) / rays : none);
  json.add("bytes", r.embree ? none : double(accel->bytes()));
  cli::add_secondary_json(json, r, secondary);
  json.add("peak_rss_bytes", peak).add("baseline_rss_bytes", baseline_rss);
  json.add("peak_bytes_per_sphere",
           double(peak - std::min(peak, baseline_rss)) / double(r.spheres));
  json.add("commit", cli::build_commit());
  // The report before the renames: a report that cannot be written replaces no file.
  print("the report", json.str() + "\n");
  try {
    files.commit();
  } catch (const OutputError& e) {
    throw cli::Failure(cli::ExitCode::io, e.what());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bvhlab::reserve_standard_streams();
  signal(SIGPIPE, SIG_IGN);  // a closed pipe is EPIPE, an I/O failure with its message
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
