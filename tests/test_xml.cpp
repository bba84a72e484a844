#define BOOST_TEST_MODULE xml
#include <boost/test/unit_test.hpp>

// io/xml.hpp and core/number.hpp on small inline documents: every construct of the reader, the
// location of every node, and an error (with file, line, column) for each malformation.
#include <string>

#include "lego/core/number.hpp"
#include "lego/io/xml.hpp"

namespace xml = lego::io::xml;

namespace {
// The ParseError `text` raises (fails the test if it parses).
lego::ParseError error_of(const std::string& text) {
  try {
    xml::parse(text, "doc.xml");
  } catch (const lego::ParseError& e) {
    return e;
  }
  BOOST_FAIL("expected a ParseError for: " << text);
  throw;  // unreachable
}
}  // namespace

BOOST_AUTO_TEST_CASE(elements_attributes_and_locations) {
  const xml::Document doc = xml::parse("<a x=\"1\" y='two'>\n  <b/>\n  <c  z = \"3\" >hi</c>\n</a>", "doc.xml");
  const xml::Element& a = doc.root();
  BOOST_TEST(a.name() == "a");
  BOOST_TEST(a.attribute_count() == 2u);
  BOOST_TEST(a.value_or("x", "") == "1");
  BOOST_TEST(a.value_or("y", "") == "two");
  BOOST_TEST(a.value_or("w", "none") == "none");
  BOOST_TEST(a.attribute("y")->value_location.column == 13u);
  const xml::Element* b = a.child("b");
  BOOST_TEST_REQUIRE(b);
  BOOST_TEST(b->location().line == 2u);
  BOOST_TEST(b->location().column == 3u);
  BOOST_TEST(b->parent() == &a);
  const xml::Element* c = a.child("c");
  BOOST_TEST_REQUIRE(c);
  BOOST_TEST(c->text() == "hi");
  BOOST_TEST(c->attribute("z")->name_location.line == 3u);
  BOOST_TEST(c->attribute("z")->name_location.column == 7u);
  int n = 0;
  for (const xml::Element& k : xml::children(a)) n += int(!k.name().empty());
  BOOST_TEST(n == 2);
  BOOST_TEST(doc.file() == "doc.xml");
  BOOST_TEST(c->file() == "doc.xml");
}

BOOST_AUTO_TEST_CASE(prolog_comments_pi_doctype_cdata) {
  const std::string text =
      "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
      "<!DOCTYPE r [ <!ELEMENT r ANY> <!ATTLIST r a CDATA \"x>y\"> ]>\r\n"
      "<!-- a comment with <tags> and -- inside -->\r\n"
      "<?pi some data?>\r\n"
      "<r><![CDATA[<not> &amp; markup]]><!-- c --><?p?>tail</r>\r\n"
      "<!-- trailing comment -->\r\n";
  const xml::Document doc = xml::parse(text, "p.xml");
  BOOST_TEST(doc.root().name() == "r");
  BOOST_TEST(doc.root().location().line == 5u);  // CRLF counts once
  BOOST_TEST(doc.root().text() == "<not> &amp; markuptail");
}

BOOST_AUTO_TEST_CASE(entities_and_character_references) {
  const xml::Document doc =
      xml::parse("<r v=\"&lt;&gt;&amp;&apos;&quot;\" n=\"&#65;&#x42;&#x20AC;&#x1F600;\">a &amp; b</r>");
  BOOST_TEST(doc.root().value_or("v", "") == "<>&'\"");
  BOOST_TEST(doc.root().value_or("n", "") == "AB\xE2\x82\xAC\xF0\x9F\x98\x80");  // UTF-8 of € and 😀
  BOOST_TEST(doc.root().text() == "a & b");
}

BOOST_AUTO_TEST_CASE(document_moves_keep_views_valid) {
  xml::Document a = xml::parse("<r k=\"v&amp;w\"><c/></r>");
  const xml::Document b = std::move(a);
  BOOST_TEST(b.root().value_or("k", "") == "v&w");
  BOOST_TEST(b.root().child("c")->parent() == &b.root());
}

BOOST_AUTO_TEST_CASE(errors_carry_file_line_column) {
  struct Case {
    std::string text;
    std::size_t line, column;
    std::string says;
  };
  const Case cases[] = {
      {"<a>\n<b>\n</a>", 3, 3, "expected </b>"},
      {"<a>\n  <b>", 2, 6, "unexpected end of input"},
      {"<a x=\"1>", 1, 9, "closing \""},
      {"<a x=1/>", 1, 6, "quoted value"},
      {"<a>&bogus;</a>", 1, 4, "unknown entity"},
      {"<a>&#xD800;</a>", 1, 4, "not a valid XML character"},
      {"<a>\n &#12x;</a>", 2, 2, "character reference"},
      {"<a x='1' x='2'/>", 1, 10, "duplicate attribute"},
      {"<a/><b/>", 1, 5, "end of input after the root"},
      {"", 1, 1, "expected a root element"},
      {"text", 1, 1, "expected '<'"},
      {"<a x='<'/>", 1, 7, "'<' is not allowed"},
      {"<a><!-- never closed </a>", 1, 26, "'-->'"},
      {"<1a/>", 1, 2, "element name"},
      {"<a b></a>", 1, 5, "expected '='"},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.text) {
      const lego::ParseError e = error_of(c.text);
      BOOST_TEST(e.file() == "doc.xml");
      BOOST_TEST(e.line() == c.line);
      BOOST_TEST(e.column() == c.column);
      BOOST_TEST(e.message().find(c.says) != std::string::npos, e.message());
    }
  }
}

