#include "rv/core/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <memory>
#include <string>

#include "rv/core/error.hpp"

namespace rv {

void init_logging(std::string_view level) {
  const auto parsed = spdlog::level::from_str(std::string(level));
  // spdlog maps unknown names to "off"; only accept "off" when it was asked for.
  if (parsed == spdlog::level::off && level != "off") {
    throw Error({.field = "log_level",
                 .expected = "one of trace, debug, info, warn, error, critical, off",
                 .got = "'" + std::string(level) + "'"},
                "unknown log level");
  }
  auto logger = spdlog::stderr_color_mt("rv");
  logger->set_pattern("%^[%l]%$ %v");
  logger->set_level(parsed);
  spdlog::set_default_logger(std::move(logger));
}

}  // namespace rv
