#pragma once
// The body shared by the MJCF and URDF libFuzzer targets: parse from memory with `parse`, then
// check the Robot's invariants and run forward kinematics at its reference configuration.
// Only lego::Error may escape the reader; anything else (crash, sanitizer report, abort) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lego/io/robot.hpp"
#include "lego/kinematics/fk.hpp"

template <class Parse>
int fuzz_robot_reader(const std::uint8_t* data, std::size_t size, Parse&& parse) {
  try {
    const lego::io::Robot robot = parse(std::string_view(reinterpret_cast<const char*>(data), size));
    if (robot.sources.size() != std::size_t(robot.model.num_joints())) std::abort();
    if (robot.model.num_frames() != int(robot.bodies.size())) std::abort();
    lego::kinematics::Data d(robot.model);
    lego::kinematics::fk(robot.model, d, robot.model.reference_configuration());
  } catch (const lego::Error&) {
  }
  return 0;
}
