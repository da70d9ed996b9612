#include "foa/logger.h"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace foa {
namespace {

std::shared_ptr<spdlog::logger>& Slot() {
  static std::shared_ptr<spdlog::logger> instance = [] {
    // Not registered with spdlog's registry: the application owns that.
    auto created = std::make_shared<spdlog::logger>(
        "foa", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
    created->set_level(spdlog::level::warn);
    return created;
  }();
  return instance;
}

}  // namespace

const std::shared_ptr<spdlog::logger>& logger() { return Slot(); }

void SetLogger(std::shared_ptr<spdlog::logger> replacement) { Slot() = std::move(replacement); }

}  // namespace foa
