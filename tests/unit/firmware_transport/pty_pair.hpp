#pragma once
// Test support: a pseudo-terminal standing in for a serial device. The test writes the
// device's bytes into the master; the source under test opens the slave by path (usually
// through a symlink, so a "re-plugged" device can come back at the same path).
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rv::test {

class PtyPair {
 public:
  PtyPair() {
    ::termios raw{};
    ::cfmakeraw(&raw);
    char name[256] = {};
    if (::openpty(&master_, &slave_, name, &raw, nullptr) != 0)
      throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
    slave_path_ = name;
    // Non-blocking, so a full pty buffer makes the test run the io_context instead of hanging.
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  }
  ~PtyPair() {
    close_master();
    if (slave_ >= 0)
      ::close(slave_);
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  const std::string& slave_path() const noexcept { return slave_path_; }
  int master_fd() const noexcept { return master_; }

  // The device goes away: readers of the slave get EIO (or end of file).
  void close_master() {
    if (master_ >= 0)
      ::close(master_);
    master_ = -1;
  }

 private:
  int master_ = -1;
  int slave_ = -1;  // held open so bytes written before the source opens are kept
  std::string slave_path_;
};

// Points `link` at `target`, replacing an existing link atomically.
inline void point_symlink(const std::filesystem::path& link, const std::string& target) {
  const std::filesystem::path temporary = link.string() + ".new";
  std::filesystem::remove(temporary);
  std::filesystem::create_symlink(target, temporary);
  std::filesystem::rename(temporary, link);
}

// Runs `io` in short slices until `done()` or the timeout; true if done.
inline bool run_until(boost::asio::io_context& io, const std::function<bool()>& done,
                      std::chrono::milliseconds timeout = std::chrono::milliseconds(1500)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    io.restart();
    io.run_for(std::chrono::milliseconds(2));
  }
  return true;
}

// Writes all of `bytes` into the pty master, running `io` whenever the pty buffer is full so
// that the source under test drains it. False if it could not finish before the timeout.
inline bool write_all(boost::asio::io_context& io, const PtyPair& pty, std::string_view bytes,
                      std::chrono::milliseconds timeout = std::chrono::milliseconds(1500)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!bytes.empty()) {
    const ::ssize_t written = ::write(pty.master_fd(), bytes.data(), bytes.size());
    if (written > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(written));
      continue;
    }
    if (written < 0 && errno != EAGAIN && errno != EINTR)
      return false;
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    io.restart();
    io.run_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace rv::test
