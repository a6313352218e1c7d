#include "rv/raw/isolated_decode.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "huge_pages.hpp"
#include "rv/core/error.hpp"

namespace rv::raw {
namespace {

// The child's message: one tag byte, then length-prefixed strings and arrays.
constexpr char kResultOk = 'R';
constexpr char kResultError = 'E';

void put_bytes(std::string& out, const void* data, std::size_t size) {
  out.append(static_cast<const char*>(data), size);
}
void put_size(std::string& out, std::uint64_t value) {
  put_bytes(out, &value, sizeof value);
}
void put_string(std::string& out, const std::string& text) {
  put_size(out, text.size());
  out += text;
}

class Reader {
 public:
  Reader(std::string_view data, std::string_view file) : data_(data), file_(file) {}
  // The next `size` bytes, in place.
  const char* take(std::size_t size) {
    if (data_.size() - pos_ < size) {
      throw Error({.file = std::string(file_)},
                  "decode failed: the decoding process sent an "
                  "incomplete result");
    }
    const char* at = data_.data() + pos_;
    pos_ += size;
    return at;
  }
  void bytes(void* out, std::size_t size) { std::memcpy(out, take(size), size); }
  // Skips the padding up to the next multiple of `n` bytes from the start.
  void align(std::size_t n) { (void)take((n - pos_ % n) % n); }
  std::uint64_t size() {
    std::uint64_t value = 0;
    bytes(&value, sizeof value);
    return value;
  }
  std::string string() {
    const auto n = size();
    std::string text(n <= data_.size() ? n : 0, '\0');
    bytes(text.data(), text.size());
    return text;
  }
  char tag() {
    char value = 0;
    bytes(&value, 1);
    return value;
  }

