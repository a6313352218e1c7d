#pragma once
// Test support: a real gpsd replaying a receiver log, started through gpsfake (Debian's
// gpsd-clients) as a child process in its own process group, on a free loopback port, with
// its temporary files in a test directory; the group is ended when this object goes away.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/ip/tcp.hpp>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace rv::test {

// A loopback TCP port free at the time of asking, for a gpsd the test starts.
inline std::uint16_t free_loopback_port() {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor probe(
      io, boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
  return probe.local_endpoint().port();
}

class GpsfakeProcess {
 public:
  static constexpr const char* kGpsfake = "/usr/bin/gpsfake";
  static constexpr const char* kGpsd = "/usr/sbin/gpsd";

  // Empty if gpsfake and gpsd are installed, else why the test must be skipped.
  static std::string missing_tools() {
    for (const char* tool : {kGpsfake, kGpsd})
      if (::access(tool, X_OK) != 0)
        return std::string(tool) + " is not installed";
    return {};
  }

  // Replays `log` in a loop, one sentence every `cycle_s` seconds, on 127.0.0.1:`port`.
  GpsfakeProcess(const std::filesystem::path& log, std::uint16_t port,
                 const std::filesystem::path& temp_dir, double cycle_s = 0.02) {
    std::vector<std::string> args = {
        kGpsfake, "-q", "-c", std::to_string(cycle_s), "-P", std::to_string(port), log.string()};
    std::vector<std::string> env;
    for (char** entry = environ; *entry != nullptr; ++entry) {
      const std::string variable = *entry;
      if (variable.rfind("PATH=", 0) != 0 && variable.rfind("TMPDIR=", 0) != 0)
        env.push_back(variable);
    }
    env.push_back("PATH=/usr/sbin:/usr/bin:/sbin:/bin");  // gpsfake looks gpsd up on PATH
    env.push_back("TMPDIR=" + temp_dir.string());         // its control socket goes there
    std::vector<char*> argv;
    for (auto& arg : args)
      argv.push_back(arg.data());
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (auto& entry : env)
      envp.push_back(entry.data());
    envp.push_back(nullptr);

    ::posix_spawn_file_actions_t actions;
    ::posix_spawn_file_actions_init(&actions);
    ::posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    ::posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    ::posix_spawnattr_t attributes;
    ::posix_spawnattr_init(&attributes);
    ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    ::posix_spawnattr_setpgroup(&attributes, 0);  // its own group: gpsd joins it
    const int failed =
        ::posix_spawn(&pid_, kGpsfake, &actions, &attributes, argv.data(), envp.data());
    ::posix_spawn_file_actions_destroy(&actions);
    ::posix_spawnattr_destroy(&attributes);
    if (failed != 0)
      pid_ = -1;
  }

  ~GpsfakeProcess() {
    if (pid_ <= 0 || exited_)
      return;
    ::kill(-pid_, SIGTERM);  // gpsfake and the gpsd it started, by their group id
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (::waitpid(pid_, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(-pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  GpsfakeProcess(const GpsfakeProcess&) = delete;
  GpsfakeProcess& operator=(const GpsfakeProcess&) = delete;

  bool started() const noexcept { return pid_ > 0; }
  // True (and the exit status text in `why`) if gpsfake has already ended.
  bool exited(std::string& why) {
    if (pid_ <= 0) {
      why = "gpsfake could not be spawned";
      return true;
    }
    int status = 0;
    if (!exited_ && ::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      why = WIFEXITED(status) ? "gpsfake exited with status " + std::to_string(WEXITSTATUS(status))
                              : "gpsfake was killed by signal " + std::to_string(WTERMSIG(status));
    }
    return exited_;
  }

 private:
  ::pid_t pid_ = -1;
  bool exited_ = false;
};

}  // namespace rv::test
