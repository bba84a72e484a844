#pragma once
// A small non-validating XML reader: elements, attributes (either quote style), character data,
// CDATA, comments, processing instructions, the XML declaration, a skipped DOCTYPE, the five
// predefined entities and numeric character references (emitted as UTF-8), a UTF-8 BOM, CRLF.
//
// The document keeps its source text; names and entity-free values are views into it. Parsing makes
// one allocation for the element table and one for the attributes (sized from the text), plus one
// per value that holds entity references — never one per character. Whitespace-only character data is
// dropped; an element's text() is the concatenation of its other character data.
// Lines count LF characters (a CRLF counts once); columns are 1-based byte offsets in the line.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "lego/core/error.hpp"
#include "lego/core/number.hpp"

namespace lego::io::xml {

// Deepest element nesting accepted (deeper input is a ParseError, so recursion stays bounded).
inline constexpr std::size_t max_depth = 256;
// Largest input accepted, in bytes (64 MiB).
inline constexpr std::size_t max_input_size = std::size_t(64) << 20;

struct Location {
  std::uint32_t line = 0, column = 0;
};

struct Attribute {
  std::string_view name, value;
  Location name_location, value_location;  // value_location: the first character after the quote
};

class Document;

class Element {
 public:
  std::string_view name() const { return name_; }
  Location location() const { return location_; }
  std::string_view text() const { return text_; }
  const std::string& file() const { return *file_; }
  const Element* parent() const { return parent_; }
  const Element* first_child() const { return first_child_; }
  const Element* next_sibling() const { return next_sibling_; }

  const Attribute* attributes_begin() const { return attributes_; }
  const Attribute* attributes_end() const { return attributes_ + attribute_count_; }
  std::size_t attribute_count() const { return attribute_count_; }
  // The attribute called `name`, or nullptr.
  const Attribute* attribute(std::string_view name) const {
    for (const Attribute* a = attributes_begin(); a != attributes_end(); ++a)
      if (a->name == name) return a;
    return nullptr;
  }
  // The value of attribute `name`, or `fallback` when absent.
  std::string_view value_or(std::string_view name, std::string_view fallback) const {
    const Attribute* a = attribute(name);
    return a ? a->value : fallback;
  }
  // The first child element called `name`, or nullptr.
  const Element* child(std::string_view name) const {
    for (const Element* c = first_child_; c; c = c->next_sibling_)
      if (c->name_ == name) return c;
    return nullptr;
  }

  // Throws ParseError at this element's start tag.
  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError(*file_, location_.line, location_.column, "<" + std::string(name_) + ">: " + message);
  }
  // Throws ParseError at attribute a's value.
  [[noreturn]] void fail(const Attribute& a, const std::string& message) const {
    throw ParseError(*file_, a.value_location.line, a.value_location.column,
                     "<" + std::string(name_) + " " + std::string(a.name) + ">: " + message);
  }
  // Where attribute a's value starts, for the number parsers.
  TextLocation where(const Attribute& a) const { return {file_, a.value_location.line, a.value_location.column}; }

  // Exactly n finite numbers from attribute a (ParseError otherwise).
  void numbers(const Attribute& a, double* out, std::size_t n) const {
    // Fast path without building the error text; the slow path re-parses to say what is wrong.
    std::size_t pos = 0, i = 0;
    for (; i < n; ++i)
      if (parse_finite_double(next_token(a.value, pos), out[i]) != nullptr) break;
    if (i == n && next_token(a.value, pos).empty()) return;
    to_finite_doubles(a.value, out, n, where(a), "'" + std::string(a.name) + "' of <" + std::string(name_) + ">");
  }
  // One finite number from attribute a.
  double number(const Attribute& a) const {
    double v;
    numbers(a, &v, 1);
    return v;
  }
  // Attribute `name` as one finite number, or `fallback` when absent.
  double number_or(std::string_view name, double fallback) const {
    const Attribute* a = attribute(name);
    return a ? number(*a) : fallback;
  }

 private:
  friend class Document;
  friend class Parser;
  std::string_view name_, text_;
  Location location_;
  const std::string* file_ = nullptr;
  std::string* joined_text_ = nullptr;  // owned by the Document when text came in several pieces
  const Attribute* attributes_ = nullptr;
  std::uint32_t attribute_count_ = 0;
  const Element *parent_ = nullptr, *first_child_ = nullptr, *next_sibling_ = nullptr;
};

