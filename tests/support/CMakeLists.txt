# cograsp_test_support: small fixtures shared by the tests (paths to shipped config,
# temporary files, child processes with captured output and time-outs).
add_library(cograsp_test_support support.cc process.cc)
target_include_directories(cograsp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(cograsp_test_support PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
cograsp_warnings(cograsp_test_support)

cograsp_gtest(test_process SOURCES test_process.cc LIBS cograsp_test_support)
