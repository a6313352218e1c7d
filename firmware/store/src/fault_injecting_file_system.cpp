#include "rv/firmware/fault_injecting_file_system.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cerrno>

#include "sqlite_fault_vfs.hpp"

namespace rv::firmware {

std::string_view to_string(Fault fault) noexcept {
  switch (fault) {
    case Fault::no_space:
      return "ENOSPC";
    case Fault::io_error:
      return "EIO";
    case Fault::short_write:
      return "short write";
  }
  return "?";
}

void FaultInjectingFileSystem::inject_from(std::uint64_t call_number, Fault fault) {
  persistent_from_ = call_number;
  persistent_fault_ = fault;
}

void FaultInjectingFileSystem::reset() noexcept {
  faults_.clear();
  persistent_from_ = 0;
  calls_ = 0;
  injected_ = 0;
}

void FaultInjectingFileSystem::reach_database(bool on) {
  reach_database_ = on;
  if (!on) {
    detail::set_sqlite_fault_hook({});
    return;
  }
  detail::set_sqlite_fault_hook([this](bool is_write) {
    const int fault = next_call(is_write);
    if (fault == -ENOSPC)
      return SQLITE_FULL;
    if (fault == -EIO)
      return SQLITE_IOERR_WRITE;
    return SQLITE_OK;  // a short write has no meaning for SQLite's page writes
  });
}

FaultInjectingFileSystem::~FaultInjectingFileSystem() {
  if (reach_database_)
    detail::set_sqlite_fault_hook({});
}

const char* FaultInjectingFileSystem::database_vfs() {
  return reach_database_ ? detail::sqlite_fault_vfs() : nullptr;
}

int FaultInjectingFileSystem::next_call(bool is_write) {
  const std::uint64_t call = ++calls_;
  Fault fault{};
  if (const auto it = faults_.find(call); it != faults_.end()) {
    fault = it->second;
  } else if (persistent_from_ != 0 && call >= persistent_from_) {
    fault = persistent_fault_;
  } else {
    return 0;
  }
  switch (fault) {
    case Fault::no_space:
      ++injected_;
      return -ENOSPC;
    case Fault::io_error:
      ++injected_;
      return -EIO;
    case Fault::short_write:
      if (!is_write)
        return 0;
      ++injected_;
      return 1;
  }
  return 0;
}

int FaultInjectingFileSystem::create_file(const std::filesystem::path& path) {
  if (const int fault = next_call(false); fault != 0)
    return fault;
  return inner_.create_file(path);
}

std::int64_t FaultInjectingFileSystem::write(int fd, const void* data, std::size_t size) {
  const int fault = next_call(true);
  if (fault < 0)
    return fault;
  if (fault == 1 && size > 1)
    return inner_.write(fd, data, std::max<std::size_t>(1, size / 2));
  return inner_.write(fd, data, size);
}

int FaultInjectingFileSystem::fsync(int fd) {
  if (const int fault = next_call(false); fault != 0)
    return fault;
  return inner_.fsync(fd);
}

int FaultInjectingFileSystem::close(int fd) {
  // The descriptor is released even when the close "fails", as on Linux.
  const int fault = next_call(false);
  const int rc = inner_.close(fd);
  return fault != 0 ? fault : rc;
}

int FaultInjectingFileSystem::rename(const std::filesystem::path& from,
                                     const std::filesystem::path& to) {
  if (const int fault = next_call(false); fault != 0)
    return fault;
  return inner_.rename(from, to);
}

int FaultInjectingFileSystem::fsync_directory(const std::filesystem::path& dir) {
  if (const int fault = next_call(false); fault != 0)
    return fault;
  return inner_.fsync_directory(dir);
}

int FaultInjectingFileSystem::make_directory(const std::filesystem::path& dir) {
  if (const int fault = next_call(false); fault != 0)
    return fault;
  return inner_.make_directory(dir);
}

int FaultInjectingFileSystem::available_bytes(const std::filesystem::path& path,
                                              std::uint64_t& bytes) {
  if (const int fault = next_call(false); fault != 0) {
    // statvfs(2) does not fail on a full disk: it reports no space left.
    if (fault == -ENOSPC) {
      bytes = 0;
      return 0;
    }
    return fault;
  }
  if (available_bytes_) {
    bytes = *available_bytes_;
    return 0;
  }
  return inner_.available_bytes(path, bytes);
}

}  // namespace rv::firmware
