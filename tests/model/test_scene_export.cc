#include <gtest/gtest.h>
TEST(Placeholder, test_scene_export) {}
