// The replay page: one self-contained replay.html that plays a run back in
// any browser, offline — the page's HTML, CSS and JavaScript
// (simulation/replay/page/, compiled into the library at build time) with
// the replay's bytes (ReplayRecorder::Encode) inlined as base64. Its
// controls, its level of detail and the state it takes from the URL
// fragment are in docs/replay.md.
//
//   foa::simulation::OutputFolder out;
//   out.Add("replay.html", foa::simulation::ReplayHtml(recorder.Encode()));
//
// Warnings:
//  1. The page loads nothing: no script, style, font or image from
//     elsewhere, and its Content-Security-Policy forbids any request.
//  2. The file is about 4/3 of the replay's bytes plus some 50 kB of page.
#pragma once

#include <string>
#include <string_view>

namespace foa::simulation {

// The page with `replay_bytes` (docs/replay.md's container) inlined.
std::string ReplayHtml(std::string_view replay_bytes);

// The page's sources as compiled in, by file name ("replay.html",
// "replay.css", "replay_data.js", "replay.js"); empty for another name.
std::string_view ReplayPageSource(std::string_view name);

}  // namespace foa::simulation
