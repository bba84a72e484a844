#pragma once
// Numbers as text, locale-independently: parsing with std::from_chars (errors say what was expected)
// and the shortest decimal that reads back to the identical double (std::to_chars), so a write/read
// round trip is exact. No reader or writer in lego uses std::stod / atof / printf / streams for the
// numbers it must read back.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>

#include "lego/core/error.hpp"

namespace lego {

// Where a token sits in a file, for error messages (1-based; 0 = unknown).
struct TextLocation {
  const std::string* file = nullptr;
  std::size_t line = 0, column = 0;
};

// Whether c is XML/BVH whitespace (space, tab, CR, LF).
constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The next whitespace-separated token of `text` starting at `pos` (pos is advanced past it);
// an empty view when only whitespace is left.
inline std::string_view next_token(std::string_view text, std::size_t& pos) {
  while (pos < text.size() && is_space(text[pos])) ++pos;
  const std::size_t start = pos;
  while (pos < text.size() && !is_space(text[pos])) ++pos;
  return text.substr(start, pos - start);
}

// Why a token is not a finite double, or nullptr if it is one (then `out` holds it).
// Accepts an optional leading '+', which std::from_chars does not.
inline const char* parse_finite_double(std::string_view token, double& out) {
  if (token.empty()) return "expected a number, found nothing";
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+' && token.size() > 1 && first[1] != '-') ++first;
  const auto [end, ec] = std::from_chars(first, last, out, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return "number out of the range of double";
  if (ec != std::errc() || end != last) return "expected a number";
  if (!std::isfinite(out)) return "expected a finite number (NaN and infinity are not accepted)";
  return nullptr;
}

// Why a token is not a non-negative decimal integer below 2^63, or nullptr (then `out` holds it).
inline const char* parse_count(std::string_view token, long long& out) {
  if (token.empty()) return "expected an integer, found nothing";
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out, 10);
  if (ec == std::errc::result_out_of_range) return "integer out of range";
  if (ec != std::errc() || end != token.data() + token.size()) return "expected an integer";
  if (out < 0) return "expected a non-negative integer";
  return nullptr;
}

// Parses a finite double or throws ParseError at `where` naming `what` and the offending token.
inline double to_finite_double(std::string_view token, const TextLocation& where, std::string_view what) {
  double v = 0;
  if (const char* why = parse_finite_double(token, v))
    throw ParseError(where.file ? *where.file : std::string(), where.line, where.column,
                     std::string(why) + " for " + std::string(what) + ", got '" + std::string(token.substr(0, 40)) + "'");
  return v;
}

// Fills out[0..n) from the whitespace-separated numbers of `text`; throws ParseError at `where`
// unless there are exactly n finite numbers.
inline void to_finite_doubles(std::string_view text, double* out, std::size_t n, const TextLocation& where,
                              std::string_view what) {
  std::size_t pos = 0;
  const std::string file = where.file ? *where.file : std::string();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view tok = next_token(text, pos);
    if (tok.empty())
      throw ParseError(file, where.line, where.column,
                       "expected " + std::to_string(n) + " numbers for " + std::string(what) + ", found " +
                           std::to_string(i));
    out[i] = to_finite_double(tok, where, what);
  }
  if (!next_token(text, pos).empty())
    throw ParseError(file, where.line, where.column,
                     "expected " + std::to_string(n) + " numbers for " + std::string(what) + ", found more");
}

// Appends the shortest decimal text of v that reads back to exactly v.
inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// The shortest decimal text of v that reads back to exactly v.
inline std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

// Writes the shortest decimal text of v that reads back to exactly v.
inline void write_number(std::ostream& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, r.ptr - buf);
}

}  // namespace lego
