# Unit tests of the config reader, the search path and safe ids (common/config/).
cograsp_gtest(test_config_reader SOURCES test_config_reader.cc LIBS cograsp_config cograsp_test_support)
cograsp_gtest(test_safe_id SOURCES test_safe_id.cc LIBS cograsp_config)
