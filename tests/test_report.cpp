#define BOOST_TEST_MODULE report
// report/: the MJCF of a decoded design (lego's reader and MuJoCo load it, with the same kinematics),
// every SVG is well-formed XML (lego's own reader), the 3-D viewer page carries its data, fetches
// nothing and marks the collision frames it is given; the URDF twin of the MJCF (below), Table I of synthetic runs has the numbers and tests it should.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "lego/io/csv.hpp"
#include "lego/io/mjcf.hpp"
#include "lego/io/xml.hpp"
#include "lego/paper.hpp"
#include "support/random_models.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif
#include <boost/mpl/list.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <Eigen/Eigenvalues>
#include "lego/core/rng.hpp"
#include "lego/design/decode.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/report/design_urdf.hpp"
#if defined(__unix__) || defined(__APPLE__)
#include <sys/wait.h>
#define LEGO_TEST_HAVE_POPEN 1
#endif

using namespace lego;
namespace fs = std::filesystem;

namespace {
// Parses `text` as XML (throws ParseError if it is not well-formed) and returns the root's name.
std::string xml_root(const std::string& text) { return std::string(io::xml::parse(text, "figure.svg").root().name()); }

io::CsvTable dataset() { return io::load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv"); }
}  // namespace

BOOST_AUTO_TEST_CASE(design_mjcf_loads_and_keeps_the_kinematics) {
  const io::CsvTable t = io::load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv");
  for (Eigen::Index row : {Eigen::Index(0), t.values.rows() - 1}) {
    const design::DecodedDesign d = design::decode_screw(Eigen::VectorXd(t.values.row(row).transpose()));
    const double scale = report::base_to_neck_scale(d.model, 0.124);
    const std::string text = report::design_mjcf(d.model, t.ids[std::size_t(row)], scale);
    const fs::path path = fs::temp_directory_path() / ("lego_test_design_" + t.ids[std::size_t(row)] + ".xml");
    std::ofstream(path) << text;
    const io::Robot robot = io::load_mjcf(path.string());
    BOOST_TEST_REQUIRE(robot.model.num_joints() == d.n_tot);
    for (int j = 0; j < d.n_tot; ++j) {
      const auto& a = robot.model.joints()[std::size_t(j)];
      const auto& b = d.model.joints()[std::size_t(j)];
      BOOST_TEST(a.name == b.name);
      BOOST_TEST((a.axis - b.axis).norm() < 1e-12);
      BOOST_TEST((a.anchor - scale * b.anchor).norm() < 1e-12);
      BOOST_TEST(a.limited);
      BOOST_TEST(a.upper == b.upper, boost::test_tools::tolerance(1e-12));
    }
    // Base-to-neck distance: 124 mm.
    Eigen::Vector3d ls = Eigen::Vector3d::Zero(), rs = Eigen::Vector3d::Zero();
    for (const auto& f : d.model.frames()) {
      if (f.name == "l_shoulder") ls = scale * f.pose.p;
      if (f.name == "r_shoulder") rs = scale * f.pose.p;
    }
    BOOST_TEST((0.5 * (ls + rs)).norm() == 0.124, boost::test_tools::tolerance(1e-12));
#ifdef LEGO_HAVE_MUJOCO
    char error[1000] = "";
    mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
    BOOST_TEST_REQUIRE(m != nullptr, "mj_loadXML: " << error);
    BOOST_TEST(m->njnt == d.n_tot);
    BOOST_TEST(m->nq == d.n_tot);
    mj_deleteModel(m);
#else
    BOOST_TEST_MESSAGE("MuJoCo not found: only lego's MJCF reader checked");
#endif
    fs::remove(path);
  }
}


BOOST_AUTO_TEST_CASE(figures_are_well_formed_svg) {
  const io::CsvTable t = dataset();
  std::vector<design::DecodedDesign> strip;
  for (Eigen::Index r = 0; r < 3; ++r) strip.push_back(design::decode_screw(Eigen::VectorXd(t.values.row(r).transpose())));
  Eigen::MatrixXd codes(2, 3);
  codes << 0, 1, 2, 0, 1, -1;
  const std::string map = report::latent_map_svg(codes, {t.ids[0], t.ids[1], "a<b&c"}, {0, 1, 1}, {{"wave", {0.5, 0.5}}}, strip,
                                                 {"x", "y", "z"}, "title with \"quotes\" & <brackets>");
  BOOST_TEST(xml_root(map) == "svg");
  BOOST_TEST(map.find("a&lt;b&amp;c") != std::string::npos);
  std::vector<report::ConvergenceSeries> series = {{"one", {Eigen::VectorXd::LinSpaced(46, 200, 100), Eigen::VectorXd::Constant(46, 150)}}};
  const std::string conv = report::convergence_svg(series, {120, 130, std::numeric_limits<double>::infinity()}, "convergence");
  BOOST_TEST(xml_root(conv) == "svg");
  BOOST_TEST(conv.find("oracle mean") != std::string::npos);
  const report::Drawing d = report::draw_design(strip[0]);
  BOOST_TEST(d.dots.size() == std::size_t(strip[0].model.num_joints() + strip[0].model.num_frames() + 1));
  BOOST_TEST(xml_root(report::robot_svg("robot", {{d, "decoded"}})) == "svg");
}

// The page's data (what a browser then draws: tests/viewer_in_browser.py), its error hooks, the
// overlay scale and capsule radius it documents, the collision frames, and every bad argument.
BOOST_AUTO_TEST_CASE(viewer_page_carries_every_frame_and_fetches_nothing) {
  const kinematics::Model model = testing::humanoid_upper_body();
  retarget::HumanMotion human;
  const int F = 5;
  human.frame_time = 1.0 / 15;
  human.joi.resize(3, 6 * F);
  human.neck.resize(3, F);
  for (int f = 0; f < F; ++f) {
    human.neck.col(f) = Eigen::Vector3d(0, 0, 0.5);
    for (int k = 0; k < 6; ++k)
      human.joi.col(6 * f + k) = Eigen::Vector3d(0.05 * f, (k < 3 ? 1 : -1) * (0.2 + 0.1 * (k % 3)), 0.5 - 0.2 * (k % 3));
  }
  retarget::RetargetWorkspace ws(model);
  retarget::RetargetResult r;
  retarget::retarget(model, ws, human, r);
  const std::string page = report::viewer_html(model, human, r, "a <title>");
  BOOST_TEST(page.rfind("<!DOCTYPE html>", 0) == 0);
  BOOST_TEST(page.find("http") == std::string::npos);
  BOOST_TEST(page.find("<script src") == std::string::npos);
  BOOST_TEST(page.find("<title>a &lt;title&gt;</title>") != std::string::npos);
  BOOST_TEST(page.find("const FPS=15,") != std::string::npos);
  BOOST_TEST(page.find("window.onerror") < page.find("const FPS="));  // errors of the page's own code are reported
  BOOST_TEST(page.find("b.viewer='ok'") != std::string::npos);
  // The text between `from` and `to` of the data line.
  auto block = [&](const std::string& from, const std::string& to) {
    const std::size_t a = page.find(from), b = page.find(to, a);
    BOOST_TEST_REQUIRE((a != std::string::npos && b != std::string::npos));
    return page.substr(a + from.size(), b - a - from.size());
  };
  auto count = [](const std::string& s, char c) {
    std::size_t n = 0;
    for (char x : s) n += x == c;
    return n;
  };
  // One flat list per frame: the human's neck and 6 JOI (21 numbers), the robot's anchors and 6 JOI.
  const std::string H = block("H=[", "], R="), R = block("R=[", "], L=");
  BOOST_TEST(count(H, '[') == std::size_t(F));
  BOOST_TEST(count(H, ',') == std::size_t(F * 21 - 1));
  BOOST_TEST(count(R, '[') == std::size_t(F));
  BOOST_TEST(count(R, ',') == std::size_t(F * 3 * (model.num_joints() + 6) - 1));
  BOOST_TEST(block("PA=[", "], C=").size() > 0u);
  BOOST_TEST(block("C=[", "], RS=").empty());
  // Overlay: base-to-neck (the human's mean shoulder midpoint over the model's); capsules the link volumes'.
  double neck = 0;
  for (int f = 0; f < F; ++f) neck += std::hypot(0.05 * f, 0.5) / F;
  BOOST_TEST(page.find("RS=" + report::detail::page_number(neck / 0.4) + ",") != std::string::npos);
  BOOST_TEST(page.find("RR=" + report::detail::page_number(0.08 * 0.4) + ",") != std::string::npos);
  BOOST_TEST(page.find("NJ=" + std::to_string(model.num_joints()) + ";") != std::string::npos);

  report::ViewerOptions options;
  options.collision_frames = {0, 1, 0, 1, 1};
  options.volumes.radius_fraction = 0.05;
  const std::string marked = report::viewer_html(model, human, r, "x", options);
  BOOST_TEST(marked.find("C=[1,3,4], RS=") != std::string::npos);
  BOOST_TEST(marked.find("RR=" + report::detail::page_number(0.05 * 0.4) + ",") != std::string::npos);
  retarget::RetargetResult checked = r;  // retargeted with link volumes: marked from its clearance
  checked.clearance = {0.1, -0.01, 0.2, -0.3, -0.2};
  BOOST_TEST(report::viewer_html(model, human, checked, "x").find("C=[1,3,4], RS=") != std::string::npos);

  retarget::RetargetResult wrong = r;
  wrong.resize(model.num_joints(), F + 1);
  BOOST_CHECK_THROW(report::viewer_html(model, human, wrong, "x"), InvalidArgument);
  options.collision_frames.pop_back();
  BOOST_CHECK_THROW(report::viewer_html(model, human, r, "x", options), InvalidArgument);
  options.collision_frames.clear();
  wrong = r;
  wrong.targets(0, 2) = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(report::viewer_html(model, human, wrong, "x"), InvalidArgument);
}

BOOST_AUTO_TEST_CASE(table1_of_synthetic_runs) {
  using pipeline::Method;
  // Ours always lower than the baseline: Mann–Whitney's smallest exact p for 3 + 3 runs, 1/20.
  std::vector<pipeline::Cell> cells;
  for (Method m : {Method::baseline, Method::screw_isoae}) {
    pipeline::Cell c{m, "wave", {}};
    for (int r = 0; r < 3; ++r) {
      pipeline::RunResult run;
      run.best = (m == Method::baseline ? 150.0 : 100.0) + r;
      c.runs.push_back(run);
    }
    cells.push_back(c);
  }
  cells[0].runs[2].best = std::numeric_limits<double>::infinity();  // a failed run is counted, not averaged
  std::map<std::string, std::map<std::string, pipeline::ReportedCell>> paper;
  paper["baseline"]["wave"] = {152.2, 13.9};
  paper["screw_isoae"]["wave"] = {97.5, 3.6};
  const report::Table1 t = report::table1(cells, {Method::baseline, Method::screw_isoae}, {"wave"}, paper, 3, "rule");
  BOOST_TEST(t.csv.find("baseline,wave,150.5,0.7071067811865476,0.1,150,150.5,151,3,1,152.2,13.9\n") != std::string::npos);
  BOOST_TEST(t.csv.find("screw_isoae,wave,101,1,,100,101,102,3,0,97.5,3.6\n") != std::string::npos);
  BOOST_TEST(t.markdown.find("150.5 ± 0.7 (p = 0.100) [paper 152.2 ± 13.9] (1 runs failed)") != std::string::npos);
  BOOST_TEST(t.reductions.find("| vs baseline (ours; paper) | 32.9 %; 35.9 % |") != std::string::npos);
  BOOST_CHECK_THROW(report::table1(cells, {Method::dh_isoae}, {"wave"}, paper, 3, "rule"), InvalidArgument);

  // lego_plus is tested the other way round (that it is lower than ours) and gets its reduction row.
  pipeline::Cell plus{Method::lego_plus, "wave", {}};
  for (int r = 0; r < 3; ++r) {
    pipeline::RunResult run;
    run.best = 80.0 + r;
    plus.runs.push_back(run);
  }
  cells.push_back(plus);
  const report::Table1 t2 = report::table1(cells, {Method::screw_isoae, Method::lego_plus}, {"wave"}, paper, 3, "rule");
  BOOST_TEST(t2.csv.find("lego_plus,wave,81,1,0.05,80,81,82,3,0,,\n") != std::string::npos, t2.csv);
  BOOST_TEST(t2.reductions.find("| lego_plus below Screw + IsoAE (ours) | 19.8 % |") != std::string::npos, t2.reductions);
}

// ---- report/design_urdf.hpp ----
// report/design_urdf.hpp, the URDF twin of design_mjcf. For every robot of data/robots_screw.csv,
// random design vectors that decode, the empty design and random trees, both files are read back
// with lego's readers: the same joints (names, parents, limits), world axes and anchors, bodies and
// frames at q = 0 and at random q within limits (1e-9); the cylinders cover design_mjcf's capsules
// (so the rpy is checked in the file), the inertials are those of the geometry; check_urdf (urdfdom)
// accepts each file and lists every link; with MuJoCo both files load with the same joint axes,
// anchors and JOI positions, and MuJoCo's inertiafromgeom finds the written inertials. Then the rpy
// helpers over float and double, and bad input.
// Every member compiles for both scalars.
template std::string lego::report::design_urdf<float>(const lego::kinematics::ModelTpl<float>&, const std::string&, float,
                                                       const lego::design::LinkVolumeOptionsTpl<float>&);
template std::string lego::report::design_urdf<double>(const lego::kinematics::Model&, const std::string&, double,
                                                        const lego::design::LinkVolumeOptions&);

namespace urdf_cases {

using namespace lego;
namespace fs = std::filesystem;
namespace xml = lego::io::xml;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Scalars = boost::mpl::list<float, double>;

namespace {

constexpr double tolerance = 1e-9;

struct Case {
  std::string id;
  kinematics::Model model;
  double scale;
};

// The largest deviation of each kind over every case, for the log.
struct Worst {
  double reference = 0, moved = 0, model = 0, geometry = 0, mass = 0, mujoco = 0, mujoco_inertia = 0;
  int by_urdfdom = 0, by_mujoco = 0;  // files checked
} worst;

void note(double& w, double v) { w = std::max(w, v); }

const io::CsvTable& dataset() {
  static const io::CsvTable t = io::load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv");
  return t;
}

Case design_case(const std::string& id, const Eigen::VectorXd& x) {
  const design::DecodedDesign d = design::decode_screw(x);
  return {id, d.model, report::base_to_neck_scale(d.model, 0.124)};
}

// Every robot of the dataset; random vectors like a decoder's output (blends of two robots plus
// noise, and pure noise with about half the slots inactive); the empty design; random trees with
// rotated frames and unlimited joints.
const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::vector<Case> out;
    const io::CsvTable& t = dataset();
    for (Eigen::Index r = 0; r < t.values.rows(); ++r) out.push_back(design_case(t.ids[std::size_t(r)], t.values.row(r).transpose()));
    Rng rng(20240611);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Index a = Eigen::Index(rng.below(std::uint64_t(t.values.rows())));
      const Eigen::Index b = Eigen::Index(rng.below(std::uint64_t(t.values.rows())));
      const double w = rng.uniform();
      Eigen::VectorXd x = (1 - w) * t.values.row(a).transpose() + w * t.values.row(b).transpose();
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        if (k < 2) x[i] += 0.1 * rng.normal();
        else x[i] = 0.6 * rng.normal();
      }
      out.push_back(design_case("random_" + std::to_string(k), x));
    }
    out.push_back({"empty", design::decode_screw(Eigen::VectorXd(Eigen::VectorXd::Zero(design::screw_features))).model, 1.0});
    for (int k = 0; k < 3; ++k) out.push_back({"tree_" + std::to_string(k), testing::random_tree(rng, 6 + 4 * k, 0.0).model(), 0.7});
    return out;
  }();
  return all;
}

