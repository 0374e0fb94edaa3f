// Typed errors for parsers and loaders: where (file, line, field) and what.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace ms {

struct Error {
  std::string file;     // path as given by the caller; empty if not from a file
  int line = 0;         // 1-based line; 0 if not applicable
  std::string field;    // dotted field path (e.g. "initial.joints.l_knee"); may be empty
  std::string message;  // what was wrong / what was expected

  // "file:line: field: message", leaving out the parts that are empty.
  std::string str() const;
};

// A value or an Error (std::expected is C++23).
template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}
  Expected(Error error) : v_(std::move(error)) {}
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

}  // namespace ms
