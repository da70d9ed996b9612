// OutputFolder: the files a run produces, held in memory until the run has
// succeeded, then written into one directory, each file atomically — so a
// run that fails (bad input, a broken invariant) writes nothing, and a
// reader never sees a partial file.
//
//   foa::simulation::OutputFolder out;
//   out.Add("steps.csv", csv_text);
//   out.Add("scene.png", png_bytes);
//   out.Write("foa-demo-out");      // creates the directory when missing
//
// Warnings:
//  1. Write() throws foa::InputError naming the directory or file when it
//     cannot create or write them; files written before the failure stay.
//  2. Files already in the directory that the run does not produce are left
//     alone; files it produces are replaced.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace foa::simulation {

class OutputFolder {
 public:
  // Adds (or replaces) the file `name`, a plain file name without '/'.
  void Add(std::string name, std::string contents);

  // The names added so far, in the order added.
  std::vector<std::string> names() const;
  // The contents of `name`; throws std::out_of_range when absent.
  const std::string& contents(const std::string& name) const;

  void Write(const std::string& directory) const;

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

}  // namespace foa::simulation