fs::path output_dir() {
  const fs::path d = fs::path(LEGO_BINARY_DIR) / "test_design_urdf";
  fs::create_directories(d);
  return d;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  BOOST_TEST_REQUIRE(bool(f), "cannot write " << p);
}

Vector3d numbers3(const xml::Element& e, const char* attr, Vector3d fallback = Vector3d::Zero()) {
  const xml::Attribute* a = e.attribute(attr);
  if (!a) return fallback;
  double v[3];
  e.numbers(*a, v, 3);
  return {v[0], v[1], v[2]};
}

// ---- what the MJCF holds beyond lego's reader (it reads bodies and joints, not geoms or sites) ----
struct MjcfBody {
  double sphere = 0;                // the body's sphere radius
  std::vector<Vector3d> capsules;   // fromto ends (the start is the origin)
};
struct MjcfSite {
  std::string body;
  Vector3d pos;
};
struct MjcfExtras {
  double capsule_radius = 0, site_size = 0;
  std::map<std::string, MjcfBody> bodies;
  std::map<std::string, MjcfSite> sites;
};

void collect_bodies(const xml::Element& e, MjcfExtras& out) {
  for (const xml::Element& c : xml::children(e)) {
    if (c.name() != "body") continue;
    MjcfBody& b = out.bodies[std::string(c.value_or("name", ""))];
    for (const xml::Element& g : xml::children(c)) {
      if (g.name() == "geom" && g.value_or("type", "") == "sphere") b.sphere = g.number(*g.attribute("size"));
      if (g.name() == "geom" && g.attribute("fromto")) {
        double v[6];
        g.numbers(*g.attribute("fromto"), v, 6);
        BOOST_TEST((v[0] == 0 && v[1] == 0 && v[2] == 0));
        b.capsules.emplace_back(v[3], v[4], v[5]);
      }
      if (g.name() == "site") out.sites[std::string(g.value_or("name", ""))] = {std::string(c.value_or("name", "")), numbers3(g, "pos")};
    }
    collect_bodies(c, out);
  }
}