BOOST_AUTO_TEST_CASE(nesting_depth_is_bounded) {
  std::string ok, deep;
  for (std::size_t i = 0; i < xml::max_depth; ++i) ok += "<a>";
  for (std::size_t i = 0; i < xml::max_depth; ++i) ok += "</a>";
  BOOST_TEST(xml::parse(ok).element_count() == xml::max_depth);
  for (std::size_t i = 0; i <= xml::max_depth; ++i) deep += "<a>";
  const lego::ParseError e = error_of(deep);
  BOOST_TEST(e.message().find("nested deeper") != std::string::npos);
  BOOST_TEST(e.line() == 1u);
}

BOOST_AUTO_TEST_CASE(numbers_are_finite_and_exact) {
  const xml::Document doc = xml::parse("<r v=\" 1 -2.5e-3\t+7 \" bad=\"1 nan 2\" inf=\"inf\" c=\"1,2\"/>", "n.xml");
  const xml::Element& r = doc.root();
  double v[3];
  r.numbers(*r.attribute("v"), v, 3);
  BOOST_TEST(v[0] == 1.0);
  BOOST_TEST(v[1] == -2.5e-3);
  BOOST_TEST(v[2] == 7.0);
  BOOST_CHECK_THROW(r.numbers(*r.attribute("v"), v, 2), lego::ParseError);  // one too many
  BOOST_CHECK_THROW(r.numbers(*r.attribute("bad"), v, 3), lego::ParseError);
  BOOST_CHECK_THROW(r.number(*r.attribute("inf")), lego::ParseError);
  BOOST_CHECK_THROW(r.number(*r.attribute("c")), lego::ParseError);
  try {
    r.numbers(*r.attribute("bad"), v, 3);
  } catch (const lego::ParseError& e) {
    BOOST_TEST(e.file() == "n.xml");
    BOOST_TEST(e.line() == 1u);
    BOOST_TEST(e.message().find("finite") != std::string::npos);
  }
  double x = 0;
  BOOST_TEST(lego::parse_finite_double("0.1", x) == nullptr);
  BOOST_TEST(x == 0.1);  // correctly rounded, whatever the locale
  BOOST_TEST(lego::parse_finite_double("1e999", x) != nullptr);
  BOOST_TEST(lego::parse_finite_double("+-1", x) != nullptr);
  long long n = 0;
  BOOST_TEST(lego::parse_count("42", n) == nullptr);
  BOOST_TEST(n == 42);
  BOOST_TEST(lego::parse_count("-3", n) != nullptr);
}

BOOST_AUTO_TEST_CASE(many_attributes_stay_linear_and_duplicates_are_found) {
  std::string text = "<r";
  for (int i = 0; i < 50000; ++i) text += " a" + std::to_string(i) + "='" + std::to_string(i) + "'";
  const xml::Document doc = xml::parse(text + "/>");
  BOOST_TEST(doc.root().attribute_count() == 50000u);
  BOOST_TEST(doc.root().value_or("a49999", "") == "49999");
  const lego::ParseError e = error_of(text + " a123='again'/>");
  BOOST_TEST(e.message().find("duplicate attribute 'a123'") != std::string::npos);
  const lego::ParseError e2 = error_of("<r a0='' a1='' a2='' a3='' a4='' a5='' a6='' a7='' a8='' a9='' a10='' a11='' "
                                       "a12='' a13='' a14='' a15='' a16='' a3=''/>");
  BOOST_TEST(e2.message().find("duplicate attribute 'a3'") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(many_entities_and_text_pieces_stay_linear) {
  // Quadratic decoding would take minutes here; linear decoding takes milliseconds.
  std::string amps, pieces;
  for (int i = 0; i < 200000; ++i) amps += "&amp;";
  for (int i = 0; i < 100000; ++i) pieces += "x<!---->";
  const xml::Document a = xml::parse("<r v='" + amps + "'>" + pieces + "</r>");
  BOOST_TEST(a.root().value_or("v", "").size() == 200000u);
  BOOST_TEST(a.root().text().size() == 100000u);
  // The location of a bad reference after many good ones is still exact.
  const lego::ParseError e = error_of("<r v='&amp;&amp;\n&amp;&bad;'/>");
  BOOST_TEST(e.line() == 2u);
  BOOST_TEST(e.column() == 6u);
}
