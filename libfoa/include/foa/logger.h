// The library's one logger (STYLE.md §6).
//
// foa logs through foa::logger(), a spdlog logger named "foa" writing to
// stderr at level warn. It is not registered with spdlog's global registry,
// and foa never touches spdlog's global level or sinks: an application that
// wants foa's messages elsewhere installs its own logger with SetLogger().
//
//   foa::logger()->set_level(spdlog::level::info);
//   foa::SetLogger(std::make_shared<spdlog::logger>("foa", my_sink));
//
// Warnings:
//  1. SetLogger() is not synchronised with logging calls in flight: call it
//     at start-up, before any foa work runs on other threads.
#pragma once

#include <memory>

#include <spdlog/logger.h>

namespace foa {

const std::shared_ptr<spdlog::logger>& logger();
void SetLogger(std::shared_ptr<spdlog::logger> replacement);

}  // namespace foa
