// curate_dataset [--robots DIR] [--curation DIR] [--out DIR | --gallery DIR]
// Curates every robot of ROBOTS.tsv (next to DIR, else inside it; "id<TAB>file[<TAB>R P Y]", the
// optional roll pitch yaw taking the file's world to x forward, z up for automatic curation) and
// writes, under --out:
//   data/robots_screw.csv   id, then the 120 screw values (torso, neck, right arm; ωx ωy ωz qx qy qz per slot)
//   data/robots_dh.csv      id, then the 105 DH values (θ d a α τ per slot, the right TCP last)
//   data/joint_ranges.csv   per half-layout slot, the median range about the A-pose of the curated
//                           robots' limited joints (design/joint_ranges.hpp; not with --gallery)
//   data/torque_budgets.csv per half-layout slot, the median effort limit per base-to-neck⁴ of the
//                           robots that state one (design/torque_budgets.hpp; not with --gallery)
//   docs/robots/<id>.svg    front and side views of the curated upper body at the A-pose and of its decoded design
//   docs/robots.md          the gallery: thumbnails, joints per group, N_tot, scale, arm asymmetry
// Defaults: the shared robots folder, the repo's data/curation, the repo root. A robot without a
// curation file is curated automatically (design/auto_curate.hpp), or refused with the reason (no
// arms, one arm, more joints than a group's slots), which the log and the gallery say. --gallery DIR
// writes only the gallery, DIR/robots.md and DIR/robots/<id>.svg (docs/wild: the robots of
// tests/data/wild). Values carry 17 significant digits so the files regenerate byte for byte (ctest
// design_dataset_is_current). Exit 1 when a robot could not be read or curated (a refusal is an answer).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "lego/paper.hpp"
#include "progress.hpp"

namespace fs = std::filesystem;
using namespace lego;
using namespace lego::design;

namespace {

struct Entry {
  std::string id, file;
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
};

// ROBOTS.tsv: id, tab, main model file[, tab, "R P Y"]; '#' starts a comment line.
std::vector<Entry> read_robot_list(const fs::path& robots) {
  fs::path tsv = robots.parent_path() / "ROBOTS.tsv";
  if (!fs::exists(tsv)) tsv = robots / "ROBOTS.tsv";
  std::ifstream in(tsv);
  if (!in) throw Error("curate_dataset: expected ROBOTS.tsv next to or inside " + robots.string());
  const std::string tsv_name = tsv.string();
  std::vector<Entry> list;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    if (f.size() < 2 || f.size() > 3)
      throw ParseError(tsv_name, number, 1, "expected 'id<TAB>file' or 'id<TAB>file<TAB>R P Y', got '" + line + "'");
    Entry e{f[0], f[1]};
    if (f.size() == 3) to_finite_doubles(f[2], e.rotation.data(), 3, {&tsv_name, number, f[0].size() + f[1].size() + 3}, "the rotation R P Y");
    list.push_back(std::move(e));
  }
  return list;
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

}  // namespace