// Range-for over an element's children: for (const Element& c : children(e)).
class ChildRange {
 public:
  class iterator {
   public:
    explicit iterator(const Element* e) : e_(e) {}
    const Element& operator*() const { return *e_; }
    const Element* operator->() const { return e_; }
    iterator& operator++() {
      e_ = e_->next_sibling();
      return *this;
    }
    bool operator!=(const iterator& o) const { return e_ != o.e_; }
    bool operator==(const iterator& o) const { return e_ == o.e_; }

   private:
    const Element* e_;
  };
  explicit ChildRange(const Element& e) : first_(e.first_child()) {}
  iterator begin() const { return iterator(first_); }
  iterator end() const { return iterator(nullptr); }

 private:
  const Element* first_;
};
inline ChildRange children(const Element& e) { return ChildRange(e); }

// A parsed document. Movable; elements and views stay valid while the document lives.
class Document {
 public:
  const Element& root() const { return elements_[root_]; }
  const std::string& file() const { return *file_; }
  std::size_t element_count() const { return elements_.size(); }

 private:
  friend class Parser;
  std::unique_ptr<std::string> file_ = std::make_unique<std::string>();
  std::unique_ptr<std::string> source_;  // heap-held, so views survive moving the Document
  std::vector<Element> elements_;
  std::vector<Attribute> attributes_;
  std::vector<std::unique_ptr<std::string>> decoded_;  // storage of values that had entities
  std::size_t root_ = 0;
};

class Parser {
 public:
  // Parses `text`, which the Document keeps; `file` names it in errors.
  static Document parse(std::string text, const std::string& file) {
    Document doc;
    *doc.file_ = file;
    if (text.size() > max_input_size)
      throw ParseError(file, 1, 1, "input larger than the " + std::to_string(max_input_size >> 20) + " MiB limit");
    doc.source_ = std::make_unique<std::string>(std::move(text));
    const std::string_view source = *doc.source_;
    // One allocation per table: every element needs a '<' and every attribute a '=', so these
    // counts bound the sizes (reallocation of large tables dominated the parse time otherwise).
    // The tables therefore never reallocate while parsing, and elements can point at each other.
    std::size_t lt = 0, eq = 0;
    for (char c : source) {
      lt += c == '<';
      eq += c == '=';
    }
    doc.elements_.reserve(lt);
    doc.attributes_.reserve(eq);
    Parser p(doc, source.data(), source.data() + source.size());
    p.document();
    return doc;
  }

 private:
  Parser(Document& doc, const char* first, const char* last)
      : doc_(doc), p_(first), end_(last), line_start_(first) {}

  // ---- positions and errors ----
  Location here() const { return {line_, std::uint32_t(p_ - line_start_ + 1)}; }
  [[noreturn]] void fail(const std::string& message) const { fail_at(here(), message); }
  [[noreturn]] void fail_at(Location at, const std::string& message) const {
    throw ParseError(*doc_.file_, at.line, at.column, message);
  }
  // Moves p_ to q, counting the line feeds passed.
  void advance_to(const char* q) {
    for (const char* s = p_; s < q;) {
      const void* nl = std::memchr(s, '\n', std::size_t(q - s));
      if (!nl) break;
      s = static_cast<const char*>(nl) + 1;
      ++line_;
      line_start_ = s;
    }
    p_ = q;
  }
  bool at_end() const { return p_ >= end_; }
  bool starts_with(std::string_view s) const {
    return std::size_t(end_ - p_) >= s.size() && std::memcmp(p_, s.data(), s.size()) == 0;
  }
  void skip_space() {
    while (p_ < end_ && is_space(*p_)) {
      if (*p_ == '\n') {
        ++line_;
        line_start_ = p_ + 1;
      }
      ++p_;
    }
  }
  // Advances past the next occurrence of `terminator` or fails naming what was being read.
  void skip_past(std::string_view terminator, const char* construct, Location opened) {
    const std::string_view rest(p_, std::size_t(end_ - p_));
    const std::size_t at = rest.find(terminator);
    if (at == std::string_view::npos)
      fail_at(eof_location(), std::string("unexpected end of input: expected '") + std::string(terminator) +
                                  "' closing the " + construct + " opened at line " + std::to_string(opened.line));
    advance_to(p_ + at + terminator.size());
  }
  Location eof_location() {
    const char* save = p_;
    const std::uint32_t l = line_;
    const char* ls = line_start_;
    advance_to(end_);
    const Location at = here();
    p_ = save;
    line_ = l;
    line_start_ = ls;
    return at;
  }

