#include "rv/firmware/sensor_sim/pty_stream.hpp"

#include <fcntl.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <boost/asio/steady_timer.hpp>

#include <cerrno>
#include <cstring>
#include <deque>
#include <system_error>
#include <utility>

#include "rv/core/error.hpp"
#include "rv/firmware/sensor_sim/utc_clock.hpp"

namespace rv::firmware::sensor_sim {

namespace {

void set_cloexec(int fd) {
  ::fcntl(fd, F_SETFD, ::fcntl(fd, F_GETFD) | FD_CLOEXEC);
}

}  // namespace

std::string PtyStreamOptions::validate() const {
  if (link.empty())
    return "link path is empty";
  if (period.count() <= 0)
    return "period must be > 0 ms, got " + std::to_string(period.count());
  if (max_backlog_bytes == 0)
    return "max_backlog_bytes must be > 0";
  if (drop_for && (drop_for->after.count() < 0 || drop_for->duration.count() <= 0))
    return "drop_for needs after >= 0 ms and duration > 0 ms";
  return {};
}

struct PtyStream::Impl : std::enable_shared_from_this<PtyStream::Impl> {
  Impl(boost::asio::io_context& io, PtyStreamOptions o, LineGenerator g)
      : options(std::move(o)), generator(std::move(g)), tick_timer(io), drop_timer(io) {}

  PtyStreamOptions options;
  LineGenerator generator;
  boost::asio::steady_timer tick_timer;
  boost::asio::steady_timer drop_timer;
  int master = -1;
  int slave = -1;  // held open: keeps the raw settings and the bytes written before a reader
  std::string slave_path;
  std::string pending;  // the rest of a line cut by a short write
  static constexpr std::chrono::milliseconds kFlipLag{20};
  std::deque<std::pair<std::chrono::steady_clock::time_point, std::size_t>> recent_writes;
  std::size_t recent_bytes = 0;
  bool running = false;
  bool stopped = false;
  std::chrono::steady_clock::time_point next_tick{};
  PtyStreamStats stats{};

  // Throws rv::Error; on success the device is present behind the link.
  void open_device() {
    ::termios raw{};
    ::cfmakeraw(&raw);
    char name[256] = {};
    if (::openpty(&master, &slave, name, &raw, nullptr) != 0) {
      master = slave = -1;
      rv::throw_system_error(errno, "cannot open a pseudo-terminal for the simulated device '" +
                                        options.link.string() + "'");
    }
    set_cloexec(master);
    set_cloexec(slave);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    slave_path = name;
    try {
      point_link();
    } catch (...) {
      close_device();
      throw;
    }
    stats.present = true;
  }

  void point_link() {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::symlink_status(options.link, error);
    if (fs::exists(status) && !fs::is_symlink(status))
      throw rv::Error("cannot create the simulated device '" + options.link.string() +
                      "': a file that is not a symlink is in the way");
    // Replace atomically: a reader never sees the link missing or half made.
    const fs::path temporary = options.link.string() + ".new";
    fs::remove(temporary, error);
    fs::create_symlink(slave_path, temporary, error);
    if (!error)
      fs::rename(temporary, options.link, error);
    if (error)
      throw rv::Error("cannot create the simulated device link '" + options.link.string() +
                      "' -> '" + slave_path + "': " + error.message());
  }

