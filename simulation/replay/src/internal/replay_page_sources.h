// The replay page's sources (simulation/replay/page/), compiled in by
// embed_page.cmake into replay_page_sources.cc at build time.
#pragma once

#include <array>
#include <string_view>

namespace foa::simulation::internal {

struct PageSource {
  std::string_view name;  // the file name in page/
  std::string_view text;
};

extern const std::array<PageSource, 4> kReplayPageSources;

}  // namespace foa::simulation::internal
