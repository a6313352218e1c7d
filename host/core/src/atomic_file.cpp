#include "rv/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

#include "rv/core/error.hpp"

namespace rv {
namespace {

std::atomic<unsigned> temp_counter{0};

void fsync_path(const std::filesystem::path& path, int open_flags) {
  const int fd = ::open(path.c_str(), open_flags | O_CLOEXEC);
  if (fd < 0)
    throw_system_error(errno, "cannot open '" + path.string() + "' to flush it");
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (rc != 0)
    throw_system_error(saved, "cannot flush '" + path.string() + "' to disk");
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path destination) : destination_(std::move(destination)) {
  if (destination_.filename().empty()) {
    throw Error({.file = destination_.string(), .expected = "a file name"},
                "output path names a directory");
  }
  const auto dir = destination_.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw Error({.file = destination_.string()},
                "cannot write output: directory '" + dir.string() + "' does not exist");
  }
  const std::string name = "." + destination_.stem().string() + ".rvtmp-" +
                           std::to_string(::getpid()) + "-" + std::to_string(temp_counter++) +
                           destination_.extension().string();
  temp_path_ = dir / name;
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
  }
}

void AtomicFile::commit() {
  if (!std::filesystem::exists(temp_path_)) {
    throw Error({.file = destination_.string()}, "output was not written (temporary file missing)");
  }
  fsync_path(temp_path_, O_RDONLY);
  if (::rename(temp_path_.c_str(), destination_.c_str()) != 0) {
    throw_system_error(errno, "cannot move finished output onto '" + destination_.string() + "'");
  }
  committed_ = true;
  const auto dir =
      destination_.parent_path().empty() ? std::filesystem::path(".") : destination_.parent_path();
  fsync_path(dir, O_RDONLY | O_DIRECTORY);
}

void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes) {
  AtomicFile file(destination);
  const int fd = ::open(file.temp_path().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw_system_error(errno, "cannot create '" + file.temp_path().string() + "'");
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      const int saved = errno;
      ::close(fd);
      throw_system_error(saved, "cannot write '" + destination.string() + "'");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    throw_system_error(errno, "cannot write '" + destination.string() + "'");
  file.commit();
}

}  // namespace rv
