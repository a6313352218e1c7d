#include <doctest/doctest.h>

#include <cstdio>
#include <string>

#include "rv/core/progress.hpp"

namespace {

std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file))
    text += static_cast<char>(c);
  return text;
}

}  // namespace

TEST_CASE("progress is silent when the stream is not a terminal") {
  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  {
    rv::ProgressReporter progress("render", 10, file);
    CHECK_FALSE(progress.visible());
    for (std::size_t i = 0; i <= 10; ++i)
      progress.update(i);
  }
  CHECK(contents(file).empty());  // CI logs and pipes stay clean
  std::fclose(file);
}

TEST_CASE("visible progress ends with the final count and a newline") {
  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  {
    rv::ProgressReporter progress("render", 4, file);
    progress.set_visible(true);
    progress.update(2);
    progress.update(99);  // clamped to the total
    progress.finish();
  }
  const std::string text = contents(file);
  CHECK(text.find("render: 4/4 (100%)") != std::string::npos);
  CHECK(text.back() == '\n');
  std::fclose(file);
}
