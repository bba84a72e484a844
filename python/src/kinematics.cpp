// lego.Model, lego.Data, forward kinematics, point and space Jacobians, IK with limits (one set of
// targets, or a trajectory of them warm-started frame to frame), robot files and the test humanoid.
// Results of fk() are read from the Data as numpy views (no copy); everything else is returned as a
// new array that owns the Eigen result it was moved from.
#include <algorithm>
#include <string>
#include <vector>

#include "../../tests/support/random_models.hpp"
#include "common.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/ik.hpp"

namespace lego_python {

using namespace pybind11::literals;
using lego::kinematics::Data;
using lego::kinematics::IkOptions;
using lego::kinematics::IkResult;
using lego::kinematics::IkStatus;
using lego::kinematics::IkTarget;
using lego::kinematics::Model;

namespace {

// A read-only numpy view of `count` × 3 doubles (or count × 3 × 3) laid out in `data`'s frame poses
// (lego::SE3: R column-major, then p), kept alive by `owner`.
static_assert(sizeof(lego::SE3) == 12 * sizeof(double), "SE3 must be 12 packed doubles for the frame views");
py::array frame_view(const Data& data, bool rotations, py::handle owner) {
  const auto F = py::ssize_t(data.frame_pose.size());
  const auto stride = py::ssize_t(sizeof(lego::SE3)), d = py::ssize_t(sizeof(double));
  static const lego::SE3 probe;
  const auto offset = reinterpret_cast<const char*>(&probe.p) - reinterpret_cast<const char*>(&probe);
  const char* base = F > 0 ? reinterpret_cast<const char*>(data.frame_pose.data()) : nullptr;
  py::array a = rotations ? py::array(py::dtype::of<double>(), {F, py::ssize_t(3), py::ssize_t(3)}, {stride, d, 3 * d},
                                      reinterpret_cast<const double*>(base), owner)
                          : py::array(py::dtype::of<double>(), {F, py::ssize_t(3)}, {stride, d},
                                      reinterpret_cast<const double*>(base ? base + offset : nullptr), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

int frame_index(const Model& model, const py::handle& frame) {
  if (py::isinstance<py::str>(frame)) {
    const std::string name = frame.cast<std::string>();
    const int f = model.find_frame(name);
    if (f < 0) throw py::key_error("no frame named '" + name + "' in the model");
    return f;
  }
  if (!py::isinstance<py::int_>(frame)) throw py::type_error("a frame is an index or a name");
  return frame.cast<int>();
}

// IkTarget from an IkTarget, or a (frame, position[, weight]) tuple; frame an index or a name.
IkTarget to_target(const Model& model, const py::handle& item) {
  if (py::isinstance<IkTarget>(item)) return item.cast<IkTarget>();
  const py::sequence s = item.cast<py::sequence>();
  if (s.size() < 2 || s.size() > 3) throw lego::InvalidArgument("ik: a target is (frame, position) or (frame, position, weight)");
  IkTarget t;
  t.frame = frame_index(model, s[0]);
  t.position = s[1].cast<Eigen::Vector3d>();
  if (s.size() == 3) t.weight = s[2].cast<double>();
  return t;
}

const char* status_name(IkStatus s) {
  switch (s) {
    case IkStatus::converged: return "converged";
    case IkStatus::max_iterations: return "max_iterations";
    case IkStatus::stalled_at_limits: return "stalled_at_limits";
    case IkStatus::unreachable: return "unreachable";
  }
  return "?";
}

}  // namespace

lego::io::Robot robot_file(const std::string& path) { return lego::io::load_robot(path); }

void register_kinematics(py::module_& m) {
  py::class_<Model>(m, "Model",
                    "An immutable kinematic tree of 1-DoF screw joints (world axis and anchor at the reference configuration) "
                    "with frames (bodies, sites, points of interest) carried by joints.")
      .def_property_readonly("num_joints", &Model::num_joints)
      .def_property_readonly("num_frames", &Model::num_frames)
      .def_property_readonly("joint_names", [](const Model& mo) {
        std::vector<std::string> n;
        for (const auto& j : mo.joints()) n.push_back(j.name);
        return n;
      }, "The joints' names, in joint order.")
      .def_property_readonly("frame_names", [](const Model& mo) {
        std::vector<std::string> n;
        for (const auto& f : mo.frames()) n.push_back(f.name);
        return n;
      }, "The frames' names, in frame order.")
      .def_property_readonly("joint_parents", [](const Model& mo) {
        Eigen::VectorXi p(mo.num_joints());
        for (int j = 0; j < mo.num_joints(); ++j) p[j] = mo.joint(j).parent;
        return p;
      }, "Each joint's parent joint (-1: the fixed base).")
      .def_property_readonly("joint_types", [](const Model& mo) {
        std::vector<std::string> t;
        for (const auto& j : mo.joints()) t.push_back(j.type == lego::kinematics::JointType::revolute ? "revolute" : "prismatic");
        return t;
      }, "'revolute' or 'prismatic' per joint.")
      .def_property_readonly("frame_joints", [](const Model& mo) {
        Eigen::VectorXi p(mo.num_frames());
        for (int f = 0; f < mo.num_frames(); ++f) p[f] = mo.frame(f).joint;
        return p;
      }, "The joint that carries each frame (-1: the fixed base).")
      .def_property_readonly("limited", [](const Model& mo) {
        py::array_t<bool> a(mo.num_joints());
        for (int j = 0; j < mo.num_joints(); ++j) a.mutable_at(j) = mo.joint(j).limited;
        return a;
      }, "Whether each joint's [lower, upper] binds.")
      .def_property_readonly("lower_limits", [](const Model& mo) {
        Eigen::VectorXd v(mo.num_joints());
        for (int j = 0; j < mo.num_joints(); ++j) v[j] = mo.joint(j).lower;
        return v;
      }, "Each joint's lower limit (-inf when unlimited).")
      .def_property_readonly("upper_limits", [](const Model& mo) {
        Eigen::VectorXd v(mo.num_joints());
        for (int j = 0; j < mo.num_joints(); ++j) v[j] = mo.joint(j).upper;
        return v;
      }, "Each joint's upper limit (+inf when unlimited).")
      .def("reference_configuration", &Model::reference_configuration, "q at which the axes and anchors are given.")
      .def("joint_axes", [](const Model& mo) {
        Eigen::Matrix3Xd a(3, mo.num_joints());
        for (int j = 0; j < mo.num_joints(); ++j) a.col(j) = mo.joint(j).axis;
        return a;
      }, "The joints' unit world axes at the reference configuration, 3 x num_joints.")
      .def("joint_anchors", [](const Model& mo) {
        Eigen::Matrix3Xd a(3, mo.num_joints());
        for (int j = 0; j < mo.num_joints(); ++j) a.col(j) = mo.joint(j).anchor;
        return a;
      }, "A point on each joint's axis, world frame, at the reference configuration, 3 x num_joints.")
      .def("frame_positions", [](const Model& mo) {
        Eigen::Matrix3Xd a(3, mo.num_frames());
        for (int f = 0; f < mo.num_frames(); ++f) a.col(f) = mo.frame(f).pose.p;
        return a;
      }, "The frames' world origins at the reference configuration, 3 x num_frames.")
      .def("joint_index", [](const Model& mo, const std::string& name) {
        const int j = mo.find_joint(name);
        if (j < 0) throw py::key_error("no joint named '" + name + "' in the model");
        return j;
      }, "name"_a, "The index of the joint called `name` (KeyError when there is none).")
      .def("frame_index", [](const Model& mo, const std::string& name) { return frame_index(mo, py::str(name)); }, "name"_a,
           "The index of the frame called `name` (KeyError when there is none).")
      .def("__repr__", [](const Model& mo) {
        return "<lego.Model: " + std::to_string(mo.num_joints()) + " joints, " + std::to_string(mo.num_frames()) + " frames>";
      });

  py::class_<Data>(m, "Data",
                   "Every result and buffer of the kinematics algorithms for one model, allocated once. After fk(), "
                   "joint_axes, joint_anchors, frame_positions and frame_rotations are read-only views of its memory "
                   "(they change with the next fk()).")
      .def(py::init<const Model&>(), "model"_a)
      .def_property_readonly("num_joints", &Data::num_joints)
      .def_property_readonly("num_frames", &Data::num_frames)
      .def_property_readonly("joint_axes", [](const Data& d) -> const Eigen::Matrix3Xd& { return d.axis; },
                             py::return_value_policy::reference_internal, "World axis of every joint at the last fk(), 3 x n (a view).")
      .def_property_readonly("joint_anchors", [](const Data& d) -> const Eigen::Matrix3Xd& { return d.anchor; },
                             py::return_value_policy::reference_internal, "World anchor of every joint at the last fk(), 3 x n (a view).")
      .def_property_readonly("frame_positions", [](py::object self) { return frame_view(self.cast<const Data&>(), false, self); },
                             "World origin of every frame at the last fk(), num_frames x 3 (a view).")
      .def_property_readonly("frame_rotations", [](py::object self) { return frame_view(self.cast<const Data&>(), true, self); },
                             "World rotation of every frame at the last fk(), num_frames x 3 x 3 (a view).")
      .def("joint_motion", [](const Data& d, int j) { return d.joint_motion(j).matrix(); }, "joint"_a,
           "The 4 x 4 world displacement (from the reference configuration) of the body joint `joint` moves.");

  m.def("fk", [](const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) { lego::kinematics::fk(model, data, q); },
        "model"_a, "data"_a, "q"_a,
        "Forward kinematics at configuration q (one entry per joint): fills data's joint axes and anchors and frame poses. "
        "ValueError if q has the wrong size or a non-finite entry, or data was made for another model.");
  m.def("point_jacobian", [](const Model& model, const Data& data, int joint, const Eigen::Vector3d& point) {
    Eigen::Matrix3Xd J(3, model.num_joints());
    lego::kinematics::point_jacobian(model, data, joint, point, J);
    return J;
  }, "model"_a, "data"_a, "joint"_a, "point"_a,
        "dp/dq (3 x n) of the world point `point` carried by joint `joint` (-1: the base), after fk().");
  m.def("frame_point_jacobian", [](const Model& model, const Data& data, const py::object& frame) {
    Eigen::Matrix3Xd J(3, model.num_joints());
    lego::kinematics::frame_point_jacobian(model, data, frame_index(model, frame), J);
    return J;
  }, "model"_a, "data"_a, "frame"_a, "dp/dq (3 x n) of the origin of frame `frame` (an index or a name), after fk().");
  m.def("space_jacobian", [](const Model& model, const Data& data) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.num_joints());
    lego::kinematics::space_jacobian(model, data, J);
    return J;
  }, "model"_a, "data"_a, "The space Jacobian (6 x n): column j is joint j's unit twist [w; v] in the world frame, after fk().");
  m.def("frame_space_jacobian", [](const Model& model, const Data& data, const py::object& frame) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.num_joints());
    lego::kinematics::frame_space_jacobian(model, data, frame_index(model, frame), J);
    return J;
  }, "model"_a, "data"_a, "frame"_a, "space_jacobian() with the columns of joints that do not move frame `frame` zeroed.");

  py::enum_<IkStatus>(m, "IkStatus", "How an IK solve ended.")
      .value("converged", IkStatus::converged)
      .value("max_iterations", IkStatus::max_iterations)
      .value("stalled_at_limits", IkStatus::stalled_at_limits)
      .value("unreachable", IkStatus::unreachable);
  py::class_<IkOptions>(m, "IkOptions", "Damped-least-squares IK settings (kinematics/ik.hpp).")
      .def(py::init<>())
      .def_readwrite("max_iterations", &IkOptions::max_iterations)
      .def_readwrite("tolerance", &IkOptions::tolerance, "converged when every target is within this distance")
      .def_readwrite("damping", &IkOptions::damping)
      .def_readwrite("min_damping", &IkOptions::min_damping)
      .def_readwrite("max_damping", &IkOptions::max_damping)
      .def_readwrite("max_step", &IkOptions::max_step, "largest |dq_i| of one step")
      .def_readwrite("min_relative_improvement", &IkOptions::min_relative_improvement)
      .def_readwrite("max_active_set_passes", &IkOptions::max_active_set_passes)
      .def_readwrite("backtracking_halvings", &IkOptions::backtracking_halvings);
  py::class_<IkResult>(m, "IkResult", "How one IK solve went.")
      .def_readonly("status", &IkResult::status)
      .def_readonly("iterations", &IkResult::iterations)
      .def_readonly("max_error", &IkResult::max_error, "largest target distance at the returned configuration")
      .def_readonly("cost", &IkResult::cost, "sum of w |e|^2 / 2 at the returned configuration")
      .def("__repr__", [](const IkResult& r) {
        return std::string("<lego.IkResult ") + status_name(r.status) + ", " + std::to_string(r.iterations) + " iterations, max_error " +
               std::to_string(r.max_error) + ">";
      });
  py::class_<IkTarget>(m, "IkTarget", "A world position the origin of a frame should reach, with a weight >= 0.")
      .def(py::init([](int frame, const Eigen::Vector3d& position, double weight) { return IkTarget{frame, position, weight}; }),
           "frame"_a, "position"_a, "weight"_a = 1.0)
      .def_readwrite("frame", &IkTarget::frame)
      .def_readwrite("position", &IkTarget::position)
      .def_readwrite("weight", &IkTarget::weight);

  m.def("ik", [](const Model& model, Data& data, const py::sequence& targets, const Eigen::Ref<const Eigen::VectorXd>& q0,
                 const IkOptions& options) {
    std::vector<IkTarget> t;
    for (const auto& item : targets) t.push_back(to_target(model, item));
    Eigen::VectorXd q = q0;
    const IkResult r = lego::kinematics::ik(model, data, t, q, options);
    return py::make_tuple(q, r);
  }, "model"_a, "data"_a, "targets"_a, "q0"_a, "options"_a = IkOptions{},
        "Damped-least-squares IK within the joint limits from the warm start q0 (clamped into the limits first) towards "
        "`targets` (IkTarget, or (frame, position[, weight]) with frame an index or a name). Returns (q, IkResult); "
        "data holds fk() at q.");
  m.def("ik_trajectory", [](const Model& model, const py::sequence& frames, const CArray& positions, py::object q0,
                            py::object weights, const IkOptions& options) {
    std::vector<int> f;
    for (const auto& x : frames) f.push_back(frame_index(model, x));
    require_dims(positions, 3, "ik_trajectory: positions");
    const py::ssize_t T = positions.shape(0), k = py::ssize_t(f.size());
    if (positions.shape(1) != k || positions.shape(2) != 3)
      throw lego::InvalidArgument("ik_trajectory: positions must be (steps, " + std::to_string(k) + ", 3), one row per target frame");
    Eigen::VectorXd q = q0.is_none() ? model.reference_configuration() : q0.cast<Eigen::VectorXd>();
    std::vector<double> w(static_cast<std::size_t>(k), 1.0);
    if (!weights.is_none()) w = weights.cast<std::vector<double>>();
    if (py::ssize_t(w.size()) != k) throw lego::InvalidArgument("ik_trajectory: one weight per target frame expected");
    RowMatrix Q(T, model.num_joints());
    std::vector<IkStatus> status(static_cast<std::size_t>(T));
    Eigen::VectorXi iterations(T);
    Eigen::VectorXd error(T);
    const double* p = positions.data();
    {
      py::gil_scoped_release release;
      Data data(model);
      std::vector<IkTarget> t(static_cast<std::size_t>(k));
      for (py::ssize_t s = 0; s < T; ++s) {
        for (py::ssize_t i = 0; i < k; ++i)
          t[std::size_t(i)] = {f[std::size_t(i)], Eigen::Vector3d(p + 3 * (s * k + i)), w[std::size_t(i)]};
        const IkResult r = lego::kinematics::ik(model, data, t, q, options);
        Q.row(s) = q.transpose();
        status[std::size_t(s)] = r.status;
        iterations[s] = r.iterations;
        error[s] = r.max_error;
      }
    }
    return py::make_tuple(Q, status, iterations, error);
  }, "model"_a, "frames"_a, "positions"_a, "q0"_a = py::none(), "weights"_a = py::none(), "options"_a = IkOptions{},
        "IK along a trajectory: for every step s, the frames `frames` (indices or names) towards positions[s] "
        "(steps x len(frames) x 3), warm-started from the previous step's solution (the first from q0, default the "
        "reference configuration). Runs without the GIL. Returns (q, status, iterations, max_error): q is steps x "
        "num_joints, the others one entry per step.");

  py::class_<lego::io::DeclaredJoint>(m, "DeclaredJoint", "A joint as the robot file declares it (a ball or free joint is one).")
      .def_readonly("name", &lego::io::DeclaredJoint::name)
      .def_property_readonly("type", [](const lego::io::DeclaredJoint& j) { return lego::io::declared_type_name(j.type); },
                             "hinge, slide, ball or free")
      .def_readonly("body", &lego::io::DeclaredJoint::body, "the index of its body in Robot.body_names")
      .def_readonly("model_joint", &lego::io::DeclaredJoint::model_joint, "the Model joint (a ball's first hinge), -1 for free")
      .def_readonly("axis", &lego::io::DeclaredJoint::axis, "world axis at the reference")
      .def_readonly("anchor", &lego::io::DeclaredJoint::anchor, "world anchor at the reference")
      .def_readonly("limited", &lego::io::DeclaredJoint::limited)
      .def_readonly("lower", &lego::io::DeclaredJoint::lower, "the range the file writes (0 0 when none)")
      .def_readonly("upper", &lego::io::DeclaredJoint::upper);
  py::class_<lego::io::Robot>(m, "Robot", "A loaded MJCF or URDF file: its Model, bodies and joints as declared.")
      .def_readonly("name", &lego::io::Robot::name)
      .def_readonly("file", &lego::io::Robot::file)
      .def_readonly("model", &lego::io::Robot::model, "the kinematics (one frame per body, named as the body)")
      .def_readonly("floating_base", &lego::io::Robot::floating_base)
      .def_readonly("warnings", &lego::io::Robot::warnings, "what the file holds that lego ignored, 'file:line: what and why'")
      .def_property_readonly("body_names", [](const lego::io::Robot& r) {
        std::vector<std::string> n;
        for (const auto& b : r.bodies) n.push_back(b.name);
        return n;
      })
      .def("declared_joints", &lego::io::Robot::declared_joints,
           "Every joint in MuJoCo's order (body by body), a ball or free joint as one entry: inspect_model's table.")
      .def("__repr__", [](const lego::io::Robot& r) {
        return "<lego.Robot '" + r.name + "': " + std::to_string(r.model.num_joints()) + " joints, " + std::to_string(r.bodies.size()) +
               " bodies>";
      });
  m.def("load_robot", &robot_file, "path"_a,
        "Loads an MJCF (<mujoco>) or URDF (<robot>) file. lego.ParseError names the file, line and column of any problem.");
  m.def("humanoid", &lego::testing::humanoid_upper_body,
        "The 20-joint humanoid upper body of lego's tests and benchmarks (torso 2, neck 2, two girdles, two 7-joint arms; "
        "frames l_shoulder, l_elbow, l_wrist, r_shoulder, r_elbow, r_wrist).");
}

}  // namespace lego_python
