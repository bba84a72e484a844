// Compiled instances (pipeline/protocol.hpp) in double, once for the programs of this project's build:
// the objective, the experiments and design studies. LEGO_COMPILED_INSTANCES is defined here too, so
// that this file takes the other groups' from their own files (an explicit instantiation may follow
// its extern declaration).
#define LEGO_COMPILED_INSTANCES
#include "lego/pipeline/design_study.hpp"
#include "lego/pipeline/experiments.hpp"
#include "lego/pipeline/objective.hpp"

namespace lego {
LEGO_OBJECTIVE_INSTANCES()
LEGO_EXPERIMENTS_INSTANCES()
LEGO_DESIGN_STUDY_INSTANCES()
}  // namespace lego
