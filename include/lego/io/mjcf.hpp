#pragma once
// MJCF (MuJoCo XML) → Robot, with MuJoCo's semantics for what shapes the kinematic tree:
// <include> (relative to the main file's directory, spliced at the include site, also inside
// <body>), nested <default> classes, childclass / class, merged <compiler> elements (angle,
// eulerseq, autolimits), every orientation form, <frame>, hinge / slide / ball / free joints.
// Mass properties as MuJoCo 2.2.2 compiles them: a body's <inertial> (pos, orientation, mass,
// diaginertia or fullinertia = ixx iyy izz ixy ixz iyz in the body frame), or, when the body has
// none (compiler inertiafromgeom="auto", the default) or always (inertiafromgeom="true"), its
// primitive geoms (sphere, capsule, cylinder, ellipsoid, box; density 1000 unless the geom's density
// or mass says otherwise; pos / orientation / fromto; default classes; inside <frame> too; groups in
// inertiagrouprange), then the compiler's boundmass, boundinertia, balanceinertia and settotalmass.
// A body whose geom mass would come from a mesh (meshes are not read) is massless, with a line in
// Robot::warnings. lego accepts what MuJoCo refuses but the dynamics can use: a fullinertia without
// positive eigenvalues, principal moments that break A + B >= C, a moving body without mass.
// Actuators (<actuator>, their default classes) give each hinge and slide the largest force the file
// lets them apply (JointSource::effort). Sites, sensors, assets... are parsed as XML and otherwise
// ignored. See docs/formats.md for what is and is not supported.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Eigenvalues>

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
  // Mass properties: from the geoms never, always, or when a body has no <inertial>.
  enum class FromGeom { never, always, automatic } inertiafromgeom = FromGeom::automatic;
  int inertiagrouprange[2] = {0, 5};  // the geom groups that count
  double boundmass = 0, boundinertia = 0;  // lower bounds of every body's mass and principal moments
  bool balanceinertia = false;      // principal moments that break A + B >= C become their mean
  double settotalmass = -1;         // > 0: every mass and inertia scaled to this total
};