int main(int argc, char** argv) {
  std::string robots_dir = std::string(LEGO_SHARED_DATA_DIR) + "/robots", curation_dir = std::string(LEGO_SOURCE_DIR) + "/data/curation",
              out_dir = LEGO_SOURCE_DIR;
  std::string gallery_dir;
  bool quiet = false;
  lego_examples::cli::Parser p("curate_dataset",
                               "Curates every robot of ROBOTS.tsv and writes the dataset (data/robots_screw.csv,\n"
                               "data/robots_dh.csv, data/joint_ranges.csv, data/torque_budgets.csv) and the gallery (docs/robots.md,\n"
                               "docs/robots/<id>.svg) under --out.");
  p.value("--robots", robots_dir, "DIR", "the robot folders (ROBOTS.tsv next to or inside DIR)").defaults("the shared data's robots/");
  p.value("--curation", curation_dir, "DIR", "the curation files <id>.xml (a robot without one is curated automatically)")
      .defaults("data/curation of the source tree");
  p.out(out_dir, "the root data/ and docs/ are written under").defaults("the source tree");
  p.value("--gallery", gallery_dir, "DIR", "write only the gallery: DIR/robots.md and DIR/robots/<id>.svg");
  p.quiet(quiet);
  p.parse(argc, argv);
  if (!gallery_dir.empty() && p.given("--out")) p.fail("give --out or --gallery, not both");
  const fs::path robots = robots_dir, curation = curation_dir, out = out_dir;
  const bool gallery_only = !gallery_dir.empty();
  const fs::path pictures = gallery_only ? fs::path(gallery_dir) / "robots" : out / "docs" / "robots";
  using lego_examples::cli::write_file;
  lego_examples::Progress progress("curate_dataset", quiet);
  try {
    io::CsvTable screw, dh;  // the two feature tables: one row per curated robot
    screw.header = dh.header = {"id"};
    for (int h = 0; h < half_slots; ++h)
      for (const char* c : {"wx", "wy", "wz", "qx", "qy", "qz"}) screw.header.push_back(slot_name(full_of_half(h)) + "_" + c);
    for (int h = 0; h < dh_slots; ++h)
      for (const char* c : {"theta", "d", "a", "alpha", "tau"})
        dh.header.push_back((h < half_slots ? slot_name(full_of_half(h)) : "r_tcp") + "_" + c);
    std::vector<ScrewVector> screw_rows;
    std::vector<DhVector> dh_rows;
    std::vector<report::GalleryRow> rows;
    std::vector<CuratedRobot> curated;  // for the joint ranges
    const auto list = read_robot_list(robots);
    progress.begin("curating " + std::to_string(list.size()) + " robots");
    for (const Entry& entry : list) {
      const std::string& id = entry.id;
      report::GalleryRow row;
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
          robot = io::load_robot((robots / id / entry.file).string());
          for (const std::string& w : robot.warnings) progress.note(id + ": warning: " + w);
          c = auto_curate(robot, id, entry.file, entry.rotation);
          row.source = "automatic";
        }
        const CuratedRobot r = resolve(c, std::move(robot));
        const ScrewFeatures f = encode_screw(r);
        const DhFeatures features_dh = encode_dh(f);
        row.scale = f.scale;
        row.pose_asymmetry = arm_asymmetry(f);
        row.asymmetry = structural_asymmetry(r);
        for (int g = 0; g < num_group_kinds; ++g) {
          row.left[std::size_t(g)] = int(c.group(Group(g), Side::left).size());
          row.right[std::size_t(g)] = int(c.group(Group(g), Side::right).size());
        }
        const DecodedDesign decoded = decode_screw(half_vector(f));
        row.n_tot = decoded.n_tot;
        report::Drawing original = report::draw_robot_bodies(r, f);
        const report::Drawing body = report::draw_design(curated_body(f));
        original.segments.insert(original.segments.end(), body.segments.begin(), body.segments.end());
        original.dots = body.dots;
        write_file(pictures / (id + ".svg"),
                   report::robot_svg(id, {{original, id + " (curated)"}, {report::draw_design(decoded), "decoded, mirrored"}}));
        screw.ids.push_back(id);
        screw_rows.push_back(half_vector(f));
        dh_rows.push_back(dh_vector(features_dh));
        if (!gallery_only) curated.push_back(r);
      } catch (const CurationRefused& e) {
        row.source = "refused";
        row.failure = std::string("refused (") + refusal_name(e.reason()) + "): " + e.what();
        progress.note(id + ": " + row.failure);
      } catch (const Error& e) {
        row.failure = e.what();
        progress.warn(id + ": " + e.what());
      }
      rows.push_back(std::move(row));
      progress.update(double(rows.size()) / double(list.size()), id);
    }
    progress.end();
    dh.ids = screw.ids;
    screw.values.resize(Eigen::Index(screw_rows.size()), design::screw_features);
    dh.values.resize(Eigen::Index(dh_rows.size()), design::dh_features);
    for (std::size_t i = 0; i < screw_rows.size(); ++i) {
      screw.values.row(Eigen::Index(i)) = screw_rows[i].transpose();
      dh.values.row(Eigen::Index(i)) = dh_rows[i].transpose();
    }
    if (gallery_only) {
      write_file(fs::path(gallery_dir) / "robots.md",
                 report::robot_gallery_md(rows, "Written by `curate_dataset --robots " + robots.string() + " --gallery " + gallery_dir + "`"));
    } else {
      write_file(out / "data" / "robots_screw.csv", io::csv_table_text(screw, "%.17g"));
      write_file(out / "data" / "robots_dh.csv", io::csv_table_text(dh, "%.17g"));
      write_file(out / "data" / "joint_ranges.csv", joint_ranges_csv(joint_ranges(curated)));
      write_file(out / "data" / "torque_budgets.csv", torque_budgets_csv(torque_budgets(curated)));
      write_file(out / "docs" / "robots.md", report::robot_gallery_md(rows));
    }
    int failed = 0, automatic = 0, refused = 0;
    for (const auto& row : rows)
      failed += !row.failure.empty() && row.source != "refused", automatic += row.source == "automatic", refused += row.source == "refused";
    std::printf("curate_dataset: %zu robots, %d curated automatically, %d refused, %d failed; wrote %s\n", rows.size(), automatic,
                refused, failed, (gallery_only ? fs::path(gallery_dir) : out).string().c_str());
    return failed ? 1 : 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "curate_dataset: %s\n", e.what());
    return 1;
  }
}
