// Compiled instances (pipeline/protocol.hpp) in double, once for the programs of this project's build:
// the autoencoders' training. LEGO_COMPILED_INSTANCES is defined here too, so that this file takes the
// other groups' from their own files (an explicit instantiation may follow its extern declaration).
#define LEGO_COMPILED_INSTANCES
#include "lego/pipeline/protocol.hpp"

namespace lego {
LEGO_TRAINING_INSTANCES()
}  // namespace lego
