// libFuzzer target: the XML reader on arbitrary bytes, then a walk of whatever it accepted.
// Only lego::Error may escape; a crash, a sanitizer report or another exception is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lego/io/xml.hpp"

namespace {
// Touches every node and attribute (bounded by the reader's own depth limit).
std::size_t walk(const lego::io::xml::Element& e, std::size_t depth) {
  if (depth > lego::io::xml::max_depth) std::abort();
  std::size_t n = e.name().size() + e.text().size();
  for (const auto* a = e.attributes_begin(); a != e.attributes_end(); ++a) {
    if (a->name.empty() || a->value_location.line == 0) std::abort();
    n += a->value.size();
  }
  for (const auto& c : lego::io::xml::children(e)) {
    if (c.parent() != &e) std::abort();
    n += walk(c, depth + 1);
  }
  return n;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto doc = lego::io::xml::parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.xml");
    if (doc.root().name().empty()) std::abort();
    walk(doc.root(), 1);
  } catch (const lego::ParseError& e) {
    if (e.line() == 0) std::abort();  // every in-memory error has a location
  } catch (const lego::Error&) {
  }
  return 0;
}