  static bool name_start(unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || c >= 0x80;
  }
  static bool name_char(unsigned char c) { return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }
  std::string_view name(const char* what) {
    if (at_end() || !name_start(static_cast<unsigned char>(*p_)))
      fail(std::string("expected ") + what + (at_end() ? ", found end of input" : ", found '" + std::string(1, *p_) + "'"));
    const char* s = p_;
    while (p_ < end_ && name_char(static_cast<unsigned char>(*p_))) ++p_;
    return {s, std::size_t(p_ - s)};
  }

  // ---- markup other than elements ----
  // Comment, PI, DOCTYPE or CDATA at p_ (which is at '<'); returns false if it is none of them.
  bool misc(bool inside_element, Element* owner) {
    const Location at = here();
    if (starts_with("<!--")) {
      advance_to(p_ + 4);
      skip_past("-->", "comment", at);
      return true;
    }
    if (starts_with("<?")) {
      advance_to(p_ + 2);
      name("a processing-instruction target");
      skip_past("?>", "processing instruction", at);
      return true;
    }
    if (starts_with("<![CDATA[")) {
      if (!inside_element) fail("CDATA section outside the root element");
      advance_to(p_ + 9);
      const char* s = p_;
      skip_past("]]>", "CDATA section", at);
      append_text(owner, std::string_view(s, std::size_t(p_ - 3 - s)), false);
      return true;
    }
    if (starts_with("<!DOCTYPE")) {
      if (inside_element || seen_root_) fail("DOCTYPE is only allowed before the root element");
      advance_to(p_ + 9);
      // Skip to the closing '>', stepping over an internal subset [...] and quoted strings.
      int bracket = 0;
      while (true) {
        if (at_end()) fail_at(eof_location(), "unexpected end of input: expected '>' closing the DOCTYPE opened at line " +
                                                  std::to_string(at.line));
        const char c = *p_;
        if (c == '"' || c == '\'') {
          const char* q = static_cast<const char*>(std::memchr(p_ + 1, c, std::size_t(end_ - p_ - 1)));
          if (!q) fail_at(eof_location(), "unexpected end of input: unterminated string in DOCTYPE");
          advance_to(q + 1);
          continue;
        }
        if (c == '[') ++bracket;
        if (c == ']') --bracket;
        if (c == '>' && bracket <= 0) {
          ++p_;
          break;
        }
        advance_to(p_ + 1);
      }
      return true;
    }
    if (starts_with("<!")) fail("expected a comment '<!--', CDATA '<![CDATA[' or DOCTYPE after '<!'");
    return false;
  }

