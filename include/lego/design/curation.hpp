#pragma once
// A robot's curation: which of its joints fill which anatomical group on each side, which body is
// the upper-body base, which bodies are the hands, and the joint values of its A-pose. Stored one
// small XML file per robot (data/curation/<id>.xml, format in docs/design.md) and resolved against
// the loaded robot file into slot → joint indices.
//
// CuratedRobotTpl and resolve() live in design/detail/curated_robot.hpp, the file format in
// design/detail/curation_file.hpp (neither reads robot files); this header adds loading every
// curated robot of a data tree.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "lego/design/detail/curation_file.hpp"
#include "lego/io/load_robot.hpp"

namespace lego::design {

// The curation files (*.xml) of a directory, sorted by name; none when the directory does not exist.
// (A template only so that it compiles when called, as in design/detail/curation_file.hpp.)
template <class = void>
std::vector<std::string> curation_files(const std::string& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".xml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Every curation of curation_dir (data/curation) resolved against its robot's file
// robots_dir/<id>/<file> (the shared robot files, see docs/curation.md), in file-name order, in
// Scalar S. Robots whose model file is absent are left out, so a partial data tree gives the robots
// it has. Throws what load_curation, io::load_robot and resolve throw.
template <class S = double>
std::vector<CuratedRobotTpl<S>> load_curated_robots(const std::string& curation_dir, const std::string& robots_dir) {
  std::vector<CuratedRobotTpl<S>> out;
  for (const std::string& f : curation_files(curation_dir)) {
    Curation c = load_curation(f);
    const std::string robot_file = robots_dir + "/" + c.robot + "/" + c.file;
    if (!std::filesystem::exists(robot_file)) continue;
    out.push_back(resolve(c, io::load_robot<S>(robot_file)));
  }
  return out;
}

}  // namespace lego::design
