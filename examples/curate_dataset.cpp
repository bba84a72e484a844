// curate_dataset [--robots DIR] [--curation DIR] [--out DIR]
// Curates every robot of ROBOTS.tsv (next to DIR, else inside it) and writes, under --out:
//   data/robots_screw.csv   id, then the 120 screw values (torso, neck, right arm; ωx ωy ωz qx qy qz per slot)
//   data/robots_dh.csv      id, then the 105 DH values (θ d a α τ per slot, the right TCP last)
//   docs/robots/<id>.svg    front and side views of the curated upper body at the A-pose and of its decoded design
//   docs/robots.md          the gallery: thumbnails, joints per group, N_tot, scale, arm asymmetry
// Defaults: the shared robots folder, the repo's data/curation, the repo root. A robot without a
// curation file is curated automatically (design/auto_curate.hpp). Values carry 17 significant
// digits so the files regenerate byte for byte (ctest design_dataset_is_current).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lego/design/auto_curate.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/dh_features.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/kinematics/fk.hpp"

namespace fs = std::filesystem;
using namespace lego;
using namespace lego::design;

namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// ROBOTS.tsv: id, tab, main model file; '#' starts a comment line.
std::vector<std::pair<std::string, std::string>> read_robot_list(const fs::path& robots) {
  fs::path tsv = robots.parent_path() / "ROBOTS.tsv";
  if (!fs::exists(tsv)) tsv = robots / "ROBOTS.tsv";
  std::ifstream in(tsv);
  if (!in) throw Error("curate_dataset: expected ROBOTS.tsv next to or inside " + robots.string());
  std::vector<std::pair<std::string, std::string>> list;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) throw Error("curate_dataset: " + tsv.string() + ": expected 'id<TAB>file' in '" + line + "'");
    list.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  return list;
}

// The half-layout slot names of the CSV header ("torso_0", ..., "r_wrist_2").
std::string half_slot_name(int h) { return slot_name(full_of_half(h)); }

// ----------------------------------------------------------------------------------------------
// SVG: a body drawn as joints (coloured by group), axes (short segments), links (parent → child
// anchor) and the joints of interest (black rings), projected front (y, z) and side (x, z).
constexpr const char* group_colour[num_group_kinds] = {"#1f77b4", "#9467bd", "#8c564b", "#d62728",
                                                      "#ff7f0e", "#2ca02c", "#17becf", "#e377c2"};
constexpr double axis_half_length = 0.12;  // normalised units

struct Drawing {
  struct Segment { Eigen::Vector3d a, b; std::string colour; double width; };
  struct Dot { Eigen::Vector3d p; std::string colour; double radius; bool ring; };
  std::vector<Segment> segments;
  std::vector<Dot> dots;
};

Drawing draw_body(const DecodedDesign& d) {
  Drawing out;
  const kinematics::Model& m = d.model;
  std::vector<int> slot_of(m.num_joints(), -1);
  for (int s = 0; s < full_slots; ++s)
    if (d.joint_of_slot[s] >= 0) slot_of[d.joint_of_slot[s]] = s;
  auto anchor_of = [&](int j) { return j < 0 ? Eigen::Vector3d::Zero().eval() : m.joint(j).anchor; };
  for (int j = 0; j < m.num_joints(); ++j)
    out.segments.push_back({anchor_of(m.joint(j).parent), m.joint(j).anchor, "#555555", 2.0});
  for (const kinematics::Frame& f : m.frames()) out.segments.push_back({anchor_of(f.joint), f.pose.p, "#555555", 2.0});
  for (int j = 0; j < m.num_joints(); ++j) {
    const std::string colour = group_colour[int(full_group(slot_of[j]))];
    const Eigen::Vector3d& a = m.joint(j).anchor;
    const Eigen::Vector3d w = axis_half_length * m.joint(j).axis;
    out.segments.push_back({a - w, a + w, colour, 2.5});
    out.dots.push_back({a, colour, 3.5, false});
  }
  for (const kinematics::Frame& f : m.frames()) out.dots.push_back({f.pose.p, "#000000", 4.5, true});
  out.dots.push_back({Eigen::Vector3d::Zero(), "#000000", 3.0, false});  // the base
  return out;
}

