#pragma once
// The image tests' scratch directories (tests/support/scratch_dir.hpp).
#include <string>

#include "scratch_dir.hpp"

namespace rv::image::test {

using rv::test::entries;
using rv::test::TempDir;

inline TempDir fresh_dir(const std::string& name) {
  return TempDir("image-" + name);
}

}  // namespace rv::image::test
