#pragma once
// For the MuJoCo comparisons only (tests and bench_io), never for lego: a copy of a robot file
// that MuJoCo 2.2.2 accepts. It keeps exactly what shapes the kinematic tree (bodies, their
// poses, joints, default classes of joints, compiler angle/eulerseq) and the actuators on joints
// with what bounds their force (transmission, class, gear, ranges and limited flags, gain, bias and
// dynamics types, kp / kv / area / diameter / range; their defaults too), and drops what 2.2.2
// rejects or cannot load: meshes and all geometry, assets, other actuators, sensors, tendons,
// equality constraints, options, newer attributes. Includes are inlined, each <frame> becomes a joint-less
// body named "__frame_N" carrying the same pos/orientation/childclass, every body gets a unit
// inertial, and autolimits is made explicit. URDF: links lose visual/collision (unit inertial),
// joints keep origin/axis/parent/child/limit, plus a <mujoco><compiler fusestatic="false"/> block.
// Masses::from_file (the dynamics comparison) keeps the file's mass properties instead of the unit
// inertials: the <inertial> elements as written, the compiler's inertia settings, and, in the bodies
// whose mass comes from their geoms (no <inertial> under inertiafromgeom="auto", every body under
// "true"; a <frame>'s geoms belong to its body), the primitive geoms (mass-relevant attributes only;
// a geom naming a mesh, an hfield or a plane dropped) and the default classes of geoms. A full
// inertia tensor (MJCF fullinertia, URDF off-diagonal products) is written in its principal axes,
// computed here (MJCF quat + diaginertia; URDF origin rpy turned by the axes, diagonal inertia):
// MuJoCo 2.2.2's own diagonalisation (mju_eig3) stops at an absolute off-diagonal of 1e-12 and leaves
// errors up to 3e-9 kg m² on the shared robots (alex's SpineYawLink), a million times the rounding.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "lego/io/xml.hpp"
#include "lego/lie/so3.hpp"

namespace lego_test {

namespace xml = lego::io::xml;

class MujocoCopy {
 public:
  // What the copy's bodies weigh: a unit inertial each (kinematics only), or what the file says.
  enum class Masses { unit, from_file };

  // The copy's text for the robot file at `path` (MJCF or URDF, by root element).
  static std::string make(const std::string& path, Masses masses = Masses::unit) {
    MujocoCopy c(path);
    c.masses_ = masses;
    c.docs_.push_back(std::make_unique<xml::Document>(xml::load(path)));
    const xml::Element& root = c.docs_.back()->root();
    if (root.name() == "robot") c.urdf(root);
    else c.mjcf(root);
    return c.out_;
  }
  // Writes the copy of `path` to `out_path` and returns out_path.
  static std::string write(const std::string& path, const std::string& out_path, Masses masses = Masses::unit) {
    const std::string text = make(path, masses);
    std::filesystem::create_directories(std::filesystem::path(out_path).parent_path());
    std::FILE* f = std::fopen(out_path.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + out_path);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    return out_path;
  }

 private:
  explicit MujocoCopy(const std::string& path) : dir_(std::filesystem::path(path).parent_path()) {}

  void attr(std::string_view name, std::string_view value) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    for (char ch : value) {
      switch (ch) {
        case '&': out_ += "&amp;"; break;
        case '<': out_ += "&lt;"; break;
        case '>': out_ += "&gt;"; break;
        case '"': out_ += "&quot;"; break;
        default: out_ += ch;
      }
    }
    out_ += '"';
  }
  void keep(const xml::Element& e, std::initializer_list<std::string_view> names) {
    for (const xml::Attribute* a = e.attributes_begin(); a != e.attributes_end(); ++a)
      for (std::string_view n : names)
        if (a->name == n) attr(a->name, a->value);
  }

  template <class F>
  void each(const xml::Element& e, F&& f) {
    for (const xml::Element& c : xml::children(e)) {
      if (c.name() != "include") {
        f(c);
        continue;
      }
      const std::filesystem::path target = dir_ / std::string(c.value_or("file", ""));
      docs_.push_back(std::make_unique<xml::Document>(xml::load(target.lexically_normal().string())));
      each(docs_.back()->root(), f);
    }
  }

