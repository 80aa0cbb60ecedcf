#include "bvhlab/io/temp_files.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace bvhlab {

namespace {

constexpr std::string_view kMarker = ".bvhlab-tmp.";

/* free -> claimed (the path being copied in, not yet for the handler) -> active. */
enum SlotState : int { kFree = 0, kClaimed = 1, kActive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[TempRegistration::kMaxPath] = {};
};
static_assert(std::atomic<int>::is_always_lock_free, "the handler reads the slots' states");

Slot g_slots[TempRegistration::kSlots];

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<bool> g_deferring{false};
std::atomic<int> g_pending{0};
static_assert(std::atomic<bool>::is_always_lock_free);

/* Only async-signal-safe calls (unlink, sigaction, pthread_sigmask, raise) and lock-free
   atomics. */
extern "C" void remove_temps_and_die(int sig) {
  const int saved = errno;
  if (g_deferring.load()) {
    g_pending.store(sig);
    errno = saved;
    return;
  }
  for (Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kActive) unlink(s.path);
  struct sigaction dfl = {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  sigset_t unblock;
  sigemptyset(&unblock);
  sigaddset(&unblock, sig);
  pthread_sigmask(SIG_UNBLOCK, &unblock, nullptr);
  raise(sig);
  errno = saved;  // reached only if the default action does not end the process
}

}  // namespace

std::filesystem::path temp_path_for(const std::filesystem::path& target, pid_t pid) {
  std::string name(1, '.');  // appended piece by piece: GCC 12 warns (-Wrestrict) on "." + s
  name += target.filename().string();
  name += kMarker;
  name += std::to_string(pid);
  std::filesystem::path temp = target;
  temp.replace_filename(name);
  return temp;
}

std::optional<pid_t> temp_owner(std::string_view file_name, std::string_view target_name) {
  if (target_name.empty() || !file_name.starts_with('.')) return std::nullopt;
  file_name.remove_prefix(1);
  if (!file_name.starts_with(target_name)) return std::nullopt;
  file_name.remove_prefix(target_name.size());
  if (!file_name.starts_with(kMarker)) return std::nullopt;
  file_name.remove_prefix(kMarker.size());
  if (file_name.empty() || file_name.size() > 10) return std::nullopt;
  for (char c : file_name)
    if (c < '0' || c > '9') return std::nullopt;
  pid_t pid = 0;
  const auto [end, ec] =
      std::from_chars(file_name.data(), file_name.data() + file_name.size(), pid);
  if (ec != std::errc() || end != file_name.data() + file_name.size() || pid <= 0)
    return std::nullopt;
  return pid;
}

std::size_t remove_stale_temps(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const std::string name = target.filename().string();
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<pid_t> pid = temp_owner(it->path().filename().string(), name);
    if (!pid || *pid == getpid()) continue;
    if (kill(*pid, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge (EPERM)
    std::error_code remove_ec;
    if (it->is_regular_file(remove_ec) && fs::remove(it->path(), remove_ec)) ++removed;
  }
  return removed;
}

void install_temp_cleanup_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : kSignals) {
      struct sigaction old = {};
      if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;
      struct sigaction act = {};
      act.sa_handler = remove_temps_and_die;
      act.sa_flags = SA_RESTART;  // a deferred signal must not fail the calls it waits for
      sigemptyset(&act.sa_mask);
      for (int other : kSignals) sigaddset(&act.sa_mask, other);  // one handler at a time
      sigaction(sig, &act, nullptr);
    }
  });
}

SignalDeferral::SignalDeferral() {
  g_deferring.store(true);
}

SignalDeferral::~SignalDeferral() {
  g_deferring.store(false);
  if (const int sig = g_pending.exchange(0); sig != 0) raise(sig);
}

TempRegistration::TempRegistration(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.size() + 1 > kMaxPath) throw std::length_error("path too long: " + text);
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kClaimed)) {
      std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
      g_slots[i].state.store(kActive, std::memory_order_release);
      slot_ = int(i);
      return;
    }
  }
  throw std::length_error("more than " + std::to_string(kSlots) + " temporary files at once");
}

TempRegistration::~TempRegistration() {
  release();
}

void TempRegistration::release() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

}  // namespace bvhlab
