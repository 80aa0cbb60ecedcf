#pragma once
// An Embree device (RTCDevice) as a value: the library instance that owns Embree's threads and
// memory, configured once, checked after every call that can fail.

#include <embree3/rtcore.h>

#include <memory>
#include <string>
#include <string_view>

namespace bvhlab::embree {

/* The build quality of rtcSetSceneBuildQuality. (Embree 3.13.5 builds spheres with its curve
   builder, BVH8HairBuilderSAH, whatever the quality: the three give the same tree.) */
enum class Quality { low, medium, high };
inline constexpr std::string_view kQualityNames[] = {"low", "medium", "high"};
std::string_view quality_name(Quality quality);
/* The quality with this name; throws std::invalid_argument for another. */
Quality quality_named(std::string_view name);

struct Config {
  Quality quality = Quality::medium;
  /* Embree's worker threads ("threads=N" in rtcNewDevice's configuration); 1 for single-thread
     measurements, 0 for Embree's default of every core. */
  int threads = 1;
  /* "verbose=2": Embree prints its configuration and, at each rtcCommitScene, the BVH's
     statistics (SAH cost, nodes, depth), which EmbreeSpheres captures. Computing them walks the
     tree, so never time a verbose build. */
  bool verbose = false;
};

/* The configuration string rtcNewDevice takes for `config`. */
std::string device_config_string(const Config& config);

/* The errors Embree reported on one device (embree_device.cpp). */
struct DeviceErrors;

/* A reference to an RTCDevice: copies share one device (rtcRetainDevice), the last releases it
   (rtcReleaseDevice). Null only once moved from. */
class Device {
 public:
  /* rtcNewDevice; throws std::runtime_error if Embree cannot make the device. */
  explicit Device(const Config& config = {});
  Device(const Device& other);
  Device(Device&& other) noexcept;
  Device& operator=(Device other) noexcept;
  ~Device();

  RTCDevice get() const { return device_; }
  const Config& config() const { return config_; }

  /* Throws std::runtime_error("Embree <what>: <error code>: <message>") for the first error
     Embree reported on this device since the last check, on any thread: Embree keeps an error
     code per thread (rtcGetDeviceError(3)), so a batch traced on several threads is checked
     once, after it, on the thread that asked for it. */
  void check(std::string_view what) const;

 private:
  RTCDevice device_ = nullptr;
  Config config_;
  std::shared_ptr<DeviceErrors> errors_; /* shared by the copies, as the device is */
};

}  // namespace bvhlab::embree
