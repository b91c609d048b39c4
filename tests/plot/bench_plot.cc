// Speed of the figure writers: a 500 x 500 heatmap (the paper's largest N) as
// PNG, SVG and PDF, a 50 x 50 one and a grouped bar chart as PNG.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

std::string BenchPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cograsp_bench_" + name)).string();
}

void BM_Heatmap(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  static const char* const kExtensions[] = {".png", ".svg", ".pdf"};
  const char* extension = kExtensions[state.range(1)];
  state.SetLabel(extension + 1);
  HeatmapSpec spec;
  spec.Resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const CellStatus status = (i * 7 + j * 3) % 10 == 0 ? CellStatus::kCollision
                                : (i + j) % 6 == 0       ? CellStatus::kNotForceClosure
                                                         : CellStatus::kOk;
      spec.cell(i, j) = {status, std::sin(0.05 * i) * std::cos(0.03 * j)};
    }
  }
  spec.markers.push_back({n / 3, n / 2, MarkerShape::kRing, Rgb{230, 30, 30}, "GO optimum"});
  const std::string path = BenchPath(std::string("heatmap") + extension);
  for (auto _ : state) benchmark::DoNotOptimize(WriteQualityHeatmap(path, spec));
}
BENCHMARK(BM_Heatmap)
    ->Args({50, 0})
    ->Args({500, 0})
    ->Args({500, 1})
    ->Args({500, 2})
    ->Unit(benchmark::kMillisecond);

void BM_BarChart(benchmark::State& state) {
  BarChartSpec spec;
  spec.title = "Change from GO";
  spec.y_label = "%";
  spec.groups = {"T1", "T2", "T3", "T4", "T5", "T6"};
  for (const char* name : {"DI", "DA", "DE"}) {
    spec.series.push_back({name, {-50, -30, -20, -10, 5, -40}, {3, 4, 2, 5, 1, 6}, std::nullopt});
  }
  const std::string path = BenchPath("bars.png");
  for (auto _ : state) benchmark::DoNotOptimize(WriteBarChart(path, spec));
}
BENCHMARK(BM_BarChart)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cograsp

BENCHMARK_MAIN();
