#include "foa/io/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "foa/input_error.h"

namespace foa::io {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what, int error_number) {
  throw InputError(path, "", what + ": " + std::strerror(error_number));
}

// Closes a descriptor when it goes out of scope.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // Closes now, reporting the error close() may give (a late write error).
  int Close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

 private:
  int fd_;
};

// Writes all of `contents`, retrying short writes; errno on failure.
bool WriteAll(int fd, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t written = ::write(fd, contents.data(), contents.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    contents.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

[[noreturn]] void FailTooLarge(const std::string& path, std::int64_t bytes,
                               std::int64_t max_bytes) {
  throw InputError(path, "",
                   "cannot read: " + std::to_string(bytes) + " bytes, more than the limit of " +
                       std::to_string(max_bytes) + " (--max-input-bytes raises it)");
}

}  // namespace

std::string ReadTextFile(const std::string& path, std::int64_t max_bytes) {
  // The type is checked before opening: opening a FIFO waits for a writer,
  // and opening a device may act on it.
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) Fail(path, "cannot open", errno);
  if (S_ISDIR(status.st_mode)) Fail(path, "cannot read", EISDIR);
  auto check = [&](const struct stat& file) {
    if (!S_ISREG(file.st_mode)) throw InputError(path, "", "cannot read: not a regular file");
    if (file.st_size > max_bytes) FailTooLarge(path, file.st_size, max_bytes);
  };
  check(status);
  // O_NONBLOCK: should the path have become a FIFO since, open() returns
  // at once and the fstat() below refuses it.
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (file.get() < 0) Fail(path, "cannot open", errno);
  if (::fstat(file.get(), &status) != 0) Fail(path, "cannot read", errno);
  check(status);

  std::string text;
  text.reserve(static_cast<std::size_t>(status.st_size));
  char buffer[1 << 16];
  while (true) {
    const ssize_t count = ::read(file.get(), buffer, sizeof buffer);
    if (count < 0) {
      if (errno == EINTR) continue;
      Fail(path, "cannot read", errno);
    }
    if (count == 0) break;
    text.append(buffer, static_cast<std::size_t>(count));
    // A file that grows while it is read is held to the limit too.
    if (static_cast<std::int64_t>(text.size()) > max_bytes) {
      FailTooLarge(path, static_cast<std::int64_t>(text.size()), max_bytes);
    }
  }
  return text;
}

void WriteTextFileAtomically(const std::string& path, std::string_view contents) {
  const std::filesystem::path destination(path);
  if (destination.filename().empty()) Fail(path, "cannot write", EISDIR);
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += destination.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::string temporary = (destination.parent_path() / name).string();

  // O_EXCL: never reuse (or follow a link at) an existing name; mode 0666
  // minus the umask, as for any new file.
  FileDescriptor file(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
  if (file.get() < 0) Fail(path, "cannot create a temporary file", errno);
  int error_number = 0;
  if (!WriteAll(file.get(), contents) || ::fsync(file.get()) != 0) error_number = errno;
  if (file.Close() != 0 && error_number == 0) error_number = errno;
  if (error_number == 0 && ::rename(temporary.c_str(), path.c_str()) != 0) error_number = errno;
  if (error_number != 0) {
    ::unlink(temporary.c_str());
    Fail(path, "cannot write", error_number);
  }
}

}  // namespace foa::io
