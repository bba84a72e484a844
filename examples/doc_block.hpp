#pragma once
// Generated blocks of the docs: the text between a begin and an end marker line of a markdown file,
// rewritten by the example that produces it (retarget_table, latent_report), so a doc cannot drift
// from its program.
#include <fstream>
#include <sstream>
#include <string>

#include "cli.hpp"
#include "lego/core/error.hpp"

namespace lego_examples {

// Replaces what lies between `begin` and `end` in the file at `path` by "\n" + content (the markers
// stay). Throws lego::Error naming the file when it cannot be read or written or lacks the markers.
inline void rewrite_doc_block(const std::string& path, const std::string& begin, const std::string& end,
                              const std::string& content) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw lego::Error(path + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::size_t b = doc.find(begin), e = doc.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw lego::Error(path + ": no '" + begin + "' ... '" + end + "' block to rewrite");
  doc.replace(b + begin.size(), e - b - begin.size(), "\n" + content);
  cli::write_file(path, doc);
}

}  // namespace lego_examples
