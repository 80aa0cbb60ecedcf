#include "embree_device.h"

#include <stdexcept>
#include <utility>

#include "stdout_capture.h"

namespace bvhlab::embree {

namespace {

/* The message of the last error Embree reported on this thread. Embree calls the error function
   on the thread that made the failing call, before that call returns, and the code then waits in
   rtcGetDeviceError; a thread-local string needs no pointer to the (movable) Device. */
thread_local std::string last_message;

void remember_error(void* /*user*/, RTCError /*code*/, const char* message) {
  last_message = message != nullptr ? message : "";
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

[[noreturn]] void fail(std::string_view what, RTCError code) {
  std::string message = "Embree " + std::string(what) + ": " + error_name(code);
  if (!last_message.empty()) message += ": " + last_message;
  last_message.clear();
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

Device::Device(const Config& config) : config_(config) {
  const std::string text = device_config_string(config);
  // A verbose device prints its whole configuration as it starts; keep it off our stdout.
  const auto make = [&] { device_ = rtcNewDevice(text.c_str()); };
  if (config.verbose) {
    capture_stdout(make);
  } else {
    make();
  }
  if (device_ == nullptr) fail("rtcNewDevice(\"" + text + "\")", rtcGetDeviceError(nullptr));
  rtcSetDeviceErrorFunction(device_, remember_error, nullptr);
}

Device::Device(const Device& other) : device_(other.device_), config_(other.config_) {
  if (device_ != nullptr) rtcRetainDevice(device_);
}

Device::Device(Device&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)), config_(other.config_) {}

Device& Device::operator=(Device other) noexcept {
  std::swap(device_, other.device_);
  std::swap(config_, other.config_);
  return *this;
}

Device::~Device() {
  if (device_ != nullptr) rtcReleaseDevice(device_);
}

void Device::check(std::string_view what) const {
  const RTCError code = rtcGetDeviceError(device_);
  if (code != RTC_ERROR_NONE) fail(what, code);
}

}  // namespace bvhlab::embree