MjcfExtras mjcf_extras(const xml::Document& doc) {
  MjcfExtras out;
  const xml::Element& d = *doc.root().child("default");
  out.capsule_radius = d.child("geom")->number(*d.child("geom")->attribute("size"));
  out.site_size = d.child("site")->number(*d.child("site")->attribute("size"));
  collect_bodies(*doc.root().child("worldbody"), out);
  return out;
}

// ---- the URDF's links as written ----
struct UrdfShape {
  bool cylinder = false;
  double radius = 0, length = 0;
  Vector3d xyz = Vector3d::Zero(), rpy = Vector3d::Zero();
};
struct UrdfLink {
  std::vector<UrdfShape> visual, collision;
  bool has_inertial = false;
  double mass = 0;
  Vector3d com = Vector3d::Zero();
  Matrix3d inertia = Matrix3d::Zero();
};

UrdfShape shape_of(const xml::Element& e) {
  UrdfShape s;
  if (const xml::Element* o = e.child("origin")) s.xyz = numbers3(*o, "xyz"), s.rpy = numbers3(*o, "rpy");
  const xml::Element& g = *e.child("geometry");
  if (const xml::Element* c = g.child("cylinder")) {
    s.cylinder = true;
    s.radius = c->number(*c->attribute("radius"));
    s.length = c->number(*c->attribute("length"));
  } else {
    s.radius = g.child("sphere")->number(*g.child("sphere")->attribute("radius"));
  }
  return s;
}

std::map<std::string, UrdfLink> urdf_links(const xml::Document& doc) {
  std::map<std::string, UrdfLink> out;
  for (const xml::Element& l : xml::children(doc.root())) {
    if (l.name() != "link") continue;
    UrdfLink& L = out[std::string(l.value_or("name", ""))];
    for (const xml::Element& c : xml::children(l)) {
      if (c.name() == "visual") L.visual.push_back(shape_of(c));
      if (c.name() == "collision") L.collision.push_back(shape_of(c));
      if (c.name() == "inertial") {
        L.has_inertial = true;
        L.mass = c.child("mass")->number(*c.child("mass")->attribute("value"));
        L.com = numbers3(*c.child("origin"), "xyz");
        const xml::Element& I = *c.child("inertia");
        auto at = [&](const char* k) { return I.number(*I.attribute(k)); };
        L.inertia << at("ixx"), at("ixy"), at("ixz"), at("ixy"), at("iyy"), at("iyz"), at("ixz"), at("iyz"), at("izz");
      }
    }
  }
  return out;
}

// The URDF link of the MJCF body `body`.
std::string link_of_body(const std::string& body) { return body == "base" ? body : report::urdf_link_name(body); }

// A configuration of `model` within its limits (±π where unlimited), by joint name.
std::map<std::string, double> random_configuration(const kinematics::Model& model, Rng& rng) {
  std::map<std::string, double> q;
  for (const auto& J : model.joints()) q[J.name] = J.limited ? rng.uniform(J.lower, J.upper) : rng.uniform(-3.14159, 3.14159);
  return q;
}

Eigen::VectorXd ordered(const kinematics::Model& model, const std::map<std::string, double>& q) {
  Eigen::VectorXd v(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) v[j] = q.at(model.joint(j).name);
  return v;
}

std::string parent_name(const kinematics::Model& m, int j) { return m.joint(j).parent < 0 ? "" : m.joint(m.joint(j).parent).name; }
std::string carrier_name(const kinematics::Model& m, int f) { return m.frame(f).joint < 0 ? "" : m.joint(m.frame(f).joint).name; }

