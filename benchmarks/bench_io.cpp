// bench_io: how fast lego reads the project's real files.
//  <id>            lego::io::load_robot on the robot's main file (MJCF includes read from disk too)
//  <id>_copy       lego on the MuJoCo-2.2.2-compatible copy (tests/mujoco_copy.hpp)
//  <id>_MuJoCo     mj_loadXML on that same copy (parse + compile), for the ratio a user would feel
//  bvh/<motion>    lego::io::parse_bvh on the motion's text held in memory
// Bytes processed = the XML/BVH bytes read per iteration (main file plus included files).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "lego/io/bvh.hpp"
#include "lego/io/load_robot.hpp"

#include "../tests/mujoco_copy.hpp"

#ifdef LEGO_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace {

namespace fs = std::filesystem;
const std::string data_dir = LEGO_SHARED_DATA_DIR;

// Size of an MJCF/URDF file plus every file it includes (once per include site, as read).
std::int64_t bytes_read(const std::string& path, const fs::path& main_dir) {
  std::int64_t n = std::int64_t(fs::file_size(path));
  const auto doc = lego::io::xml::load(path);
  std::vector<const lego::io::xml::Element*> stack{&doc.root()};
  while (!stack.empty()) {
    const auto* e = stack.back();
    stack.pop_back();
    if (e->name() == "include")
      n += bytes_read((main_dir / std::string(e->value_or("file", ""))).lexically_normal().string(), main_dir);
    for (const auto& c : lego::io::xml::children(*e)) stack.push_back(&c);
  }
  return n;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void register_all() {
  std::ifstream tsv(data_dir + "/ROBOTS.tsv");
  if (!tsv) {
    std::fprintf(stderr, "bench_io: no shared data at %s; nothing to measure\n", data_dir.c_str());
    return;
  }
  const std::string tmp = (fs::temp_directory_path() / "lego_bench_io").string();
  std::string line;
  while (std::getline(tsv, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const std::string id = line.substr(0, tab);
    std::string file = line.substr(tab + 1);
    while (!file.empty() && (file.back() == '\r' || file.back() == ' ')) file.pop_back();
    const std::string path = data_dir + "/robots/" + id + "/" + file;
    const std::int64_t bytes = bytes_read(path, fs::path(path).parent_path());
    benchmark::RegisterBenchmark(id.c_str(), [path, bytes](benchmark::State& state) {
      for (auto _ : state) {
        lego::io::Robot r = lego::io::load_robot(path);
        benchmark::DoNotOptimize(r.model.num_joints());
      }
      state.SetBytesProcessed(state.iterations() * bytes);
    })->Unit(benchmark::kMicrosecond);
    const std::string copy = lego_test::MujocoCopy::write(path, tmp + "/" + id + ".xml");
    const std::int64_t copy_bytes = std::int64_t(fs::file_size(copy));
    benchmark::RegisterBenchmark((id + "_copy").c_str(), [copy, copy_bytes](benchmark::State& state) {
      for (auto _ : state) {
        lego::io::Robot r = lego::io::load_robot(copy);
        benchmark::DoNotOptimize(r.model.num_joints());
      }
      state.SetBytesProcessed(state.iterations() * copy_bytes);
    })->Unit(benchmark::kMicrosecond);
#ifdef LEGO_HAVE_MUJOCO
    benchmark::RegisterBenchmark((id + "_MuJoCo").c_str(), [copy, copy_bytes](benchmark::State& state) {
      char error[1024];
      for (auto _ : state) {
        mjModel* m = mj_loadXML(copy.c_str(), nullptr, error, sizeof error);
        if (!m) {
          state.SkipWithError(error);
          break;
        }
        benchmark::DoNotOptimize(m->njnt);
        mj_deleteModel(m);
      }
      state.SetBytesProcessed(state.iterations() * copy_bytes);
    })->Unit(benchmark::kMicrosecond);
#endif
  }
  for (const char* motion : {"141_16", "18_15", "79_02"}) {
    const std::string path = data_dir + "/motions/" + motion + ".bvh";
    auto text = std::make_shared<const std::string>(slurp(path));
    benchmark::RegisterBenchmark((std::string("bvh/") + motion).c_str(), [text, path](benchmark::State& state) {
      for (auto _ : state) {
        auto m = lego::io::parse_bvh(*text, path);
        benchmark::DoNotOptimize(m.values.data());
      }
      state.SetBytesProcessed(state.iterations() * std::int64_t(text->size()));
    })->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
