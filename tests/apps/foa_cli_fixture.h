// The harness of the end-to-end tests of the `foa` binary (FOA_BINARY, a
// compile definition): runs it in a scratch directory with stdout and stderr
// captured, and checks the one-line error contract of docs/cli.md.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_directory.h"

extern char** environ;

namespace foa::cli_testing {

namespace fs = std::filesystem;

inline std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;

  nlohmann::json Json() const { return nlohmann::json::parse(out); }
  // stderr is exactly one line ending in a newline.
  bool OneErrorLine() const {
    return !err.empty() && err.back() == '\n' && std::count(err.begin(), err.end(), '\n') == 1;
  }
};

// A scratch directory per test; runs the binary with stdout and stderr
// captured in files there.
class FoaTest : public ::testing::Test {
 protected:
  std::string PathOf(const std::string& name) const { return scratch_.PathOf(name); }
  std::vector<std::string> Entries() const { return scratch_.Entries(); }

  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(PathOf(name), std::ios::binary) << text;
    return PathOf(name);
  }

  // With a `launcher`, runs `launcher... FOA_BINARY arguments...` instead
  // (a shell that lowers a limit first, say).
  Outcome Run(const std::vector<std::string>& arguments,
              const std::vector<std::string>& launcher = {}) const {
    const fs::path out = scratch_.path() / ".stdout";
    const fs::path err = scratch_.path() / ".stderr";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> words = launcher;
    words.push_back(FOA_BINARY);
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);

    Outcome outcome;
    pid_t pid = 0;
    const int spawned =
        posix_spawn(&pid, words[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(spawned, 0) << "cannot run " << words[0];
    if (spawned != 0) return outcome;
    int status = 0;
    EXPECT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status)) << "foa died, status " << status;
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    outcome.out = ReadAll(out);
    outcome.err = ReadAll(err);
    fs::remove(out);
    fs::remove(err);
    return outcome;
  }

  // Expects exit 2 with one line on stderr that starts with `source` and
  // holds `location` and `fragment`; nothing on stdout.
  void ExpectBadInput(const std::vector<std::string>& arguments, const std::string& source,
                      const std::string& location, const std::string& fragment) const {
    const Outcome outcome = Run(arguments);
    EXPECT_EQ(outcome.exit_code, 2) << outcome.err;
    EXPECT_TRUE(outcome.OneErrorLine()) << outcome.err;
    EXPECT_EQ(outcome.err.rfind(source + ": " + location, 0), 0u) << outcome.err;
    EXPECT_NE(outcome.err.find(fragment), std::string::npos) << outcome.err;
    EXPECT_TRUE(outcome.out.empty()) << outcome.out;
  }

  test_support::ScratchDirectory scratch_;
};

}  // namespace foa::cli_testing
