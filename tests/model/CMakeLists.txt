# Tests of cograsp_model: one gtest file per unit.
set(model_libs cograsp_model cograsp_test_support)
cograsp_gtest(test_model_grasp SOURCES test_grasp.cc LIBS ${model_libs} cograsp_quality)
cograsp_benchmark(bench_model SOURCES bench_model.cc LIBS ${model_libs})
