// The pipeline's costliest templates in double (pipeline/protocol.hpp: compiled instances), compiled
// once for the programs of this project's build that define LEGO_COMPILED_INSTANCES instead of in each.
#include "lego/pipeline/design_study.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/pipeline/protocol.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego {
LEGO_TRAINING_INSTANCES()
LEGO_RETARGET_INSTANCES()
LEGO_OBJECTIVE_INSTANCES()
LEGO_EXPERIMENTS_INSTANCES()
LEGO_DESIGN_STUDY_INSTANCES()
}  // namespace lego
