// Time of the recognition core per frame on rendered views, at three
// resolutions. Not a test: run it by hand (see README), quote the medians.
#include <benchmark/benchmark.h>

#include <map>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "rendered.hpp"

using namespace turbinenav;

namespace {

const std::vector<cv::Mat>& frames(int width, int height) {
  static std::map<int, std::vector<cv::Mat>> cache;
  auto& v = cache[width];
  if (v.empty()) {
    std::mt19937_64 rng(99);
    const Intrinsics k = Intrinsics::from_hfov(width, height, 60.0);
    for (int i = 0; i < 16; ++i)
      v.push_back(test::render(random_view(rng, k)).grey);
  }
  return v;
}

void BM_DetectFromScratch(benchmark::State& state) {
  const auto& grey = frames(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Detector detector;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detector.detect(grey[i++ % grey.size()], 0.0).found);
  }
  state.SetLabel(std::to_string(state.range(0)) + "x" + std::to_string(state.range(1)));
}

}  // namespace

BENCHMARK(BM_DetectFromScratch)
    ->Args({480, 270})
    ->Args({960, 540})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
