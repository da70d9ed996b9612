#include "foa/io/text_file.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "foa/input_error.h"
#include "scratch_directory.h"

namespace foa::io {
namespace {

namespace fs = std::filesystem;

// A fresh empty directory, removed with everything in it at the end.
class TextFileTest : public ::testing::Test {
 protected:
  std::string PathOf(const std::string& name) const { return scratch_.PathOf(name); }
  std::vector<std::string> Entries() const { return scratch_.Entries(); }

  test_support::ScratchDirectory scratch_;
};

void ExpectInputErrorNaming(const std::string& path, const std::string& fragment,
                            const std::function<void()>& action) {
  try {
    action();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
    EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
  }
}

TEST_F(TextFileTest, WriteThenRead) {
  const std::string path = PathOf("out.json");
  const std::string contents = std::string("{\"a\": 1}\n") + std::string(200'000, 'x');
  WriteTextFileAtomically(path, contents);
  EXPECT_EQ(ReadTextFile(path), contents);
  EXPECT_EQ(Entries(), std::vector<std::string>({"out.json"}));
}

TEST_F(TextFileTest, ReplacesAnExistingFileAndLeavesNoTemporary) {
  const std::string path = PathOf("out.json");
  WriteTextFileAtomically(path, "old contents, longer than the new ones");
  WriteTextFileAtomically(path, "new");
  EXPECT_EQ(ReadTextFile(path), "new");
  EXPECT_EQ(Entries(), std::vector<std::string>({"out.json"}));
}

TEST_F(TextFileTest, MissingDirectoryFailsAndCreatesNothing) {
  const std::string path = PathOf("missing/out.json");
  ExpectInputErrorNaming(path, "cannot create a temporary file",
                         [&] { WriteTextFileAtomically(path, "x"); });
  EXPECT_TRUE(Entries().empty());
}

TEST_F(TextFileTest, DestinationIsADirectory) {
  // The rename fails: the temporary must go, the directory must stay.
  const std::string path = PathOf("taken");
  fs::create_directory(path);
  std::ofstream(PathOf("taken/inside")) << "kept";
  ExpectInputErrorNaming(path, "cannot write", [&] { WriteTextFileAtomically(path, "x"); });
  EXPECT_EQ(Entries(), std::vector<std::string>({"taken"}));
  EXPECT_EQ(ReadTextFile(PathOf("taken/inside")), "kept");
}

TEST_F(TextFileTest, ReadErrorsNameThePath) {
  ExpectInputErrorNaming(PathOf("absent.json"), "cannot open: No such file",
                         [&] { ReadTextFile(PathOf("absent.json")); });
  ExpectInputErrorNaming(scratch_.path().string(), "Is a directory",
                         [&] { ReadTextFile(scratch_.path().string()); });
}

// Without a limit, /dev/zero would be read until memory runs out, and a FIFO
// would block until something writes to it: only regular files are read.
TEST_F(TextFileTest, OnlyRegularFilesAreRead) {
  const std::string fifo = PathOf("instance.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo, std::string("/dev/zero"), std::string("/dev/null")}) {
    ExpectInputErrorNaming(path, "cannot read: not a regular file", [&] { ReadTextFile(path); });
  }
}

TEST_F(TextFileTest, AFileAboveTheLimitIsRefusedBeforeItIsRead) {
  const std::string path = PathOf("big.json");
  std::ofstream(path) << std::string(1001, 'x');
  EXPECT_EQ(ReadTextFile(path, 1001).size(), 1001u);
  ExpectInputErrorNaming(
      path, "cannot read: 1001 bytes, more than the limit of 1000 (--max-input-bytes raises it)",
      [&] { ReadTextFile(path, 1000); });
}

}  // namespace
}  // namespace foa::io
