#pragma once
// Decoding in a child process, so that one hostile file cannot take down a batch: the child
// (fork) decodes and sends the result through a pipe; the parent enforces a time limit
// (SIGKILL, then waitpid) and turns a crash, a timeout or a refusal into one rv::Error
// naming the file. docs/reference/raw-decoding.md, "Isolation".
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

#include "rv/raw/raw_decoder.hpp"

namespace rv::raw {

inline constexpr double kDefaultDecodeTimeout_s = 60.0;

// decode_raw_file(path, limits) in a child process, killed after `timeout_s` seconds.
// Errors: the child's refusal as it was (rv::Error naming the file), "decode timed out
// after T s", "decode crashed: the decoding process was killed by signal N (NAME)".
DecodedRaw decode_raw_file_isolated(const std::filesystem::path& path,
                                    const DecodeLimits& limits = {},
                                    double timeout_s = kDefaultDecodeTimeout_s);

// Several files, each decoded as decode_raw_file_isolated does, with up to `processes`
// children at once (from this thread: no fork from a multi-threaded section). Results are
// in the order of `paths`. If any file fails, no further child starts, the running ones
// finish, and the error of the first failing file in `paths` order is thrown.
std::vector<DecodedRaw> decode_raw_files_isolated(const std::vector<std::filesystem::path>& paths,
                                                  unsigned processes,
                                                  const DecodeLimits& limits = {},
                                                  double timeout_s = kDefaultDecodeTimeout_s);

// The mechanism, for any decode: runs `work` in a child and returns its result. `file` is
// what errors name; `timeout_s` must be finite and > 0 (rv::Error otherwise).
DecodedRaw run_decode_isolated(std::string_view file, const std::function<DecodedRaw()>& work,
                               double timeout_s);

}  // namespace rv::raw
