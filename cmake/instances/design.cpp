// Compiled instances (pipeline/protocol.hpp) in double, once for the programs of this project's build:
// decoding, curation, collision models, human motions and retargeting. LEGO_COMPILED_INSTANCES is
// defined here too, so that this file takes the other groups' from their own files (an explicit
// instantiation may follow its extern declaration).
#define LEGO_COMPILED_INSTANCES
#include "lego/design/decode.hpp"
#include "lego/design/detail/curated_robot.hpp"
#include "lego/geometry/self_collision.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego {
LEGO_DECODE_INSTANCES()
LEGO_CURATED_ROBOT_INSTANCES()
LEGO_SELF_COLLISION_INSTANCES()
LEGO_HUMAN_INSTANCES()
LEGO_RETARGET_INSTANCES()
}  // namespace lego
