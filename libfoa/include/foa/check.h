// FOA_CHECK: the third error channel (STYLE.md §5) — a broken invariant.
//
//   FOA_CHECK(index < size) << "index " << index << " past " << size;
//
// A failed check throws foa::InvariantError carrying file, line, the condition
// and the streamed message, so tests can EXPECT_THROW it. FOA_DCHECK is the
// same check in debug builds and compiles to nothing under NDEBUG.
//
// Warnings:
//  1. Checks guard programming errors, never user input: bad input is an
//     InputError (input_error.h), an algorithm's outcome goes in its summary.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace foa {

class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {

// Collects the streamed message and throws when the statement ends.
class CheckFailure {
 public:
  CheckFailure(const char* file, int line, const char* condition) {
    stream_ << file << ":" << line << ": check failed: " << condition << ": ";
  }
  CheckFailure(const CheckFailure&) = delete;
  CheckFailure& operator=(const CheckFailure&) = delete;
  [[noreturn]] ~CheckFailure() noexcept(false) { throw InvariantError(stream_.str()); }

  template <typename T>
  CheckFailure& operator<<(const T& value) {
    stream_ << value;
    return *this;
  }

 private:
  std::ostringstream stream_;
};

}  // namespace internal
}  // namespace foa

#define FOA_CHECK(condition) \
  if (condition) {           \
  } else                     \
    ::foa::internal::CheckFailure(__FILE__, __LINE__, #condition)

#ifdef NDEBUG
#define FOA_DCHECK(condition) \
  if (true) {                 \
  } else                      \
    ::foa::internal::CheckFailure(__FILE__, __LINE__, #condition)
#else
#define FOA_DCHECK(condition) FOA_CHECK(condition)
#endif
