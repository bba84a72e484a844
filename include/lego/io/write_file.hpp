#pragma once
// Writing a text file whole, creating its directories: what every program that writes results (and
// the library functions that write a study's files, report/design_robot_files.hpp) does, with an
// error that names the path and the reason instead of a silently missing file.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "lego/core/error.hpp"

namespace lego::io {

// Creates `dir` and its parents. Throws lego::Error naming the directory when it cannot be created
// (a file of that name exists, no permission).
inline void make_output_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error(dir.string() + ": cannot create the directory: " + (ec ? ec.message() : "a file of that name exists"));
}

// Writes `text` to `path` (bytes as given), creating its parent directories. Throws lego::Error naming
// the path and the reason: a parent that is a file, a path that is a directory, or the system's
// errno message.
inline void write_file(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) make_output_directory(path.parent_path());
  if (std::filesystem::is_directory(path)) throw Error(path.string() + ": cannot write: it is a directory");
  std::FILE* f = std::fopen(path.string().c_str(), "wb");
  if (!f) throw Error(path.string() + ": cannot write: " + std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !wrote) throw Error(path.string() + ": cannot write: " + std::strerror(wrote ? errno : write_errno));
}

}  // namespace lego::io