  // ---- MJCF ----
  void mjcf(const xml::Element& root) {
    std::string angle = "degree", seq = "xyz", autolimits = "true";
    // The inertia settings, merged over the <compiler> elements (from_file only).
    const char* inertia_names[] = {"inertiafromgeom", "inertiagrouprange", "boundmass", "boundinertia", "balanceinertia",
                                   "settotalmass"};
    std::string inertia[6];
    each(root, [&](const xml::Element& c) {
      if (c.name() != "compiler") return;
      angle = std::string(c.value_or("angle", angle));
      seq = std::string(c.value_or("eulerseq", seq));
      autolimits = std::string(c.value_or("autolimits", autolimits));
      for (int i = 0; i < 6; ++i) inertia[i] = std::string(c.value_or(inertia_names[i], inertia[i]));
    });
    out_ += "<mujoco";
    keep(root, {"model"});
    out_ += ">\n<compiler";
    attr("angle", angle);
    attr("eulerseq", seq);
    attr("autolimits", autolimits);
    if (masses_ == Masses::unit) {
      attr("inertiafromgeom", "false");
    } else {
      inertia_from_geoms_ = inertia[0] != "false";
      geoms_always_ = inertia[0] == "true";
      for (int i = 0; i < 6; ++i)
        if (!inertia[i].empty()) attr(inertia_names[i], inertia[i]);
    }
    out_ += "/>\n";
    each(root, [&](const xml::Element& c) {
      if (c.name() == "default") defaults(c);
    });
    each(root, [&](const xml::Element& c) {
      if (c.name() != "worldbody") return;
      out_ += "<worldbody>\n";
      tree(c);
      out_ += "</worldbody>\n";
    });
    each(root, [&](const xml::Element& c) {
      if (c.name() != "actuator") return;
      out_ += "<actuator>\n";
      each(c, [&](const xml::Element& a) {
        if (a.attribute("joint") || a.attribute("jointinparent")) actuator(a);
      });
      out_ += "</actuator>\n";
    });
    out_ += "</mujoco>\n";
  }
  void defaults(const xml::Element& d) {
    out_ += "<default";
    keep(d, {"class"});
    out_ += ">\n";
    each(d, [&](const xml::Element& c) {
      if (c.name() == "default") {
        defaults(c);
      } else if (c.name() == "joint") {
        out_ += "<joint";
        keep(c, {"type", "pos", "axis", "range", "limited", "ref"});
        out_ += "/>\n";
      } else if (c.name() == "geom" && masses_ == Masses::from_file) {
        out_ += "<geom";
        keep_geom_attributes(c);
        out_ += "/>\n";
      } else {
        actuator(c);
      }
    });
    out_ += "</default>\n";
  }
  // An actuator element of MuJoCo 2.2.2 (in <actuator> or <default>) with what bounds its force;
  // nothing for other elements.
  void actuator(const xml::Element& a) {
    const std::string_view n = a.name();
    if (n != "general" && n != "motor" && n != "position" && n != "velocity" && n != "intvelocity" && n != "damper" &&
        n != "cylinder" && n != "muscle")
      return;
    out_ += "<" + std::string(n);
    keep(a, {"name", "class", "joint", "jointinparent", "gear", "ctrllimited", "ctrlrange", "forcelimited", "forcerange"});
    if (n == "general") keep(a, {"gaintype", "biastype", "dyntype", "gainprm"});
    if (n == "position" || n == "intvelocity") keep(a, {"kp"});
    if (n == "intvelocity") keep(a, {"actrange"});
    if (n == "velocity" || n == "damper") keep(a, {"kv"});
    if (n == "cylinder") keep(a, {"area", "diameter"});
    if (n == "muscle") keep(a, {"range"});
    out_ += "/>\n";
  }
  static std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  static std::string nums(std::initializer_list<double> v) {
    std::string out;
    for (double x : v) out += (out.empty() ? "" : " ") + num(x);
    return out;
  }
  // The principal axes R (a rotation) and moments d of the symmetric I = R diag(d) Rᵀ, turned after
  // `frame` by the signed permutation of the axes that keeps frame·R furthest from the roll-pitch-yaw
  // singularity (|pitch| = 90°).
  static std::pair<Eigen::Matrix3d, Eigen::Vector3d> principal_axes(const Eigen::Matrix3d& I,
                                                                    const Eigen::Matrix3d& frame = Eigen::Matrix3d::Identity()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    const Eigen::Matrix3d V = eig.eigenvectors();
    const Eigen::Vector3d d = eig.eigenvalues();
    std::pair<Eigen::Matrix3d, Eigen::Vector3d> best;
    double best_pitch = 2;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
      for (int signs = 0; signs < 8; ++signs) {
        Eigen::Matrix3d R;
        Eigen::Vector3d m;
        for (int c = 0; c < 3; ++c) {
          R.col(c) = ((signs >> c) & 1 ? -1.0 : 1.0) * V.col(p[c]);
          m[c] = d[p[c]];
        }
        if (R.determinant() < 0) continue;
        const double pitch = std::abs((frame * R)(2, 0));
        if (pitch < best_pitch) best_pitch = pitch, best = {R, m};
      }
    return best;
  }
  // <inertial> of an MJCF body: as written, or a fullinertia in principal axes (see the top).
  void mjcf_inertial(const xml::Element& k) {
    out_ += "<inertial";
    const xml::Attribute* full = k.attribute("fullinertia");
    if (!full) {
      keep(k, {"pos", "quat", "axisangle", "euler", "xyaxes", "zaxis", "mass", "diaginertia"});
    } else {
      keep(k, {"pos", "mass"});
      double f[6];  // ixx iyy izz ixy ixz iyz
      k.numbers(*full, f, 6);
      Eigen::Matrix3d I;
      I << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
      const auto [R, m] = principal_axes(I);
      const Eigen::Quaterniond q(R);
      attr("quat", nums({q.w(), q.x(), q.y(), q.z()}));
      attr("diaginertia", nums({m[0], m[1], m[2]}));
    }
    out_ += "/>\n";
  }
  // <inertial> of a URDF link: as written, or with a full tensor in principal axes (see the top).
  void urdf_inertial(const xml::Element& in) {
    out_ += "<inertial>";
    const xml::Element* origin = in.child("origin");
    const xml::Element* inertia = in.child("inertia");
    double v[6] = {0, 0, 0, 0, 0, 0};  // ixx ixy ixz iyy iyz izz
    const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    if (inertia)
      for (int i = 0; i < 6; ++i) v[i] = inertia->number_or(names[i], 0);
    if (const xml::Element* mass = in.child("mass")) {
      out_ += "<mass";
      keep(*mass, {"value"});
      out_ += "/>";
    }
    if (!inertia || (v[1] == 0 && v[2] == 0 && v[4] == 0)) {
      if (origin) {
        out_ += "<origin";
        keep(*origin, {"xyz", "rpy"});
        out_ += "/>";
      }
      if (inertia) {
        out_ += "<inertia";
        keep(*inertia, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
        out_ += "/>";
      }
    } else {
      double rpy[3] = {0, 0, 0};
      if (origin)
        if (const xml::Attribute* a = origin->attribute("rpy")) origin->numbers(*a, rpy, 3);
      const Eigen::Matrix3d frame = lego::rotation_from_rpy(rpy[0], rpy[1], rpy[2]);
      Eigen::Matrix3d I;
      I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
      const auto [R, m] = principal_axes(I, frame);
      const Eigen::Matrix3d F = frame * R;  // = Rz(yaw) Ry(pitch) Rx(roll)
      out_ += "<origin";
      if (origin) keep(*origin, {"xyz"});
      attr("rpy", nums({std::atan2(F(2, 1), F(2, 2)), std::atan2(-F(2, 0), std::hypot(F(2, 1), F(2, 2))),
                        std::atan2(F(1, 0), F(0, 0))}));
      out_ += "/><inertia";
      attr("ixx", num(m[0]));
      attr("ixy", "0");
      attr("ixz", "0");
      attr("iyy", num(m[1]));
      attr("iyz", "0");
      attr("izz", num(m[2]));
      out_ += "/>";
    }
    out_ += "</inertial>";
  }

  // What decides a geom's mass and where it sits.
  void keep_geom_attributes(const xml::Element& g) {
    keep(g, {"type", "size", "pos", "quat", "axisangle", "euler", "xyaxes", "zaxis", "fromto", "density", "mass", "group"});
  }
  static bool primitive(const xml::Element& g) {
    const std::string_view type = g.value_or("type", "");
    return !g.attribute("mesh") && type != "mesh" && type != "hfield" && type != "plane";
  }
  // The children of e (a body, frame or worldbody); `weigh_geoms`: e is, or is a frame inside, a body
  // whose mass comes from its geoms (from_file only).
  void tree(const xml::Element& e, bool weigh_geoms = false) {
    each(e, [&](const xml::Element& c) {
      if (c.name() == "body" || c.name() == "frame") {
        out_ += "<body";
        if (c.name() == "frame") attr("name", "__frame_" + std::to_string(frames_++));
        else keep(c, {"name"});
        keep(c, {"pos", "quat", "axisangle", "euler", "xyaxes", "zaxis", "childclass"});
        out_ += ">\n";
        bool has_inertial = false;
        if (masses_ == Masses::unit) {
          out_ += "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>\n";
        } else if (c.name() == "body") {
          each(c, [&](const xml::Element& k) {
            if (k.name() != "inertial") return;
            has_inertial = true;
            mjcf_inertial(k);
          });
        }
        const bool own_geoms = masses_ == Masses::from_file && (geoms_always_ || (!has_inertial && inertia_from_geoms_));
        tree(c, c.name() == "frame" ? weigh_geoms : own_geoms);
        out_ += "</body>\n";
      } else if (c.name() == "geom" && weigh_geoms && primitive(c)) {
        out_ += "<geom";
        keep(c, {"class"});
        keep_geom_attributes(c);
        out_ += "/>\n";
      } else if (c.name() == "joint") {
        out_ += "<joint";
        keep(c, {"name", "class", "type", "pos", "axis", "range", "limited", "ref"});
        out_ += "/>\n";
      } else if (c.name() == "freejoint") {
        out_ += "<freejoint";
        keep(c, {"name"});
        out_ += "/>\n";
      }
    });
  }

  // ---- URDF ----
  void urdf(const xml::Element& root) {
    out_ += "<robot";
    keep(root, {"name"});
    out_ += ">\n<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\" autolimits=\"true\"/></mujoco>\n";
    for (const xml::Element& c : xml::children(root)) {
      if (c.name() == "link") {
        out_ += "<link";
        keep(c, {"name"});
        out_ += ">";
        if (masses_ == Masses::unit) {
          out_ += "<inertial><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><mass value=\"1\"/>"
                  "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>";
        } else if (const xml::Element* in = c.child("inertial")) {
          urdf_inertial(*in);
        }
        out_ += "</link>\n";
      } else if (c.name() == "joint") {
        out_ += "<joint";
        keep(c, {"name", "type"});
        out_ += ">";
        for (const xml::Element& k : xml::children(c)) {
          if (k.name() == "origin") { out_ += "<origin"; keep(k, {"xyz", "rpy"}); out_ += "/>"; }
          if (k.name() == "axis") { out_ += "<axis"; keep(k, {"xyz"}); out_ += "/>"; }
          if (k.name() == "parent" || k.name() == "child") {
            out_ += "<" + std::string(k.name());
            keep(k, {"link"});
            out_ += "/>";
          }
          if (k.name() == "limit") { out_ += "<limit"; keep(k, {"lower", "upper", "effort", "velocity"}); out_ += "/>"; }
        }
        out_ += "</joint>\n";
      }
    }
    out_ += "</robot>\n";
  }

  std::filesystem::path dir_;
  std::vector<std::unique_ptr<xml::Document>> docs_;
  std::string out_;
  int frames_ = 0;
  Masses masses_ = Masses::unit;
  bool inertia_from_geoms_ = true;  // the compiler's inertiafromgeom is not "false"
  bool geoms_always_ = false;       // it is "true"
};

}  // namespace lego_test
