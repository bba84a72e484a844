#pragma once
// load_robot(path): an MJCF or URDF file, told apart by its root element (<mujoco> / <robot>).
#include <string>

#include "lego/io/mjcf.hpp"
#include "lego/io/urdf.hpp"

namespace lego::io {

// Loads the robot at `path`, MJCF if its root element is <mujoco>, URDF if it is <robot>.
// Throws ParseError (naming file, line and column) for anything else or any malformed input.
template <class Scalar = double>
RobotTpl<Scalar> load_robot(const std::string& path) {
  xml::Document doc = xml::load(path);
  const std::string_view root = doc.root().name();
  if (root == "robot") return urdf::detail::read<Scalar>(doc);
  if (root == "mujoco") return load_mjcf<Scalar>(path);  // re-read: includes resolve against the file's directory
  doc.root().fail("expected the root element <mujoco> (MJCF) or <robot> (URDF)");
}

}  // namespace lego::io
