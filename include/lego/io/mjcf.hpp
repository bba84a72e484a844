#pragma once
// MJCF (MuJoCo XML) → Robot, with MuJoCo's semantics for what shapes the kinematic tree:
// <include> (relative to the main file's directory, spliced at the include site, also inside
// <body>), nested <default> classes, childclass / class, merged <compiler> elements (angle,
// eulerseq, autolimits), every orientation form, <frame>, hinge / slide / ball / free joints.
// Geometry, sites, actuators, sensors, assets... are parsed as XML and otherwise ignored.
// See docs/formats.md for what is and is not supported.
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "lego/core/scalar.hpp"
#include "lego/io/robot.hpp"
#include "lego/io/xml.hpp"

namespace lego::io {

namespace mjcf {

// Longest chain of nested includes, and deepest body/frame nesting, accepted.
inline constexpr std::size_t max_include_depth = 32;
inline constexpr std::size_t max_body_depth = 1024;

// The merged <compiler> settings that change how numbers are read.
struct Compiler {
  bool degree = true;               // angle="degree" (MuJoCo's default)
  char eulerseq[3] = {'x', 'y', 'z'};
  bool autolimits = true;           // a range alone makes a joint limited
};

namespace detail {

using xml::Attribute;
using xml::Element;

// One default class: the attributes it gives <joint> (after inheritance), by name.
struct DefaultClass {
  std::string name;
  std::vector<std::pair<const Element*, const Attribute*>> joint;
};

// Reads numbers in double (as MuJoCo does) and builds the Robot in Scalar.
template <class Scalar>
class Reader {
  using Mat3 = Matrix3<Scalar>;
  using Vec3 = Vector3<Scalar>;
  using Pose = SE3Tpl<Scalar>;

 public:
  explicit Reader(const std::string& path) : main_dir_(std::filesystem::path(path).parent_path()) {}

  RobotTpl<Scalar> read(const std::string& path, std::string_view text_or_empty, bool from_memory) {
    docs_.push_back(std::make_unique<xml::Document>(from_memory ? xml::parse(text_or_empty, path) : xml::load(path)));
    const Element& root = docs_.back()->root();
    if (root.name() != "mujoco") root.fail("expected the root element <mujoco> of an MJCF file");
    builder_.robot().name = std::string(root.value_or("model", ""));
    builder_.robot().file = path;
    include_stack_.push_back(normal(path));
    // MuJoCo reads every <compiler> and <default> section before the bodies, wherever they are.
    for_each_child(root, [&](const Element& e) {
      if (e.name() == "compiler") compiler(e);
    });
    add_class("main", -1);
    for_each_child(root, [&](const Element& e) {
      if (e.name() == "default") default_class(e, -1);
    });
    for_each_child(root, [&](const Element& e) {
      if (e.name() == "worldbody") children(e, -1, Pose::Identity(), 0, 0);
    });
    if (builder_.robot().bodies.empty()) root.fail("expected at least one <body> in <worldbody>");
    return builder_.finish();
  }

 private:
  static std::string normal(const std::string& p) { return std::filesystem::path(p).lexically_normal().string(); }

  // ---- includes ----
  // Calls f on every child of e, splicing the children of included files' <mujoco> roots in place.
  template <class F>
  void for_each_child(const Element& e, F&& f) {
    for (const Element& c : xml::children(e)) {
      if (c.name() != "include") {
        f(c);
        continue;
      }
      const Attribute* file = c.attribute("file");
      if (!file) c.fail("expected a 'file' attribute");
      std::filesystem::path target(std::string(file->value));
      if (target.is_relative()) target = main_dir_ / target;
      const std::string path = target.lexically_normal().string();
      for (const std::string& open : include_stack_)
        if (open == path) c.fail(*file, "include cycle: '" + path + "' is already being included");
      if (include_stack_.size() > max_include_depth)
        c.fail("includes nested deeper than " + std::to_string(max_include_depth) + " files");
      const Element& root = included(c, *file, path);
      include_stack_.push_back(path);
      for_each_child(root, f);
      include_stack_.pop_back();
    }
  }
  const Element& included(const Element& site, const Attribute& file, const std::string& path) {
    auto it = cache_.find(path);
    if (it == cache_.end()) {
      std::string text;
      std::error_code ec;
      // Only regular files: an include naming a FIFO or a device must not block or read forever.
      if (!std::filesystem::is_regular_file(path, ec))
        site.fail(file, "cannot read included file '" + path + "' (not an existing regular file)");
      try {
        text = xml::read_file(path);
      } catch (const ParseError& err) {
        site.fail(file, "cannot read included file '" + path + "' (" + err.message() + ")");
      }
      docs_.push_back(std::make_unique<xml::Document>(xml::parse(text, path)));
      it = cache_.emplace(path, docs_.back().get()).first;
    }
    const Element& root = it->second->root();
    if (root.name() != "mujoco") root.fail("expected the root element <mujoco> of an included MJCF file");
    return root;
  }

