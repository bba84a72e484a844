// Motions: BVH files (lego.BvhMotion), the human side of retargeting (lego.HumanMotion: the joints of
// interest per frame in the pelvis frame), a user's motion read the way design_robot reads it, and the
// embedded motions of the paper. A HumanMotion's arrays are views of its memory: frame f's 6 JOI are
// joi[f] (6 x 3, design order l_shoulder .. r_wrist), its neck neck[f].
#include <string>
#include <vector>

#include "common.hpp"
#include "lego/design/taxonomy.hpp"
#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"
#include "lego/pipeline/design_robot.hpp"
#include "lego/pipeline/motion_file.hpp"
#include "lego/pipeline/protocol.hpp"
#include "lego/pipeline/retarget_design.hpp"
#include "lego/pipeline/user_motion.hpp"
#include "lego/retarget/human.hpp"

namespace lego_python {

using namespace pybind11::literals;
using lego::io::BvhMotion;
using lego::retarget::HumanMotion;

namespace {

// A read-only (rows x 3) or (rows x 6 x 3) view of a 3 x N column-major Eigen matrix, kept alive by owner.
py::array points_view(const lego::Matrix3X<double>& M, py::ssize_t rows, bool joi, py::handle owner) {
  const auto d = py::ssize_t(sizeof(double));
  py::array a = joi ? py::array(py::dtype::of<double>(), {rows, py::ssize_t(lego::retarget::num_joi), py::ssize_t(3)},
                                {py::ssize_t(lego::retarget::num_joi) * 3 * d, 3 * d, d}, M.data(), owner)
                    : py::array(py::dtype::of<double>(), {rows, py::ssize_t(3)}, {3 * d, d}, M.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// World positions (frames x joints x 3) of every BVH joint at frames [first, last), file units x scale.
py::array bvh_positions(const BvhMotion& b, std::size_t first, std::size_t last, double scale) {
  if (first >= last || last > b.num_frames()) throw py::index_error("frame out of range [0, " + std::to_string(b.num_frames()) + ")");
  const auto J = py::ssize_t(b.num_joints());
  py::array_t<double> out({py::ssize_t(last - first), J, py::ssize_t(3)});
  double* p = out.mutable_data();
  lego::io::BvhPose pose(b);
  lego::io::BvhFkOptions o;
  o.scale = scale;
  for (std::size_t f = first; f < last; ++f) {
    lego::io::bvh_fk(b, f, pose, o);
    std::copy(pose.positions.data(), pose.positions.data() + 3 * J, p + 3 * J * py::ssize_t(f - first));
  }
  return out;
}

}  // namespace

HumanMotion retarget_motion_for(const std::string& spec, double fps, const std::string& data_dir) {
  return lego::pipeline::load_retarget_motion(spec, fps, data_dir + "/motions");
}

std::vector<lego::pipeline::UserMotion> design_motions_for(const lego::pipeline::DesignRobotOptions& options) {
  return lego::pipeline::load_design_motions(options);
}

void register_motion(py::module_& m) {
  std::vector<std::string> joi;
  for (auto n : lego::design::joi_frames) joi.emplace_back(n);
  m.attr("joi_names") = joi;
  std::vector<std::string> embedded;
  for (const auto& e : lego::pipeline::paper_motions) embedded.emplace_back(e.name);
  m.attr("embedded_motions") = embedded;

  py::class_<BvhMotion>(m, "BvhMotion", "A parsed BVH file: the skeleton (joints in depth-first file order) and its frames.")
      .def_property_readonly("num_frames", &BvhMotion::num_frames)
      .def_property_readonly("num_joints", &BvhMotion::num_joints)
      .def_readonly("frame_time", &BvhMotion::frame_time, "seconds per frame")
      .def_property_readonly("joint_names", [](const BvhMotion& b) {
        std::vector<std::string> n;
        for (const auto& j : b.joints) n.push_back(j.name);
        return n;
      }, "End Sites are named '<parent>_end'.")
      .def_property_readonly("joint_parents", [](const BvhMotion& b) {
        std::vector<int> p;
        for (const auto& j : b.joints) p.push_back(j.parent);
        return p;
      })
      .def_property_readonly("offsets", [](const BvhMotion& b) {
        Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> o(Eigen::Index(b.num_joints()), 3);
        for (std::size_t j = 0; j < b.num_joints(); ++j) o.row(Eigen::Index(j)) = b.joints[j].offset.transpose();
        return o;
      }, "Each joint's offset from its parent, file units (joints x 3).")
      .def_property_readonly("values", [](const BvhMotion& b) -> const BvhMotion::Frames& { return b.values; },
                             py::return_value_policy::reference_internal,
                             "The channel values, frames x channels (positions in file units, angles in degrees; a view).")
      .def("positions", [](const BvhMotion& b, py::object frame, double scale) {
        if (frame.is_none()) return bvh_positions(b, 0, b.num_frames(), scale);
        const long f = frame.cast<long>();
        if (f < 0 || std::size_t(f) >= b.num_frames())
          throw py::index_error("frame " + std::to_string(f) + " out of range [0, " + std::to_string(b.num_frames()) + ")");
        py::array a = bvh_positions(b, std::size_t(f), std::size_t(f) + 1, scale);
        return py::array(a[py::int_(0)]);
      }, "frame"_a = py::none(), "scale"_a = 1.0,
           "World position of every joint: joints x 3 at one frame, or frames x joints x 3 (frame=None), file units x scale "
           "(inspect_motion's numbers).");
  m.def("load_bvh", [](const std::string& path) { return lego::io::load_bvh(path); }, "path"_a,
        "Reads a BVH file (lego.ParseError names the line and column of any problem).");

  py::class_<lego::retarget::SkeletonMap>(m, "SkeletonMap", "Which BVH joints play which part (default: the CMU skeleton).")
      .def(py::init<>())
      .def_readwrite("base", &lego::retarget::SkeletonMap::base)
      .def_readwrite("neck", &lego::retarget::SkeletonMap::neck)
      .def_readwrite("left_hip", &lego::retarget::SkeletonMap::left_hip)
      .def_readwrite("right_hip", &lego::retarget::SkeletonMap::right_hip)
      .def_readwrite("joi", &lego::retarget::SkeletonMap::joi, "l_shoulder, l_elbow, l_wrist, r_shoulder, r_elbow, r_wrist");

  py::class_<HumanMotion>(m, "HumanMotion",
                          "A prepared human motion: per frame the neck and the 6 joints of interest, metres, robot axes (x forward, "
                          "y left, z up), pelvis frame.")
      .def(py::init([](const CArray& joi, const CArray& neck, double frame_time) {
             require_dims(joi, 3, "HumanMotion: joi");
             require_dims(neck, 2, "HumanMotion: neck");
             const py::ssize_t F = joi.shape(0);
             if (joi.shape(1) != lego::retarget::num_joi || joi.shape(2) != 3 || neck.shape(0) != F || neck.shape(1) != 3 || F < 1)
               throw lego::InvalidArgument("HumanMotion: joi must be frames x 6 x 3 and neck frames x 3, frames >= 1");
             if (!(frame_time > 0) || !std::isfinite(frame_time)) throw lego::InvalidArgument("HumanMotion: frame_time must be > 0");
             HumanMotion h;
             h.joi = Eigen::Map<const lego::Matrix3X<double>>(joi.data(), 3, lego::retarget::num_joi * F);
             h.neck = Eigen::Map<const lego::Matrix3X<double>>(neck.data(), 3, F);
             if (!h.joi.allFinite() || !h.neck.allFinite()) throw lego::InvalidArgument("HumanMotion: positions must be finite");
             h.frame_time = frame_time;
             h.source_frames = int(F);
             return h;
           }),
           "joi"_a, "neck"_a, "frame_time"_a, "A motion from arrays: joi frames x 6 x 3 (joi_names order), neck frames x 3 (copied).")
      .def_property_readonly("num_frames", &HumanMotion::num_frames)
      .def_property_readonly("joi", [](py::object self) {
        const auto& h = self.cast<const HumanMotion&>();
        return points_view(h.joi, h.num_frames(), true, self);
      }, "frames x 6 x 3: the joints of interest (joi_names order), a view")
      .def_property_readonly("neck", [](py::object self) {
        const auto& h = self.cast<const HumanMotion&>();
        return points_view(h.neck, h.num_frames(), false, self);
      }, "frames x 3, a view")
      .def_readonly("frame_time", &HumanMotion::frame_time, "seconds between frames")
      .def_property_readonly("fps", [](const HumanMotion& h) { return 1 / h.frame_time; })
      .def_readonly("tpose_dropped", &HumanMotion::tpose_dropped, "whether a T-pose first frame was dropped")
      .def_readonly("source_frames", &HumanMotion::source_frames, "frames in the file")
      .def_readonly("facing", &HumanMotion::facing, "BVH axes to robot axes (rows: forward, left, up)")
      .def_readonly("max_pelvis_tilt", &HumanMotion::max_pelvis_tilt, "rad")
      .def("__repr__", [](const HumanMotion& h) {
        return "<lego.HumanMotion: " + std::to_string(h.num_frames()) + " frames at " + lego::format_number(1 / h.frame_time) + " fps>";
      });
  m.def("load_human_motion", [](const std::string& path, double fps, const lego::retarget::SkeletonMap& skeleton, double scale,
                                bool drop_tpose) {
    lego::retarget::HumanOptions o;
    o.fps = fps;
    o.skeleton = skeleton;
    o.scale = scale;
    o.drop_tpose = drop_tpose;
    return lego::retarget::load_human_motion(path, o);
  }, "path"_a, "fps"_a = 0.0, "skeleton"_a = lego::retarget::SkeletonMap{}, "scale"_a = 0.056444, "drop_tpose"_a = true,
        "The human motion of a BVH file with a known skeleton and unit (default: CMU; fps 0 keeps the file's frames).");
  m.def("load_motion", [](const std::string& spec, double fps, const py::object& data_dir) {
    return retarget_motion_for(spec, fps, data_dir_or_default(data_dir));
  }, "spec"_a, "fps"_a = 0.0, "data_dir"_a = py::none(),
        "The motion retarget_motion reads for --motion spec: an embedded motion (wave, dance, swim) or a BVH with the CMU "
        "defaults, at the file's frame rate unless fps > 0.");

  using UserMotion = lego::pipeline::UserMotion;
  py::class_<UserMotion>(m, "UserMotion", "A user's motion as design_robot reads it, with how it was read.")
      .def_readonly("name", &UserMotion::name)
      .def_readonly("source", &UserMotion::source, "the path read")
      .def_readonly("skeleton", &UserMotion::skeleton, "the naming family, 'map FILE', or 'embedded'")
      .def_readonly("units", &UserMotion::units)
      .def_readonly("metres_per_unit", &UserMotion::metres_per_unit)
      .def_readonly("file_fps", &UserMotion::file_fps)
      .def_readonly("resampled", &UserMotion::resampled)
      .def_readonly("motion", &UserMotion::motion)
      .def("__repr__", [](const UserMotion& u) {
        return "<lego.UserMotion '" + u.name + "': " + std::to_string(u.motion.num_frames()) + " frames, skeleton " + u.skeleton +
               ", units " + u.units + ">";
      });
  m.def("load_user_motion", [](const std::string& spec, const std::string& skeleton, const std::string& units, double fps,
                               const py::object& data_dir) {
    lego::pipeline::UserMotionOptions o;
    o.skeleton = skeleton;
    o.units = units;
    o.fps = fps;
    return lego::pipeline::load_user_motion(spec, o, data_dir_or_default(data_dir) + "/motions");
  }, "spec"_a, "skeleton"_a = "auto", "units"_a = "auto", "fps"_a = 15.0, "data_dir"_a = py::none(),
        "A BVH of any naming family and unit (detected, or given), an embedded motion or a motion CSV, resampled to fps "
        "(design_robot's --motion).");
}

}  // namespace lego_python
