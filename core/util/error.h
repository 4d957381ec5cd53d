#pragma once
// A user-data error: which file, which line, what was expected. Parsers and loaders
// return these instead of crashing; internal invariants are asserts.

#include <string>
#include <utility>
#include <variant>

namespace glance {

struct Error {
  std::string file;  // path as given by the caller; empty when not about a file
  int line = 0;      // 1-based; 0 when the error is about the whole file
  std::string message;

  // "file:line: message", "file: message" or just "message".
  std::string str() const;
};

// A value or an Error. Small on purpose: enough for parsers and loaders.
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

// Thrown inside parsers only and turned into an Error at their boundary.
struct ParseFailure {
  int line;
  std::string message;
};

}  // namespace glance
