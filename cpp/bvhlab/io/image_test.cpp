#include "bvhlab/io/image.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "bvhlab/testing/scratch_dir.h"

namespace bvhlab {
namespace {

using test::read_text;
using test::ScratchDir;

/* A small frame: a hit in the middle pixel, misses elsewhere. */
Frame small_frame(const Camera& camera) {
  Frame frame{camera.width, camera.height,
              std::vector<Hit>(std::size_t(camera.width) * std::size_t(camera.height))};
  frame.hits[frame.hits.size() / 2] = Hit{1.5f, 0, 0};
  return frame;
}

const std::vector<Sphere> kSpheres = {Sphere{{0.5f, 0.5f, 0.5f}, 0.25f}};

struct Magic {
  const char* extension;
  std::string bytes;
};

class ImageFormats : public testing::TestWithParam<Magic> {};

// Each extension the tools take writes through the sink, in the format the extension names.
TEST_P(ImageFormats, WritesTheFormatTheExtensionNames) {
  const ScratchDir dir;
  const Magic& m = GetParam();
  const auto target = dir / (std::string("r") + m.extension);
  EXPECT_EQ(image_extension_problem(target), "");
  const int fd = open((dir / "temporary").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  FileSink sink(fd, dir / "temporary");
  const Camera camera{16, 8};
  write_render(sink, target, small_frame(camera), kSpheres, camera);
  close(fd);
  EXPECT_EQ(sink.error(), 0);
  const std::string bytes = read_text(dir / "temporary");
  EXPECT_EQ(bytes.size(), sink.end());
  EXPECT_EQ(bytes.substr(0, m.bytes.size()), m.bytes);
  EXPECT_EQ(dir.names(), std::set<std::string>{"temporary"});  // nothing written by name
}

INSTANTIATE_TEST_SUITE_P(Extensions, ImageFormats,
                         testing::Values(Magic{".png", "\x89PNG"}, Magic{".jpg", "\xFF\xD8\xFF"},
                                         Magic{".jpeg", "\xFF\xD8\xFF"},
                                         Magic{".tif", std::string("II*\0", 4)},
                                         Magic{".tiff", std::string("II*\0", 4)},
                                         Magic{".exr", "\x76\x2F\x31\x01"}, Magic{".bmp", "BM"},
                                         Magic{".ppm", "P6"}, Magic{".PNG", "\x89PNG"}));

TEST(Image, RefusesExtensionsItDoesNotWrite) {
  EXPECT_EQ(image_extension_problem("r.xyz"),
            "unknown image extension '.xyz' (one of " + image_extensions() + ")");
  EXPECT_NE(image_extension_problem("r"), "");
  EXPECT_NE(image_extension_problem("r.gif"), "");
  EXPECT_NE(image_extensions().find(".png"), std::string::npos);
}

// A full disk under the encoder: the failure shows, as the sink's error or the encoder's.
TEST(Image, AFullDiskIsAFailureForEveryImage) {
  const Camera camera{64, 64};
  const Frame frame = small_frame(camera);
  const std::vector<uint32_t> counts(64 * 64, 3);
  for (const char* ext : {".png", ".jpg", ".tif", ".exr", ".bmp", ".ppm"}) {
    const int fd = open("/dev/full", O_WRONLY);
    ASSERT_GE(fd, 0);
    FileSink render(fd, "/dev/full"), heatmap(fd, "/dev/full");
    bool threw = false;
    try {
      write_render(render, std::string("r") + ext, frame, kSpheres, camera);
    } catch (const std::runtime_error&) {
      threw = true;
    }
    EXPECT_TRUE(threw || render.error() != 0) << ext;
    threw = false;
    try {
      write_heatmap(heatmap, std::string("h") + ext, counts, 64, 64);
    } catch (const std::runtime_error&) {
      threw = true;
    }
    EXPECT_TRUE(threw || heatmap.error() != 0) << ext;
    close(fd);
  }
}

}  // namespace
}  // namespace bvhlab