namespace detail {

using xml::Attribute;
using xml::Element;

// The attributes a default class gives one element kind (after inheritance): where each was written.
using ClassAttributes = std::vector<std::pair<const Element*, const Attribute*>>;

// What bounds the force of an actuator. MuJoCo 2.2.2 keeps one actuator per default class, which every
// actuator element of the class (<general>, <motor>, <position>, ...) edits in turn, each shortcut
// setting its gain, bias and dynamics types; an actuator starts from its class's and is edited alike.
struct Actuator {
  enum class Limited { no, yes, automatic };
  Limited ctrllimited = Limited::automatic, forcelimited = Limited::automatic;
  double ctrlrange[2] = {0, 0}, forcerange[2] = {0, 0};
  double gear = 1;  // gear[0], all that a hinge or slide uses
  double gain = 1;  // gainprm[0]
  bool fixed_gain = true, no_bias = true, no_dynamics = true;  // gaintype fixed, biastype none, dyntype none
};

// One default class: the attributes it gives <joint> and <geom> (after inheritance), by name, and its
// actuator. A geom `size` is merged value by value as MuJoCo does (a class writing one number keeps
// the others).
struct DefaultClass {
  std::string name;
  ClassAttributes joint, geom;
  double geom_size[3] = {0, 0, 0};
  Actuator actuator;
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
    for_each_child(root, [&](const Element& e) {
      if (e.name() == "actuator") actuators(e);
    });
    // settotalmass rescales every body (MuJoCo's mj_setTotalmass, after the bounds).
    Scalar total = 0;
    for (const Inertia& I : body_inertia_) total += I.mass;
    if (compiler_.settotalmass > 0 && total > Scalar(0)) {
      const Scalar scale = Scalar(compiler_.settotalmass) / total;
      for (Inertia& I : body_inertia_) {
        I.mass *= scale;
        I.rotational *= scale;
      }
    }
    for (std::size_t b = 0; b < body_inertia_.size(); ++b) builder_.set_inertia(int(b), body_inertia_[b]);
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
    if (const Attribute* a = e.attribute("inertiafromgeom")) {
      if (a->value == "true") compiler_.inertiafromgeom = Compiler::FromGeom::always;
      else if (a->value == "false") compiler_.inertiafromgeom = Compiler::FromGeom::never;
      else if (a->value == "auto") compiler_.inertiafromgeom = Compiler::FromGeom::automatic;
      else e.fail(*a, "expected 'true', 'false' or 'auto'");
    }
    if (const Attribute* a = e.attribute("inertiagrouprange")) {
      double g[2];
      e.numbers(*a, g, 2);
      for (int i = 0; i < 2; ++i) compiler_.inertiagrouprange[i] = integer(e, *a, g[i]);
    }
    for (auto [name, field] : {std::pair{"boundmass", &compiler_.boundmass}, std::pair{"boundinertia", &compiler_.boundinertia}})
      if (const Attribute* a = e.attribute(name)) {
        *field = e.number(*a);
        if (*field < 0) e.fail(*a, "expected a number >= 0");
      }
    if (const Attribute* a = e.attribute("balanceinertia")) compiler_.balanceinertia = boolean(e, *a);
    if (const Attribute* a = e.attribute("settotalmass")) compiler_.settotalmass = e.number(*a);
  }
  static int integer(const Element& e, const Attribute& a, double v) {
    if (v != std::floor(v) || std::abs(v) > 1e9) e.fail(a, "expected an integer");
    return int(v);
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
    // As MuJoCo: a nested class inherits everything its parent writes, before or after it.
    for_each_child(e, [&](const Element& c) {
      if (c.name() == "default") return;
      if (is_actuator(c.name())) {
        actuator_settings(c, classes_[index].actuator);
      } else if (c.name() == "joint") {
        for (const Attribute* a = c.attributes_begin(); a != c.attributes_end(); ++a)
          if (is_kinematic_joint_attribute(a->name)) set_class_attribute(classes_[index].joint, c, *a);  // six at most
      } else if (c.name() == "geom") {
        for (const Attribute* a = c.attributes_begin(); a != c.attributes_end(); ++a) {
          if (a->name == "size") {
            sizes(c, *a, classes_[index].geom_size);
          } else if (is_orientation(a->name)) {
            // One orientation per class: a form written here replaces any form inherited.
            auto& attrs = classes_[index].geom;
            const auto oriented = [](const auto& kv) { return is_orientation(kv.second->name); };
            attrs.erase(std::remove_if(attrs.begin(), attrs.end(), oriented), attrs.end());
            attrs.push_back({&c, a});
          } else if (is_mass_geom_attribute(a->name)) {
            set_class_attribute(classes_[index].geom, c, *a);
          }
        }
      }
    });
    for_each_child(e, [&](const Element& c) {
      if (c.name() == "default") default_class(c, index);
    });
  }
  static void set_class_attribute(ClassAttributes& attrs, const Element& owner, const Attribute& a) {
    for (auto& kv : attrs)
      if (kv.second->name == a.name) {
        kv = {&owner, &a};
        return;
      }
    attrs.push_back({&owner, &a});
  }
  // The geom attributes that decide its mass and where it sits (orientation forms apart).
  static bool is_mass_geom_attribute(std::string_view n) {
    return n == "type" || n == "density" || n == "mass" || n == "group" || n == "pos" || n == "fromto" || n == "mesh";
  }
  static bool is_orientation(std::string_view n) {
    return n == "quat" || n == "axisangle" || n == "euler" || n == "xyaxes" || n == "zaxis";
  }
  // A geom's `size` (one to three numbers) written over `size`, value by value.
  static void sizes(const Element& e, const Attribute& a, double size[3]) {
    double v[3];
    const std::size_t n = leading_numbers(e, a, 3, v);
    for (std::size_t i = 0; i < n; ++i) size[i] = v[i];
  }
  // The one to `most` numbers of attribute a (MuJoCo reads what is written and keeps the rest); how many.
  static std::size_t leading_numbers(const Element& e, const Attribute& a, std::size_t most, double* out) {
    std::size_t pos = 0, n = 0;
    while (!next_token(a.value, pos).empty()) ++n;
    if (n < 1 || n > most) e.fail(a, "expected 1 to " + std::to_string(most) + " numbers");
    e.numbers(a, out, n);
    return n;
  }
  int find_class(std::string_view name) const {
    const auto it = class_index_.find(std::string(name));
    return it == class_index_.end() ? -1 : it->second;
  }
  int add_class(std::string name, int parent) {
    classes_.push_back(parent >= 0 ? classes_[parent] : DefaultClass{});
    classes_.back().name = name;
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
    return z_to(unit(e, a, vec3(e, a)));
  }
  // zaxis: the shortest rotation taking (0, 0, 1) to the unit vector z (MuJoCo's convention; a half
  // turn about x for z = −z).
  static Mat3 z_to(const Vec3& z) {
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
    if (body_inertia_.size() <= std::size_t(b)) body_inertia_.resize(std::size_t(b) + 1);
    body_inertia_[std::size_t(b)] = mass_properties(e, b, pose, childclass, depth);
    children(e, b, pose, childclass, depth);
  }

