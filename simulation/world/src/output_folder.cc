#include "foa/simulation/output_folder.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"

namespace foa::simulation {

void OutputFolder::Add(std::string name, std::string contents) {
  FOA_CHECK(!name.empty() && name.find('/') == std::string::npos && name != "." && name != "..")
      << "'" << name << "' is not a plain file name";
  for (auto& [existing, text] : files_) {
    if (existing == name) {
      text = std::move(contents);
      return;
    }
  }
  files_.emplace_back(std::move(name), std::move(contents));
}

std::vector<std::string> OutputFolder::names() const {
  std::vector<std::string> result;
  for (const auto& [name, unused] : files_) result.push_back(name);
  return result;
}

const std::string& OutputFolder::contents(const std::string& name) const {
  for (const auto& [existing, text] : files_) {
    if (existing == name) return text;
  }
  throw std::out_of_range("no output file '" + name + "'");
}

void OutputFolder::CheckDirectory(const std::string& directory) {
  std::error_code error;
  if (std::filesystem::exists(directory, error) && !std::filesystem::is_directory(directory)) {
    throw InputError(directory, "", "cannot create the output directory: not a directory");
  }
}

void OutputFolder::Write(const std::string& directory) const {
  namespace fs = std::filesystem;
  CheckDirectory(directory);
  std::error_code error;
  // The directories this call creates, deepest first: a failure removes
  // them again (those still empty), so it leaves no empty folder behind.
  std::vector<fs::path> created;
  for (fs::path level = fs::absolute(directory, error); !error && !level.empty();
       level = level.parent_path()) {
    if (fs::exists(level, error) || level == level.parent_path()) break;
    created.push_back(level);
  }
  std::vector<fs::path> staged;
  const auto remove_staged = [&staged, &created] {
    std::error_code ignored;
    for (const fs::path& path : staged) fs::remove(path, ignored);
    for (const fs::path& path : created) fs::remove(path, ignored);  // only if empty
  };
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    remove_staged();
    throw InputError(directory, "",
                     "cannot create the output directory" +
                         (error ? ": " + error.message() : std::string(": not a directory")));
  }
  // Phase 1: every file complete on disk under a hidden name; a destination
  // that a file cannot replace (a directory) fails here, before any change.
  try {
    for (const auto& [name, text] : files_) {
      const fs::path destination = fs::path(directory) / name;
      if (fs::is_directory(destination)) {
        throw InputError(destination.string(), "", "cannot replace a directory with a file");
      }
      staged.push_back(fs::path(directory) / ("." + name + ".staged"));
      io::WriteTextFileAtomically(staged.back().string(), text);
    }
  } catch (...) {
    remove_staged();
    throw;
  }
  // Phase 2: the renames, each atomic.
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const fs::path destination = fs::path(directory) / files_[i].first;
    fs::rename(staged[i], destination, error);
    if (error) {
      staged.erase(staged.begin(), staged.begin() + static_cast<std::ptrdiff_t>(i));
      remove_staged();
      throw InputError(destination.string(), "", "cannot write: " + error.message());
    }
  }
}

}  // namespace foa::simulation
