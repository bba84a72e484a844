#pragma once
// For the MuJoCo comparisons only (tests and bench_io), never for lego: a copy of a robot file
// that MuJoCo 2.2.2 accepts. It keeps exactly what shapes the kinematic tree (bodies, their
// poses, joints, default classes of joints, compiler angle/eulerseq) and drops what 2.2.2 rejects
// or cannot load: meshes and all geometry, assets, actuators, sensors, tendons, equality
// constraints, options, newer attributes. Includes are inlined, each <frame> becomes a joint-less
// body named "__frame_N" carrying the same pos/orientation/childclass, every body gets a unit
// inertial, and autolimits is made explicit. URDF: links lose visual/collision (unit inertial),
// joints keep origin/axis/parent/child/limit, plus a <mujoco><compiler fusestatic="false"/> block.
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lego/io/xml.hpp"

namespace lego_test {

namespace xml = lego::io::xml;

class MujocoCopy {
 public:
  // The copy's text for the robot file at `path` (MJCF or URDF, by root element).
  static std::string make(const std::string& path) {
    MujocoCopy c(path);
    c.docs_.push_back(std::make_unique<xml::Document>(xml::load(path)));
    const xml::Element& root = c.docs_.back()->root();
    if (root.name() == "robot") c.urdf(root);
    else c.mjcf(root);
    return c.out_;
  }
  // Writes the copy of `path` to `out_path` and returns out_path.
  static std::string write(const std::string& path, const std::string& out_path) {
    const std::string text = make(path);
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
    each(root, [&](const xml::Element& c) {
      if (c.name() != "compiler") return;
      angle = std::string(c.value_or("angle", angle));
      seq = std::string(c.value_or("eulerseq", seq));
      autolimits = std::string(c.value_or("autolimits", autolimits));
    });
    out_ += "<mujoco";
    keep(root, {"model"});
    out_ += ">\n<compiler";
    attr("angle", angle);
    attr("eulerseq", seq);
    attr("autolimits", autolimits);
    attr("inertiafromgeom", "false");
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
      }
    });
    out_ += "</default>\n";
  }
  void tree(const xml::Element& e) {
    each(e, [&](const xml::Element& c) {
      if (c.name() == "body" || c.name() == "frame") {
        out_ += "<body";
        if (c.name() == "frame") attr("name", "__frame_" + std::to_string(frames_++));
        else keep(c, {"name"});
        keep(c, {"pos", "quat", "axisangle", "euler", "xyaxes", "zaxis", "childclass"});
        out_ += ">\n<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>\n";
        tree(c);
        out_ += "</body>\n";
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
        out_ += "><inertial><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><mass value=\"1\"/>"
                "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n";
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
};

}  // namespace lego_test
