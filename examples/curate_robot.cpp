// curate_robot FILE [--curation CUR.xml] [--write OUT.xml] [--id ID] [--rotation "R P Y"]
// Loads a robot file, takes the given curation (else the automatic one), solves the A-pose
// (design/apose.hpp), and prints the groups, the pose, the joints-of-interest positions and the
// rule's residuals; --write stores the curation with the solved pose (how data/curation/ is made:
// propose automatically, correct by hand, re-solve).
#include <cmath>
#include <cstdio>
#include <string>

#include "cli.hpp"
#include "lego/core/number.hpp"
#include "lego/design/auto_curate.hpp"
#include "lego/io/load_robot.hpp"

namespace {

double deg(double rad) { return rad * 180.0 / lego::ScalarTraits<double>::pi(); }

std::string basename_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string folder_name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return "robot";
  const std::string dir = path.substr(0, slash);
  return basename_of(dir);
}

void print_groups(const lego::design::Curation& c) {
  using namespace lego::design;
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
    return s.empty() ? std::string("-") : s;
  };
  std::printf("base      %s\n", c.base.c_str());
  std::printf("torso     %s\n", list(c.torso).c_str());
  std::printf("neck      %s\n", list(c.neck).c_str());
  for (Side s : {Side::left, Side::right}) {
    std::printf("%s arm    hand %s\n", s == Side::left ? "left " : "right", c.arms[int(s)].hand.c_str());
    for (int g = int(Group::girdle); g <= int(Group::wrist); ++g)
      std::printf("  %-10s %s\n", std::string(group_name(Group(g))).c_str(), list(c.group(Group(g), s)).c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lego::design;
  std::string file, curation_file, out_file, id;
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  std::string rotation;
  lego_examples::cli::Parser p("curate_robot",
                               "Loads a robot file, takes the given curation (else the automatic one), solves the A-pose\n"
                               "(docs/curation.md) and prints the groups, the pose, the joints of interest and the residuals.");
  p.positional("FILE", file, "the robot file (MJCF or URDF)").required();
  p.value("--curation", curation_file, "CUR.xml", "the curation to use").defaults("the automatic curation");
  p.value("--write", out_file, "OUT.xml", "store the curation with the solved pose (parents created)");
  p.value("--id", id, "ID", "the robot's id in the written curation").defaults("the folder of FILE");
  p.value("--rotation", rotation, "\"R P Y\"", "roll, pitch, yaw (rad) from the file's world to x forward, z up").defaults("0 0 0");
  p.parse(argc, argv);
  try {
    if (!rotation.empty()) lego::to_finite_doubles(rotation, rpy.data(), 3, {}, "--rotation \"R P Y\"");
  } catch (const lego::ParseError& e) {
    p.fail(e.message());
  }
  try {
    const lego::io::Robot robot = lego::io::load_robot(file);
    if (id.empty()) id = folder_name_of(file);
    Curation given;
    if (!curation_file.empty()) {
      given = load_curation(curation_file);
      rpy = given.rotation_rpy;  // the automatic proposal is made in the same canonical frame
    }
    Curation automatic;
    bool have_automatic = false;
    std::string automatic_error;
    try {
      automatic = propose_curation(robot, id, basename_of(file), rpy);
      have_automatic = true;
    } catch (const CurationRefused& e) {
      if (curation_file.empty()) throw;
      automatic_error = std::string("refused (") + refusal_name(e.reason()) + "): " + e.what();
    } catch (const lego::Error& e) {
      automatic_error = e.what();
    }
    Curation c;
    if (!curation_file.empty()) c = given;
    else if (have_automatic) c = automatic;
    else throw lego::InvalidArgument(automatic_error);

    CuratedRobot r = resolve(c, robot);
    const Apose a = solve_apose(r);
    c.pose = apose_entries(r, a.q);
    r = resolve(c, robot);

    std::printf("# %s (%s): %s curation\n", id.c_str(), file.c_str(), curation_file.empty() ? "automatic" : "given");
    print_groups(c);
    std::printf("pose (rad)\n");
    for (const auto& [name, q] : c.pose) std::printf("  %-32s % .6f  (% .2f deg)\n", name.c_str(), q, deg(q));

    // JOI in the canonical frame, relative to the base body.
    lego::kinematics::Data data(robot.model);
    lego::kinematics::fk(robot.model, data, a.q);
    const Eigen::Vector3d base = r.base_point(data);
    std::printf("joints of interest (canonical frame, base-relative, m)\n");
    for (Side s : {Side::left, Side::right}) {
      const ArmPoints& p = a.points[int(s)];
      const char* side = s == Side::left ? "l" : "r";
      const Eigen::Vector3d sh = p.shoulder - base, el = p.elbow - base, wr = p.wrist - base;
      std::printf("  %s_shoulder % .4f % .4f % .4f   %s_elbow % .4f % .4f % .4f   %s_wrist % .4f % .4f % .4f\n", side, sh.x(),
                  sh.y(), sh.z(), side, el.x(), el.y(), el.z(), side, wr.x(), wr.y(), wr.z());
    }
    if (!c.neck.empty()) {
      Eigen::Vector3d head = Eigen::Vector3d::Zero();
      for (const std::string& n : c.neck) head += data.anchor.col(robot.model.find_joint(n));
      head = r.rotation * head / double(c.neck.size()) - base;
      std::printf("  neck point % .4f % .4f % .4f\n", head.x(), head.y(), head.z());
    }
    std::printf("residuals (deg): arm upper_arm forearm elbow_bend flexion_axis | ik error (m)\n");
    for (Side s : {Side::left, Side::right}) {
      const AposeArmResidual& e = a.arms[int(s)];
      std::printf("  %-5s % 8.3f % 8.3f % 8.3f % 8.3f | %.3g\n", s == Side::left ? "left" : "right", deg(e.upper_arm),
                  deg(e.forearm), deg(e.elbow_bend), deg(e.flexion_axis), e.position_error);
    }
    // Mirror asymmetry: the right arm's JOI mirrored (y → −y) against the left's, base-relative.
    double asym = 0;
    const ArmPoints &L = a.points[0], &R = a.points[1];
    for (const auto& [l, rr] : {std::pair{L.shoulder, R.shoulder}, std::pair{L.elbow, R.elbow}, std::pair{L.wrist, R.wrist}}) {
      Eigen::Vector3d m = rr - base;
      m.y() = -m.y();
      asym = std::max(asym, (m - (l - base)).norm());
    }
    std::printf("mirror asymmetry of the JOI: %.3g m; within limits: %s\n", asym, a.within_limits ? "yes" : "NO");
    if (have_automatic && !curation_file.empty()) {
      const std::array<bool, 14> same = group_agreement(automatic, c);
      int agree = 0;
      std::string differ;
      const char* names[14] = {"torso", "neck", "l.girdle", "l.shoulder", "l.upper_arm", "l.elbow", "l.forearm", "l.wrist",
                               "r.girdle", "r.shoulder", "r.upper_arm", "r.elbow", "r.forearm", "r.wrist"};
      for (int k = 0; k < 14; ++k) {
        if (same[k]) ++agree;
        else differ += std::string(" ") + names[k];
      }
      std::printf("automatic curation agrees on %d/14 groups%s%s; base %s, hands %s\n", agree, differ.empty() ? "" : "; differs:",
                  differ.c_str(), automatic.base == c.base ? "same" : ("differs (" + automatic.base + ")").c_str(),
                  automatic.arms[0].hand == c.arms[0].hand && automatic.arms[1].hand == c.arms[1].hand ? "same" : "differ");
    } else if (!have_automatic) {
      std::printf("automatic curation failed: %s\n", automatic_error.c_str());
    }
    if (!out_file.empty()) {
      lego_examples::cli::write_file(out_file, write_curation(c));
      std::printf("wrote %s\n", out_file.c_str());
    }
  } catch (const CurationRefused& e) {
    std::fprintf(stderr, "curate_robot: refused (%s): %s\n", refusal_name(e.reason()), e.what());
    return 1;
  } catch (const lego::Error& e) {
    std::fprintf(stderr, "curate_robot: %s\n", e.what());
    return 1;
  }
  return 0;
}
