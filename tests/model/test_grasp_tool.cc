#include <gtest/gtest.h>
TEST(Placeholder, test_grasp_tool) {}
