#include "embree_device.h"

#include <mutex>
#include <stdexcept>
#include <utility>

#include "stdout_capture.h"

namespace bvhlab::embree {

/* The first error since the last check, from whichever thread made it. Embree calls the error
   function on the failing thread, before the failing call returns, for every error
   (rtcSetDeviceErrorFunction(3)), and keeps only the first in each thread's code
   (rtcGetDeviceError(3)); so does this, for all threads at once. On the heap, so that the error
   function's user pointer outlives moves of the Device. */
struct DeviceErrors {
  std::mutex mutex;
  RTCError code = RTC_ERROR_NONE;
  std::string message;
};

namespace {

void remember_error(void* user, RTCError code, const char* message) {
  DeviceErrors& errors = *static_cast<DeviceErrors*>(user);
  const std::lock_guard lock(errors.mutex);
  if (errors.code != RTC_ERROR_NONE) return;
  errors.code = code;
  errors.message = message != nullptr ? message : "";
}

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN:
      return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION:
      return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED:
      return "RTC_ERROR_CANCELLED";
  }
  return "RTC_ERROR (unknown code)";
}

[[noreturn]] void fail(std::string_view what, RTCError code, std::string_view detail = {}) {
  std::string message = "Embree " + std::string(what) + ": " + error_name(code);
  if (!detail.empty()) message += ": " + std::string(detail);
  throw std::runtime_error(message);
}

}  // namespace

std::string_view quality_name(Quality quality) {
  return kQualityNames[int(quality)];
}

Quality quality_named(std::string_view name) {
  for (int i = 0; i < int(std::size(kQualityNames)); ++i)
    if (kQualityNames[i] == name) return Quality(i);
  throw std::invalid_argument("unknown Embree build quality '" + std::string(name) +
                              "' (low, medium, high)");
}

std::string device_config_string(const Config& config) {
  if (config.threads < 0) throw std::invalid_argument("Embree threads must be 0 or more");
  // threads=0 is Embree's own default: one worker per hardware thread.
  return "threads=" + std::to_string(config.threads) + ",verbose=" + (config.verbose ? "2" : "0");
}

Device::Device(const Config& config) : config_(config), errors_(std::make_shared<DeviceErrors>()) {
  const std::string text = device_config_string(config);
  // A verbose device prints its whole configuration as it starts; keep it off our stdout.
  const auto make = [&] { device_ = rtcNewDevice(text.c_str()); };
  if (config.verbose) {
    capture_stdout(make);
  } else {
    make();
  }
  if (device_ == nullptr) fail("rtcNewDevice(\"" + text + "\")", rtcGetDeviceError(nullptr));
  rtcSetDeviceErrorFunction(device_, remember_error, errors_.get());
}

Device::Device(const Device& other)
    : device_(other.device_), config_(other.config_), errors_(other.errors_) {
  if (device_ != nullptr) rtcRetainDevice(device_);
}

Device::Device(Device&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)),
      config_(other.config_),
      errors_(std::move(other.errors_)) {}

Device& Device::operator=(Device other) noexcept {
  std::swap(device_, other.device_);
  std::swap(config_, other.config_);
  std::swap(errors_, other.errors_);
  return *this;
}

Device::~Device() {
  if (device_ == nullptr) return;
  // The last copy takes the log with it; a scene that still held the device must not reach it.
  if (errors_.use_count() == 1) rtcSetDeviceErrorFunction(device_, nullptr, nullptr);
  rtcReleaseDevice(device_);
}

void Device::check(std::string_view what) const {
  // This thread's code, read to clear it: the log holds the same error, and other threads'.
  const RTCError own = rtcGetDeviceError(device_);
  if (errors_ == nullptr) {  // moved from: `own` is the thread's error without a device
    if (own != RTC_ERROR_NONE) fail(what, own);
    return;
  }
  RTCError code = RTC_ERROR_NONE;
  std::string message;
  {
    const std::lock_guard lock(errors_->mutex);
    code = std::exchange(errors_->code, RTC_ERROR_NONE);
    message = std::exchange(errors_->message, {});
  }
  if (code != RTC_ERROR_NONE) fail(what, code, message);
}

}  // namespace bvhlab::embree