  // ---- mass properties ----
  using Inertia = kinematics::InertiaTpl<Scalar>;

  // The mass properties of body b (element e, world pose `pose`) as MuJoCo 2.2.2 compiles them.
  Inertia mass_properties(const Element& e, int b, const Pose& pose, int childclass, std::size_t depth) {
    const Element* inertial = nullptr;
    for_each_child(e, [&](const Element& c) {
      if (c.name() != "inertial") return;
      if (inertial) c.fail("expected at most one <inertial> in a <body>");
      inertial = &c;
    });
    Inertia I;
    I.com = pose.p;  // a body without mass properties has its inertial frame at the body frame
    bool from_geoms = false;
    const Compiler::FromGeom mode = compiler_.inertiafromgeom;
    if (mode == Compiler::FromGeom::always || (mode == Compiler::FromGeom::automatic && !inertial)) {
      int count = 0;
      bool mesh = false;
      each_geom(e, pose, childclass, depth, [&](const Element& g, int cls, const Pose& frame) {
        Inertia part;
        if (!geom(g, cls, frame, part, mesh)) return;
        I = count++ == 0 ? part : I + part;  // one geom: its own values, as MuJoCo copies them
      });
      if (mesh) {
        const BodyTpl<Scalar>& body = builder_.robot().bodies[std::size_t(b)];
        if (body.carrier >= 0)  // a body fixed to the base does not matter
          builder_.robot().warnings.push_back(e.file() + ":" + std::to_string(e.location().line) + ": body '" + body.name +
                                              "' is massless in the Model: its mass comes from mesh geoms, which lego "
                                              "does not read");
        Inertia none;
        none.com = pose.p;
        return none;
      }
      from_geoms = count > 0;
      if (!(I.mass > Scalar(0))) I.com = pose.p;
    }
    if (!from_geoms && inertial) I = inertial_element(*inertial, pose);
    return bounded(I);
  }

  // <inertial pos orientation mass diaginertia|fullinertia> of a body at world pose `pose`.
  Inertia inertial_element(const Element& in, const Pose& pose) const {
    const Attribute* pos = in.attribute("pos");
    if (!pos) in.fail("expected a 'pos' attribute (the centre of mass)");
    const Attribute* mass = in.attribute("mass");
    if (!mass) in.fail("expected a 'mass' attribute");
    const double m = in.number(*mass);
    if (m < 0) in.fail(*mass, "expected a mass >= 0");
    const Attribute* diag = in.attribute("diaginertia");
    const Attribute* full = in.attribute("fullinertia");
    if (diag && full) in.fail(*full, "expected diaginertia or fullinertia, not both");
    Eigen::Matrix3d local = Eigen::Matrix3d::Zero();
    if (diag) {
      double d[3];
      in.numbers(*diag, d, 3);
      if (d[0] < 0 || d[1] < 0 || d[2] < 0) in.fail(*diag, "expected three principal moments >= 0");
      local.diagonal() << d[0], d[1], d[2];
    } else if (full) {
      for (const Attribute* a = in.attributes_begin(); a != in.attributes_end(); ++a)
        if (is_orientation(a->name))
          in.fail(*a, "expected no orientation with fullinertia (it is given in the body frame)");
      double f[6];  // ixx iyy izz ixy ixz iyz
      in.numbers(*full, f, 6);
      local << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
    }
    return placed_inertia<Scalar>(Scalar(m), pose.act(vec3(in, *pos)), Mat3(pose.R * orientation(in)),
                                  local.cast<Scalar>());
  }

