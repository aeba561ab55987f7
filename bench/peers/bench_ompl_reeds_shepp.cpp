// OMPL's ReedsSheppStateSpace::distance on the same pose pairs as BM_ReedsShepp_Distance_Mhs,
// in the same benchmark run (built only when find_package(ompl) finds OMPL).
#include <benchmark/benchmark.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <random>

namespace {

void BM_ReedsShepp_Distance_Ompl(benchmark::State& state) {
  auto space = std::make_shared<ompl::base::ReedsSheppStateSpace>(3.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-20, 20), th(-M_PI, M_PI);
  std::vector<ompl::base::ScopedState<ompl::base::SE2StateSpace>> a, b;
  for (int i = 0; i < 1024; ++i) {
    a.emplace_back(space), b.emplace_back(space);
    a.back()->setXY(xy(rng), xy(rng)), a.back()->setYaw(th(rng));
    b.back()->setXY(xy(rng), xy(rng)), b.back()->setYaw(th(rng));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(space->distance(a[k].get(), b[k].get()));
  }
  state.counters["evals/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReedsShepp_Distance_Ompl);

} // namespace
