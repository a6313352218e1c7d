// rv_write_test_bundle DIR [--at-range]: the synthetic bundle of the render and composite suites
// (tests/unit/render/test_bundle.hpp) on disk, for the command-line checks that need a bundle
// a render can read (tests/cli).
#include <cstring>
#include <exception>
#include <iostream>

#include "../unit/render/test_bundle.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || (argc == 3 && std::strcmp(argv[2], "--at-range") != 0)) {
    std::cerr << "usage: rv_write_test_bundle DIR [--at-range]\n";
    return 2;
  }
  try {
    rv::test::TestBundleOptions options;
    options.at_range = argc == 3;
    rv::test::write_test_bundle(argv[1], options);
  } catch (const std::exception& e) {
    std::cerr << "rv_write_test_bundle: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
