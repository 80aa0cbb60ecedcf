#include "bvhlab/io/image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace bvhlab {

namespace {

/* A bright, well-spread colour for index i: golden-ratio hue steps (HSV, s = 0.6, v = 1). */
Vec3 index_colour(uint32_t i) {
  const float hue = float(std::fmod(double(i) * 0.6180339887498949, 1.0)) * 6.0f;
  const int sector = int(hue) % 6;
  const float f = hue - float(int(hue)), s = 0.6f;
  const float p = 1.0f - s, q = 1.0f - s * f, t = 1.0f - s * (1.0f - f);
  switch (sector) {
    case 0:
      return {1, t, p};
    case 1:
      return {q, 1, p};
    case 2:
      return {p, 1, t};
    case 3:
      return {p, q, 1};
    case 4:
      return {t, p, 1};
    default:
      return {1, p, q};
  }
}

/* The extensions written, lower case, each with an encoder that writes through an IOProxy. */
constexpr const char* kExtensions[] = {".png",  ".jpg", ".jpeg", ".tif",
                                       ".tiff", ".exr", ".bmp",  ".ppm"};

/* OIIO's writes go to the sink: every byte checked there, nothing opened by name. */
class SinkProxy final : public OIIO::Filesystem::IOProxy {
 public:
  explicit SinkProxy(FileSink& sink) : IOProxy(sink.path().string(), Write), sink_(sink) {}
  const char* proxytype() const override { return "bvhlab_sink"; }
  bool seek(int64_t offset) override {
    if (offset < 0) return false;
    m_pos = offset;
    return true;
  }
  size_t write(const void* buf, size_t size) override {
    const size_t n = sink_.pwrite(buf, size, uint64_t(m_pos));
    m_pos += int64_t(n);
    return n;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    return offset < 0 ? 0 : sink_.pwrite(buf, size, uint64_t(offset));
  }
  size_t read(void* buf, size_t size) override {
    const size_t n = m_pos < 0 ? 0 : sink_.pread(buf, size, uint64_t(m_pos));
    m_pos += int64_t(n);
    return n;
  }
  size_t pread(void* buf, size_t size, int64_t offset) override {
    return offset < 0 ? 0 : sink_.pread(buf, size, uint64_t(offset));
  }
  size_t size() const override { return size_t(sink_.end()); }

 private:
  FileSink& sink_;
};

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/* OIIO's error text in one line. */
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? "the image encoder failed" : text;
}

void encode(FileSink& sink, const std::filesystem::path& format_of, const OIIO::ImageBuf& image) {
  if (const std::string problem = image_extension_problem(format_of); !problem.empty())
    throw std::runtime_error(problem);
  const std::unique_ptr<OIIO::ImageOutput> out =
      OIIO::ImageOutput::create(lower_extension(format_of).substr(1));
  if (!out) throw std::runtime_error(one_line(OIIO::geterror()));
  SinkProxy proxy(sink);
  if (!out->set_ioproxy(&proxy)) throw std::runtime_error(one_line(out->geterror()));
  OIIO::ImageSpec spec = image.spec();
  spec.set_format(OIIO::TypeDesc::UINT8);
  // Every call checked, and its error taken: an encoder that fails says so only here.
  if (!out->open(sink.path().string(), spec)) throw std::runtime_error(one_line(out->geterror()));
  const bool wrote = image.write(out.get());
  const std::string write_error = wrote ? "" : image.geterror() + " " + out->geterror();
  const bool closed = out->close();
  if (!wrote) throw std::runtime_error(one_line(write_error));
  if (!closed) throw std::runtime_error(one_line(out->geterror()));
}

/* What a pixel shows where its primary ray hits nothing. */
constexpr Vec3 kBackground{0.08f, 0.08f, 0.1f};

/* The shaded render as an RGB float image. */
OIIO::ImageBuf shade(const Frame& frame, const LeafSpheres& leaf_spheres, const Camera& camera) {
  OIIO::ImageBuf image(OIIO::ImageSpec(frame.width, frame.height, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const Hit& hit = frame.hits[std::size_t(y) * frame.width + x];
      Vec3 rgb = kBackground;
      if (hit.prim != kNoHit) {
        const Ray ray = camera.primary_ray(x, y);
        const Sphere s = leaf_spheres[hit.leaf];
        const Vec3 normal = (1.0f / s.radius) * (ray.origin + hit.t * ray.dir - s.center);
        const float light = 0.15f + 0.85f * std::max(0.0f, -dot(normal, ray.dir));
        rgb = light * index_colour(hit.prim);
      }
      const float pixel[3] = {rgb.x, rgb.y, rgb.z};
      image.setpixel(x, y, pixel);
    }
  }
  return image;
}

/* Where the camera sees point p, in pixels; nullopt behind the eye. */
std::optional<std::array<float, 2>> project(const Camera& camera, Vec3 p) {
  const Vec3 d = p - camera.eye;
  if (d.z <= 1e-3f) return std::nullopt;
  const float aspect = float(camera.width) / float(camera.height);
  const float u = d.x / d.z / (camera.tan_half * aspect), v = d.y / d.z / camera.tan_half;
  return std::array<float, 2>{(u + 1.0f) * 0.5f * float(camera.width) - 0.5f,
                              (1.0f - v) * 0.5f * float(camera.height) - 0.5f};
}

