#pragma once
// Numeric CSV tables (the dataset's data/robots_*.csv, the embedded motions data/motions/*_joi.csv):
// optional leading '# key value' comment lines, a header line, then rows of an id followed by numbers.
// Numbers are written as the shortest text that reads back to the same double (core/number.hpp) and
// read with std::from_chars, so a write/read round trip is exact and independent of the locale.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"

namespace lego::io {

// A table: '# key value' comments, the header's column names, and per row an id and its numbers.
struct CsvTable {
  std::vector<std::pair<std::string, std::string>> comments;  // in file order
  std::vector<std::string> header;                             // every column, the id column included
  std::vector<std::string> ids;
  Eigen::MatrixXd values;          // rows × (header.size() − 1)
  std::vector<std::size_t> lines;  // per row, its line in the text (1-based; 0 for a table built in code)
  std::size_t header_line = 0;     // the header's line

  // The value of comment `key`, or throws ParseError naming `source`.
  const std::string& comment(const std::string& key, const std::string& source) const {
    for (const auto& kv : comments)
      if (kv.first == key) return kv.second;
    throw ParseError(source, 0, 0, "missing the '# " + key + " ...' line");
  }
};

namespace detail {
inline std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    out.push_back(line.substr(start, end - start));
    if (end == line.size()) break;
    start = end + 1;
  }
  return out;
}
}  // namespace detail

// Parses a table from `text`; `source` names it in errors. Throws ParseError (line, column, what was
// expected) for a missing header, a row of the wrong width or a field that is not a finite number.
inline CsvTable parse_csv_table(std::string_view text, const std::string& source) {
  CsvTable t;
  std::size_t pos = 0, line_no = 0;
  bool have_header = false;
  std::vector<double> numbers;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::string_view rest = line.substr(1);
      std::size_t p = 0;
      const std::string key(next_token(rest, p));
      while (p < rest.size() && is_space(rest[p])) ++p;
      t.comments.emplace_back(key, std::string(rest.substr(p)));
      continue;
    }
    const std::vector<std::string_view> fields = detail::split_commas(line);
    if (!have_header) {
      if (fields.size() < 2) throw ParseError(source, line_no, 1, "expected a header with an id column and at least one value column");
      for (auto f : fields) t.header.emplace_back(f);
      t.header_line = line_no;
      have_header = true;
      continue;
    }
    if (fields.size() != t.header.size())
      throw ParseError(source, line_no, 1, "expected " + std::to_string(t.header.size()) + " fields, got " +
                                               std::to_string(fields.size()));
    t.ids.emplace_back(fields[0]);
    t.lines.push_back(line_no);
    std::size_t column = fields[0].size() + 2;
    for (std::size_t i = 1; i < fields.size(); ++i) {
      double v = 0;
      if (const char* why = parse_finite_double(fields[i], v))
        throw ParseError(source, line_no, column, std::string(why) + " in column '" + t.header[i] + "'");
      numbers.push_back(v);
      column += fields[i].size() + 1;
    }
  }
  if (!have_header) throw ParseError(source, line_no, 0, "expected a header line");
  const Eigen::Index cols = Eigen::Index(t.header.size() - 1), rows = Eigen::Index(t.ids.size());
  t.values = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(numbers.data(), rows, cols);
  return t;
}

// Reads the table at `path` (ParseError if it cannot be opened or parsed).
inline CsvTable load_csv_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_csv_table(s.str(), path);
}

// The text of table `t` (comments, header, rows; '\n' line ends). Numbers are the shortest text that
// reads back exactly, or printed with `number_format` (e.g. "%.17g", also exact) when given.
inline std::string csv_table_text(const CsvTable& t, const char* number_format = nullptr) {
  require(t.header.size() == std::size_t(t.values.cols()) + 1 && t.ids.size() == std::size_t(t.values.rows()),
          "csv_table_text: header, ids and values disagree in size");
  std::string out;
  for (const auto& kv : t.comments) out += "# " + kv.first + " " + kv.second + "\n";
  for (std::size_t i = 0; i < t.header.size(); ++i) out += (i ? "," : "") + t.header[i];
  out += "\n";
  char buf[64];
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    out += t.ids[std::size_t(r)];
    for (Eigen::Index c = 0; c < t.values.cols(); ++c) {
      out += ',';
      if (number_format) {
        const int n = std::snprintf(buf, sizeof buf, number_format, t.values(r, c));
        out.append(buf, std::size_t(std::clamp(n, 0, int(sizeof buf) - 1)));
      } else {
        append_number(out, t.values(r, c));
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace lego::io
