// mujoco_load FILE.xml [QPOS.csv MARGIN_M CLEARANCE.csv]: loads an MJCF with MuJoCo (the referee) and
// prints "njnt=N nbody=N nsite=N"; exit 0 when MuJoCo compiles it, 1 with its message otherwise. Built
// only when MuJoCo is found.
// With QPOS.csv (a header "frame,<joint>,..." naming the file's joints in its order, then one row of
// qpos per frame) and CLEARANCE.csv (retarget_motion's collisions.csv: "frame,min_clearance_mm"),
// every frame is replayed (mj_forward, every geom's margin MARGIN_M) and judged: a frame MuJoCo finds
// penetrating (a contact distance < 0) must be one lego reports (clearance < 0) and conversely, and
// where either sees a pair within the margin the two smallest distances must agree to 1e-6 m. Prints
// "frames=N penetrating=N compared=N worst_m=X"; exit 1 on the first disagreement, naming the frame.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

int replay(mjModel* m, const char* qpos_path, double margin, const char* clearance_path) {
  std::ifstream in(qpos_path), lego_in(clearance_path);
  std::string line, lego_line;
  if (!in || !std::getline(in, line) || !lego_in || !std::getline(lego_in, lego_line)) {
    std::fprintf(stderr, "mujoco_load: cannot read %s or %s\n", qpos_path, clearance_path);
    return 1;
  }
  const std::vector<std::string> header = split(line);
  if (int(header.size()) != m->njnt + 1 || header[0] != "frame") {
    std::fprintf(stderr, "mujoco_load: %s: expected frame and %d joint columns\n", qpos_path, m->njnt);
    return 1;
  }
  for (int j = 0; j < m->njnt; ++j)
    if (header[std::size_t(j + 1)] != mj_id2name(m, mjOBJ_JOINT, j)) {
      std::fprintf(stderr, "mujoco_load: %s: column %d is %s, the file's joint %d is %s\n", qpos_path, j + 1,
                   header[std::size_t(j + 1)].c_str(), j, mj_id2name(m, mjOBJ_JOINT, j));
      return 1;
    }
  for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = margin;
  mjData* d = mj_makeData(m);
  int frames = 0, penetrating = 0, compared = 0, status = 0;
  double worst = 0;
  while (status == 0 && std::getline(in, line)) {
    const std::vector<std::string> cells = split(line), lego = std::getline(lego_in, lego_line) ? split(lego_line) : std::vector<std::string>{};
    if (int(cells.size()) != m->njnt + 1 || lego.size() != 2 || lego[0] != cells[0]) {
      std::fprintf(stderr, "mujoco_load: frame %d: rows of %s and %s do not match\n", frames, qpos_path, clearance_path);
      status = 1;
      break;
    }
    for (int j = 0; j < m->njnt; ++j) d->qpos[m->jnt_qposadr[j]] = std::strtod(cells[std::size_t(j + 1)].c_str(), nullptr);
    mj_forward(m, d);
    double closest = INFINITY;
    for (int c = 0; c < d->ncon; ++c) closest = std::fmin(closest, d->contact[c].dist);
    const double mine = std::strtod(lego[1].c_str(), nullptr) / 1000;  // "inf" without pairs
    if ((mine < 0) != (closest < 0)) {
      std::fprintf(stderr, "mujoco_load: frame %s: lego's clearance %.17g m, MuJoCo's %.17g m: one penetrates, the other not\n",
                   cells[0].c_str(), mine, closest);
      status = 1;
    }
    if (d->ncon > 0 || mine < margin - 1e-6) {
      const double gap = std::fabs(mine - closest);
      worst = std::fmax(worst, gap);
      ++compared;
      if (!(gap <= 1e-6)) {
        std::fprintf(stderr, "mujoco_load: frame %s: lego's clearance %.17g m, MuJoCo's %.17g m\n", cells[0].c_str(), mine, closest);
        status = 1;
      }
    }
    penetrating += closest < 0;
    ++frames;
  }
  mj_deleteData(d);
  std::printf("frames=%d penetrating=%d compared=%d worst_m=%.3g\n", frames, penetrating, compared, worst);
  return status;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5) {
    std::fprintf(stderr, "usage: mujoco_load FILE.xml [QPOS.csv MARGIN_M CLEARANCE.csv]\n");
    return 2;
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, error, sizeof error);
  if (!m) {
    std::fprintf(stderr, "mujoco_load: %s: %s\n", argv[1], error);
    return 1;
  }
  int status = 0;
  if (argc == 5)
    status = replay(m, argv[2], std::strtod(argv[3], nullptr), argv[4]);
  else
    std::printf("njnt=%d nbody=%d nsite=%d\n", m->njnt, m->nbody, m->nsite);
  mj_deleteModel(m);
  return status;
}
