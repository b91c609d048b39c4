# Tests of cograsp_logging: level names, the option/variable/default order, messages.
cograsp_gtest(test_logging SOURCES test_logging.cc LIBS cograsp_logging)