  void remove_link() {
    std::error_code error;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(options.link, error)) &&
        std::filesystem::read_symlink(options.link, error) == slave_path)
      std::filesystem::remove(options.link, error);
  }

  void close_device() {
    if (master >= 0)
      ::close(master);
    if (slave >= 0)
      ::close(slave);
    master = slave = -1;
    pending.clear();
    recent_writes.clear();
    recent_bytes = 0;
    stats.present = false;
  }

  void vanish() {
    if (master < 0)
      return;
    remove_link();
    close_device();
    slave_path.clear();
    ++stats.vanishings;
  }

  void reappear() {
    if (stopped || master >= 0)
      return;
    try {
      open_device();
    } catch (const rv::Error& error) {
      stats.last_error = error.what();  // tried again at the next tick
    }
  }

  // Writes bytes; returns how many went out (0 when the pty is full).
  std::size_t write_some(const std::string& bytes) {
    for (;;) {
      const ::ssize_t n = ::write(master, bytes.data(), bytes.size());
      if (n >= 0)
        return static_cast<std::size_t>(n);
      if (errno != EINTR)
        return 0;
    }
  }

  std::size_t unread_bytes() const {
    int count = 0;
    if (::ioctl(slave, FIONREAD, &count) != 0 || count < 0)
      return 0;
    return static_cast<std::size_t>(count);
  }

  void send(const std::vector<std::string>& lines) {
    std::size_t index = 0;
    if (master >= 0 && !pending.empty()) {
      const std::size_t n = write_some(pending);
      stats.bytes_written += n;
      pending.erase(0, n);
      if (pending.empty())
        ++stats.lines_written;
    }
    // The kernel counts bytes once its flip buffer has handed them to the slave's line
    // discipline, a little after write() (a work queue: usually microseconds, longer on a
    // loaded machine); so the bytes written in the last kFlipLag count as unread too.
    const auto now = std::chrono::steady_clock::now();
    while (!recent_writes.empty() && now - recent_writes.front().first > kFlipLag) {
      recent_bytes -= recent_writes.front().second;
      recent_writes.pop_front();
    }
    std::size_t backlog = master >= 0 ? unread_bytes() + recent_bytes : 0;
    for (; index < lines.size(); ++index) {
      if (master < 0 || !pending.empty())
        break;
      const std::string bytes = lines[index] + options.line_ending;
      if (backlog + bytes.size() > options.max_backlog_bytes)
        break;
      const std::size_t n = write_some(bytes);
      if (n == 0)
        break;
      stats.bytes_written += n;
      backlog += n;
      recent_writes.emplace_back(now, n);
      recent_bytes += n;
      if (n < bytes.size()) {
        pending = bytes.substr(n);
        ++index;  // this line is on its way; the rest of the tick is dropped
        break;
      }
      ++stats.lines_written;
    }
    stats.lines_dropped += lines.size() - index;
  }

  void schedule_tick() {
    const auto now = std::chrono::steady_clock::now();
    next_tick += options.period;
    if (next_tick + options.period < now)
      next_tick = now + options.period;  // fell behind
    tick_timer.expires_at(next_tick);
    tick_timer.async_wait([self = shared_from_this()](const boost::system::error_code& error) {
      if (error || self->stopped)
        return;
      self->tick();
    });
  }

  void tick() {
    ++stats.ticks;
    if (master < 0 && !drop_timer_armed)
      reappear();
    std::vector<std::string> lines;
    if (generator)
      lines = generator();
    send(lines);
    schedule_tick();
  }

  bool drop_timer_armed = false;

  void vanish_for(std::chrono::milliseconds duration) {
    vanish();
    drop_timer_armed = true;
    drop_timer.expires_after(duration);
    drop_timer.async_wait([self = shared_from_this()](const boost::system::error_code& error) {
      if (error || self->stopped)
        return;
      self->drop_timer_armed = false;
      self->reappear();
    });
  }
};

PtyStream::PtyStream(boost::asio::io_context& io, PtyStreamOptions options,
                     LineGenerator generator) {
  if (const std::string problem = options.validate(); !problem.empty())
    throw rv::Error("simulated device '" + options.link.string() + "': " + problem);
  impl_ = std::make_shared<Impl>(io, std::move(options), std::move(generator));
  impl_->stats.link = impl_->options.link;
  impl_->open_device();
}

PtyStream::~PtyStream() {
  stop();
}

void PtyStream::start() {
  Impl& s = *impl_;
  if (s.running || s.stopped)
    return;
  s.running = true;
  s.next_tick = std::chrono::steady_clock::now();
  if (s.options.align_to_realtime) {
    const std::int64_t period_ms = s.options.period.count();
    const std::int64_t now_ms = realtime_now_ms();
    const std::int64_t to_boundary_ms = period_ms - now_ms % period_ms + 20;
    // The first tick lands 20 ms after the next boundary (schedule_tick adds one period).
    s.next_tick += std::chrono::milliseconds(to_boundary_ms % period_ms - period_ms);
  }
  s.schedule_tick();
  if (s.options.drop_for) {
    const DropWindow window = *s.options.drop_for;
    s.drop_timer.expires_after(window.after);
    s.drop_timer.async_wait([self = impl_, window](const boost::system::error_code& error) {
      if (error || self->stopped)
        return;
      self->vanish_for(window.duration);
    });
  }
}

void PtyStream::stop() {
  if (!impl_)
    return;
  Impl& s = *impl_;
  if (s.stopped)
    return;
  s.stopped = true;
  s.tick_timer.cancel();
  s.drop_timer.cancel();
  if (s.master >= 0)
    s.remove_link();
  s.close_device();
}

void PtyStream::vanish_for(std::chrono::milliseconds duration) {
  if (!impl_->stopped)
    impl_->vanish_for(duration);
}

const std::filesystem::path& PtyStream::link() const noexcept {
  return impl_->options.link;
}

PtyStreamStats PtyStream::stats() const {
  PtyStreamStats out = impl_->stats;
  out.slave_path = impl_->slave_path;
  return out;
}

}  // namespace rv::firmware::sensor_sim