  // The compiler's lower bounds (boundmass, boundinertia) and balanceinertia applied to I.
  Inertia bounded(Inertia I) const {
    using std::max;
    I.mass = max(I.mass, Scalar(compiler_.boundmass));
    if (!(compiler_.boundinertia > 0) && !compiler_.balanceinertia) return I;
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(I.rotational);
    Vec3 m = eig.eigenvalues();
    for (int k = 0; k < 3; ++k) m[k] = max(m[k], Scalar(compiler_.boundinertia));
    if (compiler_.balanceinertia && (m[0] + m[1] < m[2] || m[0] + m[2] < m[1] || m[1] + m[2] < m[0]))
      m.setConstant(m.sum() / Scalar(3));
    I = placed_inertia<Scalar>(I.mass, I.com, eig.eigenvectors(), Mat3(m.asDiagonal()));
    return I;
  }

  // Calls f(geom, its class, the world pose of the frame it is given in) for every geom of body e,
  // also those inside its <frame>s (not its child bodies).
  template <class F>
  void each_geom(const Element& e, const Pose& frame, int childclass, std::size_t depth, F&& f) {
    if (depth > max_body_depth) e.fail("bodies nested deeper than " + std::to_string(max_body_depth) + " levels");
    for_each_child(e, [&](const Element& c) {
      if (c.name() == "geom") f(c, class_of(c, "class", childclass), frame);
      else if (c.name() == "frame")
        each_geom(c, frame * local_pose(c), class_of(c, "childclass", childclass), depth + 1, f);
    });
  }

  // What geom g (default class cls, given in a frame of world pose `frame`) adds to its body, as
  // MuJoCo 2.2.2's compiler computes it: density × volume or its `mass`, the solid's principal
  // moments (the capsule's exact: a cylinder and two hemispheres moved by the parallel-axis theorem).
  // False when its group is outside inertiagrouprange; sets `mesh` when the mass would come from a mesh.
  bool geom(const Element& g, int cls, const Pose& frame, Inertia& out, bool& mesh) const {
    const ClassAttributes& attrs = classes_[std::size_t(cls)].geom;
    const Element* owner = nullptr;
    int group = 0;
    if (const Attribute* a = class_attr(g, attrs, "group", owner)) group = integer(*owner, *a, owner->number(*a));
    if (group < compiler_.inertiagrouprange[0] || group > compiler_.inertiagrouprange[1]) return false;
    std::string_view type = "sphere";
    if (const Attribute* a = class_attr(g, attrs, "type", owner)) {
      type = a->value;
      if (type != "plane" && type != "hfield" && type != "sphere" && type != "capsule" && type != "ellipsoid" &&
          type != "cylinder" && type != "box" && type != "mesh")
        owner->fail(*a, "unknown geom type '" + std::string(type) +
                            "' (expected plane, hfield, sphere, capsule, ellipsoid, cylinder, box or mesh)");
    }
    double density = 1000, given_mass = 0;
    if (const Attribute* a = class_attr(g, attrs, "density", owner)) {
      density = owner->number(*a);
      if (density < 0) owner->fail(*a, "expected a density >= 0");
    }
    const Attribute* mass_attr = class_attr(g, attrs, "mass", owner);
    if (mass_attr) {
      given_mass = owner->number(*mass_attr);
      if (given_mass < 0) owner->fail(*mass_attr, "expected a mass >= 0");
    }
    out = Inertia{};
    if (mass_attr ? given_mass == 0 : density == 0) return true;  // massless whatever its shape
    if (type == "mesh" || class_attr(g, attrs, "mesh", owner)) {
      mesh = true;  // a mesh geom, or a primitive fitted to a mesh
      return true;
    }
    if (type == "plane" || type == "hfield") return true;  // no volume in MuJoCo 2.2.2
    double size[3] = {classes_[std::size_t(cls)].geom_size[0], classes_[std::size_t(cls)].geom_size[1],
                      classes_[std::size_t(cls)].geom_size[2]};
    const Attribute* size_attr = g.attribute("size");
    if (size_attr) sizes(g, *size_attr, size);
    Pose local;
    const Attribute* pos = class_attr(g, attrs, "pos", owner);
    const Element* pos_owner = owner;
    if (const Attribute* ft = class_attr(g, attrs, "fromto", owner)) {
      if (type != "capsule" && type != "cylinder" && type != "ellipsoid" && type != "box")
        owner->fail(*ft, "expected fromto only on a capsule, cylinder, ellipsoid or box geom");
      double f[6];
      owner->numbers(*ft, f, 6);
      if (pos && !vec3(*pos_owner, *pos).isZero()) g.fail("expected either pos or fromto, not both");
      const Eigen::Vector3d from(f[0], f[1], f[2]), to(f[3], f[4], f[5]), d = from - to;
      const double half = d.norm() / 2;
      if (!(half >= 1e-14)) owner->fail(*ft, "expected two distinct points");
      if (type == "capsule" || type == "cylinder") size[1] = half;
      else size[2] = half, size[1] = size[0];
      local.p = ((from + to) / 2).cast<Scalar>();
      local.R = z_to((d / (2 * half)).cast<Scalar>());
    } else {
      if (pos) local.p = vec3(*pos_owner, *pos);
      const auto oriented = [](const Attribute& a) { return is_orientation(a.name); };
      if (std::any_of(g.attributes_begin(), g.attributes_end(), oriented)) {
        local.R = orientation(g);
      } else {
        for (const auto& kv : attrs)
          if (is_orientation(kv.second->name)) local.R = orientation(*kv.first);
      }
    }
    const int needed = type == "sphere" ? 1 : (type == "capsule" || type == "cylinder") ? 2 : 3;
    for (int i = 0; i < needed; ++i)
      if (!(size[i] > 0)) {
        const std::string why =
            "expected " + std::to_string(needed) + " positive size values for a " + std::string(type) + " geom";
        if (size_attr) g.fail(*size_attr, why);
        g.fail(why);
      }
    double m[3];
    const double volume = solid(type, size, m);
    const double mass = mass_attr ? (volume > 1e-15 ? given_mass : 0) : density * volume;  // 1e-15: mjMINVAL
    const Pose world = frame * local;
    out = placed_inertia<Scalar>(Scalar(mass), world.p, world.R,
                                 Mat3(Vec3(Scalar(mass * m[0]), Scalar(mass * m[1]), Scalar(mass * m[2])).asDiagonal()));
    return true;
  }

