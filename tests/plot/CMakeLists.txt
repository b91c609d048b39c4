cograsp_gtest(test_plot SOURCES test_plot.cc LIBS cograsp_plot PkgConfig::CAIRO)
cograsp_benchmark(bench_plot SOURCES bench_plot.cc LIBS cograsp_plot)