// The robot's own bodies at the A-pose (normalised): grey context lines parent origin → origin.
Drawing draw_context(const CuratedRobot& r, const ScrewFeatures& f) {
  Drawing out;
  kinematics::Data data(r.robot.model);
  kinematics::fk(r.robot.model, data, r.apose);
  auto at = [&](int b) { return Eigen::Vector3d((r.rotation * data.frame_pose[r.robot.bodies[b].frame].p - f.base) / f.scale); };
  for (std::size_t b = 0; b < r.robot.bodies.size(); ++b)
    if (r.robot.bodies[b].parent >= 0) out.segments.push_back({at(r.robot.bodies[b].parent), at(int(b)), "#cccccc", 1.5});
  return out;
}

struct View { int u; const char* title; };  // the horizontal coordinate (1 = y: front, 0 = x: side)

std::string svg(const std::string& id, const std::vector<std::pair<Drawing, std::string>>& panels) {
  const View views[2] = {{1, "front"}, {0, "side"}};
  constexpr double panel_w = 220, panel_h = 300, margin = 10, title_h = 18, legend_h = 26;
  // One scale for every panel: fit the largest extent.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  auto grow = [&](const Eigen::Vector3d& p) { for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]); };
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
      auto X = [&](const Eigen::Vector3d& p) { return format("%.1f", cu + k * (p[v.u] - mu)); };
      auto Y = [&](const Eigen::Vector3d& p) { return format("%.1f", cz - k * (p[2] - mz)); };
      o << "<text x=\"" << format("%.1f", x0 + margin) << "\" y=\"14\">" << title << " — " << v.title << "</text>\n";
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
  for (int g = 0; g < num_group_kinds; ++g) {
    o << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly - 4 << "\" r=\"5\" fill=\"" << group_colour[g] << "\"/>";
    o << "<text x=\"" << lx + 14 << "\" y=\"" << ly << "\">" << group_name(Group(g)) << "</text>\n";
    lx += 84;
  }
  o << "<circle cx=\"" << lx + 5 << "\" cy=\"" << ly - 4 << "\" r=\"5\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>";
  o << "<text x=\"" << lx + 14 << "\" y=\"" << ly << "\">joints of interest</text>\n";
  o << "</svg>\n";
  return o.str();
}

// The curated body itself (real left arm), as build_upper_body sees it.
DecodedDesign curated_body(const ScrewFeatures& f) {
  BodySlots body;
  for (int s = 0; s < full_slots; ++s) {
    body.active[s] = f.valid[s];
    body.axis.col(s) = f.slots.col(s).head<3>();
    body.anchor.col(s) = f.slots.col(s).tail<3>();
  }
  for (Side side : {Side::left, Side::right})
    for (Group g : {Group::shoulder, Group::elbow, Group::wrist}) body.joi[joi_index(g, side)] = group_point(f, g, side);
  return build_upper_body(body);
}

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw Error("curate_dataset: cannot write " + path.string());
}

struct Row {
  std::string id, source, failure;
  ScrewVector screw;
  DhVector dh;
  std::array<int, num_group_kinds> right{}, left{};
  int n_tot = 0, wrapped = 0;
  double scale = 0, asymmetry = 0, pose_asymmetry = 0;
};

}  // namespace

