// OutputFolder: the files a run produces, held in memory until the run has
// succeeded, then written into one directory all together — so a run that
// fails (bad input, a broken invariant, a full disk) writes nothing, and a
// reader never sees a partial file or a mix of two runs' files.
//
//   foa::simulation::OutputFolder out;
//   out.Add("steps.csv", csv_text);
//   out.Add("scene.png", png_bytes);
//   out.Write("foa-demo-out");      // creates the directory when missing
//
// Write() stages every file under a hidden temporary name in the directory
// (each written and flushed), and only when all are staged renames them
// over their destinations.
//
// Warnings:
//  1. Write() throws foa::InputError naming the directory or file when it
//     cannot create or write them (a full disk); then no destination file
//     has changed: the staged temporaries are removed, and so are the
//     directories this Write() created. Only a rename failing between
//     two others, which a writable directory does not do, could leave the
//     files of two runs.
//  2. Files already in the directory that the run does not produce are left
//     alone; files it produces are replaced.
//  3. CheckDirectory() before a long run reports a --out that can never
//     work (an existing non-directory) before the work is done.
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

  // Throws foa::InputError when `directory` exists and is not a directory.
  static void CheckDirectory(const std::string& directory);

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

}  // namespace foa::simulation