  // ---- compiler and defaults ----
  // The joint attributes that shape the kinematic tree (the only ones defaults need to carry).
  static bool is_kinematic_joint_attribute(std::string_view n) {
    return n == "type" || n == "pos" || n == "axis" || n == "ref" || n == "range" || n == "limited";
  }
  void compiler(const Element& e) {
    if (const Attribute* a = e.attribute("angle")) {
      if (a->value == "degree") compiler_.degree = true;
      else if (a->value == "radian") compiler_.degree = false;
      else e.fail(*a, "expected 'degree' or 'radian'");
    }
    if (const Attribute* a = e.attribute("eulerseq")) {
      if (a->value.size() != 3) e.fail(*a, "expected three characters from xyzXYZ");
      for (int i = 0; i < 3; ++i) {
        const char c = a->value[i];
        if (c != 'x' && c != 'y' && c != 'z' && c != 'X' && c != 'Y' && c != 'Z')
          e.fail(*a, "expected three characters from xyzXYZ");
        compiler_.eulerseq[i] = c;
      }
    }
    if (const Attribute* a = e.attribute("autolimits")) compiler_.autolimits = boolean(e, *a);
  }
  static bool boolean(const Element& e, const Attribute& a) {
    if (a.value == "true") return true;
    if (a.value == "false") return false;
    e.fail(a, "expected 'true' or 'false'");
  }
  void default_class(const Element& e, int parent) {
    const Attribute* cls = e.attribute("class");
    int index;
    if (parent < 0) {
      // The top-level <default> is the root class "main", named or not.
      index = 0;
      if (cls && cls->value != "main") {
        if (find_class(cls->value) >= 0) e.fail(*cls, "repeated default class '" + std::string(cls->value) + "'");
        index = add_class(std::string(cls->value), 0);
      }
    } else {
      if (!cls) e.fail("expected a 'class' attribute on a nested <default>");
      if (find_class(cls->value) >= 0) e.fail(*cls, "repeated default class '" + std::string(cls->value) + "'");
      index = add_class(std::string(cls->value), parent);
    }
    for_each_child(e, [&](const Element& c) {
      if (c.name() == "default") {
        default_class(c, index);
      } else if (c.name() == "joint") {
        auto& attrs = classes_[index].joint;
        for (const Attribute* a = c.attributes_begin(); a != c.attributes_end(); ++a) {
          if (!is_kinematic_joint_attribute(a->name)) continue;  // keeps the list at six entries
          bool replaced = false;
          for (auto& kv : attrs)
            if (kv.second->name == a->name) {
              kv = {&c, a};
              replaced = true;
            }
          if (!replaced) attrs.push_back({&c, a});
        }
      }
    });
  }
  int find_class(std::string_view name) const {
    const auto it = class_index_.find(std::string(name));
    return it == class_index_.end() ? -1 : it->second;
  }
  int add_class(std::string name, int parent) {
    classes_.push_back({name, parent >= 0 ? classes_[parent].joint : decltype(DefaultClass::joint){}});
    class_index_.emplace(std::move(name), int(classes_.size()) - 1);
    return int(classes_.size()) - 1;
  }
  // The class named by e's attribute `attr`, or `fallback` when absent.
  int class_of(const Element& e, const char* attr, int fallback) const {
    const Attribute* a = e.attribute(attr);
    if (!a) return fallback;
    const int c = find_class(a->value);
    if (c < 0) e.fail(*a, "unknown default class '" + std::string(a->value) + "'");
    return c;
  }