  // ---- entities ----
  static void put_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }
  // Decodes the entity reference at s (pointing at '&') into out; returns the position after ';'.
  const char* entity(const char* s, const char* last, std::string& out, Location at) const {
    const char* semi = static_cast<const char*>(std::memchr(s, ';', std::size_t(last - s)));
    if (!semi || semi - s > 12)
      fail_at(at, "expected an entity reference '&name;' or '&#N;' after '&' (write '&amp;' for a literal '&')");
    const std::string_view ref(s + 1, std::size_t(semi - s - 1));
    if (ref == "lt") out += '<';
    else if (ref == "gt") out += '>';
    else if (ref == "amp") out += '&';
    else if (ref == "apos") out += '\'';
    else if (ref == "quot") out += '"';
    else if (!ref.empty() && ref[0] == '#') {
      const bool hex = ref.size() > 1 && ref[1] == 'x';
      const std::string_view digits = ref.substr(hex ? 2 : 1);
      std::uint32_t cp = 0;
      const auto [e, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
      if (digits.empty() || ec != std::errc() || e != digits.data() + digits.size())
        fail_at(at, "expected a character reference '&#N;' or '&#xH;', got '&" + std::string(ref) + ";'");
      if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        fail_at(at, "character reference '&" + std::string(ref) + ";' is not a valid XML character");
      put_utf8(out, cp);
    } else {
      fail_at(at, "unknown entity '&" + std::string(ref) +
                      ";' (expected one of &lt; &gt; &amp; &apos; &quot; or a character reference)");
    }
    return semi + 1;
  }
  // `raw` with its references decoded; a view of raw itself when it has none.
  std::string_view decode(std::string_view raw, Location at) {
    const void* amp = std::memchr(raw.data(), '&', raw.size());
    if (!amp) return raw;
    auto storage = std::make_unique<std::string>();
    std::string& out = *storage;
    out.reserve(raw.size());
    const char* s = raw.data();
    const char* last = raw.data() + raw.size();
    // The location of each reference, kept up to date incrementally (linear in the value's length).
    Location ref_at = at;
    const char* counted = raw.data();
    while (s < last) {
      const char* a = static_cast<const char*>(std::memchr(s, '&', std::size_t(last - s)));
      if (!a) {
        out.append(s, std::size_t(last - s));
        break;
      }
      out.append(s, std::size_t(a - s));
      for (; counted < a; ++counted) {
        if (*counted == '\n') {
          ++ref_at.line;
          ref_at.column = 1;
        } else {
          ++ref_at.column;
        }
      }
      s = entity(a, last, out, ref_at);
    }
    doc_.decoded_.push_back(std::move(storage));
    return *doc_.decoded_.back();
  }
  void append_text(Element* owner, std::string_view piece, bool may_have_entities, Location at = {}) {
    if (!owner) return;
    bool blank = true;
    for (char c : piece)
      if (!is_space(c)) {
        blank = false;
        break;
      }
    if (blank) return;
    const std::string_view decoded = may_have_entities ? decode(piece, at) : piece;
    if (owner->text_.empty()) {
      owner->text_ = decoded;
      return;
    }
    // Several pieces: append into one string the element owns (amortised linear, not quadratic).
    if (!owner->joined_text_) {
      doc_.decoded_.push_back(std::make_unique<std::string>(owner->text_));
      owner->joined_text_ = doc_.decoded_.back().get();
    }
    owner->joined_text_->append(decoded.data(), decoded.size());
    owner->text_ = *owner->joined_text_;
  }

  // ---- elements ----
  void document() {
    if (starts_with("\xEF\xBB\xBF")) p_ += 3;
    if (starts_with("<?xml") && p_ + 5 < end_ && is_space(p_[5])) {
      const Location at = here();
      advance_to(p_ + 5);
      skip_past("?>", "XML declaration", at);
    }
    while (true) {
      skip_space();
      if (at_end()) break;
      if (*p_ != '<') fail("expected '<' (only markup is allowed outside the root element)");
      if (misc(false, nullptr)) continue;
      if (seen_root_) fail("expected end of input after the root element, found another element");
      seen_root_ = true;
      doc_.root_ = doc_.elements_.size();
      element(-1, 1);
    }
    if (!seen_root_) fail("expected a root element, found end of input");
  }

  // Parses the element at p_ ('<' of its start tag); returns its index.
  std::int64_t element(std::int64_t parent, std::size_t depth) {
    const Location at = here();
    if (depth > max_depth) fail("elements nested deeper than " + std::to_string(max_depth) + " levels");
    ++p_;  // '<'
    if (doc_.elements_.size() == doc_.elements_.capacity()) fail("internal error: element table full");
    const std::int64_t index = std::int64_t(doc_.elements_.size());
    doc_.elements_.emplace_back();
    {
      Element& e = doc_.elements_.back();
      e.location_ = at;
      e.parent_ = parent >= 0 ? &doc_.elements_[parent] : nullptr;
      e.file_ = doc_.file_.get();
    }
    const std::string_view tag = name("an element name after '<'");
    doc_.elements_[index].name_ = tag;
    const std::int64_t first = std::int64_t(doc_.attributes_.size());
    doc_.elements_[index].attributes_ = doc_.attributes_.data() + first;
    // Attributes.
    std::uint32_t count = 0;
    while (true) {
      const char* before = p_;
      skip_space();
      if (at_end()) fail("unexpected end of input in the start tag of <" + std::string(tag) + ">: expected '>' or '/>'");
      if (*p_ == '>' || *p_ == '/') break;
      if (before == p_) fail("expected whitespace, '>' or '/>' after <" + std::string(tag) + " ...");
      Attribute a;
      a.name_location = here();
      a.name = name("an attribute name");
      skip_space();
      if (at_end()) fail("unexpected end of input in the start tag of <" + std::string(tag) + ">: expected '='");
      if (*p_ != '=') fail("expected '=' after attribute name '" + std::string(a.name) + "'");
      ++p_;
      skip_space();
      if (at_end()) fail("unexpected end of input in the start tag of <" + std::string(tag) + ">: expected a value");
      if (*p_ != '"' && *p_ != '\'')
        fail("expected a quoted value (\" or ') for attribute '" + std::string(a.name) + "'");
      const char quote = *p_++;
      a.value_location = here();
      const char* close = static_cast<const char*>(std::memchr(p_, quote, std::size_t(end_ - p_)));
      if (!close)
        fail_at(eof_location(), "unexpected end of input: expected the closing " + std::string(1, quote) +
                                    " of attribute '" + std::string(a.name) + "' opened at line " +
                                    std::to_string(a.value_location.line));
      const std::string_view raw(p_, std::size_t(close - p_));
      if (const void* lt = std::memchr(raw.data(), '<', raw.size())) {
        advance_to(static_cast<const char*>(lt));
        fail("'<' is not allowed in an attribute value (expected the closing quote of '" + std::string(a.name) + "')");
      }
      a.value = decode(raw, a.value_location);
      advance_to(close + 1);
      // Duplicate check: a scan for the usual few attributes, a hash set beyond (no quadratic blow-up).
      bool duplicate = false;
      if (count < 16) {
        for (std::int64_t k = first; k < std::int64_t(doc_.attributes_.size()); ++k)
          duplicate |= doc_.attributes_[k].name == a.name;
      } else {
        if (count == 16) {
          seen_.clear();
          for (std::int64_t k = first; k < std::int64_t(doc_.attributes_.size()); ++k) seen_.insert(doc_.attributes_[k].name);
        }
        duplicate = !seen_.insert(a.name).second;
      }
      if (duplicate) fail_at(a.name_location, "duplicate attribute '" + std::string(a.name) + "'");
      if (doc_.attributes_.size() == doc_.attributes_.capacity()) fail("internal error: attribute table full");
      doc_.attributes_.push_back(a);
      ++count;
    }
    doc_.elements_[index].attribute_count_ = count;
    if (*p_ == '/') {
      ++p_;
      if (at_end() || *p_ != '>') fail("expected '>' after '/' in <" + std::string(tag) + " .../>");
      ++p_;
      return index;
    }
    ++p_;  // '>'
    // Content.
    std::int64_t last_child = -1;
    while (true) {
      const char* lt = static_cast<const char*>(std::memchr(p_, '<', std::size_t(end_ - p_)));
      if (!lt)
        fail_at(eof_location(), "unexpected end of input: expected </" + std::string(tag) + "> closing <" +
                                    std::string(tag) + "> opened at line " + std::to_string(at.line));
      if (lt > p_) {
        const Location text_at = here();
        const std::string_view piece(p_, std::size_t(lt - p_));
        advance_to(lt);
        append_text(&doc_.elements_[index], piece, true, text_at);
      }
      if (starts_with("</")) {
        p_ += 2;
        const Location close_at = here();
        const std::string_view closing = at_end() || !name_start(static_cast<unsigned char>(*p_))
                                             ? std::string_view()
                                             : name("an element name after '</'");
        if (closing != tag)
          fail_at(close_at, "expected </" + std::string(tag) + "> closing <" + std::string(tag) + "> opened at line " +
                                std::to_string(at.line) + ", found </" + std::string(closing) + ">");
        skip_space();
        if (at_end() || *p_ != '>') fail("expected '>' to end </" + std::string(tag) + ">");
        ++p_;
        return index;
      }
      if (misc(true, &doc_.elements_[index])) continue;
      const std::int64_t child = element(index, depth + 1);
      if (last_child < 0) doc_.elements_[index].first_child_ = &doc_.elements_[child];
      else doc_.elements_[last_child].next_sibling_ = &doc_.elements_[child];
      last_child = child;
    }
  }

  Document& doc_;
  const char* p_;
  const char* end_;
  const char* line_start_;
  std::uint32_t line_ = 1;
  bool seen_root_ = false;
  std::unordered_set<std::string_view> seen_;  // attribute names of a start tag with many attributes
};

// Parses an XML document held in memory (copied); `file` names it in errors.
inline Document parse(std::string_view text, const std::string& file = "<memory>") {
  return Parser::parse(std::string(text), file);
}

// Reads the whole file at `path` (ParseError at line 0 if it cannot be read, or is too large).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, "cannot open file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ParseError(path, 0, 0, "cannot read file");
  if (std::size_t(size) > max_input_size)
    throw ParseError(path, 1, 1, "file larger than the " + std::to_string(max_input_size >> 20) + " MiB limit");
  std::string text(std::size_t(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) throw ParseError(path, 0, 0, "cannot read file");
  return text;
}

// Parses the XML file at `path`.
inline Document load(const std::string& path) { return Parser::parse(read_file(path), path); }

}  // namespace lego::io::xml
