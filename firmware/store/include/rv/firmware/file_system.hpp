#pragma once
// The seam between the session store and the operating system: every file-system call the
// store makes to keep an image or a sidecar durable goes through this small interface, so
// that tests can replace it and inject ENOSPC, EIO or a short write at any one call (the
// idea of fmt's "system calls through a seam"). SQLite's own I/O does not go through it.
//
// Calls report failure the way the kernel does, as a negative errno value, and never throw:
// the caller turns a failure into one rv::Error sentence naming the file.
#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace rv::firmware {

class FileSystem {
 public:
  virtual ~FileSystem() = default;

  // Creates `path` for writing; fails if it exists (O_WRONLY|O_CREAT|O_EXCL, mode 0644).
  // Returns a file descriptor, or -errno.
  virtual int create_file(const std::filesystem::path& path) = 0;
  // write(2): the number of bytes written (possibly fewer than `size`), or -errno.
  virtual std::int64_t write(int fd, const void* data, std::size_t size) = 0;
  virtual int fsync(int fd) = 0;  // 0 or -errno
  virtual int close(int fd) = 0;  // 0 or -errno; the descriptor is gone either way
  virtual int rename(const std::filesystem::path& from, const std::filesystem::path& to) = 0;
  virtual int fsync_directory(const std::filesystem::path& dir) = 0;  // open + fsync + close
  virtual int make_directory(const std::filesystem::path& dir) = 0;   // mkdir(2), mode 0755
  // statvfs(2): bytes available to an unprivileged user on the file system holding `path`.
  virtual int available_bytes(const std::filesystem::path& path, std::uint64_t& bytes) = 0;
  // The SQLite VFS a session database on this file system opens with (null: SQLite's default):
  // a fault-injecting file system routes the database's writes through its faults too.
  virtual const char* database_vfs() { return nullptr; }
};

// The operating system's calls (POSIX), shared by every session.
FileSystem& real_file_system();

}  // namespace rv::firmware
