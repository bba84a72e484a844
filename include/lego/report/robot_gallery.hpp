#pragma once
// The robot gallery of the dataset (docs/robots.md, docs/robots/<id>.svg): each curated robot drawn
// as its joints (coloured by group), axes (short segments), links (parent → child anchor) and joints
// of interest (black rings), projected front (y, z) and side (x, z), beside its decoded design; and the
// Markdown table of every robot's groups, N_tot, scale and arm asymmetry.
#include <algorithm>
#include <array>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lego/design/screw_features.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/plot/svg.hpp"

namespace lego::report {

// Points and segments of one figure panel, in the design's (normalised) coordinates.
struct Drawing {
  struct Segment {
    Eigen::Vector3d a, b;
    std::string colour;
    double width;
  };
  struct Dot {
    Eigen::Vector3d p;
    std::string colour;
    double radius;
    bool ring;
  };
  std::vector<Segment> segments;
  std::vector<Dot> dots;
};

namespace detail {
inline constexpr const char* group_colour[design::num_group_kinds] = {"#1f77b4", "#9467bd", "#8c564b", "#d62728",
                                                                      "#ff7f0e", "#2ca02c", "#17becf", "#e377c2"};
inline constexpr double axis_half_length = 0.12;  // normalised units
}  // namespace detail

// A decoded (or curated) body: links from each joint to its parent and from the JOI to their
// carriers, each joint's axis coloured by its group, the JOI ringed, the base dotted.
template <class Design>
Drawing draw_design(const Design& d) {
  Drawing out;
  const auto& m = d.model;
  std::vector<int> slot_of(std::size_t(m.num_joints()), -1);
  for (int s = 0; s < design::full_slots; ++s)
    if (d.joint_of_slot[s] >= 0) slot_of[std::size_t(d.joint_of_slot[s])] = s;
  auto anchor_of = [&](int j) -> Eigen::Vector3d {
    return j < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(m.joint(j).anchor.template cast<double>());
  };
  for (int j = 0; j < m.num_joints(); ++j) out.segments.push_back({anchor_of(m.joint(j).parent), anchor_of(j), "#555555", 2.0});
  for (const auto& f : m.frames()) out.segments.push_back({anchor_of(f.joint), f.pose.p.template cast<double>(), "#555555", 2.0});
  for (int j = 0; j < m.num_joints(); ++j) {
    const std::string colour = detail::group_colour[int(design::full_group(slot_of[std::size_t(j)]))];
    const Eigen::Vector3d a = anchor_of(j);
    const Eigen::Vector3d w = detail::axis_half_length * m.joint(j).axis.template cast<double>();
    out.segments.push_back({a - w, a + w, colour, 2.5});
    out.dots.push_back({a, colour, 3.5, false});
  }
  for (const auto& f : m.frames()) out.dots.push_back({f.pose.p.template cast<double>(), "#000000", 4.5, true});
  out.dots.push_back({Eigen::Vector3d::Zero(), "#000000", 3.0, false});  // the base
  return out;
}

// A curated robot's own bodies at its A-pose, in the coordinates of its screw features (canonical
// frame, base-relative, divided by the scale): grey lines from each body's parent origin to its origin.
template <class CuratedRobot, class Features>
Drawing draw_robot_bodies(const CuratedRobot& r, const Features& f) {
  Drawing out;
  using S = typename std::decay_t<decltype(r.apose)>::Scalar;
  const kinematics::ModelTpl<S>& model = r.robot.model;
  kinematics::DataTpl<S> data(model);
  kinematics::fk(model, data, r.apose);
  auto at = [&](int b) {
    return Eigen::Vector3d(((r.rotation * data.frame_pose[r.robot.bodies[std::size_t(b)].frame].p - f.base) / f.scale).template cast<double>());
  };
  for (std::size_t b = 0; b < r.robot.bodies.size(); ++b)
    if (r.robot.bodies[b].parent >= 0) out.segments.push_back({at(r.robot.bodies[b].parent), at(int(b)), "#cccccc", 1.5});
  return out;
}

// The SVG of robot `id`: every (drawing, title) panel in a front and a side view at one common scale,
// and the legend of group colours.
inline std::string robot_svg(const std::string& id, const std::vector<std::pair<Drawing, std::string>>& panels) {
  struct View {
    int u;  // the horizontal coordinate (1 = y: front, 0 = x: side)
    const char* title;
  };
  const View views[2] = {{1, "front"}, {0, "side"}};
  constexpr double panel_w = 220, panel_h = 300, margin = 10, title_h = 18, legend_h = 26;
  // One scale for every panel: fit the largest extent.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  auto grow = [&](const Eigen::Vector3d& p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  };
  for (const auto& [d, title] : panels) {
    for (const auto& s : d.segments) grow(s.a), grow(s.b);
    for (const auto& p : d.dots) grow(p.p);
  }
  const double span_u = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-6}), span_z = std::max(hi[2] - lo[2], 1e-6);
  const double k = std::min((panel_w - 2 * margin) / span_u, (panel_h - 2 * margin) / span_z);
  const int columns = int(panels.size()) * 2;
  std::ostringstream o;
  const double width = columns * panel_w, height = title_h + panel_h + legend_h;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 "
    << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<title>" << id << ": curated upper body at the A-pose and its decoded design</title>\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  int column = 0;
  for (const auto& [d, title] : panels)
    for (const View& v : views) {
      const double x0 = column * panel_w, cu = x0 + panel_w / 2, cz = title_h + panel_h / 2;
      const double mu = (lo[v.u] + hi[v.u]) / 2, mz = (lo[2] + hi[2]) / 2;
      auto X = [&](const Eigen::Vector3d& p) { return plot::format("%.1f", cu + k * (p[v.u] - mu)); };
      auto Y = [&](const Eigen::Vector3d& p) { return plot::format("%.1f", cz - k * (p[2] - mz)); };
      o << "<text x=\"" << plot::format("%.1f", x0 + margin) << "\" y=\"14\">" << title << " — " << v.title << "</text>\n";
      if (column > 0) o << "<line x1=\"" << x0 << "\" y1=\"0\" x2=\"" << x0 << "\" y2=\"" << title_h + panel_h << "\" stroke=\"#eeeeee\"/>\n";
      for (const auto& s : d.segments)
        o << "<line x1=\"" << X(s.a) << "\" y1=\"" << Y(s.a) << "\" x2=\"" << X(s.b) << "\" y2=\"" << Y(s.b) << "\" stroke=\""
          << s.colour << "\" stroke-width=\"" << s.width << "\" stroke-linecap=\"round\"/>\n";
      for (const auto& p : d.dots)
        o << "<circle cx=\"" << X(p.p) << "\" cy=\"" << Y(p.p) << "\" r=\"" << p.radius << "\" "
          << (p.ring ? "fill=\"none\" stroke=\"" + p.colour + "\" stroke-width=\"1.5\"" : "fill=\"" + p.colour + "\"") << "/>\n";
      ++column;
    }
  double lx = margin;
  const double ly = title_h + panel_h + 16;
  for (int g = 0; g < design::num_group_kinds; ++g) {
    o << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly - 4 << "\" r=\"5\" fill=\"" << detail::group_colour[g] << "\"/>";
    o << "<text x=\"" << lx + 14 << "\" y=\"" << ly << "\">" << design::group_name(design::Group(g)) << "</text>\n";
    lx += 84;
  }
  o << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly - 4 << "\" r=\"5\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>";
  o << "<text x=\"" << lx + 14 << "\" y=\"" << ly << "\">joints of interest</text>\n";
  o << "</svg>\n";
  return o.str();
}

