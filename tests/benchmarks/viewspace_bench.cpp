// CPU reference evaluation throughput: characters per second for a 32-joint skeleton, 16 key
// views, r = 3 (camera -> stencil -> blend -> hierarchy -> palette), on one thread and on all
// threads. Each iteration evaluates one character with its own camera.
//   build/tests/benchmarks/vantage_viewspace_bench [--benchmark_min_time=2]
#include <random>
#include <thread>

#include <benchmark/benchmark.h>
#include <glm/gtc/quaternion.hpp>

#include "viewspace/evaluator.h"

namespace vantage {
namespace {

constexpr std::uint32_t kJoints = 32;
constexpr std::uint32_t kKeys = 16;
constexpr std::uint32_t kCameras = 4096;

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> n;
  return glm::normalize(glm::vec3{n(rng), n(rng), n(rng)} + glm::vec3(1e-6f));
}

// A humanoid-sized tree: a spine chain with limbs branching off, one palette entry per joint.
Character makeCharacter() {
  Character c;
  for (std::uint32_t j = 0; j < kJoints; ++j) {
    Node n;
    n.name = "j" + std::to_string(j);
    n.parent = j == 0 ? kNoIndex : (j < 8 ? j - 1 : 1 + (j % 7));
    n.rest.translation = glm::vec3(0.0f, 0.1f, 0.0f);
    c.nodes.push_back(n);
    c.palette.push_back({j, glm::mat4(1.0f)});
  }
  return c;
}

struct Fixture {
  Character character = makeCharacter();
  ViewSpace viewSpace;
  std::vector<ViewCamera> cameras;

  Fixture() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> angle(-1.0f, 1.0f), dist(2.0f, 5.0f);
    ViewSpaceDesc desc;
    desc.jointCount = kJoints;
    ViewSampleDesc sample;
    for (std::uint32_t k = 0; k < kKeys; ++k) {
      Pose p = restPose(character);
      for (Transform& t : p.locals) {  // two statements: the draws' order may not depend on the compiler
        const float a = angle(rng);
        t.rotation = glm::angleAxis(a, randomUnit(rng));
      }
      desc.poses.push_back(p);
      KeyViewDesc v;
      v.id = "k" + std::to_string(k);
      v.direction = randomUnit(rng);
      v.stations = {{2.0f, k, 0.0f}, {5.0f, (k + 1) % kKeys, 0.0f}};
      sample.views.push_back(v);
    }
    desc.samples = {sample};
    viewSpace = std::move(buildViewSpace(std::move(desc))).value();
    for (std::uint32_t i = 0; i < kCameras; ++i)
      cameras.push_back({glm::vec3(0.0f), randomUnit(rng), dist(rng), 0.0f});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void evaluateCharacters(benchmark::State& state, WeightingMode mode) {
  const Fixture& f = fixture();
  Evaluation eval;
  prepareEvaluation(f.character, eval);
  const StencilOptions options{3, mode};
  std::uint32_t i = static_cast<std::uint32_t>(state.thread_index()) * 977u;
  for (auto _ : state) {
    evaluate(f.character, f.viewSpace, f.cameras[i++ % kCameras], options, eval);
    benchmark::DoNotOptimize(eval.palette.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["characters_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_EvaluateContinuous(benchmark::State& s) { evaluateCharacters(s, WeightingMode::kContinuous); }
void BM_EvaluateBarycentric(benchmark::State& s) { evaluateCharacters(s, WeightingMode::kBarycentric); }

const int kAllThreads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
BENCHMARK(BM_EvaluateContinuous)->Threads(1)->Threads(kAllThreads)->UseRealTime();
BENCHMARK(BM_EvaluateBarycentric)->Threads(1)->Threads(kAllThreads)->UseRealTime();

}  // namespace
}  // namespace vantage

BENCHMARK_MAIN();
