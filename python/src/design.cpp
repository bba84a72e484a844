// The paper's layer: the design dataset (features, decoding, mirroring), designs to retarget onto,
// lego.retarget (retarget_motion's code path: pipeline/retarget_design.hpp), the objective J and
// lego.design_robot (the command's pipeline: pipeline/design_robot.hpp and the files of
// report/design_robot_files.hpp). The long calls run without the GIL.
#include <string>
#include <vector>

#include "common.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/dh_features.hpp"
#include "lego/design/mirror.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/design/torque_budgets.hpp"
#include "lego/io/csv.hpp"
#include "lego/pipeline/design_robot.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/pipeline/retarget_design.hpp"
#include "lego/report/design_robot_files.hpp"

namespace lego_python {

using namespace pybind11::literals;
using lego::pipeline::DesignRobotResult;
using lego::pipeline::ObjectiveValue;
using lego::pipeline::RetargetDesign;
using lego::pipeline::RetargetRun;
using lego::retarget::HumanMotion;

namespace {

// A read-only view (rows x cols, C order) of the column-major cols x rows matrix M: a trajectory
// stored a column per frame, seen a row per frame. Kept alive by owner.
py::array rows_view(const double* data, py::ssize_t rows, py::ssize_t cols, py::handle owner) {
  const auto d = py::ssize_t(sizeof(double));
  py::array a(py::dtype::of<double>(), {rows, cols}, {cols * d, d}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
py::array joi_view(const lego::Matrix3X<double>& M, py::handle owner) {
  const auto d = py::ssize_t(sizeof(double));
  const py::ssize_t F = M.cols() / lego::retarget::num_joi;
  py::array a(py::dtype::of<double>(), {F, py::ssize_t(lego::retarget::num_joi), py::ssize_t(3)}, {18 * d, 3 * d, d}, M.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

RetargetDesign decoded(const lego::design::DecodedDesign& d, const std::string& name) { return {name, d.model, d.n_tot, 1.0, false}; }

// A design from what retarget() and objective() accept: a Design, a Model (every joint active), a
// loaded Robot or a robot file's path (decode(encode(robot)) under its curation, in metres).
RetargetDesign as_design(const py::object& x, const py::object& curation, const std::string& data_dir) {
  if (py::isinstance<RetargetDesign>(x)) return x.cast<RetargetDesign>();
  if (py::isinstance<lego::kinematics::Model>(x)) return lego::pipeline::model_design("model", x.cast<lego::kinematics::Model>());
  if (py::isinstance<lego::io::Robot>(x)) {
    const auto& r = x.cast<const lego::io::Robot&>();
    const std::string c = curation.is_none() ? lego::pipeline::default_curation_file(data_dir, r.file) : curation.cast<std::string>();
    return lego::pipeline::robot_design(lego::design::load_curation(c), r);
  }
  if (py::isinstance<py::str>(x)) {
    const std::string file = x.cast<std::string>();
    return lego::pipeline::robot_design(
        lego::design::load_curation(curation.is_none() ? lego::pipeline::default_curation_file(data_dir, file) : curation.cast<std::string>()),
        robot_file(file));
  }
  throw py::type_error("expected a lego.Design, lego.Model, lego.Robot or the path of a robot file");
}

// A prepared motion from a HumanMotion, a UserMotion or a spec (an embedded name or a BVH path,
// read as retarget_motion reads it).
HumanMotion as_motion(const py::object& x, double fps, const std::string& data_dir) {
  if (py::isinstance<HumanMotion>(x)) return x.cast<HumanMotion>();
  if (py::isinstance<lego::pipeline::UserMotion>(x)) return x.cast<lego::pipeline::UserMotion>().motion;
  if (py::isinstance<py::str>(x)) return retarget_motion_for(x.cast<std::string>(), fps, data_dir);
  throw py::type_error("expected a lego.HumanMotion, a lego.UserMotion, an embedded motion's name or a BVH path");
}

lego::design::Curation curation_of(const lego::io::Robot& r, const py::object& curation, const std::string& data_dir) {
  return lego::design::load_curation(curation.is_none() ? lego::pipeline::default_curation_file(data_dir, r.file) : curation.cast<std::string>());
}

void register_dataset(py::module_& m) {
  py::class_<lego::io::CsvTable>(m, "Table", "A numeric CSV table: '# key value' comments, a header, per row an id and numbers.")
      .def_readonly("comments", &lego::io::CsvTable::comments)
      .def_readonly("header", &lego::io::CsvTable::header, "every column, the id column included")
      .def_readonly("ids", &lego::io::CsvTable::ids)
      .def_readonly("values", &lego::io::CsvTable::values, "rows x (columns - 1)");
  m.def("load_table", &lego::io::load_csv_table, "path"_a, "Reads a numeric CSV table (data/robots_screw.csv, a motion CSV, ...).");
  m.def("load_dataset", [](const std::string& kind, const py::object& data_dir) {
    if (kind != "screw" && kind != "dh") throw lego::InvalidArgument("load_dataset: kind is 'screw' or 'dh', got '" + kind + "'");
    return lego::io::load_csv_table(data_dir_or_default(data_dir) + "/robots_" + kind + ".csv");
  }, "kind"_a = "screw", "data_dir"_a = py::none(),
        "The design dataset: one curated robot per row, its 120 screw features (kind='screw') or 105 DH features ('dh').");
  std::vector<std::string> slots;
  for (int s = 0; s < lego::design::full_slots; ++s) slots.push_back(lego::design::slot_name(s));
  m.attr("slot_names") = slots;

  using lego::design::ScrewFeatures;
  py::class_<ScrewFeatures>(m, "ScrewFeatures",
                            "A curated robot's slots at its A-pose in the canonical frame, base-relative, divided by the "
                            "shoulder-to-base distance `scale` (paper Sec. IV-B).")
      .def_property_readonly("slots", [](const ScrewFeatures& f) { return RowMatrix(f.slots.transpose()); },
                             "30 x 6: full-layout slot s (slot_names) as (wx, wy, wz, qx, qy, qz)")
      .def_property_readonly("valid", [](const ScrewFeatures& f) { return std::vector<bool>(f.valid.begin(), f.valid.end()); },
                             "per slot, whether it holds a curated joint")
      .def_readonly("base", &ScrewFeatures::base, "base body origin in the canonical frame (m)")
      .def_readonly("scale", &ScrewFeatures::scale, "shoulder-to-base distance (m)")
      .def("vector", [](const ScrewFeatures& f) { return Eigen::VectorXd(lego::design::half_vector(f)); },
           "The paper's 120-D vector: torso, neck and the right arm.")
      .def("full_vector", [](const ScrewFeatures& f) { return Eigen::VectorXd(lego::design::full_vector(f)); },
           "The 180-D vector of every full-layout slot.")
      .def("dh_vector", [](const ScrewFeatures& f) { return Eigen::VectorXd(lego::design::dh_vector(lego::design::encode_dh(f))); },
           "The 105-D DH vector of the same robot (design/dh_features.hpp).")
      .def("arm_asymmetry", &lego::design::arm_asymmetry<double>,
           "How far the left arm is from the mirror image of the right (m): the largest distance of its shoulder, elbow and "
           "wrist points from the mirrored right ones.");
  m.def("encode_screw", [](const py::object& robot, const py::object& curation, const py::object& data_dir) {
    const std::string dir = data_dir_or_default(data_dir);
    const lego::io::Robot r = py::isinstance<py::str>(robot) ? robot_file(robot.cast<std::string>()) : robot.cast<lego::io::Robot>();
    return lego::design::encode_screw(lego::design::resolve(curation_of(r, curation, dir), r));
  }, "robot"_a, "curation"_a = py::none(), "data_dir"_a = py::none(),
        "The screw features of a robot (a lego.Robot or a file's path) under its curation (default: "
        "data/curation/<folder of the file>.xml).");

  py::class_<RetargetDesign>(m, "Design",
                             "A model to retarget onto with its active joints (n_tot, J's joint count) and its size: scale "
                             "metres per normalised unit, in_metres false for a design in normalised units.")
      .def(py::init([](const lego::kinematics::Model& model, std::string name, py::object n_tot) {
             RetargetDesign d = lego::pipeline::model_design(std::move(name), model);
             if (!n_tot.is_none()) d.n_tot = n_tot.cast<int>();
             return d;
           }),
           "model"_a, "name"_a = "model", "n_tot"_a = py::none(), "A model as it is, in metres (n_tot: default every joint).")
      .def_readonly("name", &RetargetDesign::name)
      .def_readonly("model", &RetargetDesign::model)
      .def_readonly("n_tot", &RetargetDesign::n_tot)
      .def_readonly("scale", &RetargetDesign::scale)
      .def_readonly("in_metres", &RetargetDesign::in_metres)
      .def("rescaled", &lego::pipeline::rescaled<double>, "metres"_a, "The design at `metres` per normalised unit.")
      .def("__repr__", [](const RetargetDesign& d) {
        return "<lego.Design '" + d.name + "': " + std::to_string(d.model.num_joints()) + " joints, N_tot " + std::to_string(d.n_tot) +
               (d.in_metres ? ", metres>" : ", normalised>");
      });
  m.def("decode_screw", [](const Eigen::VectorXd& x) { return decoded(lego::design::decode_screw(x), "decoded"); }, "x"_a,
        "The mirrored full upper body of a 120-D screw vector (normalised units): slots with |w| >= 0.5 become joints, the "
        "left arm mirrors the right.");
  m.def("decode_dh", [](const Eigen::VectorXd& x) { return decoded(lego::design::decode_dh(x), "decoded"); }, "x"_a,
        "The mirrored full upper body of a 105-D DH vector (normalised units).");
  m.def("screw_n_tot", [](const Eigen::VectorXd& x) { return lego::design::screw_n_tot(x); }, "x"_a,
        "The active joints of the mirrored body of a 120-D screw vector.");
  m.def("dataset_design", [](const std::string& id, const py::object& data_dir) {
    const std::string path = data_dir_or_default(data_dir) + "/robots_screw.csv";
    return lego::pipeline::dataset_row_design(lego::io::load_csv_table(path), id, path);
  }, "id"_a, "data_dir"_a = py::none(), "The decoded design of a row of data/robots_screw.csv (retarget_motion --dataset-row).");
  m.def("robot_design", [](const py::object& robot, const py::object& curation, const py::object& data_dir) {
    return as_design(robot, curation, data_dir_or_default(data_dir));
  }, "robot"_a, "curation"_a = py::none(), "data_dir"_a = py::none(),
        "The design decode(encode(robot)) of a robot (a lego.Robot or a file's path) in metres (retarget_motion --robot).");
  m.def("mirror_point", [](const Eigen::Vector3d& p) { return lego::design::mirror_point(p); }, "p"_a,
        "The reflection of a point or an axis across the sagittal plane y = 0.");
  m.def("mirror_screw_slot", [](const lego::Vector6<double>& s) { return lego::design::mirror_screw_slot(s); }, "slot"_a,
        "A screw slot (wx, wy, wz, qx, qy, qz) reflected across y = 0.");
  m.def("mirror_dh_slot", [](const Eigen::Matrix<double, 5, 1>& s) { return lego::design::mirror_dh_slot(s); }, "slot"_a,
        "A DH slot (theta, d, a, alpha, tau) of the reflected chain.");
}

void register_scores(py::module_& m) {
  using lego::pipeline::MotionScore;
  py::class_<MotionScore>(m, "MotionScore", "One motion's terms of J.")
      .def_readonly("pa_mpjpe_mm", &MotionScore::pa_mpjpe_mm)
      .def_readonly("mpjpe_mm", &MotionScore::mpjpe_mm)
      .def_readonly("frames", &MotionScore::frames)
      .def_property_readonly("ik_not_converged", [](const MotionScore& s) { return s.ik.not_converged(); })
      .def_readonly("collision_frames", &MotionScore::collision_frames)
      .def_readonly("peak_torque", &MotionScore::peak_torque, "N m (with torques on)")
      .def_readonly("peak_torque_ratio", &MotionScore::peak_torque_ratio, "peak torque / budget (with torque budgets)")
      .def_property_readonly("collision_percent", &MotionScore::collision_percent);
  py::class_<ObjectiveValue>(m, "ObjectiveValue",
                             "J = sum of weight x PA-MPJPE [mm] + lambda_joint x N_tot (+ the collision and torque terms), with "
                             "its parts; value = inf and the reason in `failure` when the design could not be scored.")
      .def_readonly("value", &ObjectiveValue::value)
      .def_readonly("pa_mpjpe_sum_mm", &ObjectiveValue::pa_mpjpe_sum_mm)
      .def_readonly("collision_percent", &ObjectiveValue::collision_percent)
      .def_readonly("peak_torque", &ObjectiveValue::peak_torque)
      .def_readonly("peak_torque_ratio", &ObjectiveValue::peak_torque_ratio)
      .def_readonly("n_tot", &ObjectiveValue::n_tot)
      .def_readonly("motions", &ObjectiveValue::motions)
      .def_readonly("failure", &ObjectiveValue::failure)
      .def_property_readonly("ok", &ObjectiveValue::ok)
      .def("__repr__", [](const ObjectiveValue& J) {
        return "<lego.ObjectiveValue J=" + lego::format_number(J.value) + " PA-MPJPE_mm=" + lego::format_number(J.pa_mpjpe_sum_mm) +
               " N_tot=" + std::to_string(J.n_tot) + ">";
      });

  m.def("objective", [](const py::object& design, const py::object& motions, py::object weights, double lambda_joint, bool collisions,
                        bool avoid_collisions, bool feasibility, double lambda_collision, bool torques, double torque_base_to_neck,
                        double lambda_torque, bool torque_budgets, const py::object& data_dir) {
    lego::pipeline::ObjectiveOptions o;
    o.lambda_joint = lambda_joint;
    if (!weights.is_none()) o.weights = weights.cast<std::vector<double>>();
    o.collisions = collisions;
    o.retarget.collision.enabled = avoid_collisions;
    o.lambda_collision = lambda_collision;
    o.torques = torques;
    o.torque_base_to_neck = torque_base_to_neck;
    o.lambda_torque = lambda_torque;
    const std::string dir = data_dir_or_default(data_dir);
    if (torque_budgets) o.torque_budgets = lego::design::load_torque_budgets(dir + "/torque_budgets.csv");
    if (feasibility) lego::pipeline::enable_feasibility(o, lego::design::load_joint_ranges(dir + "/joint_ranges.csv"), lambda_collision);
    std::vector<HumanMotion> set;
    if (py::isinstance<py::sequence>(motions) && !py::isinstance<py::str>(motions))
      for (const auto& x : motions.cast<py::sequence>()) set.push_back(as_motion(py::reinterpret_borrow<py::object>(x), 0, dir));
    else
      set.push_back(as_motion(motions, 0, dir));
    lego::pipeline::ObjectiveWorkspace ws;
    if (py::isinstance<py::array>(design)) {  // a 120-D screw vector: never throws for a bad design
      const Eigen::VectorXd x = design.cast<Eigen::VectorXd>();
      py::gil_scoped_release release;
      return lego::pipeline::objective(x, set, ws, o);
    }
    RetargetDesign d = as_design(design, py::none(), dir);
    py::gil_scoped_release release;
    return lego::pipeline::objective(d.model, d.n_tot, set, ws, o);
  }, "design"_a, "motions"_a, "weights"_a = py::none(), "lambda_joint"_a = 3.5, "collisions"_a = false, "avoid_collisions"_a = false,
        "feasibility"_a = false, "lambda_collision"_a = 0.0, "torques"_a = false, "torque_base_to_neck"_a = 0.124, "lambda_torque"_a = 0.0,
        "torque_budgets"_a = false, "data_dir"_a = py::none(),
        "J of a design (lego.Design, Model, Robot, a robot file, or a 120-D screw vector, decoded) over a motion or a list of "
        "motions (HumanMotion, UserMotion, or a spec as lego.load_motion reads it), with the options of pipeline/objective.hpp; "
        "feasibility=True: the dataset's joint ranges, link volumes kept apart, lambda_collision mm per percent of frames in "
        "collision (docs/feasibility.md); torque_budgets=True: the torque term is the peak torque ratio to the dataset's "
        "budgets (data/torque_budgets.csv, docs/dynamics.md). Runs without the GIL.");
}

void register_retarget(py::module_& m) {
  py::class_<RetargetRun>(m, "RetargetRun",
                          "A motion retargeted onto a design and scored as retarget_motion does. The trajectories are "
                          "read-only views, one row per frame.")
      .def_readonly("J", &RetargetRun::J)
      .def_property_readonly("pa_mpjpe_mm", [](const RetargetRun& r) { return r.J.motions[0].pa_mpjpe_mm; })
      .def_property_readonly("mpjpe_mm", [](const RetargetRun& r) { return r.J.motions[0].mpjpe_mm; },
                             "in mm when the design is in metres (else normalised units x 1000)")
      .def_property_readonly("n_tot", [](const RetargetRun& r) { return r.J.n_tot; })
      .def_property_readonly("objective", [](const RetargetRun& r) { return r.J.value; }, "J = PA-MPJPE + 3.5 N_tot")
      .def_property_readonly("num_frames", [](const RetargetRun& r) { return r.result.num_frames(); })
      .def_property_readonly("joints", [](py::object self) {
        const auto& r = self.cast<const RetargetRun&>();
        return rows_view(r.result.joints.data(), r.result.joints.cols(), r.result.joints.rows(), self);
      }, "frames x joints: the joint trajectory (radians; joints.csv)")
      .def_property_readonly("robot_joi", [](py::object self) { return joi_view(self.cast<const RetargetRun&>().result.joi, self); },
                             "frames x 6 x 3: the robot's joints of interest (joi_names order)")
      .def_property_readonly("targets", [](py::object self) { return joi_view(self.cast<const RetargetRun&>().result.targets, self); },
                             "frames x 6 x 3: the IK targets")
      .def_property_readonly("status", [](const RetargetRun& r) { return r.result.status; }, "the IK status per frame")
      .def_property_readonly("iterations", [](const RetargetRun& r) { return r.result.iterations; }, "IK iterations per frame")
      .def_property_readonly("ik_not_converged", [](const RetargetRun& r) { return r.result.ik.not_converged(); })
      .def_property_readonly("ik_mean_error", [](const RetargetRun& r) { return r.result.ik.mean_error; },
                             "the mean over frames of the largest target distance (model units)")
      .def_property_readonly("clearance_mm", [](const RetargetRun& r) {
        Eigen::VectorXd c(Eigen::Index(r.result.clearance.size()));
        for (std::size_t f = 0; f < r.result.clearance.size(); ++f) c[Eigen::Index(f)] = 1000 * r.metres_per_unit * r.result.clearance[f];
        return c;
      }, "per frame, the smallest clearance of the checked capsule pairs (mm; negative: penetration)")
      .def_property_readonly("collision_frames", [](const RetargetRun& r) { return r.result.collision_frames; })
      .def_property_readonly("min_clearance_mm", &RetargetRun::min_clearance_mm)
      .def_property_readonly("torques", [](py::object self) {
        const auto& r = self.cast<const RetargetRun&>();
        return rows_view(r.torques.tau.data(), r.torques.tau.cols(), r.torques.tau.rows(), self);
      }, "(frames - 2) x joints: the joint torques at the interior frames (N m)")
      .def_readonly("peak_torque", &RetargetRun::peak_torque, "N m")
      .def_readonly("metres_per_unit", &RetargetRun::metres_per_unit)
      .def("__repr__", [](const RetargetRun& r) {
        return "<lego.RetargetRun PA-MPJPE_mm=" + lego::format_number(r.J.motions[0].pa_mpjpe_mm) + " N_tot=" + std::to_string(r.J.n_tot) +
               " frames=" + std::to_string(r.result.num_frames()) + ">";
      });
  m.def("retarget", [](const py::object& design, const py::object& motion, py::object fps, bool avoid_collisions, const py::object& curation,
                       py::object scale, const py::object& data_dir) {
    const std::string dir = data_dir_or_default(data_dir);
    RetargetDesign d = as_design(design, curation, dir);
    if (!scale.is_none()) d = lego::pipeline::rescaled(d, scale.cast<double>());
    if (!fps.is_none() && !py::isinstance<py::str>(motion)) throw lego::InvalidArgument("retarget: fps applies to a motion read from a file");
    const HumanMotion h = as_motion(motion, fps.is_none() ? 0.0 : fps.cast<double>(), dir);
    py::gil_scoped_release release;
    return lego::pipeline::retarget_design(d, h, avoid_collisions);
  }, "design"_a, "motion"_a, "fps"_a = py::none(), "avoid_collisions"_a = false, "curation"_a = py::none(), "scale"_a = py::none(),
        "data_dir"_a = py::none(),
        "Retargets a motion onto a design as retarget_motion does: design a robot file's path or a lego.Robot (the design "
        "decode(encode(robot)) under its curation, in metres), a lego.Design (dataset_design, decode_screw, ...) or a "
        "lego.Model; motion an embedded name (wave, dance, swim), a BVH path (CMU skeleton and unit; fps resamples), or a "
        "HumanMotion / UserMotion. scale: metres per normalised unit. Runs without the GIL.");
}

void register_design_robot(py::module_& m) {
  py::class_<DesignRobotResult>(m, "DesignRobotResult", "What design_robot found: the best design, its J, every evaluation.")
      .def_property_readonly("model", [](const DesignRobotResult& r) { return r.best.model; }, "the best design, normalised units")
      .def_property_readonly("robot", [](const DesignRobotResult& r) {
        return RetargetDesign{"best", lego::pipeline::scaled_model(r.best.model, r.metres_per_unit), r.best.n_tot, r.metres_per_unit, true};
      }, "the best design at the performer's size (metres), as best.xml")
      .def_property_readonly("n_tot", [](const DesignRobotResult& r) { return r.best.n_tot; })
      .def_readonly("J", &DesignRobotResult::J, "the best design's J, rescored on the motion set")
      .def_property_readonly("z", [](const DesignRobotResult& r) { return r.study.best()->z; }, "its point in the searched box")
      .def_property_readonly("seed", [](const DesignRobotResult& r) { return r.study.runs[std::size_t(r.study.best_run)].seed; })
      .def_readonly("metres_per_unit", &DesignRobotResult::metres_per_unit)
      .def_readonly("base_to_neck", &DesignRobotResult::base_to_neck, "the performer's mean pelvis-to-neck distance (m)")
      .def_readonly("motions", &DesignRobotResult::motions)
      .def_property_readonly("command", [](const DesignRobotResult& r) { return r.options.command; },
                             "the design_robot command line that gives the same result (report.md)")
      .def_property_readonly("evaluations", [](const DesignRobotResult& r) {
        const auto& E = r.study.evaluations;
        const auto n = Eigen::Index(E.size());
        Eigen::VectorXi run(n), index(n), n_tot(n);
        Eigen::VectorXd J(n), pa(n);
        RowMatrix z(n, r.study.box.dim());
        std::vector<std::string> failure;
        for (Eigen::Index i = 0; i < n; ++i) {
          const auto& e = E[std::size_t(i)];
          run[i] = e.run, index[i] = e.index, n_tot[i] = e.J.n_tot, J[i] = e.J.value, pa[i] = e.J.pa_mpjpe_sum_mm;
          z.row(i) = e.z.transpose();
          failure.push_back(e.J.failure);
        }
        py::dict d;
        d["run"] = run, d["index"] = index, d["J"] = J, d["z"] = z, d["pa_mpjpe_sum_mm"] = pa, d["n_tot"] = n_tot, d["failure"] = failure;
        return d;
      }, "every evaluated design, run by run: arrays run, index, J, z (evaluations x d), pa_mpjpe_sum_mm, n_tot, failure")
      .def_property_readonly("best_so_far", [](const DesignRobotResult& r) {
        RowMatrix b(Eigen::Index(r.study.runs.size()), r.study.runs.empty() ? 0 : r.study.runs.front().best_so_far.size());
        for (std::size_t k = 0; k < r.study.runs.size(); ++k) b.row(Eigen::Index(k)) = r.study.runs[k].best_so_far.transpose();
        return b;
      }, "seeds x evaluations: each run's best-so-far J (convergence.svg)")
      .def("files", [](const DesignRobotResult& r) {
        py::dict d;
        for (const auto& [name, text] : lego::report::design_robot_files(r)) d[py::str(name)] = py::bytes(text);
        return d;
      }, "Every file design_robot writes, name -> bytes.")
      .def("write_files", &lego::report::write_design_robot_files<double>, "out"_a,
           "Writes best.xml, best.urdf, viewer.html, convergence.svg, pareto.svg, evaluations.csv and report.md into `out` "
           "(created); returns their paths.")
      .def("__repr__", [](const DesignRobotResult& r) {
        return "<lego.DesignRobotResult J=" + lego::format_number(r.J.value) + " PA-MPJPE_mm=" + lego::format_number(r.J.pa_mpjpe_sum_mm) +
               " N_tot=" + std::to_string(r.best.n_tot) + " evaluations=" + std::to_string(r.study.evaluations.size()) + ">";
      });

  m.def("design_robot", [](const std::vector<std::string>& motions, py::object weights, const py::object& out, const std::string& skeleton,
                           const std::string& units, double fps, const std::string& model, const std::string& method, bool collisions,
                           bool torque, int evaluations, int seeds, std::uint64_t master_seed, const py::object& latent, int threads,
                           const py::object& progress, const py::object& data_dir) {
    lego::pipeline::DesignRobotOptions o;
    o.motions = motions;
    if (!weights.is_none()) o.weights = weights.cast<std::vector<double>>();
    o.read.skeleton = skeleton;
    o.read.units = units;
    o.read.fps = fps;
    o.model = model;
    o.method = method;
    o.collisions = collisions;
    o.torque = torque;
    o.evaluations = evaluations;
    o.seeds = seeds;
    o.master_seed = master_seed;
    if (!latent.is_none()) o.latent = latent.cast<std::string>();
    o.threads = threads;
    o.data_dir = data_dir_or_default(data_dir);
    lego::pipeline::check_design_robot_options(o);
    const std::string out_dir = out.is_none() ? std::string() : out.cast<std::string>();
    const auto report = progress_callback(progress);
    py::gil_scoped_release release;
    // The command's three steps (examples/design_robot.cpp); progress as a share of the whole.
    std::vector<lego::pipeline::UserMotion> read = design_motions_for(o);
    report(0.01, std::to_string(read.size()) + " motions read");
    const lego::pipeline::LatentModels models = latent_models_for(o);
    report(0.05, o.latent.empty() ? "latent model trained" : "latent model read from " + o.latent);
    DesignRobotResult r = lego::pipeline::design_robot(o, std::move(read), models,
                                                       [&](double f, const std::string& line) { report(0.05 + 0.94 * f, line); });
    if (!out_dir.empty()) lego::report::write_design_robot_files(r, out_dir);
    report(1.0, out_dir.empty() ? "done" : "wrote " + out_dir);
    return r;
  }, "motions"_a, "weights"_a = py::none(), "out"_a = py::none(), "skeleton"_a = "auto", "units"_a = "auto", "fps"_a = 15.0,
        "model"_a = "screw_isoae", "method"_a = "voo", "collisions"_a = false, "torque"_a = false, "evaluations"_a = 46, "seeds"_a = 10,
        "master_seed"_a = 123456789, "latent"_a = py::none(), "threads"_a = 2, "progress"_a = py::none(), "data_dir"_a = py::none(),
        "The design_robot command as a call (docs/design_robot.md): searches the latent design space for the upper body that "
        "performs `motions` (BVH files, embedded motions wave/dance/swim, motion CSVs) best, with the command's options and "
        "defaults (the paper's settings). With `out`, writes the command's files there, byte for byte. progress(fraction, "
        "message) is called as it goes; Ctrl-C stops it at the next step. Runs without the GIL.");
}

}  // namespace

void register_design(py::module_& m) {
  register_dataset(m);
  register_scores(m);
  register_retarget(m);
  register_design_robot(m);
}

}  // namespace lego_python
