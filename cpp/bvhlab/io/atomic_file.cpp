#include "bvhlab/io/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <set>

namespace bvhlab {

namespace fs = std::filesystem;

namespace {

std::string name_of(const OutputRequest& o) {
  return o.label + " " + o.path.string();
}

fs::path directory_of(const fs::path& p) {
  const fs::path dir = p.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

/* How one rename of commit() went, so that it can be undone. */
enum class Renamed { no, swapped, created, replaced };

/* Moves `temp` over `target`: swapped with the old file where there is one (the old file then
   under `temp`, for undoing), created where there was none; a plain rename where the file
   system cannot swap. Returns how, or Renamed::no with errno set. */
Renamed move_into_place(const fs::path& temp, const fs::path& target) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    struct stat st = {};
    const bool exists = lstat(target.c_str(), &st) == 0;
    const unsigned flags = exists ? RENAME_EXCHANGE : RENAME_NOREPLACE;
    if (renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, target.c_str(), flags) == 0)
      return exists ? Renamed::swapped : Renamed::created;
    if (errno == EINVAL || errno == ENOSYS)  // no renameat2 flags on this file system
      return rename(temp.c_str(), target.c_str()) == 0 ? Renamed::replaced : Renamed::no;
    if (errno != (exists ? ENOENT : EEXIST)) return Renamed::no;  // else it changed: again
  }
  return Renamed::no;
}

void undo(const fs::path& temp, const fs::path& target, Renamed how) {
  if (how == Renamed::swapped)
    renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE);
  if (how == Renamed::created) rename(target.c_str(), temp.c_str());
}

}  // namespace

void check_outputs(const std::vector<OutputRequest>& outputs) {
  std::vector<fs::path> seen;
  std::map<std::pair<dev_t, ino_t>, std::size_t> inodes;  // of the targets that exist
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputRequest& o = outputs[i];
    const std::string name = name_of(o);
    if (o.path.empty()) throw OutputError(o.label + ": the path is empty", true);
    const std::string file = o.path.filename().string();
    if (file.empty() || file == "." || file == "..")
      throw OutputError(name + ": names a directory, not a file", false);
    const fs::path temp = temp_path_for(o.path, INT_MAX);  // the longest a pid makes it
    if (temp.filename().string().size() > NAME_MAX)
      throw OutputError(name + ": the file name is too long", false);
    const fs::path dir = directory_of(o.path);
    std::error_code ec;
    if (!fs::is_directory(dir, ec) || access(dir.c_str(), W_OK | X_OK) != 0)
      throw OutputError(name + ": directory " + dir.string() + " does not exist or is not writable",
                        false);
    struct stat st = {};
    if (stat(o.path.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) throw OutputError(name + ": is a directory", false);
      if (!S_ISREG(st.st_mode)) throw OutputError(name + ": is not a regular file", false);
    }
    const fs::path canonical = fs::weakly_canonical(fs::absolute(o.path), ec);
    for (std::size_t j = 0; j < seen.size(); ++j)
      if (!ec && seen[j] == canonical)
        throw OutputError(name + " names the same file as " + name_of(outputs[j]), true);
    if (stat(o.path.c_str(), &st) == 0) {
      const auto [at, fresh] = inodes.emplace(std::pair{st.st_dev, st.st_ino}, i);
      if (!fresh)
        throw OutputError(name + " is the same file as " + name_of(outputs[at->second]), true);
    }
    seen.push_back(ec ? o.path : canonical);
  }
}

OutputFiles::OutputFiles(std::vector<OutputRequest> outputs)
    : outputs_(std::move(outputs)), pending_(outputs_.size()) {
  check_outputs(outputs_);
  install_temp_cleanup_handlers();
  for (const OutputRequest& o : outputs_) remove_stale_temps(o.path);
}

OutputFiles::~OutputFiles() {
  discard();
}

void OutputFiles::discard() {
  for (Pending& p : pending_) {
    if (p.registration) unlink(p.temp.c_str());
    p.registration.reset();
    p.written = false;
  }
}

void OutputFiles::fail(std::size_t i, const std::string& what) {
  discard();
  throw OutputError(name_of(outputs_[i]) + ": " + what, false);
}

void OutputFiles::write(std::size_t i, const std::function<void(FileSink&)>& encode) {
  const fs::path& target = outputs_.at(i).path;
  Pending& p = pending_[i];
  if (p.registration) fail(i, "written twice");
  p.temp = temp_path_for(target, getpid());
  p.registration = std::make_unique<TempRegistration>(p.temp);  // before the file exists
  const auto create = [&] {
    return open(p.temp.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  };
  int fd = create();
  if (fd < 0 && errno == EEXIST) {  // this pid's, so a dead process's that had the same pid
    unlink(p.temp.c_str());
    fd = create();
  }
  if (fd < 0) fail(i, "cannot create " + p.temp.string() + ": " + std::strerror(errno));
  const auto fail_closing = [&](const std::string& what) {
    close(fd);
    fail(i, what);
  };
  struct stat old = {};
  if (stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode)) fchmod(fd, old.st_mode & 07777);
  FileSink sink(fd, p.temp);
  std::string encode_error;
  try {
    encode(sink);
  } catch (const std::exception& e) {
    encode_error = e.what();
  }
  if (sink.error() != 0) fail_closing(std::string("cannot write: ") + std::strerror(sink.error()));
  if (!encode_error.empty()) fail_closing(encode_error);
  if (sink.end() == 0) fail_closing("nothing was written");
  if (fsync(fd) != 0) fail_closing(std::string("cannot sync: ") + std::strerror(errno));
  struct stat st = {};
  if (fstat(fd, &st) != 0 || uint64_t(st.st_size) != sink.end())
    fail_closing("the file has " + std::to_string(st.st_size) + " bytes, not the " +
                 std::to_string(sink.end()) + " written");
  if (close(fd) != 0) fail(i, std::string("cannot close: ") + std::strerror(errno));
  p.written = true;
}

void OutputFiles::commit() {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (!pending_[i].written) fail(i, "committed before it was written");
    struct stat st = {};  // what appeared since the check would be swapped away: refuse it
    if (lstat(outputs_[i].path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
      fail(i, "is no longer a regular file (nothing was replaced)");
  }
  {
    const SignalDeferral defer;  // all renames, or a signal after them and none between
    std::vector<Renamed> done;
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
      const Renamed how = move_into_place(pending_[i].temp, outputs_[i].path);
      if (how == Renamed::no) {
        const std::string why = std::strerror(errno);
        bool undone = true;
        for (std::size_t j = done.size(); j-- > 0;) {
          undo(pending_[j].temp, outputs_[j].path, done[j]);
          undone = undone && done[j] != Renamed::replaced;
        }
        fail(i, "cannot replace it: " + why +
                    (undone ? " (nothing was replaced)" : " (earlier outputs were replaced)"));
      }
      done.push_back(how);
    }
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
      if (done[i] == Renamed::swapped) unlink(pending_[i].temp.c_str());  // the old file
      pending_[i].registration.reset();
    }
  }
  std::set<fs::path> synced;
  for (const OutputRequest& o : outputs_) {
    const fs::path dir = directory_of(o.path);
    if (!synced.insert(dir).second) continue;
    const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    const bool ok = fd >= 0 && fsync(fd) == 0;
    const std::string why = ok ? "" : std::strerror(errno);
    if (fd >= 0) close(fd);
    if (!ok)
      throw OutputError(name_of(o) + ": cannot sync directory " + dir.string() + ": " + why, false);
  }
}

}  // namespace bvhlab
