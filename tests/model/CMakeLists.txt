# Tests of cograsp_model: one gtest file per unit.
set(model_libs cograsp_model cograsp_test_support)
cograsp_gtest(test_model_mesh SOURCES test_mesh.cc LIBS ${model_libs})
cograsp_gtest(test_model_pose SOURCES test_pose.cc LIBS ${model_libs} yaml-cpp)
cograsp_gtest(test_model_object SOURCES test_object.cc LIBS ${model_libs})
cograsp_gtest(test_model_hand SOURCES test_hand.cc LIBS ${model_libs})
cograsp_gtest(test_model_collision SOURCES test_collision.cc LIBS ${model_libs})
cograsp_gtest(test_model_grasp SOURCES test_grasp.cc LIBS ${model_libs} cograsp_quality)
cograsp_benchmark(bench_model SOURCES bench_model.cc LIBS ${model_libs})
