#pragma once
// A FileSystem for tests: passes every call through to another one (the real one by default)
// and counts them; at the calls a test names it fails instead, with ENOSPC or EIO, or makes a
// write short (half the bytes), so that every step of a capture can be made to fail in turn:
//   FaultInjectingFileSystem fs;  run once and read fs.calls();
//   then for n in 1..calls: fs.inject(n, Fault::no_space) and run again.
// The daemon's disk-full tests use it too.
#include <cstdint>
#include <map>
#include <optional>
#include <string_view>

#include "rv/firmware/file_system.hpp"

namespace rv::firmware {

enum class Fault {
  no_space,     // the call fails with ENOSPC (available_bytes reports 0, as statvfs does)
  io_error,     // the call fails with EIO
  short_write,  // a write writes only half its bytes (at least one); other calls ignore it
};

std::string_view to_string(Fault fault) noexcept;

class FaultInjectingFileSystem final : public FileSystem {
 public:
  explicit FaultInjectingFileSystem(FileSystem& inner = real_file_system()) : inner_(inner) {}

  // Makes call number `call_number` (1-based, counting every call since construction or
  // reset()) fail with `fault`.
  void inject(std::uint64_t call_number, Fault fault) { faults_[call_number] = fault; }
  // Fails every call from `call_number` on (a disk that stays full).
  void inject_from(std::uint64_t call_number, Fault fault);
  // Makes available_bytes() report `bytes` (a nearly full card); nullopt: the real value.
  void set_available_bytes(std::optional<std::uint64_t> bytes) noexcept {
    available_bytes_ = bytes;
  }
  void reset() noexcept;  // forgets faults and counts (not the available bytes)
  // Whether the session database's writes, syncs and truncations count as calls and fail as
  // the faults say (SQLITE_FULL for no_space, SQLITE_IOERR for io_error) — a disk full for
  // SQLite too, not only for the capture files. Off by default; one such system at a time.
  void reach_database(bool on);
  ~FaultInjectingFileSystem() override;

  std::uint64_t calls() const noexcept { return calls_; }
  std::uint64_t faults_injected() const noexcept { return injected_; }

  int create_file(const std::filesystem::path& path) override;
  std::int64_t write(int fd, const void* data, std::size_t size) override;
  int fsync(int fd) override;
  int close(int fd) override;
  int rename(const std::filesystem::path& from, const std::filesystem::path& to) override;
  int fsync_directory(const std::filesystem::path& dir) override;
  int make_directory(const std::filesystem::path& dir) override;
  int available_bytes(const std::filesystem::path& path, std::uint64_t& bytes) override;
  const char* database_vfs() override;

 private:
  // Counts this call; returns -errno if it must fail, 0 otherwise. `is_write` lets a
  // short-write fault through to the write itself (reported as 1).
  int next_call(bool is_write);

  FileSystem& inner_;
  std::map<std::uint64_t, Fault> faults_;
  std::uint64_t persistent_from_ = 0;  // 0: none
  Fault persistent_fault_ = Fault::no_space;
  std::uint64_t calls_ = 0;
  std::uint64_t injected_ = 0;
  std::optional<std::uint64_t> available_bytes_;
  bool reach_database_ = false;
};

}  // namespace rv::firmware