  // ---- numbers and orientations ----
  double angle(double v) const { return compiler_.degree ? deg2rad(v) : v; }
  static Mat3 axis_angle(const Vec3& axis, double angle) {
    return Eigen::AngleAxis<Scalar>(Scalar(angle), axis).toRotationMatrix();
  }
  static Vec3 vec3(const Element& e, const Attribute& a) {
    double v[3];
    e.numbers(a, v, 3);
    return Vec3(Scalar(v[0]), Scalar(v[1]), Scalar(v[2]));
  }
  static Vec3 unit(const Element& e, const Attribute& a, const Vec3& v) {
    const Scalar n = v.norm();
    if (!(n > ScalarTraits<Scalar>::dummy_precision()) || !std::isfinite(n))
      e.fail(a, "expected a non-zero vector (of representable length)");
    return v / n;
  }
  // The rotation given by e's orientation attribute (identity when it has none).
  Mat3 orientation(const Element& e) const {
    static constexpr const char* forms[] = {"quat", "axisangle", "euler", "xyaxes", "zaxis"};
    const Attribute* found = nullptr;
    for (const char* f : forms)
      if (const Attribute* a = e.attribute(f)) {
        if (found) e.fail(*a, "expected at most one orientation (found '" + std::string(found->name) + "' too)");
        found = a;
      }
    if (!found) return Mat3::Identity();
    const Attribute& a = *found;
    if (a.name == "quat") {
      double q[4];
      e.numbers(a, q, 4);
      const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(n > ScalarTraits<double>::dummy_precision()) || !std::isfinite(n))
        e.fail(a, "expected a non-zero quaternion (of representable length)");
      return rotation_from_wxyz(Scalar(q[0]), Scalar(q[1]), Scalar(q[2]), Scalar(q[3]));
    }
    if (a.name == "axisangle") {
      double v[4];
      e.numbers(a, v, 4);
      return axis_angle(unit(e, a, Vec3(Scalar(v[0]), Scalar(v[1]), Scalar(v[2]))), angle(v[3]));
    }
    if (a.name == "euler") {
      const Vec3 v = vec3(e, a);
      // Lower case: about the moving (intrinsic) axes, post-multiplied; upper case: fixed axes.
      Mat3 R = Mat3::Identity();
      for (int i = 0; i < 3; ++i) {
        const char c = compiler_.eulerseq[i];
        const int k = (c == 'x' || c == 'X') ? 0 : (c == 'y' || c == 'Y') ? 1 : 2;
        const Mat3 E = axis_angle(Vec3::Unit(k), angle(v[i]));
        R = (c >= 'a') ? Mat3(R * E) : Mat3(E * R);
      }
      return R;
    }
    if (a.name == "xyaxes") {
      double v[6];
      e.numbers(a, v, 6);
      const Vec3 x = unit(e, a, Vec3(Scalar(v[0]), Scalar(v[1]), Scalar(v[2])));
      Vec3 y = Vec3(Scalar(v[3]), Scalar(v[4]), Scalar(v[5]));
      y -= x * x.dot(y);
      y = unit(e, a, y);
      Mat3 R;
      R.col(0) = x;
      R.col(1) = y;
      R.col(2) = x.cross(y);
      return R;
    }
    // zaxis: the shortest rotation taking (0, 0, 1) to the given direction (MuJoCo's convention).
    const Vec3 z = unit(e, a, vec3(e, a));
    Vec3 axis = Vec3::UnitZ().cross(z);
    const Scalar s = axis.norm();
    axis = s < ScalarTraits<Scalar>::epsilon() ? Vec3(Vec3::UnitX()) : Vec3(axis / s);
    return axis_angle(axis, double(std::atan2(s, z.z())));
  }
  Pose local_pose(const Element& e) const {
    Pose T;
    if (const Attribute* a = e.attribute("pos")) T.p = vec3(e, *a);
    T.R = orientation(e);
    return T;
  }