// Joints, bodies and frames of the two files against each other and against the model, at q
// (empty = the reference configuration); returns the largest deviation.
double compare_kinematics(const Case& c, const io::Robot& mjcf, const io::Robot& urdf, const MjcfExtras& extras,
                          const std::map<std::string, double>& q) {
  const kinematics::Model &M = mjcf.model, &U = urdf.model;
  kinematics::Data dm(M), du(U), dc(c.model);
  if (q.empty()) {
    kinematics::fk(M, dm, M.reference_configuration());
    kinematics::fk(U, du, U.reference_configuration());
    kinematics::fk(c.model, dc, c.model.reference_configuration());
  } else {
    kinematics::fk(M, dm, ordered(M, q));
    kinematics::fk(U, du, ordered(U, q));
    kinematics::fk(c.model, dc, ordered(c.model, q));
  }
  double dev = 0, model_dev = 0;
  for (int j = 0; j < U.num_joints(); ++j) {
    const int m = M.find_joint(U.joint(j).name), k = c.model.find_joint(U.joint(j).name);
    dev = std::max({dev, (du.axis.col(j) - dm.axis.col(m)).norm(), (du.anchor.col(j) - dm.anchor.col(m)).norm()});
    model_dev = std::max({model_dev, (du.axis.col(j) - dc.axis.col(k)).norm(), (du.anchor.col(j) - c.scale * dc.anchor.col(k)).norm()});
  }
  // MJCF bodies (base and one per joint) against the URDF's links: whole poses.
  for (int f = 0; f < M.num_frames(); ++f) {
    const int u = U.find_frame(link_of_body(M.frame(f).name));
    BOOST_TEST_REQUIRE(u >= 0, "no URDF link for MJCF body " << M.frame(f).name);
    dev = std::max({dev, (du.frame_pose[std::size_t(u)].p - dm.frame_pose[std::size_t(f)].p).norm(),
                    (du.frame_pose[std::size_t(u)].R - dm.frame_pose[std::size_t(f)].R).norm()});
  }
  // The model's frames: the URDF's frame links (whole pose) and the MJCF's sites (position).
  for (int f = 0; f < c.model.num_frames(); ++f) {
    const auto& F = c.model.frame(f);
    const int u = U.find_frame(F.name);
    BOOST_TEST_REQUIRE(u >= 0, "no URDF link for frame " << F.name);
    const SE3& pose = du.frame_pose[std::size_t(u)];
    model_dev = std::max({model_dev, (pose.p - c.scale * dc.frame_pose[std::size_t(f)].p).norm(),
                          (pose.R - dc.frame_pose[std::size_t(f)].R).norm()});
    const MjcfSite& site = extras.sites.at(F.name);
    const SE3& body = dm.frame_pose[std::size_t(M.find_frame(site.body))];
    dev = std::max(dev, (pose.p - body.act(site.pos)).norm());
  }
  BOOST_TEST(model_dev < tolerance, c.id << ": URDF against the scaled model: " << model_dev);
  note(worst.model, model_dev);
  return dev;
}

// The tree, the limits and the kinematics of the URDF and the MJCF of one case, read by lego.
void check_readers(const Case& c, const fs::path& mjcf_path, const fs::path& urdf_path, std::uint64_t seed) {
  const io::Robot mjcf = io::load_robot(mjcf_path.string()), urdf = io::load_robot(urdf_path.string());
  const kinematics::Model &M = mjcf.model, &U = urdf.model;
  BOOST_TEST_REQUIRE(U.num_joints() == c.model.num_joints());
  BOOST_TEST_REQUIRE(M.num_joints() == c.model.num_joints());
  BOOST_TEST(urdf.name == c.id);
  BOOST_TEST(urdf.warnings.empty());
  for (int j = 0; j < U.num_joints(); ++j) {
    const auto& J = U.joint(j);
    const int m = M.find_joint(J.name), k = c.model.find_joint(J.name);
    BOOST_TEST_REQUIRE(m == j, "joint " << J.name << " at " << j << " in the URDF, " << m << " in the MJCF");
    BOOST_TEST_REQUIRE(k >= 0);
    BOOST_TEST(parent_name(U, j) == parent_name(M, m));
    BOOST_TEST(parent_name(U, j) == parent_name(c.model, k));
    BOOST_TEST(J.limited == M.joint(m).limited);
    BOOST_TEST(J.limited == c.model.joint(k).limited);
    if (J.limited) {  // written as the shortest text of the same double: exact
      BOOST_TEST(J.lower == M.joint(m).lower);
      BOOST_TEST(J.upper == M.joint(m).upper);
      BOOST_TEST(J.lower == c.model.joint(k).lower);
      BOOST_TEST(J.upper == c.model.joint(k).upper);
    }
  }
  // One URDF frame per body of the MJCF and per frame of the model, and nothing else.
  BOOST_TEST(U.num_frames() == M.num_frames() + c.model.num_frames());
  for (int f = 0; f < c.model.num_frames(); ++f) {
    const int u = U.find_frame(c.model.frame(f).name);
    BOOST_TEST_REQUIRE(u >= 0);
    BOOST_TEST(carrier_name(U, u) == carrier_name(c.model, f));
  }
  const xml::Document mjcf_doc = xml::load(mjcf_path.string());
  const MjcfExtras extras = mjcf_extras(mjcf_doc);
  const double at_reference = compare_kinematics(c, mjcf, urdf, extras, {});
  BOOST_TEST(at_reference < tolerance, c.id << " at q = 0: " << at_reference);
  note(worst.reference, at_reference);
  Rng rng(seed);
  for (int k = 0; k < 3; ++k) {
    const double moved = compare_kinematics(c, mjcf, urdf, extras, random_configuration(c.model, rng));
    BOOST_TEST(moved < tolerance, c.id << " at random q: " << moved);
    note(worst.moved, moved);
  }
}

// The URDF's solids against design_mjcf's: a sphere per body, a cylinder per capsule with the same
// ends, the same radii; collision = visual; the inertial of that geometry.
void check_geometry(const Case& c, const fs::path& mjcf_path, const fs::path& urdf_path) {
  const MjcfExtras mj = mjcf_extras(xml::load(mjcf_path.string()));
  const std::map<std::string, UrdfLink> links = urdf_links(xml::load(urdf_path.string()));
  BOOST_TEST(links.size() == mj.bodies.size() + mj.sites.size());
  const double pi = ScalarTraits<double>::pi();
  double dev = 0, mass_dev = 0;
  for (const auto& [body, B] : mj.bodies) {
    const auto it = links.find(link_of_body(body));
    BOOST_TEST_REQUIRE((it != links.end()), "no link for body " << body);
    const UrdfLink& L = it->second;
    BOOST_TEST_REQUIRE(L.visual.size() == 1 + B.capsules.size());
    BOOST_TEST_REQUIRE(L.collision.size() == L.visual.size());
    BOOST_TEST((!L.visual[0].cylinder && L.visual[0].radius == B.sphere && L.visual[0].xyz.isZero()));
    double volume = 4.0 / 3.0 * pi * std::pow(B.sphere, 3);
    for (std::size_t i = 0; i < B.capsules.size(); ++i) {
      const UrdfShape& s = L.visual[i + 1];
      BOOST_TEST_REQUIRE(s.cylinder);
      BOOST_TEST(s.radius == mj.capsule_radius);
      // The cylinder runs along its frame's z, centred at its origin: its ends are the capsule's.
      const Vector3d half = 0.5 * s.length * rotation_from_rpy(s.rpy.x(), s.rpy.y(), s.rpy.z()).col(2);
      dev = std::max({dev, (s.xyz - half).norm(), (s.xyz + half - B.capsules[i]).norm()});
      const UrdfShape& k = L.collision[i + 1];
      BOOST_TEST((k.cylinder && k.radius == s.radius && k.length == s.length && k.xyz == s.xyz && k.rpy == s.rpy));
      volume += pi * s.radius * s.radius * s.length;
    }
    BOOST_TEST_REQUIRE(L.has_inertial);
    mass_dev = std::max(mass_dev, std::abs(L.mass - 1000 * volume) / L.mass);
    // What simulators check: a positive-definite inertia that satisfies the triangle inequality.
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Matrix3d>(L.inertia).eigenvalues();
    BOOST_TEST((e[0] > 0 && e[0] + e[1] >= e[2] * (1 - 1e-12)), body << ": principal inertia " << e.transpose());
  }
  for (const auto& kv : mj.sites) {
    const std::string& site = kv.first;
    const auto it = links.find(site);
    BOOST_TEST_REQUIRE((it != links.end()), "no link for site " << site);
    BOOST_TEST(it->second.visual.size() == 1u);
    BOOST_TEST(it->second.visual[0].radius == mj.site_size);
    BOOST_TEST(it->second.collision.empty());
    BOOST_TEST(!it->second.has_inertial);
  }
  BOOST_TEST(dev < 1e-12, c.id << ": cylinder ends off the capsules by " << dev);
  BOOST_TEST(mass_dev < 1e-12, c.id << ": mass off the geometry's by " << mass_dev);
  note(worst.geometry, dev);
  note(worst.mass, mass_dev);
}