void draw_line(OIIO::ImageBuf& image, std::array<float, 2> a, std::array<float, 2> b,
               const float rgb[3]) {
  const int steps = int(std::max(std::abs(b[0] - a[0]), std::abs(b[1] - a[1]))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const float t = float(i) / float(steps);
    const int x = int(std::lround(a[0] + t * (b[0] - a[0])));
    const int y = int(std::lround(a[1] + t * (b[1] - a[1])));
    if (x >= 0 && y >= 0 && x < image.spec().width && y < image.spec().height)
      image.setpixel(x, y, rgb);
  }
}

void draw_box(OIIO::ImageBuf& image, const Camera& camera, const Aabb& box, const float rgb[3]) {
  std::optional<std::array<float, 2>> corner[8];
  for (int c = 0; c < 8; ++c)
    corner[c] = project(camera, {(c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                                 (c & 4) ? box.hi.z : box.lo.z});
  for (int c = 0; c < 8; ++c)
    for (int bit = 1; bit < 8; bit <<= 1)
      if ((c & bit) == 0 && corner[c] && corner[c | bit])
        draw_line(image, *corner[c], *corner[c | bit], rgb);
}

/* Calls fn(box) for every interior node at `depth` of the subtree over [first, first + n). */
template <class Fn>
void for_each_at_depth(std::span<const Node> nodes, uint32_t first, uint32_t n, int depth,
                       Fn&& fn) {
  if (n < 2) return;
  if (depth == 0) return fn(nodes[root_of(first, n)].box);
  const uint32_t left = left_size(n);
  for_each_at_depth(nodes, first, left, depth - 1, fn);
  for_each_at_depth(nodes, first + left, n - left, depth - 1, fn);
}

}  // namespace

std::string image_extensions() {
  std::string out;
  for (const char* ext : kExtensions) out += (out.empty() ? "" : ", ") + std::string(ext);
  return out;
}

std::string image_extension_problem(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  const auto known = [&] {
    for (const char* e : kExtensions)
      if (ext == e) return true;
    return false;
  };
  if (!known())
    return "unknown image extension '" + path.extension().string() + "' (one of " +
           image_extensions() + ")";
  const std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(ext.substr(1));
  if (!out || !out->supports("ioproxy")) return "this OpenImageIO cannot write " + ext + " images";
  return {};
}

void write_render(FileSink& sink, const std::filesystem::path& format_of, const Frame& frame,
                  const LeafSpheres& leaf_spheres, const Camera& camera) {
  encode(sink, format_of, shade(frame, leaf_spheres, camera));
}

void write_hierarchy(FileSink& sink, const std::filesystem::path& format_of, const Frame& frame,
                     const LeafSpheres& leaf_spheres, const Camera& camera,
                     std::span<const Node> nodes, std::span<const int> depths) {
  OIIO::ImageBuf image = shade(frame, leaf_spheres, camera);
  OIIO::ImageBufAlgo::mul(image, image, 0.35f);
  constexpr float palette[4][3] = {
      {1, 0.85f, 0.2f}, {0.2f, 0.9f, 1}, {1, 0.3f, 0.6f}, {0.5f, 1, 0.4f}};
  for (std::size_t i = depths.size(); i-- > 0;) {  // the deepest first, so coarse boxes stay on top
    const float* rgb = palette[i % 4];
    for_each_at_depth(nodes, 0, uint32_t(nodes.size()), depths[i],
                      [&](const Aabb& box) { draw_box(image, camera, box, rgb); });
  }
  encode(sink, format_of, image);
}

void write_heatmap(FileSink& sink, const std::filesystem::path& format_of,
                   std::span<const uint32_t> counts, int width, int height, uint32_t scale_max) {
  if (scale_max == 0 && !counts.empty()) {
    std::vector<uint32_t> sorted(counts.begin(), counts.end());
    const auto at = sorted.begin() + std::ptrdiff_t(double(sorted.size() - 1) * 0.995);
    std::nth_element(sorted.begin(), at, sorted.end());
    scale_max = *at;
  }
  scale_max = std::max(1u, scale_max);
  OIIO::ImageBuf values(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = std::min(1.0f, float(counts[std::size_t(y) * width + x]) / float(scale_max));
      values.setpixel(x, y, &v);
    }
  encode(sink, format_of, OIIO::ImageBufAlgo::color_map(values, 0, "inferno"));
}

void write_occlusion(FileSink& sink, const std::filesystem::path& format_of,
                     std::span<const float> unoccluded, int width, int height) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = unoccluded[std::size_t(y) * width + x];
      const Vec3 rgb = std::isnan(v) ? kBackground : Vec3{v, v, v};
      const float pixel[3] = {rgb.x, rgb.y, rgb.z};
      image.setpixel(x, y, pixel);
    }
  encode(sink, format_of, image);
}

}  // namespace bvhlab