// One robot of the gallery table.
struct GalleryRow {
  std::string id, source, failure;  // source: "file", "automatic" or "refused"; failure: why it was not curated
  std::array<int, design::num_group_kinds> right{}, left{};  // joints per group
  int n_tot = 0;
  double scale = 0, pose_asymmetry = 0, asymmetry = 0;  // metres; asymmetry < 0: the arms' joint counts differ
};

// docs/robots.md: the explanation and one table row per robot (a failed or refused robot says why).
// `written_by` starts the page (default: the dataset's gallery, regenerated by a ctest).
inline std::string robot_gallery_md(const std::vector<GalleryRow>& rows,
                                    const std::string& written_by = "Written by `curate_dataset` (examples/curate_dataset.cpp) from the "
                                                                    "shared robot files and `data/curation/`") {
  std::ostringstream md;
  std::size_t failed = 0, automatic = 0;
  for (const GalleryRow& row : rows) failed += !row.failure.empty(), automatic += row.source == "automatic";
  md << "# The curated robots\n\n"
     << written_by << ";\n"
     << "do not edit by hand (ctest `design_dataset_is_current` regenerates it). " << rows.size() - failed << " of "
     << rows.size() << " robots curated";
  if (automatic) md << " (" << automatic << " automatically: no curation file)";
  md << ". Each picture shows the robot's bodies at the A-pose (grey), its curated joints (coloured by\n"
     << "group, axes as short segments, links from each joint to the next along the chain) and its\n"
     << "shoulder, elbow and wrist points (rings), front and side, then the decoded 120-D design\n"
     << "(left arm mirrored from the right). Units: the shoulder-to-base distance (`scale`).\n\n"
     << "Joints per group: right arm, with the left arm's count after a slash where it differs.\n"
     << "`asymmetry at the A-pose`: the largest distance between the left shoulder, elbow and wrist points and the\n"
     << "mirror image of the right ones at the curated A-pose: what mirroring the right arm loses on this robot.\n"
     << "`asymmetry, mirrored angles`: the same with every left-arm joint at the mirrored angle of its right twin, so\n"
     << "that a left A-pose solved differently from the right drops out (a joint whose zero differs by a half turn\n"
     << "between the sides, as in armar6, shows up here instead; n/a: the arms' joint counts differ). See\n"
     << "docs/design.md, \"Mirror\".\n"
     << "`N_tot`: active joints of the mirrored body.\n\n"
     << "| picture | id | curation | torso | neck | girdle | shoulder | upper arm | elbow | forearm | wrist | N_tot | scale (m) | asymmetry at the A-pose (mm) | asymmetry, mirrored angles (mm) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const GalleryRow& row : rows) {
    if (!row.failure.empty()) {
      std::string why = row.failure;
      std::replace(why.begin(), why.end(), '|', '/');
      md << "| | " << row.id << " | " << (row.source == "refused" ? "" : "failed: ") << why << " | | | | | | | | | | | | |\n";
      continue;
    }
    md << "| <img src=\"robots/" << row.id << ".svg\" width=\"360\"> | " << row.id << " | " << row.source;
    for (int g = 0; g < design::num_group_kinds; ++g) {
      md << " | " << row.right[std::size_t(g)];
      if (design::is_arm_group(design::Group(g)) && row.left[std::size_t(g)] != row.right[std::size_t(g)])
        md << "/" << row.left[std::size_t(g)];
    }
    md << " | " << row.n_tot << " | " << plot::format("%.4f", row.scale) << " | " << plot::format("%.2f", row.pose_asymmetry * 1e3)
       << " | " << (row.asymmetry < 0 ? std::string("n/a") : plot::format("%.2f", row.asymmetry * 1e3)) << " |\n";
  }
  return md.str();
}

}  // namespace lego::report
