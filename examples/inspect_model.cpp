// inspect_model FILE [--csv]: every joint of an MJCF or URDF robot as the file declares it (a ball or
// a free joint is one row, as in MuJoCo's joint table), at its reference configuration: world axis and
// anchor, limits; as a table or as CSV with the header of docs/formats.md. An unlimited joint prints
// the range its file writes (0 0 when none), as MuJoCo's tables do.
#include <cstdio>
#include <string>
#include <vector>

#include "cli.hpp"
#include "lego/io/load_robot.hpp"

int main(int argc, char** argv) {
  std::string file;
  bool csv = false;
  lego_examples::cli::Parser p("inspect_model",
                               "Prints every joint of an MJCF or URDF robot as the file declares it, at its reference\n"
                               "configuration: world axis, anchor and limits (docs/formats.md).");
  p.positional("FILE", file, "the robot file (MJCF or URDF)").required();
  p.flag("--csv", csv, "CSV with the header of docs/formats.md instead of a table");
  p.parse(argc, argv);
  try {
    const lego::io::Robot robot = lego::io::load_robot(file);
    for (const std::string& w : robot.warnings) std::fprintf(stderr, "inspect_model: warning: %s\n", w.c_str());
    const std::vector<lego::io::DeclaredJoint> joints = robot.declared_joints();
    if (csv) std::printf("joint,type,body,axis_x,axis_y,axis_z,anchor_x,anchor_y,anchor_z,limited,lower,upper\n");
    else
      std::printf("# %s: %zu joints (%d model joints), %zu bodies, %s base\n", robot.name.c_str(), joints.size(),
                  robot.model.num_joints(), robot.bodies.size(), robot.floating_base ? "floating" : "fixed");
    const char* fmt = csv ? "%s,%s,%s,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%d,%.12g,%.12g\n"
                          : "%-28s %-5s %-28s % .6f % .6f % .6f  % .6f % .6f % .6f  %d % .6f % .6f\n";
    for (const lego::io::DeclaredJoint& J : joints)
      std::printf(fmt, J.name.c_str(), lego::io::declared_type_name(J.type), robot.bodies[std::size_t(J.body)].name.c_str(),
                  J.axis.x(), J.axis.y(), J.axis.z(), J.anchor.x(), J.anchor.y(), J.anchor.z(), int(J.limited), J.lower, J.upper);
  } catch (const lego::Error& e) {
    std::fprintf(stderr, "inspect_model: %s\n", e.what());
    return 1;
  }
  return 0;
}
