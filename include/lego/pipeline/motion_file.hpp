#pragma once
// The embedded human motions (data/motions/<id>_joi.csv): a prepared retarget::HumanMotion written
// out exactly, so the main job runs without the BVH files and scores designs bit-identically to a
// run that prepares the motion from the BVH. One row per kept frame: the neck, then the 6 JOI in
// design::joi_frames order (metres, robot axes, pelvis frame); the scalars of HumanMotion are the
// '# key value' lines. Regenerate with `reproduce_paper --export-motions data/motions`.
#include <string>

#include "lego/core/error.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/core/number.hpp"
#include "lego/io/csv.hpp"
#include "lego/retarget/human.hpp"

namespace lego::pipeline {

// The table of `m` (see the file comment); `source` is recorded as the '# source' line.
template <class S>
io::CsvTable motion_table(const retarget::HumanMotionTpl<S>& m, const std::string& source) {
  io::CsvTable t;
  t.comments = {{"lego-motion", "1"},
                {"source", source},
                {"frame_time", format_number(double(m.frame_time))},
                {"tpose_dropped", m.tpose_dropped ? "1" : "0"},
                {"source_frames", std::to_string(m.source_frames)},
                {"max_pelvis_tilt", format_number(double(m.max_pelvis_tilt))}};
  std::string facing;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) facing += (facing.empty() ? "" : " ") + format_number(double(m.facing(r, c)));
  t.comments.emplace_back("facing", facing);
  t.header = {"frame", "neck_x", "neck_y", "neck_z"};
  for (auto name : design::joi_frames)
    for (const char* ax : {"_x", "_y", "_z"}) t.header.push_back(std::string(name) + ax);
  const int F = m.num_frames();
  t.values.resize(F, 3 + 3 * retarget::num_joi);
  for (int f = 0; f < F; ++f) {
    t.ids.push_back(std::to_string(f));
    t.values.row(f).head<3>() = m.neck.col(f).transpose().template cast<double>();
    for (int k = 0; k < retarget::num_joi; ++k)
      t.values.row(f).segment<3>(3 + 3 * k) = m.joi.col(Eigen::Index(retarget::num_joi) * f + k).transpose().template cast<double>();
  }
  return t;
}

// The HumanMotion stored in table `t` (as motion_table wrote it); throws ParseError naming `source`
// when a key is missing or malformed or the columns are not the expected 21.
template <class S = double>
retarget::HumanMotionTpl<S> motion_from_table(const io::CsvTable& t, const std::string& source) {
  if (t.comment("lego-motion", source) != "1") throw ParseError(source, 0, 0, "expected '# lego-motion 1'");
  if (t.values.cols() != 3 + 3 * retarget::num_joi || t.values.rows() < 1)
    throw ParseError(source, 0, 0, "expected at least one frame of 21 values (neck and 6 JOI)");
  auto number = [&](const std::string& key) {
    double v = 0;
    if (lego::parse_finite_double(t.comment(key, source), v)) throw ParseError(source, 0, 0, "'# " + key + "' is not a number");
    return v;
  };
  retarget::HumanMotionTpl<S> m;
  m.frame_time = S(number("frame_time"));
  m.tpose_dropped = t.comment("tpose_dropped", source) == "1";
  m.source_frames = int(number("source_frames"));
  m.max_pelvis_tilt = S(number("max_pelvis_tilt"));
  double facing[9];
  lego::to_finite_doubles(t.comment("facing", source), facing, 9, lego::TextLocation{&source, 0, 0}, "facing");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.facing(r, c) = S(facing[3 * r + c]);
  const Eigen::Index F = t.values.rows();
  m.neck.resize(3, F);
  m.joi.resize(3, Eigen::Index(retarget::num_joi) * F);
  for (Eigen::Index f = 0; f < F; ++f) {
    m.neck.col(f) = t.values.row(f).head<3>().transpose().template cast<S>();
    for (int k = 0; k < retarget::num_joi; ++k)
      m.joi.col(Eigen::Index(retarget::num_joi) * f + k) = t.values.row(f).segment<3>(3 + 3 * k).transpose().template cast<S>();
  }
  return m;
}

// Reads an embedded motion file (ParseError on any problem).
template <class S = double>
retarget::HumanMotionTpl<S> load_motion_file(const std::string& path) {
  return motion_from_table<S>(io::load_csv_table(path), path);
}

}  // namespace lego::pipeline
