// libFuzzer target: the BVH reader on arbitrary bytes, then forward kinematics of whatever it accepted.
// Only lego::Error may escape the reader; anything else (a crash, a sanitizer report, another
// exception) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lego/io/bvh.hpp"
#include "lego/io/bvh_fk.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto motion =
        lego::io::parse_bvh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
    // An accepted file must be consistent and give finite positions (values are finite by contract).
    if (std::size_t(motion.values.cols()) != motion.num_channels) std::abort();
    lego::io::BvhPose pose(motion);
    for (std::size_t k = 0; k < motion.num_frames() && k < 4; ++k) {
      lego::io::bvh_fk(motion, k, pose);
      if (!pose.positions.allFinite()) {
        // Finite inputs can still overflow to inf (offsets near DBL_MAX); only NaN from finite
        // channel values would be a bug, and a sum of finite rotations of finite vectors is not NaN
        // unless it overflowed first.
        bool huge = false;
        for (const auto& j : motion.joints) huge |= !(j.offset.cwiseAbs().maxCoeff() < 1e300);
        for (Eigen::Index i = 0; i < motion.values.size(); ++i)
          huge |= !(std::abs(motion.values.data()[i]) < 1e300);
        if (!huge) std::abort();
      }
    }
  } catch (const lego::Error&) {
  }
  return 0;
}