 private:
  std::string_view data_;
  std::string_view file_;
  std::size_t pos_ = 0;
};

// Everything but the DNs, which follow it: dn count 16-bit values.
std::string serialize_header(const DecodedRaw& raw) {
  std::string out(1, kResultOk);
  put_string(out, raw_metadata_to_json(raw.metadata).dump());
  put_size(out, raw.mosaic.width);
  put_size(out, raw.mosaic.height);
  put_size(out, static_cast<std::uint64_t>(raw.mosaic.cfa));
  put_size(out, raw.mosaic.black_level_dn);
  put_size(out, raw.mosaic.white_level_dn);
  put_size(out, static_cast<std::uint64_t>(raw.mosaic.bits_per_sample));
  put_size(out, raw.data_error_count);
  put_size(out, raw.mosaic.dn.size());
  // The DNs start at a multiple of 8 bytes: the mapping is page-aligned, so they are read
  // in place as properly aligned 16-bit values (the metadata JSON has any length).
  out.resize((out.size() + 7) / 8 * 8, '\0');
  return out;
}

RawMetadata metadata_from_json(const nlohmann::json& j) {
  RawMetadata m;
  m.make = j.at("make").get<std::string>();
  m.model = j.at("model").get<std::string>();
  m.serial = j.at("serial").get<std::string>();
  m.exposure_s = j.at("exposure_s").get<double>();
  m.iso = j.at("iso").get<double>();
  m.aperture_f = j.at("aperture_f").get<double>();
  m.focal_length_mm = j.value("focal_length_mm", 0.0);
  if (!j.at("timestamp_camera_clock").is_null()) {
    m.timestamp_camera_clock = j.at("timestamp_camera_clock").get<std::string>();
  }
  m.white_level_dn = j.at("white_level_dn").get<std::uint16_t>();
  m.black_level_dn = j.at("black_level_dn").get<std::array<std::uint16_t, 4>>();
  m.cfa = parse_cfa_pattern(j.at("cfa").get<std::string>());
  m.bits_per_sample = j.at("bits_per_sample").get<int>();
  m.container_bits = j.at("container_bits").get<int>();
  m.width = j.at("width").get<std::size_t>();
  m.height = j.at("height").get<std::size_t>();
  m.left_margin = j.at("left_margin").get<std::size_t>();
  m.top_margin = j.at("top_margin").get<std::size_t>();
  m.raw_width = j.at("raw_width").get<std::size_t>();
  m.raw_height = j.at("raw_height").get<std::size_t>();
  m.decoder = j.at("decoder").get<std::string>();
  return m;
}

DecodedRaw deserialize(std::string_view data, std::string_view file) {
  Reader in(data, file);
  const char tag = in.tag();
  if (tag == kResultError) {
    ErrorContext context{.file = std::string(file)};
    context.field = in.string();
    context.expected = in.string();
    context.got = in.string();
    throw Error(context, in.string());
  }
  if (tag != kResultOk) {
    throw Error({.file = std::string(file)},
                "decode failed: unreadable result from the "
                "decoding process");
  }
  DecodedRaw raw;
  raw.metadata = metadata_from_json(nlohmann::json::parse(in.string()));
  raw.mosaic.width = in.size();
  raw.mosaic.height = in.size();
  raw.mosaic.cfa = static_cast<CfaPattern>(in.size());
  raw.mosaic.black_level_dn = static_cast<std::uint16_t>(in.size());
  raw.mosaic.white_level_dn = static_cast<std::uint16_t>(in.size());
  raw.mosaic.bits_per_sample = static_cast<int>(in.size());
  raw.data_error_count = in.size();
  const auto dn_count = in.size();
  if (dn_count != raw.mosaic.width * raw.mosaic.height || dn_count > data.size()) {
    throw Error({.file = std::string(file)},
                "decode failed: inconsistent result from the "
                "decoding process");
  }
  in.align(8);  // serialize_header pads to 8 bytes
  // One pass from the shared result into the mosaic (no zero fill first).
  const auto* dn =
      reinterpret_cast<const std::uint16_t*>(in.take(dn_count * sizeof(std::uint16_t)));  // NOLINT
  raw.mosaic.dn.reserve(dn_count);
  detail::advise_huge_pages(raw.mosaic.dn.data(), dn_count * sizeof(std::uint16_t));
  raw.mosaic.dn.insert(raw.mosaic.dn.end(), dn, dn + dn_count);
  return raw;
}

void write_all(int fd, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      ::_exit(3);
    done += static_cast<std::size_t>(n);
  }
}

// The child writes its result into `result_fd` (a memfd the parent maps afterwards: the
// 12 MB of a 12-MP mosaic are not pushed through a pipe and re-assembled) and ends by
// closing `done_fd`, whose end of file tells the parent it has finished or died.
[[noreturn]] void child_main(int result_fd, int done_fd, const std::function<DecodedRaw()>& work) {
  // A crash must kill the child, whatever handlers the parent installed (a test framework's,
  // a sanitizer's): the parent reports the signal.
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
    ::signal(signal, SIG_DFL);
  std::string message;
  try {
    const DecodedRaw raw = work();
    message = serialize_header(raw);
    write_all(result_fd, message.data(), message.size());
    write_all(result_fd, raw.mosaic.dn.data(), raw.mosaic.dn.size() * sizeof(std::uint16_t));
    ::close(result_fd);
    ::close(done_fd);
    ::_exit(0);
  } catch (const Error& error) {
    message.assign(1, kResultError);
    put_string(message, error.context().field);
    put_string(message, error.context().expected);
    put_string(message, error.context().got);
    put_string(message, error.description());
  } catch (const std::exception& error) {
    message.assign(1, kResultError);
    for (int i = 0; i < 3; ++i)
      put_string(message, "");
    put_string(message, std::string("decode failed: ") + error.what());
  }
  write_all(result_fd, message.data(), message.size());
  ::close(result_fd);
  ::close(done_fd);
  ::_exit(0);  // no atexit handlers, no destructors of the parent's objects
}

std::string signal_text(int signal) {
  const char* name = ::sigabbrev_np(signal);
  const char* what = ::strsignal(signal);
  return std::to_string(signal) + " (" + (name != nullptr ? std::string("SIG") + name : "?") +
         ": " + (what != nullptr ? what : "unknown signal") + ")";
}

// One decoding child: its pipe, its deadline and what it has sent so far.
struct Child {
  std::string name{};
  pid_t pid = -1;
  int fd = -1;         // the pipe's read end: end of file when the child is done
  int result_fd = -1;  // the memfd holding the child's result
  std::chrono::steady_clock::time_point deadline{};
  double timeout_s = 0.0;
  bool timed_out = false;
};

void check_timeout(double timeout_s) {
  if (!std::isfinite(timeout_s) || timeout_s <= 0.0) {
    throw Error({.field = "timeout_s",
                 .expected = "a finite number of seconds > 0",
                 .got = std::to_string(timeout_s)},
                "bad decode time limit");
  }
}

Child start_child(std::string name, const std::function<DecodedRaw()>& work, double timeout_s) {
  const int result_fd = ::memfd_create("rv-decode", MFD_CLOEXEC);
  if (result_fd < 0)
    throw_system_error(errno, "cannot create the result buffer for decoding " + name);
  int fds[2];
  if (::pipe(fds) != 0) {
    const int saved = errno;
    ::close(result_fd);
    throw_system_error(saved, "cannot create a pipe for decoding " + name);
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int saved = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    ::close(result_fd);
    throw_system_error(saved, "cannot start a process to decode " + name);
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(result_fd, fds[1], work);
  }
  ::close(fds[1]);
  return {.name = std::move(name),
          .pid = pid,
          .fd = fds[0],
          .result_fd = result_fd,
          .deadline = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(timeout_s)),
          .timeout_s = timeout_s};
}

