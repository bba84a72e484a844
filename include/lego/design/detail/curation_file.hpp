#pragma once
// The curation file format (data/curation/<id>.xml, described in docs/design.md): parse_curation,
// load_curation and write_curation, part of design/curation.hpp and design/auto_curate.hpp.
// Every function is a template (on nothing: `template <class = void>`) only so that including the
// header compiles none of them, nor what they call, until one is called.
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "lego/design/detail/curated_robot.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/io/xml.hpp"
#include "lego/plot/svg.hpp"  // plot::escape: text and double-quoted attribute values

namespace lego::design {

namespace detail {
template <class = void>
std::vector<std::string> joint_names(const io::xml::Element& group) {
  std::vector<std::string> names;
  for (const io::xml::Element& j : io::xml::children(group)) {
    if (j.name() != "joint") j.fail("expected <joint name=\"...\"/> inside <group>");
    const io::xml::Attribute* a = j.attribute("name");
    if (!a || a->value.empty()) j.fail("expected a non-empty 'name' attribute");
    names.emplace_back(a->value);
  }
  return names;
}

template <class = void>
std::string required(const io::xml::Element& e, std::string_view attribute) {
  const io::xml::Attribute* a = e.attribute(attribute);
  if (!a) e.fail("expected attribute '" + std::string(attribute) + "'");
  return std::string(a->value);
}

template <class = void>
Group group_of(const io::xml::Element& e, bool arm) {
  const io::xml::Attribute* a = e.attribute("name");
  if (!a) e.fail("expected attribute 'name'");
  Group g;
  try {
    g = group_from_name(a->value);
  } catch (const InvalidArgument& error) {
    e.fail(*a, error.what());
  }
  if (is_arm_group(g) != arm)
    e.fail(*a, arm ? "expected an arm group (girdle .. wrist) inside <arm>" : "expected torso or neck outside <arm>");
  return g;
}

template <class = void>
void write_group(std::ostream& out, const char* indent, Group g, const std::vector<std::string>& names) {
  out << indent << "<group name=\"" << group_name(g) << "\"";
  if (names.empty()) {
    out << "/>\n";
    return;
  }
  out << ">";
  for (const std::string& n : names) out << "<joint name=\"" << plot::escape(n) << "\"/>";
  out << "</group>\n";
}
}  // namespace detail

// Parses a curation document (root <curation>); ParseError names file, line and column.
template <class = void>
Curation parse_curation(const io::xml::Document& doc) {
  const io::xml::Element& root = doc.root();
  if (root.name() != "curation") root.fail("expected the root element <curation>");
  Curation c;
  c.robot = detail::required(root, "robot");
  c.file = detail::required(root, "file");
  c.base = detail::required(root, "base");
  if (const io::xml::Attribute* a = root.attribute("rotation")) root.numbers(*a, c.rotation_rpy.data(), 3);
  bool seen_arm[2] = {false, false};
  for (const io::xml::Element& e : io::xml::children(root)) {
    if (e.name() == "group") {
      const Group g = detail::group_of(e, false);
      c.group(g, Side::right) = detail::joint_names(e);
    } else if (e.name() == "arm") {
      const std::string side = detail::required(e, "side");
      if (side != "left" && side != "right") e.fail(*e.attribute("side"), "expected side=\"left\" or side=\"right\"");
      const Side s = side == "left" ? Side::left : Side::right;
      if (seen_arm[int(s)]) e.fail("the " + side + " arm is curated twice");
      seen_arm[int(s)] = true;
      c.arms[int(s)].hand = detail::required(e, "hand");
      if (const io::xml::Attribute* p = e.attribute("hand_point")) e.numbers(*p, c.arms[int(s)].hand_point.data(), 3);
      for (const io::xml::Element& g : io::xml::children(e)) {
        if (g.name() != "group") g.fail("expected <group> inside <arm>");
        c.arms[int(s)].group(detail::group_of(g, true)) = detail::joint_names(g);
      }
    } else if (e.name() == "pose") {
      const io::xml::Attribute* q = e.attribute("q");
      if (!q) e.fail("expected attribute 'q'");
      c.pose.emplace_back(detail::required(e, "joint"), e.number(*q));
    } else if (e.name() == "note") {
      c.note = std::string(e.text());
    } else {
      e.fail("expected <group>, <arm>, <pose> or <note>");
    }
  }
  if (!seen_arm[0] || !seen_arm[1]) root.fail("expected an <arm side=\"left\"> and an <arm side=\"right\">");
  return c;
}

// Reads data/curation/<id>.xml-style files.
template <class = void>
Curation load_curation(const std::string& path) { return parse_curation(io::xml::load(path)); }

// The curation as XML, readable back by parse_curation (values with 17 significant digits).
template <class = void>
std::string write_curation(const Curation& c) {
  std::ostringstream out;
  out.precision(17);
  out << "<curation robot=\"" << plot::escape(c.robot) << "\" file=\"" << plot::escape(c.file) << "\" base=\""
      << plot::escape(c.base) << "\"";
  if (!c.rotation_rpy.isZero()) out << " rotation=\"" << c.rotation_rpy.x() << " " << c.rotation_rpy.y() << " " << c.rotation_rpy.z() << "\"";
  out << ">\n";
  if (!c.note.empty()) out << "  <note>" << plot::escape(c.note) << "</note>\n";
  detail::write_group(out, "  ", Group::torso, c.torso);
  detail::write_group(out, "  ", Group::neck, c.neck);
  for (Side s : {Side::right, Side::left}) {
    const ArmCuration& arm = c.arms[int(s)];
    out << "  <arm side=\"" << (s == Side::left ? "left" : "right") << "\" hand=\"" << plot::escape(arm.hand) << "\"";
    if (!arm.hand_point.isZero())
      out << " hand_point=\"" << arm.hand_point.x() << " " << arm.hand_point.y() << " " << arm.hand_point.z() << "\"";
    out << ">\n";
    for (int k = int(Group::girdle); k <= int(Group::wrist); ++k)
      detail::write_group(out, "    ", Group(k), c.arms[int(s)].group(Group(k)));
    out << "  </arm>\n";
  }
  for (const auto& [joint, q] : c.pose) out << "  <pose joint=\"" << plot::escape(joint) << "\" q=\"" << q << "\"/>\n";
  out << "</curation>\n";
  return out.str();
}

}  // namespace lego::design