  // The volume of a primitive solid of MuJoCo's `size` (radius, half-length / half-extents) and its
  // principal moments per unit mass about the centre, axes as the geom's (a capsule or cylinder along z).
  static double solid(std::string_view type, const double size[3], double m[3]) {
    const double r = size[0], pi = ScalarTraits<double>::pi();
    auto sq = [&](int k) { return size[k % 3] * size[k % 3]; };
    if (type == "sphere") {
      m[0] = m[1] = m[2] = 2 * r * r / 5;
      return 4 * pi * r * r * r / 3;
    }
    if (type == "capsule") {
      const double h = 2 * size[1];
      const double sphere = 4 * r / (4 * r + 3 * h), cylinder = 1 - sphere;  // mass fractions
      m[0] = m[1] = cylinder * (3 * r * r + h * h) / 12 + sphere * (2 * r * r / 5 + h * (3 * r + 2 * h) / 8);
      m[2] = cylinder * r * r / 2 + sphere * 2 * r * r / 5;
      return pi * (r * r * h + 4 * r * r * r / 3);
    }
    if (type == "cylinder") {
      const double h = 2 * size[1];
      m[0] = m[1] = (3 * r * r + h * h) / 12;
      m[2] = r * r / 2;
      return pi * r * r * h;
    }
    const bool box = type == "box";
    for (int k = 0; k < 3; ++k) m[k] = (sq(k + 1) + sq(k + 2)) / (box ? 3 : 5);
    return box ? 8 * size[0] * size[1] * size[2] : 4 * pi * size[0] * size[1] * size[2] / 3;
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

  // The attribute `name` of e, from e itself or (as written in `owner`) from its class's `attrs`.
  static const Attribute* class_attr(const Element& e, const ClassAttributes& attrs, std::string_view name,
                                     const Element*& owner) {
    if (const Attribute* a = e.attribute(name)) {
      owner = &e;
      return a;
    }
    for (const auto& kv : attrs)
      if (kv.second->name == name) {
        owner = kv.first;
        return kv.second;
      }
    return nullptr;
  }
  // The attribute `name` of joint e, from e itself or its default class.
  const Attribute* joint_attr(const Element& e, int cls, std::string_view name, const Element*& owner) const {
    return class_attr(e, classes_[cls].joint, name, owner);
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

  // ---- actuators ----
  // The actuator elements of MuJoCo 2.2.2 that may drive a joint (<adhesion> acts on a body).
  static bool is_actuator(std::string_view n) {
    return n == "general" || n == "motor" || n == "position" || n == "velocity" || n == "intvelocity" ||
           n == "damper" || n == "cylinder" || n == "muscle";
  }
  static Actuator::Limited limited_flag(const Element& e, const Attribute& a) {
    if (a.value == "true") return Actuator::Limited::yes;
    if (a.value == "false") return Actuator::Limited::no;
    if (a.value == "auto") return Actuator::Limited::automatic;
    e.fail(a, "expected 'true', 'false' or 'auto'");
  }
  // Whether e's attribute `name`, which must be one of `kinds`, is the first of them; `current` when absent.
  static bool first_kind(const Element& e, const char* name, std::initializer_list<std::string_view> kinds, bool current) {
    const Attribute* a = e.attribute(name);
    if (!a) return current;
    std::string list;
    for (const std::string_view k : kinds) {
      if (a->value == k) return k == *kinds.begin();
      list += (list.empty() ? "'" : k == *(kinds.end() - 1) ? " or '" : ", '") + std::string(k) + "'";
    }
    e.fail(*a, "expected " + list);
  }
  // Edits `a` by actuator element e (in a <default> or an <actuator>) as MuJoCo 2.2.2's reader does:
  // the common attributes, then what the element's kind implies.
  static void actuator_settings(const Element& e, Actuator& a) {
    if (const Attribute* x = e.attribute("ctrllimited")) a.ctrllimited = limited_flag(e, *x);
    if (const Attribute* x = e.attribute("forcelimited")) a.forcelimited = limited_flag(e, *x);
    if (const Attribute* x = e.attribute("ctrlrange")) e.numbers(*x, a.ctrlrange, 2);
    if (const Attribute* x = e.attribute("forcerange")) e.numbers(*x, a.forcerange, 2);
    double v[10];
    if (const Attribute* x = e.attribute("gear")) {
      leading_numbers(e, *x, 6, v);
      a.gear = v[0];
    }
    const auto gain = [&](const char* name) {
      if (const Attribute* x = e.attribute(name)) a.gain = e.number(*x);
    };
    const auto kind = [&](bool fixed_gain, bool no_bias, bool no_dynamics) {
      a.fixed_gain = fixed_gain;
      a.no_bias = no_bias;
      a.no_dynamics = no_dynamics;
    };
    const std::string_view type = e.name();
    if (type == "general") {
      a.fixed_gain = first_kind(e, "gaintype", {"fixed", "affine", "muscle", "user"}, a.fixed_gain);
      a.no_bias = first_kind(e, "biastype", {"none", "affine", "muscle", "user"}, a.no_bias);
      a.no_dynamics = first_kind(e, "dyntype", {"none", "integrator", "filter", "muscle", "user"}, a.no_dynamics);
      if (const Attribute* x = e.attribute("gainprm")) {
        leading_numbers(e, *x, 10, v);
        a.gain = v[0];
      }
    } else if (type == "motor") {
      a.gain = 1;
      kind(true, true, true);
    } else if (type == "position" || type == "intvelocity") {
      gain("kp");
      kind(true, false, type == "position");
    } else if (type == "velocity") {
      gain("kv");
      kind(true, false, true);
    } else if (type == "damper") {  // force = −kv · velocity · ctrl: an affine gain
      a.gain = 0;
      a.ctrllimited = Actuator::Limited::yes;
      kind(false, true, true);
    } else if (type == "cylinder") {
      gain("area");
      if (const Attribute* x = e.attribute("diameter")) {
        const double d = e.number(*x);
        a.gain = ScalarTraits<double>::pi() / 4 * d * d;
      }
      kind(true, false, false);
    } else {  // muscle: gainprm[0] is its range[0], 0.75 unless a class set the gain
      if (a.gain == 1) a.gain = 0.75;
      if (const Attribute* x = e.attribute("range")) {
        e.numbers(*x, v, 2);
        a.gain = v[0];
      }
      kind(false, false, false);
    }
  }
  // Whether a range is in force: "auto" means limited under autolimits unless it is MuJoCo's "no range"
  // 0 0 (as for joints; with autolimits="false" a range alone binds nothing).
  bool in_force(Actuator::Limited limited, const double range[2]) const {
    return limited == Actuator::Limited::yes ||
           (limited == Actuator::Limited::automatic && compiler_.autolimits && !(range[0] == 0 && range[1] == 0));
  }
  // The largest |force| actuator e (settings a) can apply to its joint: |gear| × the largest |actuator
  // force|. That force is clamped to forcerange when force-limited; it is gain · ctrl, so bounded by the
  // ctrlrange, only with a fixed gain and neither bias nor dynamics (a <motor>; servos, dampers and
  // filters add terms that depend on the state). −1 when nothing bounds it.
  double force_bound(const Element& e, const Actuator& a) const {
    const bool ctrl = in_force(a.ctrllimited, a.ctrlrange), force = in_force(a.forcelimited, a.forcerange);
    if (ctrl && !(a.ctrlrange[0] < a.ctrlrange[1])) e.fail("expected ctrlrange lower < upper (the control is limited)");
    if (force && !(a.forcerange[0] < a.forcerange[1])) e.fail("expected forcerange lower < upper (the force is limited)");
    const bool by_ctrl = ctrl && a.fixed_gain && a.no_bias && a.no_dynamics;
    if (!by_ctrl && !force) return -1;
    const double inf = std::numeric_limits<double>::infinity();
    double lo = -inf, hi = inf;
    if (by_ctrl) {
      lo = std::min(a.gain * a.ctrlrange[0], a.gain * a.ctrlrange[1]);
      hi = std::max(a.gain * a.ctrlrange[0], a.gain * a.ctrlrange[1]);
    }
    if (force) {
      lo = std::clamp(lo, a.forcerange[0], a.forcerange[1]);
      hi = std::clamp(hi, a.forcerange[0], a.forcerange[1]);
    }
    return std::abs(a.gear) * std::max(std::abs(lo), std::abs(hi));
  }
  // Each actuator of an <actuator> section on a hinge or slide adds its bound to the joint's effort
  // (MuJoCo sums the forces of a joint's actuators; an actuator without a bound adds nothing). Those
  // on ball or free joints, tendons, sites and bodies are not read.
  void actuators(const Element& section) {
    if (joint_index_.empty()) {
      // -1: a joint that exists but is no hinge or slide (a ball, a free joint).
      const RobotTpl<Scalar>& r = builder_.robot();
      for (const FreeJointTpl<Scalar>& f : r.free_joints)
        if (!f.name.empty()) joint_index_.emplace(f.name, -1);
      for (std::size_t j = 0; j < r.sources.size(); ++j)
        if (r.sources[j].ball_component <= 0 && !builder_.joints()[j].name.empty())
          joint_index_.emplace(builder_.joints()[j].name, r.sources[j].ball_component == 0 ? -1 : int(j));
    }
    for_each_child(section, [&](const Element& c) {
      if (!is_actuator(c.name())) return;
      Actuator a = classes_[std::size_t(class_of(c, "class", 0))].actuator;  // childclass does not reach actuators
      actuator_settings(c, a);
      const Attribute* target = c.attribute("joint");
      if (!target) target = c.attribute("jointinparent");  // the same as joint on a hinge or slide
      if (!target) return;
      const auto it = joint_index_.find(std::string(target->value));
      if (it == joint_index_.end()) c.fail(*target, "no joint called '" + std::string(target->value) + "'");
      const double bound = force_bound(c, a);
      if (it->second < 0 || bound < 0) return;
      Scalar& effort = builder_.robot().sources[std::size_t(it->second)].effort;
      effort += Scalar(bound);
      if (!is_finite(effort)) c.fail("the force this actuator can apply is not finite (numbers too large)");
    });
  }

  std::filesystem::path main_dir_;
  std::vector<std::unique_ptr<xml::Document>> docs_;
  std::map<std::string, const xml::Document*> cache_;
  std::vector<std::string> include_stack_;
  Compiler compiler_;
  std::vector<DefaultClass> classes_;
  std::unordered_map<std::string, int> class_index_;
  std::unordered_map<std::string, int> joint_index_;  // model joint by name, for actuators (-1: ball, free)
  std::vector<char> free_body_;  // per body: carries a free joint
  std::vector<Inertia> body_inertia_;  // per body: its own mass properties (world, reference configuration)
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

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp): the
// readers are among the largest functions of any program that loads a robot.
#define LEGO_MJCF_INSTANCES(prefix) prefix template class io::mjcf::detail::Reader<double>;
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_MJCF_INSTANCES(extern)
}  // namespace lego
#endif