// Reads what the children have sent until one of them closes its pipe or runs out of time;
// returns that child's index in `children`.
std::size_t wait_for_one(std::vector<Child>& children, std::vector<char>& chunk) {
  while (true) {
    const auto now = std::chrono::steady_clock::now();
    long long wait_ms = 1000;
    std::vector<pollfd> fds;
    for (std::size_t i = 0; i < children.size(); ++i) {
      const long long left =
          std::chrono::duration_cast<std::chrono::milliseconds>(children[i].deadline - now).count();
      if (left <= 0) {
        children[i].timed_out = true;
        return i;
      }
      wait_ms = std::min(wait_ms, left);
      fds.push_back({.fd = children[i].fd, .events = POLLIN, .revents = 0});
    }
    const int ready = ::poll(fds.data(), fds.size(), static_cast<int>(wait_ms));
    if (ready <= 0)
      continue;  // EINTR or a deadline to check
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0)
        continue;
      const ssize_t n = ::read(fds[i].fd, chunk.data(), chunk.size());
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0)
        return i;  // end of file: the child closed its end or died
      // The child writes nothing here; anything read is ignored until end of file.
    }
  }
}

// Reaps a child whose pipe closed or whose time ran out, and turns its end into the result.
DecodedRaw finish_child(Child& child) {
  ::close(child.fd);
  struct CloseResult {
    int fd;
    ~CloseResult() { ::close(fd); }
  } close_result{child.result_fd};
  if (child.timed_out)
    ::kill(child.pid, SIGKILL);
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string& name = child.name;
  if (child.timed_out) {
    throw Error({.file = name}, "decode timed out after " + std::to_string(child.timeout_s) +
                                    " s: the decoding process was killed");
  }
  if (WIFSIGNALED(status)) {
    throw Error({.file = name}, "decode crashed: the decoding process was killed by signal " +
                                    signal_text(WTERMSIG(status)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error({.file = name}, "decode failed: the decoding process exited with status " +
                                    std::to_string(WEXITSTATUS(status)));
  }
  struct stat info {};
  if (::fstat(child.result_fd, &info) != 0)
    throw_system_error(errno, "cannot read the decoded result of " + name);
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size == 0)
    throw Error({.file = name}, "decode failed: the decoding process sent no result");
  // MAP_POPULATE: the pages are mapped in one call, not faulted in one by one.
  void* mapped = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, child.result_fd, 0);
  if (mapped == MAP_FAILED)
    throw_system_error(errno, "cannot map the decoded result of " + name);
  struct Unmap {
    void* at;
    std::size_t size;
    ~Unmap() { ::munmap(at, size); }
  } unmap{mapped, size};
  return deserialize(std::string_view(static_cast<const char*>(mapped), size), name);
}

}  // namespace

DecodedRaw run_decode_isolated(std::string_view file, const std::function<DecodedRaw()>& work,
                               double timeout_s) {
  check_timeout(timeout_s);
  std::vector<Child> children;
  children.push_back(start_child(std::string(file), work, timeout_s));
  std::vector<char> chunk(256);
  wait_for_one(children, chunk);
  return finish_child(children.front());
}

std::vector<DecodedRaw> decode_raw_files_isolated(const std::vector<std::filesystem::path>& paths,
                                                  unsigned processes, const DecodeLimits& limits,
                                                  double timeout_s) {
  check_timeout(timeout_s);
  if (processes == 0)
    throw Error({.field = "processes", .expected = ">= 1"}, "bad number of decoding processes");
  std::vector<DecodedRaw> results(paths.size());
  std::vector<std::exception_ptr> errors(paths.size());
  std::vector<Child> running;
  std::vector<std::size_t> running_index;
  std::vector<char> chunk(256);
  std::size_t next = 0;
  bool failed = false;
  // After the first failure no new child starts; the running ones finish, so every file
  // before the failing one has been decoded and the error reported is the first in order.
  while (next < paths.size() || !running.empty()) {
    while (!failed && next < paths.size() && running.size() < processes) {
      const std::filesystem::path& path = paths[next];
      try {
        running.push_back(start_child(
            path.string(), [&] { return decode_raw_file(path, limits); }, timeout_s));
        running_index.push_back(next);
      } catch (...) {
        errors[next] = std::current_exception();
        failed = true;
      }
      ++next;
    }
    if (running.empty())
      break;
    const std::size_t done = wait_for_one(running, chunk);
    const std::size_t index = running_index[done];
    try {
      results[index] = finish_child(running[done]);
    } catch (...) {
      errors[index] = std::current_exception();
      failed = true;
    }
    running.erase(running.begin() + static_cast<std::ptrdiff_t>(done));
    running_index.erase(running_index.begin() + static_cast<std::ptrdiff_t>(done));
  }
  for (const std::exception_ptr& error : errors)
    if (error)
      std::rethrow_exception(error);
  return results;
}

DecodedRaw decode_raw_file_isolated(const std::filesystem::path& path, const DecodeLimits& limits,
                                    double timeout_s) {
  return run_decode_isolated(
      path.string(), [&] { return decode_raw_file(path, limits); }, timeout_s);
}

}  // namespace rv::raw
