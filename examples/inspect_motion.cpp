// inspect_motion FILE.bvh [--frame K] [--csv] [--scale S]
// Prints the world position of every joint (End Sites included, named "<parent>_end") of a BVH
// motion, at every frame or at frame K (0-based), in file units times S (CMU files: 0.056444 m/unit).
// With --csv the output is exactly "frame,joint,x,y,z" rows; without, a summary and an aligned table.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"
#include "lego/core/number.hpp"

namespace {

const char* const kUsage = "usage: inspect_motion FILE.bvh [--frame K] [--csv] [--scale S]\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "inspect_motion: %s\n%s", message.c_str(), kUsage);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  std::optional<long long> frame;
  bool csv = false;
  double scale = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--csv") {
      csv = true;
    } else if (a == "--frame" || a == "--scale") {
      if (i + 1 >= argc) return fail(std::string(a) + " needs a value");
      const std::string_view v = argv[++i];
      if (a == "--frame") {
        long long k = 0;
        if (const char* why = lego::parse_count(v, k))
          return fail(std::string("--frame '") + std::string(v) + "': " + why);
        frame = k;
      } else {
        if (const char* why = lego::parse_finite_double(v, scale))
          return fail(std::string("--scale '") + std::string(v) + "': " + why);
        if (!(scale > 0)) return fail("--scale must be positive");
      }
    } else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + std::string(a) + "'");
    } else if (file.empty()) {
      file = std::string(a);
    } else {
      return fail("more than one input file");
    }
  }
  if (file.empty()) return fail("no input file");

  try {
    const lego::io::BvhMotion motion = lego::io::load_bvh(file);
    if (frame && std::size_t(*frame) >= motion.num_frames())
      return fail("--frame " + std::to_string(*frame) + " is out of range: the motion has " +
                  std::to_string(motion.num_frames()) + " frames");
    lego::io::BvhFkOptions options;
    options.scale = scale;
    lego::io::BvhPose pose(motion);
    const std::size_t first = frame ? std::size_t(*frame) : 0;
    const std::size_t last = frame ? first + 1 : motion.num_frames();

    std::string out;
    if (csv) {
      out = "frame,joint,x,y,z\n";
    } else {
      char line[256];
      std::snprintf(line, sizeof line, "%s: %zu joints (%zu End Sites), %zu channels, %zu frames, %g s per frame\n",
                    file.c_str(), motion.num_joints(),
                    std::size_t(std::count_if(motion.joints.begin(), motion.joints.end(),
                                              [](const auto& j) { return j.end_site; })),
                    motion.num_channels, motion.num_frames(), motion.frame_time);
      out = line;
      std::snprintf(line, sizeof line, "%6s  %-24s %14s %14s %14s\n", "frame", "joint", "x", "y", "z");
      out += line;
    }
    for (std::size_t k = first; k < last; ++k) {
      lego::io::bvh_fk(motion, k, pose, options);
      for (std::size_t j = 0; j < motion.num_joints(); ++j) {
        const auto p = pose.positions.col(Eigen::Index(j));
        if (csv) {
          out += std::to_string(k);
          out += ',';
          out += motion.joints[j].name;
          for (int c = 0; c < 3; ++c) {
            out += ',';
            lego::append_number(out, p[c]);
          }
          out += '\n';
        } else {
          char line[256];
          std::snprintf(line, sizeof line, "%6zu  %-24s %14.6f %14.6f %14.6f\n", k,
                        motion.joints[j].name.c_str(), p[0], p[1], p[2]);
          out += line;
        }
      }
      // Flush in chunks: a long motion need not sit in memory as text.
      if (out.size() > (1u << 20)) {
        std::fwrite(out.data(), 1, out.size(), stdout);
        out.clear();
      }
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 1;
  } catch (const lego::Error& e) {
    std::fprintf(stderr, "inspect_motion: %s\n", e.what());
    return 1;
  }
}
