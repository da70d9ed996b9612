// Whole-file text input and atomic output for the command line and the
// JSON readers.
//
// ReadTextFile() reads regular files only, and at most a limit of bytes
// (kDefaultMaxInputBytes unless the caller gives another): a FIFO, a
// device such as /dev/zero or a file above the limit is an InputError
// before anything is read, never a wait or memory without bound.
//
// WriteTextFileAtomically() writes to a new temporary file in the same
// directory, flushes it to disk, then renames it over the destination, so a
// reader of `path` sees either the old contents or the new ones, never a
// partial file; when anything fails, the temporary is removed and the old
// file is untouched.
//
//   std::string text = foa::io::ReadTextFile("instance.json");
//   foa::io::WriteTextFileAtomically("result.json", json_text);
//
// Warnings:
//  1. Failures throw foa::InputError(path as given, "", why), e.g.
//     "out/result.json: cannot create a temporary file: No such file or
//     directory".
//  2. The temporary is named ".<file name>.tmp-<pid>-<n>"; a process killed
//     mid-write may leave one behind, never a partial `path`.
//  3. POSIX only (open, fsync, rename).
//  4. The limit counts bytes of the file, not the memory its reader needs:
//     docs/reliability.md has both.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace foa::io {

// The most bytes an input file may hold unless the caller raises it (`foa
// --max-input-bytes`): 256 MiB for an instance or an assignment, whose
// readers hold about twice the text; 4 MiB for a scenario, which yaml-cpp
// reads into a tree of about 90 times the text (a scenario of 150,000
// cameras listed one by one fits).
inline constexpr std::int64_t kDefaultMaxInputBytes = std::int64_t{256} << 20;
inline constexpr std::int64_t kDefaultMaxScenarioBytes = std::int64_t{4} << 20;

// The contents of the regular file at `path`, of at most `max_bytes` (>= 0)
// bytes.
std::string ReadTextFile(const std::string& path, std::int64_t max_bytes = kDefaultMaxInputBytes);

// Replaces (or creates) the file at `path` with `contents`, atomically. The
// new file's permissions follow the process umask, as with a plain create.
void WriteTextFileAtomically(const std::string& path, std::string_view contents);

}  // namespace foa::io
