// The replay page (replay_page.h): the compiled-in sources with the data
// inlined.
#include "foa/simulation/replay_page.h"

#include <cctype>
#include <cstdint>
#include <string>

#include "foa/check.h"
#include "internal/replay_page_sources.h"

namespace foa::simulation {
namespace {

// RFC 4648 base64, with padding and no line breaks.
std::string Base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t group = static_cast<std::uint8_t>(bytes[i]) << 16 |
                                static_cast<std::uint8_t>(bytes[i + 1]) << 8 |
                                static_cast<std::uint8_t>(bytes[i + 2]);
    for (int shift : {18, 12, 6, 0}) text.push_back(kDigits[(group >> shift) & 63]);
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t group = static_cast<std::uint8_t>(bytes[i]) << 16 |
                                (two ? static_cast<std::uint8_t>(bytes[i + 1]) << 8 : 0);
    text.push_back(kDigits[(group >> 18) & 63]);
    text.push_back(kDigits[(group >> 12) & 63]);
    text.push_back(two ? kDigits[(group >> 6) & 63] : '=');
    text.push_back('=');
  }
  return text;
}

// `page` with its one `marker` replaced by `text`.
void Fill(std::string* page, std::string_view marker, std::string_view text) {
  const std::size_t at = page->find(marker);
  FOA_CHECK(at != std::string::npos) << "the page has no " << marker;
  page->replace(at, marker.size(), text);
}

}  // namespace

std::string_view ReplayPageSource(std::string_view name) {
  for (const internal::PageSource& source : internal::kReplayPageSources) {
    if (source.name == name) return source.text;
  }
  return {};
}

std::string ReplayHtml(std::string_view replay_bytes) {
  // The scripts and the style sit inside <script> and <style> elements, so
  // they must not close one; base64 has no '<'.
  for (const char* name : {"replay.css", "replay_data.js", "replay.js"}) {
    std::string text(ReplayPageSource(name));
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    FOA_CHECK(text.find("</script") == std::string::npos &&
              text.find("</style") == std::string::npos)
        << name << " closes its element";
  }
  std::string page(ReplayPageSource("replay.html"));
  // The data last, so that no marker is looked for in it.
  Fill(&page, "/*@foa:css@*/", ReplayPageSource("replay.css"));
  Fill(&page, "/*@foa:data-js@*/", ReplayPageSource("replay_data.js"));
  Fill(&page, "/*@foa:page-js@*/", ReplayPageSource("replay.js"));
  Fill(&page, "@foa:data@", Base64(replay_bytes));
  return page;
}

}  // namespace foa::simulation
