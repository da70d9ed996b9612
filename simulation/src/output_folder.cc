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

void OutputFolder::Write(const std::string& directory) const {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw InputError(directory, "",
                     "cannot create the output directory" +
                         (error ? ": " + error.message() : std::string(": not a directory")));
  }
  for (const auto& [name, text] : files_) {
    io::WriteTextFileAtomically((std::filesystem::path(directory) / name).string(), text);
  }
}

}  // namespace foa::simulation