#ifdef LEGO_TEST_HAVE_POPEN
// The exit status and the output (stdout and stderr) of a shell command.
std::pair<int, std::string> run(const std::string& command) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  BOOST_TEST_REQUIRE(pipe != nullptr, "cannot run " << command);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}
#endif

bool have_check_urdf() {
#ifdef LEGO_TEST_HAVE_POPEN
  static const bool found = std::system("command -v check_urdf > /dev/null 2>&1") == 0;
  return found;
#else
  return false;
#endif
}

// check_urdf (urdfdom) parses the file, exits 0 and prints a tree with every link of the file.
void check_with_urdfdom(const fs::path& urdf_path) {
#ifdef LEGO_TEST_HAVE_POPEN
  if (!have_check_urdf()) return;
  const auto [status, output] = run("check_urdf '" + urdf_path.string() + "'");
  BOOST_TEST(status == 0, "check_urdf " << urdf_path << ":\n" << output);
  std::set<std::string> printed, written;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    for (const char* key : {"root Link: ", "):  "}) {
      const std::size_t at = line.find(key);
      if (at == std::string::npos) continue;
      const std::size_t from = at + std::strlen(key);
      printed.insert(line.substr(from, line.find(' ', from) - from));
    }
  }
  for (const auto& [name, link] : urdf_links(xml::load(urdf_path.string()))) written.insert(name);
  BOOST_TEST((printed == written), "check_urdf lists " << printed.size() << " links, the file has " << written.size());
  ++worst.by_urdfdom;
#else
  (void)urdf_path;
#endif
}

#ifdef LEGO_HAVE_MUJOCO
// A MuJoCo model of `path`, `extra` spliced into a URDF's <robot> (MuJoCo reads a <mujoco> element there).
mjModel* mujoco_load(const fs::path& path, const std::string& extra = "") {
  fs::path load = path;
  if (!extra.empty()) {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.insert(text.find('>', text.find("<robot")) + 1, "\n  " + extra);
    load = fs::path(path).replace_extension(".mujoco.urdf");
    write_file(load, text);
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(load.string().c_str(), nullptr, error, sizeof error);
  BOOST_TEST_REQUIRE(m != nullptr, "mj_loadXML " << load << ": " << error);
  if (load != path) fs::remove(load);  // only the files the writers wrote stay for inspection
  return m;
}

Vector3d vec(const mjtNum* p) { return {p[0], p[1], p[2]}; }

// MuJoCo on both files: joints, anchors and axes, the JOI sites and frame bodies at q = 0 and random
// q; the written inertials against MuJoCo's own from the URDF's collision geometry.
void check_with_mujoco(const Case& c, const fs::path& mjcf_path, const fs::path& urdf_path, std::uint64_t seed) {
  mjModel* a = mujoco_load(mjcf_path);
  mjModel* b = mujoco_load(urdf_path, "<mujoco><compiler fusestatic=\"false\"/></mujoco>");
  mjModel* g = mujoco_load(urdf_path, "<mujoco><compiler fusestatic=\"false\" inertiafromgeom=\"true\"/></mujoco>");
  mjData* da = mj_makeData(a);
  mjData* db = mj_makeData(b);
  BOOST_TEST(a->njnt == c.model.num_joints());
  BOOST_TEST(b->njnt == c.model.num_joints());
  Rng rng(seed);
  double dev = 0;
  for (int k = 0; k < 3; ++k) {
    const std::map<std::string, double> q = k == 0 ? std::map<std::string, double>{} : random_configuration(c.model, rng);
    for (const auto& [name, value] : q) {
      da->qpos[a->jnt_qposadr[mj_name2id(a, mjOBJ_JOINT, name.c_str())]] = value;
      db->qpos[b->jnt_qposadr[mj_name2id(b, mjOBJ_JOINT, name.c_str())]] = value;
    }
    mj_kinematics(a, da);
    mj_kinematics(b, db);
    for (int j = 0; j < c.model.num_joints(); ++j) {
      const char* name = c.model.joint(j).name.c_str();
      const int ja = mj_name2id(a, mjOBJ_JOINT, name), jb = mj_name2id(b, mjOBJ_JOINT, name);
      BOOST_TEST_REQUIRE((ja >= 0 && jb >= 0));
      dev = std::max({dev, (vec(da->xanchor + 3 * ja) - vec(db->xanchor + 3 * jb)).norm(),
                      (vec(da->xaxis + 3 * ja) - vec(db->xaxis + 3 * jb)).norm()});
    }
    for (const auto& F : c.model.frames()) {
      const int s = mj_name2id(a, mjOBJ_SITE, F.name.c_str()), f = mj_name2id(b, mjOBJ_BODY, F.name.c_str());
      BOOST_TEST_REQUIRE((s >= 0 && f >= 0));
      dev = std::max(dev, (vec(da->site_xpos + 3 * s) - vec(db->xpos + 3 * f)).norm());
    }
  }
  BOOST_TEST(dev < tolerance, c.id << ": MuJoCo on the URDF against MuJoCo on the MJCF: " << dev);
  note(worst.mujoco, dev);
  // Written inertials against MuJoCo's inertiafromgeom (the URDF's collision geometry, density 1000).
  double inertia_dev = 0;
  auto tensor = [](const mjModel* m, int body) {
    mjtNum R[9];
    mju_quat2Mat(R, m->body_iquat + 4 * body);
    const Matrix3d Rm = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(R);
    return Matrix3d(Rm * vec(m->body_inertia + 3 * body).asDiagonal() * Rm.transpose());
  };
  std::vector<std::string> links{"base"};
  for (const auto& J : c.model.joints()) links.push_back(report::urdf_link_name(J.name));
  for (const std::string& link : links) {
    const int i = mj_name2id(b, mjOBJ_BODY, link.c_str()), k = mj_name2id(g, mjOBJ_BODY, link.c_str());
    BOOST_TEST_REQUIRE((i >= 0 && k >= 0));
    const Matrix3d Ib = tensor(b, i), Ig = tensor(g, k);
    inertia_dev = std::max({inertia_dev, std::abs(b->body_mass[i] - g->body_mass[k]) / g->body_mass[k],
                            (vec(b->body_ipos + 3 * i) - vec(g->body_ipos + 3 * k)).norm(),
                            (Ib - Ig).norm() / Ig.norm()});
  }
  BOOST_TEST(inertia_dev < 1e-9, c.id << ": written inertials against MuJoCo's inertiafromgeom: " << inertia_dev);
  note(worst.mujoco_inertia, inertia_dev);
  ++worst.by_mujoco;
  mj_deleteData(da);
  mj_deleteData(db);
  mj_deleteModel(a);
  mj_deleteModel(b);
  mj_deleteModel(g);
}
#endif

}  // namespace

