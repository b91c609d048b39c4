# cograsp_test_support: small fixtures shared by the tests (paths to shipped config,
# temporary files).
add_library(cograsp_test_support support.cc)
target_include_directories(cograsp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(cograsp_test_support PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
cograsp_warnings(cograsp_test_support)
