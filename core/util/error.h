#pragma once
// A user-data error: which file, which line, what was expected. Parsers and loaders
// return these instead of crashing; internal invariants are asserts.

#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace glance {

struct Error {
  std::string file;  // path as given by the caller; empty when not about a file
  int line = 0;      // 1-based; 0 when the error is about the whole file
  std::string message;

  // "file:line: message", "file: message" or just "message", with every non-printable byte
  // (control bytes, bytes that are not UTF-8) written as \xNN, so that a message about binary
  // input never puts raw bytes on a terminal or into a dialog.
  std::string str() const;
};

// `text` with control bytes, DEL and bytes that do not form UTF-8 written as \xNN (a
// backslash itself stays as it is); valid UTF-8 (names with accents, the em dash) is kept.
std::string escape_unprintable(std::string_view text);

// A value or an Error. Small on purpose: enough for parsers and loaders. Expected<void> is
// "done, or why not" for operations with no value (writes, edits).
template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}
  Expected(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

template <>
class Expected<void> {
 public:
  Expected() = default;
  Expected(Error error) : error_(std::move(error)), ok_(false) {}

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

// Thrown inside parsers only and turned into an Error at their boundary.
struct ParseFailure {
  int line;
  std::string message;
};

// Runs a reader's parse `body` (which throws ParseFailure on bad input) and turns a failure
// into the "file:line: message" Error every reader reports; the body's value otherwise.
template <class Body>
auto parse_reporting(const std::string& file, Body&& body) -> Expected<decltype(body())> {
  try {
    if constexpr (std::is_void_v<decltype(body())>) {
      body();
      return {};
    } else {
      return body();
    }
  } catch (const ParseFailure& f) {
    return Error{file, f.line, f.message};
  }
}

}  // namespace glance
