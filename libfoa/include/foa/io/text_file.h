// Whole-file text input and atomic output for the command line and the
// JSON readers.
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
#pragma once

#include <string>
#include <string_view>

namespace foa::io {

// The contents of the file at `path`.
std::string ReadTextFile(const std::string& path);

// Replaces (or creates) the file at `path` with `contents`, atomically. The
// new file's permissions follow the process umask, as with a plain create.
void WriteTextFileAtomically(const std::string& path, std::string_view contents);

}  // namespace foa::io
