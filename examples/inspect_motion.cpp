// inspect_motion FILE.bvh [--frame K] [--csv] [--scale S]
// Prints the world position of every joint (End Sites included, named "<parent>_end") of a BVH
// motion, at every frame or at frame K (0-based), in file units times S (CMU files: 0.056444 m/unit).
// With --csv the output is exactly "frame,joint,x,y,z" rows; without, a summary and an aligned table.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "cli.hpp"
#include "lego/core/number.hpp"
#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"

int main(int argc, char** argv) {
  std::string file;
  long long frame = -1;
  bool csv = false;
  double scale = 1.0;
  lego_examples::cli::Parser p("inspect_motion",
                               "Prints the world position of every joint of a BVH motion (End Sites included, named\n"
                               "\"<parent>_end\"), at every frame or at one, in file units times --scale.");
  p.positional("FILE.bvh", file, "the motion").required();
  p.value("--frame", frame, "K", "only frame K (0-based)", 0, std::numeric_limits<long long>::max()).defaults("every frame");
  p.flag("--csv", csv, "exactly \"frame,joint,x,y,z\" rows instead of a summary and a table");
  p.value("--scale", scale, "S", "metres (or any unit) per file unit; CMU files: 0.056444", 1e-12, 1e12);
  p.parse(argc, argv);

  try {
    const lego::io::BvhMotion motion = lego::io::load_bvh(file);
    if (frame >= 0 && std::size_t(frame) >= motion.num_frames())
      p.fail("--frame " + std::to_string(frame) + " is out of range: the motion has " + std::to_string(motion.num_frames()) +
             " frames");
    lego::io::BvhFkOptions options;
    options.scale = scale;
    lego::io::BvhPose pose(motion);
    const std::size_t first = frame >= 0 ? std::size_t(frame) : 0;
    const std::size_t last = frame >= 0 ? first + 1 : motion.num_frames();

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