  // ---- the tree ----
  // Bodies and frames under e (a body, frame or worldbody) whose poses are given in `frame`.
  void children(const Element& e, int parent_body, const Pose& frame, int childclass, std::size_t depth) {
    if (depth > max_body_depth) e.fail("bodies nested deeper than " + std::to_string(max_body_depth) + " levels");
    for_each_child(e, [&](const Element& c) {
      if (c.name() == "body") {
        body(c, parent_body, frame, childclass, depth + 1);
      } else if (c.name() == "frame") {
        children(c, parent_body, frame * local_pose(c), class_of(c, "childclass", childclass), depth + 1);
      } else if (c.name() == "joint" || c.name() == "freejoint") {
        if (e.name() != "body") c.fail("expected joints only inside a <body> (not in <" + std::string(e.name()) + ">)");
      } else if (c.name() == "replicate" || c.name() == "composite" || c.name() == "flexcomp" || c.name() == "attach") {
        c.fail("not supported by lego's MJCF reader (it would add bodies)");
      }
    });
  }

  void body(const Element& e, int parent_body, const Pose& frame, int inherited_class, std::size_t depth) {
    const Pose pose = frame * local_pose(e);
    const int childclass = class_of(e, "childclass", inherited_class);
    const int b = builder_.add_body(std::string(e.value_or("name", "")), parent_body, pose, e.location().line);
    // MuJoCo numbers a body's joints before its children's, whatever the document order.
    for_each_child(e, [&](const Element& c) {
      if (c.name() == "joint") joint(c, b, pose, class_of(c, "class", childclass), parent_body);
      else if (c.name() == "freejoint") free_joint(c, b, parent_body, kNoRange, false);
    });
    children(e, b, pose, childclass, depth);
  }

  // A free joint: recorded with the range its attributes give (MuJoCo lists it), nothing in the Model.
  void free_joint(const Element& e, int b, int parent_body, const double range[2], bool limited) {
    if (parent_body >= 0) e.fail("a free joint is only allowed in a body that is a child of <worldbody>");
    if (!builder_.robot().bodies[b].joints.empty()) e.fail("a free joint must be the only joint of its body");
    RobotTpl<Scalar>& r = builder_.robot();
    const std::string name(e.value_or("name", ""));
    r.free_joints.push_back({b, name, limited, Scalar(range[0]), Scalar(range[1])});
    if (!r.floating_base) {
      r.floating_base = true;
      r.base_body = b;
      r.free_joint = name;
    }
    if (free_body_.size() <= std::size_t(b)) free_body_.resize(b + 1, 0);
    free_body_[b] = 1;
  }

  // The attribute `name` of joint e, from e itself or its default class.
  const Attribute* joint_attr(const Element& e, int cls, std::string_view name, const Element*& owner) const {
    if (const Attribute* a = e.attribute(name)) {
      owner = &e;
      return a;
    }
    for (const auto& kv : classes_[cls].joint)
      if (kv.second->name == name) {
        owner = kv.first;
        return kv.second;
      }
    return nullptr;
  }

