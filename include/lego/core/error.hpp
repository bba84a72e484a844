#pragma once
// One exception hierarchy: every error lego raises derives from lego::Error.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace lego {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A caller broke a documented precondition (wrong size, non-finite input, bad index).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A file (or in-memory text) could not be read as what it claims to be.
// what() reads "file:line:column: message"; line and column are 1-based (0 = unknown).
class ParseError : public Error {
 public:
  ParseError(std::string file, std::size_t line, std::size_t column, const std::string& message)
      : Error(format(file, line, column, message)),
        file_(std::move(file)), line_(line), column_(column), message_(message) {}

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  std::size_t column() const noexcept { return column_; }
  // The message without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  static std::string format(const std::string& file, std::size_t line, std::size_t column,
                            const std::string& message) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
    return s + ": " + message;
  }
  std::string file_;
  std::size_t line_, column_;
  std::string message_;
};

// Throws InvalidArgument with `message` unless `condition` holds.
inline void require(bool condition, const char* message) {
  if (!condition) throw InvalidArgument(message);
}

}  // namespace lego
