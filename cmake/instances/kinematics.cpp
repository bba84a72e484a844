// Compiled instances (pipeline/protocol.hpp) in double, once for the programs of this project's build:
// models, their data and fk, the robot readers. LEGO_COMPILED_INSTANCES is defined here too, so that
// this file takes the other groups' from their own files (an explicit instantiation may follow its
// extern declaration).
#define LEGO_COMPILED_INSTANCES
#include "lego/io/bvh.hpp"
#include "lego/io/mjcf.hpp"
#include "lego/io/robot.hpp"
#include "lego/io/urdf.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/model.hpp"

namespace lego {
LEGO_MODEL_INSTANCES()
LEGO_DATA_INSTANCES()
LEGO_FK_INSTANCES()
LEGO_ROBOT_BUILDER_INSTANCES()
LEGO_MJCF_INSTANCES()
LEGO_URDF_INSTANCES()
LEGO_BVH_INSTANCES()
}  // namespace lego