BOOST_AUTO_TEST_CASE(urdf_is_the_twin_of_design_mjcf) {
  const fs::path dir = output_dir();
  if (!have_check_urdf()) BOOST_TEST_MESSAGE("check_urdf (urdfdom, Debian liburdfdom-tools) not found: urdfdom checks skipped");
#ifndef LEGO_HAVE_MUJOCO
  BOOST_TEST_MESSAGE("MuJoCo not found: MuJoCo checks skipped");
#endif
  for (std::size_t i = 0; i < cases().size(); ++i) {
    const Case& c = cases()[i];
    BOOST_TEST_CONTEXT(c.id) {
      const fs::path mjcf = dir / (c.id + ".xml"), urdf = dir / (c.id + ".urdf");
      write_file(mjcf, report::design_mjcf(c.model, c.id, c.scale));
      write_file(urdf, report::design_urdf(c.model, c.id, c.scale));
      check_readers(c, mjcf, urdf, Rng::derive_seed(7, i));
      check_geometry(c, mjcf, urdf);
      check_with_urdfdom(urdf);
#ifdef LEGO_HAVE_MUJOCO
      check_with_mujoco(c, mjcf, urdf, Rng::derive_seed(11, i));
#endif
    }
  }
  BOOST_TEST_MESSAGE(cases().size() << " designs; largest deviations: URDF–MJCF at q = 0 " << worst.reference
                                    << ", at random q " << worst.moved << "; URDF against the scaled model " << worst.model
                                    << "; cylinder ends " << worst.geometry << "; relative mass " << worst.mass
                                    << "; MuJoCo URDF–MJCF " << worst.mujoco << "; MuJoCo inertiafromgeom "
                                    << worst.mujoco_inertia << "; " << worst.by_urdfdom << " URDFs checked by check_urdf, "
                                    << worst.by_mujoco << " pairs by MuJoCo");
}

BOOST_AUTO_TEST_CASE(names_of_links_and_joints) {
  const Case& c = cases().front();
  const xml::Document doc = xml::parse(report::design_urdf(c.model, c.id, c.scale), "names.urdf");
  std::set<std::string> links, joints;
  std::map<std::string, std::string> type;
  for (const xml::Element& e : xml::children(doc.root())) {
    const std::string name(e.value_or("name", ""));
    if (e.name() == "link") links.insert(name);
    if (e.name() == "joint") joints.insert(name), type[name] = std::string(e.value_or("type", ""));
  }
  BOOST_TEST(links.count("base") == 1u);
  for (const auto& J : c.model.joints()) {
    BOOST_TEST(links.count(report::urdf_link_name(J.name)) == 1u);
    BOOST_TEST(type[J.name] == "revolute");
  }
  for (const auto& F : c.model.frames()) {
    BOOST_TEST(links.count(F.name) == 1u);  // TF frames l_shoulder ... r_wrist
    BOOST_TEST(type[report::urdf_frame_joint_name(F.name)] == "fixed");
  }
  std::vector<std::string> both;
  std::set_intersection(links.begin(), links.end(), joints.begin(), joints.end(), std::back_inserter(both));
  BOOST_TEST(both.empty());
  BOOST_TEST(links.size() == std::size_t(1 + c.model.num_joints() + c.model.num_frames()));
}

BOOST_AUTO_TEST_CASE(unlimited_joints_are_continuous) {
  Rng rng(3);
  const kinematics::Model m = testing::random_tree(rng, 12, 0.0).model();
  const std::string text = report::design_urdf(m, "tree", 1.0);
  const io::Robot r = io::parse_urdf(text, "tree.urdf");
  const xml::Document doc = xml::parse(text, "tree.urdf");
  int continuous = 0;
  for (const xml::Element& e : xml::children(doc.root())) {
    if (e.name() != "joint" || e.value_or("type", "") == "fixed") continue;
    const auto& J = m.joint(m.find_joint(std::string(e.value_or("name", ""))));
    BOOST_TEST(e.value_or("type", "") == (J.limited ? "revolute" : "continuous"));
    BOOST_TEST((e.child("limit") != nullptr) == J.limited);
    if (const xml::Element* l = e.child("limit")) {
      BOOST_TEST(l->number(*l->attribute("effort")) == report::design_urdf_effort);
      BOOST_TEST(l->number(*l->attribute("velocity")) == report::design_urdf_velocity);
    }
    continuous += !J.limited;
  }
  BOOST_TEST(continuous > 0);
  for (int j = 0; j < m.num_joints(); ++j) BOOST_TEST(r.model.joint(r.model.find_joint(m.joint(j).name)).limited == m.joint(j).limited);
}