int main(int argc, char** argv) {
  fs::path robots = fs::path(LEGO_SHARED_DATA_DIR) / "robots", curation = fs::path(LEGO_SOURCE_DIR) / "data" / "curation",
           out = LEGO_SOURCE_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--robots" || a == "--curation" || a == "--out") && i + 1 < argc) {
      (a == "--robots" ? robots : a == "--curation" ? curation : out) = argv[++i];
    } else {
      std::fprintf(stderr, "usage: curate_dataset [--robots DIR] [--curation DIR] [--out DIR]\n");
      return 2;
    }
  }
  try {
    std::vector<Row> rows;
    for (const auto& [id, file] : read_robot_list(robots)) {
      Row row;
      row.id = id;
      try {
        const fs::path cfile = curation / (id + ".xml");
        Curation c;
        io::Robot robot;
        if (fs::exists(cfile)) {
          c = load_curation(cfile.string());
          robot = io::load_robot((robots / id / c.file).string());
          row.source = "file";
        } else {
          robot = io::load_robot((robots / id / file).string());
          c = auto_curate(robot, id, file);
          row.source = "automatic";
        }
        const CuratedRobot r = resolve(c, std::move(robot));
        const ScrewFeatures f = encode_screw(r);
        const DhFeatures dh = encode_dh(f);
        row.screw = half_vector(f);
        row.dh = dh_vector(dh);
        row.wrapped = dh.wrapped;
        row.scale = f.scale;
        row.pose_asymmetry = arm_asymmetry(f);
        row.asymmetry = structural_asymmetry(r);
        for (Side side : {Side::left, Side::right})
          for (int g = 0; g < num_group_kinds; ++g)
            (side == Side::left ? row.left : row.right)[g] = int(c.group(Group(g), side).size());
        const DecodedDesign decoded = decode_screw(row.screw);
        row.n_tot = decoded.n_tot;
        Drawing original = draw_context(r, f);
        const Drawing body = draw_body(curated_body(f));
        original.segments.insert(original.segments.end(), body.segments.begin(), body.segments.end());
        original.dots = body.dots;
        write_file(out / "docs" / "robots" / (id + ".svg"),
                   svg(id, {{original, id + " (curated)"}, {draw_body(decoded), "decoded, mirrored"}}));
      } catch (const Error& e) {
        row.failure = e.what();
        std::fprintf(stderr, "curate_dataset: %s: %s\n", id.c_str(), e.what());
      }
      rows.push_back(std::move(row));
    }
    // The CSVs.
    std::ostringstream screw, dh;
    screw << "id";
    for (int h = 0; h < half_slots; ++h)
      for (const char* c : {"wx", "wy", "wz", "qx", "qy", "qz"}) screw << "," << half_slot_name(h) << "_" << c;
    dh << "id";
    for (int h = 0; h < dh_slots; ++h)
      for (const char* c : {"theta", "d", "a", "alpha", "tau"}) dh << "," << (h < half_slots ? half_slot_name(h) : "r_tcp") << "_" << c;
    screw << "\n";
    dh << "\n";
    for (const Row& row : rows) {
      if (!row.failure.empty()) continue;
      screw << row.id;
      for (int i = 0; i < row.screw.size(); ++i) screw << "," << format("%.17g", row.screw[i]);
      screw << "\n";
      dh << row.id;
      for (int i = 0; i < row.dh.size(); ++i) dh << "," << format("%.17g", row.dh[i]);
      dh << "\n";
    }
    write_file(out / "data" / "robots_screw.csv", screw.str());
    write_file(out / "data" / "robots_dh.csv", dh.str());
    // The gallery.
    std::ostringstream md;
    int failed = 0, automatic = 0;
    for (const Row& row : rows) failed += !row.failure.empty(), automatic += row.source == "automatic";
    md << "# The curated robots\n\n"
       << "Written by `curate_dataset` (examples/curate_dataset.cpp) from `../shared/data/robots` and `data/curation/`;\n"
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
    for (const Row& row : rows) {
      if (!row.failure.empty()) {
        std::string why = row.failure;
        std::replace(why.begin(), why.end(), '|', '/');
        md << "| | " << row.id << " | failed: " << why << " | | | | | | | | | | | | |\n";
        continue;
      }
      md << "| <img src=\"robots/" << row.id << ".svg\" width=\"360\"> | " << row.id << " | " << row.source;
      for (int g = 0; g < num_group_kinds; ++g) {
        md << " | " << row.right[g];
        if (is_arm_group(Group(g)) && row.left[g] != row.right[g]) md << "/" << row.left[g];
      }
      md << " | " << row.n_tot << " | " << format("%.4f", row.scale) << " | " << format("%.2f", row.pose_asymmetry * 1e3) << " | "
         << (row.asymmetry < 0 ? std::string("n/a") : format("%.2f", row.asymmetry * 1e3)) << " |\n";
    }
    write_file(out / "docs" / "robots.md", md.str());
    std::printf("curate_dataset: %zu robots, %d failed, %d curated automatically; wrote %s\n", rows.size(), failed, automatic,
                out.string().c_str());
    return failed ? 1 : 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "curate_dataset: %s\n", e.what());
    return 1;
  }
}