  void joint(const Element& e, int b, const Pose& pose, int cls, int parent_body) {
    const Element* owner = nullptr;
    const Attribute* type_attr = joint_attr(e, cls, "type", owner);
    const std::string_view type = type_attr ? type_attr->value : std::string_view("hinge");
    if (type != "free" && type != "hinge" && type != "slide" && type != "ball")
      owner->fail(*type_attr, "unknown joint type '" + std::string(type) + "' (expected hinge, slide, ball or free)");
    if (std::size_t(b) < free_body_.size() && free_body_[b]) e.fail("a body with a free joint cannot have other joints");
    const bool hinge = type == "hinge" || type == "ball";

    double range[2] = {0, 0};
    const Attribute* range_attr = joint_attr(e, cls, "range", owner);
    if (range_attr) owner->numbers(*range_attr, range, 2);
    // As MuJoCo: with autolimits a range makes the joint limited, except the default range "0 0".
    bool limited = compiler_.autolimits && range_attr && !(range[0] == 0 && range[1] == 0);
    if (const Attribute* a = joint_attr(e, cls, "limited", owner)) {
      if (a->value == "true") limited = true;
      else if (a->value == "false") limited = false;
      else if (a->value != "auto") owner->fail(*a, "expected 'true', 'false' or 'auto'");
    }
    if (type == "free") return free_joint(e, b, parent_body, range, limited);  // its range is as written
    Vec3 pos = Vec3::Zero(), axis = Vec3::UnitZ();
    if (const Attribute* a = joint_attr(e, cls, "pos", owner)) pos = vec3(*owner, *a);
    if (const Attribute* a = joint_attr(e, cls, "axis", owner)) axis = unit(*owner, *a, vec3(*owner, *a));
    double ref = 0;
    if (const Attribute* a = joint_attr(e, cls, "ref", owner)) ref = owner->number(*a);
    if (hinge) {
      ref = angle(ref);
      range[0] = angle(range[0]);
      range[1] = angle(range[1]);
    }
    if (limited && range[0] > range[1]) e.fail("expected range lower <= upper");

    kinematics::JointTpl<Scalar> J;
    J.name = std::string(e.value_or("name", ""));
    J.type = hinge ? kinematics::JointType::revolute : kinematics::JointType::prismatic;
    J.anchor = pose.act(pos);
    J.reference = Scalar(ref);
    JointSourceTpl<Scalar> src{-1, e.file(), e.location().line, -1, Scalar(range[0]), Scalar(range[1]), limited};
    if (type != "ball") {
      J.axis = pose.R * axis;
      J.limited = limited;
      if (limited) {
        J.lower = Scalar(range[0]);
        J.upper = Scalar(range[1]);
      }
      builder_.add_joint(b, std::move(J), std::move(src));
      return;
    }
    // A ball joint becomes three unlimited hinges through its centre: the first about its own
    // axis (so it sits where MuJoCo's xaxis does), then two completing a right-handed frame.
    const Vec3 u = axis;
    const Vec3 helper = std::abs(u.x()) < Scalar(0.9) ? Vec3(Vec3::UnitX()) : Vec3(Vec3::UnitY());
    const Vec3 v = u.cross(helper).normalized();
    const Vec3 w = u.cross(v);
    const Vec3 local[3] = {u, v, w};
    const std::string base = J.name;
    for (int k = 0; k < 3; ++k) {
      J.name = k == 0 ? base : base + "_" + std::to_string(k);
      J.axis = pose.R * local[k];
      J.reference = 0;
      src.ball_component = k;
      if (k > 0) src.range_lower = src.range_upper = 0, src.range_limited = false;  // the ball's range stays on its first hinge
      builder_.add_joint(b, J, src);
    }
  }

  std::filesystem::path main_dir_;
  std::vector<std::unique_ptr<xml::Document>> docs_;
  std::map<std::string, const xml::Document*> cache_;
  std::vector<std::string> include_stack_;
  Compiler compiler_;
  std::vector<DefaultClass> classes_;
  std::unordered_map<std::string, int> class_index_;
  std::vector<char> free_body_;  // per body: carries a free joint
  static constexpr double kNoRange[2] = {0, 0};
  RobotBuilderTpl<Scalar> builder_;
};

}  // namespace detail

}  // namespace mjcf

// Loads the MJCF file at `path` (includes resolve against its directory). Throws ParseError.
template <class Scalar = double>
RobotTpl<Scalar> load_mjcf(const std::string& path) {
  return mjcf::detail::Reader<Scalar>(path).read(path, {}, false);
}

// Parses MJCF text held in memory; `path` names it in errors and anchors relative includes.
template <class Scalar = double>
RobotTpl<Scalar> parse_mjcf(std::string_view text, const std::string& path) {
  return mjcf::detail::Reader<Scalar>(path).read(path, text, true);
}

}  // namespace lego::io