BOOST_AUTO_TEST_CASE(float_model_writes_what_it_holds) {
  const Case& c = cases().front();
  const kinematics::ModelTpl<float> f = c.model.cast<float>();
  const io::Robot r = io::parse_urdf(report::design_urdf(f, c.id, float(c.scale)), "float.urdf");
  BOOST_TEST_REQUIRE(r.model.num_joints() == f.num_joints());
  for (int j = 0; j < f.num_joints(); ++j) {
    BOOST_TEST((r.model.joint(j).axis - f.joint(j).axis.cast<double>()).norm() < 1e-7);
    BOOST_TEST((r.model.joint(j).anchor - double(float(c.scale)) * f.joint(j).anchor.cast<double>()).norm() < 1e-6);
    BOOST_TEST(r.model.joint(j).upper == double(f.joint(j).upper));  // a float's double, written exactly
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(cylinder_rpy_takes_z_onto_the_segment, S, Scalars) {
  using V = Vector3<S>;
  const S eps = ScalarTraits<S>::epsilon();
  std::vector<V> directions = {V::UnitX(), V::UnitY(), V::UnitZ(), -V::UnitX(), -V::UnitY(), -V::UnitZ(),
                               V(1, 1, 1).normalized(), V(0, -1, -1e-30f).normalized(), V(-1e-20f, 1, 0).normalized()};
  Rng rng(5);
  for (int k = 0; k < 200; ++k) directions.push_back(testing::random_unit(rng).cast<S>());
  S dev = 0;
  for (const V& d : directions) {
    const V rpy = report::detail::rpy_z_onto(d);
    BOOST_TEST(rpy.z() == S(0));
    dev = std::max(dev, (rotation_from_rpy(rpy.x(), rpy.y(), rpy.z()).col(2) - d).norm());
  }
  BOOST_TEST(dev < 8 * eps);
  // Worked values: x needs a quarter turn in pitch, y a quarter turn back in roll, −z a half turn in pitch.
  const S pi = ScalarTraits<S>::pi();
  BOOST_TEST((report::detail::rpy_z_onto<S>(V::UnitX()) - V(0, pi / 2, 0)).norm() < 4 * eps);
  BOOST_TEST((report::detail::rpy_z_onto<S>(V::UnitY()) - V(-pi / 2, 0, 0)).norm() < 4 * eps);
  const V down = report::detail::rpy_z_onto<S>(V(0, 0, -1));
  BOOST_TEST((std::abs(down.x()) + std::abs(std::abs(down.y()) - pi) + std::abs(down.z())) < 4 * eps);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(rpy_from_rotation_gives_the_rotation_back, S, Scalars) {
  using M = Matrix3<S>;
  const S eps = ScalarTraits<S>::epsilon(), pi = ScalarTraits<S>::pi();
  std::vector<M> rotations = {M::Identity()};
  for (int a = 0; a < 3; ++a) rotations.push_back(Eigen::AngleAxis<S>(pi, Vector3<S>::Unit(a)).toRotationMatrix());
  Rng rng(9);
  for (int k = 0; k < 200; ++k) rotations.push_back(testing::random_rotation(rng).cast<S>());
  // At and near gimbal lock (pitch = ±π/2), where roll and yaw share one angle.
  for (S pitch : {pi / 2, -pi / 2, pi / 2 - S(1e-5), -pi / 2 + S(3e-8), pi / 2 + S(1e-6)})
    for (int k = 0; k < 20; ++k)
      rotations.push_back(rotation_from_rpy(S(rng.uniform(-3.1, 3.1)), pitch, S(rng.uniform(-3.1, 3.1))));
  S dev = 0;
  for (const M& R : rotations) {
    const Vector3<S> rpy = report::detail::rpy_from_rotation(R);
    BOOST_TEST((std::abs(rpy.y()) <= pi / 2 * (1 + eps)));
    dev = std::max(dev, (rotation_from_rpy(rpy.x(), rpy.y(), rpy.z()) - R).norm());
  }
  BOOST_TEST(dev < 16 * eps);
  // Away from gimbal lock the angles themselves come back.
  const Vector3<S> angles(S(0.3), S(-1.2), S(2.5));
  BOOST_TEST((report::detail::rpy_from_rotation<S>(rotation_from_rpy(angles.x(), angles.y(), angles.z())) - angles).norm() < 16 * eps);
}

BOOST_AUTO_TEST_CASE(bad_input_throws) {
  const Case& c = cases().front();
  for (double scale : {0.0, -0.124, std::nan(""), HUGE_VAL})
    BOOST_CHECK_THROW(report::design_urdf(c.model, c.id, scale), InvalidArgument);
  BOOST_CHECK_THROW(report::design_urdf(c.model, "", c.scale), InvalidArgument);
  auto with = [&](auto edit) {
    std::vector<kinematics::Joint> joints = c.model.joints();
    std::vector<kinematics::Frame> frames = c.model.frames();
    edit(joints, frames);
    return kinematics::Model(joints, frames);
  };
  using Js = std::vector<kinematics::Joint>;
  using Fs = std::vector<kinematics::Frame>;
  const std::vector<kinematics::Model> bad = {
      with([](Js& j, Fs&) { j[1].type = kinematics::JointType::prismatic; }),
      with([](Js& j, Fs&) { j[1].reference = 0.1; }),
      with([](Js& j, Fs&) { j[1].lower = j[1].upper = 0; }),
      with([](Js& j, Fs&) { j[1].name = ""; }),
      with([](Js& j, Fs&) { j[1].name = j[0].name; }),
      with([](Js& j, Fs&) { j[1].name = "base"; }),
      with([](Js& j, Fs&) { j[1].name = j[0].name + "_link"; }),
      with([](Js&, Fs& f) { f[1].name = f[0].name; }),
      with([](Js& j, Fs& f) { f[0].name = j[0].name; }),
      with([](Js& j, Fs& f) { j[0].name = f[0].name + "_fixed"; }),
  };
  for (const auto& m : bad) BOOST_CHECK_THROW(report::design_urdf(m, c.id, c.scale), InvalidArgument);
  // The message names the offender.
  try {
    report::design_urdf(bad[5], c.id, c.scale);
    BOOST_FAIL("expected InvalidArgument");
  } catch (const InvalidArgument& e) {
    BOOST_TEST(std::string(e.what()).find("'base'") != std::string::npos, e.what());
  }
}

}  // namespace urdf_cases

// Self-collision with MuJoCo as the referee: decoded designs of the dataset retarget the embedded
// motions (plain and collision-aware IK); every frame replayed on design_mjcf's file in MuJoCo
// (mj_forward, contacts within a margin): the frames MuJoCo finds penetrating are exactly lego's, and
// lego's minimum clearance equals MuJoCo's smallest contact distance to 1e-6 m wherever either sees a
// pair within the margin; every contact is between capsules of a pair lego checks.
namespace collision_cases {
#ifdef LEGO_HAVE_MUJOCO
struct Tally {
  int frames = 0, penetrating = 0, compared = 0;
  double worst = 0;
};

void referee(const design::DecodedDesign& d, const std::string& id, const retarget::HumanMotion& motion, bool avoid, Tally& tally) {
  const double scale = report::base_to_neck_scale(d.model, 0.124);
  const fs::path path = fs::temp_directory_path() / ("lego_test_collision_" + id + ".xml");
  std::ofstream(path) << report::design_mjcf(d.model, id, scale);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
  BOOST_TEST_REQUIRE(m != nullptr, "mj_loadXML: " << error);
  const double margin = 0.05;  // metres: well above the clearances compared
  for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = margin;
  mjData* md = mj_makeData(m);

  const geometry::CollisionModel cm = design::design_collision_model(d.model);
  std::set<std::pair<std::string, std::string>> checked;
  for (const auto& p : cm.pairs()) {
    checked.insert({cm.capsules()[p[0]].name, cm.capsules()[p[1]].name});
    checked.insert({cm.capsules()[p[1]].name, cm.capsules()[p[0]].name});
  }
  retarget::RetargetWorkspace ws(d.model, {}, cm);
  retarget::RetargetOptions options;
  options.collision.enabled = avoid;
  retarget::RetargetResult r;
  retarget::retarget(d.model, ws, motion, r, options);
  std::vector<int> address(std::size_t(d.model.num_joints()));
  for (int j = 0; j < d.model.num_joints(); ++j) {
    const int id_j = mj_name2id(m, mjOBJ_JOINT, d.model.joint(j).name.c_str());
    BOOST_TEST_REQUIRE(id_j >= 0);
    address[std::size_t(j)] = m->jnt_qposadr[id_j];
  }
  for (int f = 0; f < r.num_frames(); ++f) {
    for (int j = 0; j < d.model.num_joints(); ++j) md->qpos[address[std::size_t(j)]] = r.joints(j, f) - d.model.joint(j).reference;
    mj_forward(m, md);
    double closest = std::numeric_limits<double>::infinity();
    for (int c = 0; c < md->ncon; ++c) {
      const mjContact& k = md->contact[c];
      closest = std::min(closest, double(k.dist));
      const std::string a = mj_id2name(m, mjOBJ_GEOM, k.geom1) ? mj_id2name(m, mjOBJ_GEOM, k.geom1) : "?";
      const std::string b = mj_id2name(m, mjOBJ_GEOM, k.geom2) ? mj_id2name(m, mjOBJ_GEOM, k.geom2) : "?";
      BOOST_TEST(checked.count({a, b}) == 1u, id << " frame " << f << ": MuJoCo collides " << a << " with " << b << ", a pair lego does not check");
    }
    const double lego = scale * r.clearance[std::size_t(f)];
    const bool lego_in = lego < 0, mujoco_in = closest < 0;
    BOOST_TEST(lego_in == mujoco_in, id << " frame " << f << ": lego clearance " << lego << " m, MuJoCo " << closest << " m");
    if (lego < margin - 1e-6 || md->ncon > 0) {
      BOOST_TEST(std::abs(lego - closest) < 1e-6, id << " frame " << f << ": lego clearance " << lego << " m, MuJoCo " << closest << " m");
      tally.worst = std::max(tally.worst, std::abs(lego - closest));
      ++tally.compared;
    }
    tally.penetrating += int(lego_in);
    ++tally.frames;
  }
  BOOST_TEST(r.collision_frames == int(std::count_if(r.clearance.begin(), r.clearance.end(), [](double c) { return c < 0; })));
  mj_deleteData(md);
  mj_deleteModel(m);
  fs::remove(path);
}
#endif

BOOST_AUTO_TEST_CASE(self_collision_agrees_with_mujoco) {
#ifdef LEGO_HAVE_MUJOCO
  const io::CsvTable t = dataset();
  std::vector<retarget::HumanMotion> motions;
  for (const char* id : {"141_16", "18_15", "79_02"})
    motions.push_back(pipeline::load_motion_file(std::string(LEGO_SOURCE_DIR) + "/data/motions/" + id + "_joi.csv"));
  Tally plain, aware;
  for (Eigen::Index row = 0; row < t.values.rows(); row += 3) {
    const design::DecodedDesign d = design::decode_screw(Eigen::VectorXd(t.values.row(row).transpose()));
    for (std::size_t k = 0; k < motions.size(); ++k) {
      referee(d, t.ids[std::size_t(row)] + "_" + std::to_string(k), motions[k], false, plain);
      referee(d, t.ids[std::size_t(row)] + "_" + std::to_string(k) + "_aware", motions[k], true, aware);
    }
  }
  BOOST_TEST_MESSAGE("self-collision vs MuJoCo: plain IK " << plain.penetrating << " of " << plain.frames << " frames in collision, "
                     << plain.compared << " compared, worst " << plain.worst << " m; collision-aware IK " << aware.penetrating
                     << " of " << aware.frames << ", " << aware.compared << " compared, worst " << aware.worst << " m");
  BOOST_TEST(plain.penetrating > 0);           // the referee saw collisions to agree on
  BOOST_TEST(aware.penetrating < plain.penetrating);  // and the collision-aware IK removes most of them
  BOOST_TEST(plain.compared > 100);
#else
  BOOST_TEST_MESSAGE("MuJoCo not found: the self-collision referee is skipped");
#endif
}
}  // namespace collision_cases

// Dynamics of designs with MuJoCo as the referee: design_dynamic_model's masses, centres of mass and
// inertias are those MuJoCo computes from design_mjcf's geoms (the file forced to inertiafromgeom;
// MuJoCo diagonalises each body's inertia to an absolute 1e-12 in each step, 1e-10 kg·m² here), and the torques along a
// retargeted motion (central differences at the frame rate, gravity −9.81 along z, no damping or
// armature) are mj_inverse's on the file as written to 1e-9 relative (to max(1 N·m, |τ|∞)).
namespace dynamics_cases {
#ifdef LEGO_HAVE_MUJOCO
mjModel* load_text(const std::string& text, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("lego_test_dynamics_" + name + ".xml");
  std::ofstream(path) << text;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
  fs::remove(path);
  BOOST_TEST_REQUIRE(m != nullptr, "mj_loadXML: " << error);
  return m;
}
#endif

BOOST_AUTO_TEST_CASE(design_torques_agree_with_mujoco) {
#ifdef LEGO_HAVE_MUJOCO
  const io::CsvTable t = dataset();
  const retarget::HumanMotion dance = pipeline::load_motion_file(std::string(LEGO_SOURCE_DIR) + "/data/motions/18_15_joi.csv");
  double worst_mass = 0, worst_inertia = 0, worst_tau = 0;
  int frames = 0;
  for (Eigen::Index row = 0; row < t.values.rows(); row += 4) {
    const std::string id = t.ids[std::size_t(row)];
    const design::DecodedDesign d = design::decode_screw(Eigen::VectorXd(t.values.row(row).transpose()));
    const double scale = report::base_to_neck_scale(d.model, 0.124);
    const kinematics::Model dyn = design::design_dynamic_model(d.model, scale);
    std::string text = report::design_mjcf(d.model, id, scale);
    const std::string compiler = "<compiler angle=\"radian\"";
    BOOST_TEST_REQUIRE(text.find(compiler) != std::string::npos);
    std::string from_geoms = text;
    from_geoms.replace(from_geoms.find(compiler), compiler.size(), compiler + " inertiafromgeom=\"true\"");
    mjModel* g = load_text(from_geoms, id + "_geoms");
    mjData* gd = mj_makeData(g);
    mj_kinematics(g, gd);
    for (int j = 0; j < dyn.num_joints(); ++j) {
      const int b = mj_name2id(g, mjOBJ_BODY, dyn.joint(j).name.c_str());
      BOOST_TEST_REQUIRE(b > 0);
      const kinematics::Inertia& I = dyn.inertia(j);
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = gd->ximat[9 * b + 3 * r + c];
      const Eigen::Matrix3d Iw = R * Eigen::Vector3d(g->body_inertia[3 * b], g->body_inertia[3 * b + 1], g->body_inertia[3 * b + 2]).asDiagonal() * R.transpose();
      const Eigen::Vector3d com(gd->xipos[3 * b], gd->xipos[3 * b + 1], gd->xipos[3 * b + 2]);
      worst_mass = std::max({worst_mass, std::abs(I.mass - g->body_mass[b]) / I.mass, (I.com - com).norm() / 0.124});
      worst_inertia = std::max(worst_inertia, (I.rotational - Iw).cwiseAbs().maxCoeff());
    }
    mj_deleteData(gd);
    mj_deleteModel(g);

    mjModel* m = load_text(text, id);
    m->opt.gravity[0] = m->opt.gravity[1] = 0;
    m->opt.gravity[2] = -9.81;
    m->opt.disableflags |= mjDSBL_PASSIVE | mjDSBL_CONSTRAINT;
    mjData* md = mj_makeData(m);
    retarget::RetargetWorkspace ws(d.model);
    retarget::RetargetResult r;
    retarget::retarget(d.model, ws, dance, r);
    kinematics::Data data(dyn);
    dynamics::TrajectoryTorques tt;
    dynamics::trajectory_torques(dyn, data, r.joints, dance.frame_time, dynamics::standard_gravity(), tt);
    BOOST_TEST_REQUIRE(tt.num_samples() == r.num_frames() - 2);
    std::vector<int> dof(std::size_t(dyn.num_joints())), adr(dof.size());
    for (int j = 0; j < dyn.num_joints(); ++j) {
      const int id_j = mj_name2id(m, mjOBJ_JOINT, dyn.joint(j).name.c_str());
      dof[std::size_t(j)] = m->jnt_dofadr[id_j];
      adr[std::size_t(j)] = m->jnt_qposadr[id_j];
    }
    const double h = dance.frame_time;
    for (int k = 0; k < tt.num_samples(); ++k) {
      for (int j = 0; j < dyn.num_joints(); ++j) {
        const double a = r.joints(j, k), b = r.joints(j, k + 1), c = r.joints(j, k + 2);
        md->qpos[adr[std::size_t(j)]] = b;
        md->qvel[dof[std::size_t(j)]] = (c - a) / (2 * h);
        md->qacc[dof[std::size_t(j)]] = (c - 2 * b + a) / (h * h);
      }
      mj_inverse(m, md);
      double scale_tau = 1;
      for (int j = 0; j < dyn.num_joints(); ++j) scale_tau = std::max(scale_tau, std::abs(tt.tau(j, k)));
      for (int j = 0; j < dyn.num_joints(); ++j)
        worst_tau = std::max(worst_tau, std::abs(tt.tau(j, k) - md->qfrc_inverse[dof[std::size_t(j)]]) / scale_tau);
      ++frames;
    }
    mj_deleteData(md);
    mj_deleteModel(m);
  }
  BOOST_TEST(worst_mass < 1e-12);
  BOOST_TEST(worst_inertia < 1e-10);  // of inertias up to 1e-4 kg m2: MuJoCo's diagonalisation, not lego's formula
  BOOST_TEST(worst_tau < 1e-9);
  BOOST_TEST_MESSAGE("design dynamics vs MuJoCo: masses and centres " << worst_mass << " relative, inertias " << worst_inertia
                     << " kg m2, torques " << worst_tau << " relative over " << frames << " frames");
#else
  BOOST_TEST_MESSAGE("MuJoCo not found: the dynamics referee is skipped");
#endif
}
}  // namespace dynamics_cases
