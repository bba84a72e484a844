#define BOOST_TEST_MODULE plot
// plot/: escaping, tick steps, the palette, viridis against matplotlib's own anchor colours, and label
// placement that avoids what is already drawn.
#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

#include "lego/io/xml.hpp"
#include "lego/plot/labels.hpp"
#include "lego/plot/svg.hpp"

namespace plot = lego::plot;

BOOST_AUTO_TEST_CASE(text_is_escaped_and_well_formed) {
  BOOST_TEST(plot::escape("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
  const std::string svg = plot::begin_svg(100, 50) + plot::text(1, 2, "x < y & z", 11, "middle") +
                          plot::line(0, 0, 1.25, 2, "stroke=\"black\"") + plot::frame(0, 0, 10, 10) + "</svg>\n";
  const auto doc = lego::io::xml::parse(svg, "t.svg");  // throws unless well-formed
  BOOST_TEST(std::string(doc.root().name()) == "svg");
  BOOST_TEST(svg.find("x2=\"1.2\"") != std::string::npos);  // "%.1f" rounds half to even on binary 1.25
  BOOST_TEST(plot::format("%.3g", 1234.5) == "1.23e+03");
}

BOOST_AUTO_TEST_CASE(tick_steps_are_one_two_five) {
  BOOST_TEST(plot::tick_step(10) == 2.0);
  BOOST_TEST(plot::tick_step(1) == 0.2);
  BOOST_TEST(plot::tick_step(30, 6) == 5.0);
  BOOST_TEST(plot::tick_step(700) == 200.0);
  BOOST_TEST(plot::tick_step(0.06, 6) == 0.01, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(palette_and_viridis) {
  BOOST_TEST(std::string(plot::palette(0)) == "#1f77b4");
  BOOST_TEST(std::string(plot::palette(8)) == "#1f77b4");
  BOOST_TEST(std::string(plot::palette(-1)) == "#17becf");
  // matplotlib's viridis ends, #440154 and #fde725; halfway between the first two anchors (68, 1, 84)
  // and (72, 40, 120), the mean (70, 20.5 → 21, 102).
  BOOST_TEST(plot::viridis(0) == "#440154");
  BOOST_TEST(plot::viridis(1) == "#fde725");
  BOOST_TEST(plot::viridis(1.0 / 16) == "#461566");
  BOOST_TEST(plot::viridis(2) == "#fde725");   // clamped
  BOOST_TEST(plot::viridis(0, 1) == "#ffffff");  // fully pale
}

BOOST_AUTO_TEST_CASE(labels_avoid_what_is_taken) {
  const plot::Box area{0, 0, 200, 200};
  std::vector<plot::Box> taken;
  const plot::LabelPlacement first = plot::place_label(100, 100, 30, taken, area);
  BOOST_TEST(std::string(first.anchor) == "start");  // nothing in the way: right of the point
  BOOST_TEST(taken.size() == 1u);
  // The same point again: the right side is taken, so the label goes left.
  const plot::LabelPlacement second = plot::place_label(100, 100, 30, taken, area);
  BOOST_TEST(second.box.overlap(first.box) == 0.0);
  BOOST_TEST(std::string(second.anchor) == "end");
  // At the right edge of the plot the label stays inside.
  const plot::LabelPlacement edge = plot::place_label(195, 100, 30, taken, area);
  BOOST_TEST(edge.box.x1 <= 200.0);
}
