#include "cograsp/quality/task.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

// Vertex set as a set of rounded tuples, for order-free comparison.
std::set<std::vector<long>> VertexSet(const WrenchMatrix& v) {
  std::set<std::vector<long>> set;
  for (Eigen::Index k = 0; k < v.cols(); ++k) {
    std::vector<long> key;
    for (int i = 0; i < 6; ++i) key.push_back(std::lround(v(i, k) * 1e6));
    set.insert(key);
  }
  return set;
}

// The vertices of DESIGN §4.4 written out: background +-0.2 e_i and e_fy + signs on axes.
WrenchMatrix ExpectedVertices(const std::vector<int>& axes) {
  std::vector<Eigen::Matrix<double, 6, 1>> list;
  for (int i = 0; i < 6; ++i) {
    for (double s : {0.2, -0.2}) {
      Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
      v(i) = s;
      list.push_back(v);
    }
  }
  for (double s0 : {1.0, -1.0}) {
    for (double s1 : {1.0, -1.0}) {
      if (axes.size() == 1 && s1 < 0) continue;
      Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
      v(1) = 1.0;
      v(axes[0]) += s0;
      if (axes.size() == 2) v(axes[1]) += s1;
      list.push_back(v);
    }
  }
  WrenchMatrix m(6, static_cast<Eigen::Index>(list.size()));
  for (std::size_t k = 0; k < list.size(); ++k) m.col(k) = list[k];
  return m;
}

TEST(TaskLibrary, ShippedFileHoldsTheSixStandardTasks) {
  const TaskLibrary library = LoadTaskLibrary(std::string(COGRASP_SOURCE_DIR) +
                                              "/config/tasks.yaml");
  ASSERT_EQ(library.size(), 6u);
  const std::vector<std::vector<int>> axes = {{3}, {4}, {5}, {3, 4}, {3, 5}, {4, 5}};
  for (int t = 0; t < 6; ++t) {
    const Task& task = library[t];
    EXPECT_EQ(task.name, "T" + std::to_string(t + 1));
    const WrenchMatrix expected = ExpectedVertices(axes[t]);
    EXPECT_EQ(task.vertices.cols(), expected.cols()) << task.name;
    EXPECT_EQ(VertexSet(task.vertices), VertexSet(expected)) << task.name;
  }
  EXPECT_EQ(FindTask(library, "T5").name, "T5");
  EXPECT_THROW(FindTask(library, "T7"), std::out_of_range);
}

TEST(MakeStandardTask, MatchesDefinition) {
  StandardTaskSpec spec;
  spec.torque_axes = {3, 5};
  spec.torque = 0.5;
  spec.background = 0.1;
  const Task task = MakeStandardTask("x", spec);
  ASSERT_EQ(task.vertices.cols(), 16);
  std::set<std::vector<long>> expected;
  for (int i = 0; i < 6; ++i) {
    for (long s : {100000L, -100000L}) {
      std::vector<long> v(6, 0);
      v[i] = s;
      expected.insert(v);
    }
  }
  for (long a : {500000L, -500000L}) {
    for (long b : {500000L, -500000L}) expected.insert({0, 1000000, 0, a, 0, b});
  }
  EXPECT_EQ(VertexSet(task.vertices), expected);
}

TEST(MakeCustomTask, AddsBackground) {
  WrenchMatrix w(6, 1);
  w << 0, 1, 0, 0, 0, 0.5;
  const Task task = MakeCustomTask("lift", w, 0.3);
  ASSERT_EQ(task.vertices.cols(), 13);
  EXPECT_EQ(task.vertices.col(12), w.col(0));
  EXPECT_DOUBLE_EQ(task.vertices.leftCols(12).cwiseAbs().colwise().sum().minCoeff(), 0.3);
}

class TaskFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    return scratch_.Write("tasks_" + std::to_string(counter_++) + ".yaml", text);
  }
  // The error message of loading @p text.
  std::string ErrorOf(const std::string& text, std::string* path_out = nullptr) {
    const std::string path = Write(text);
    if (path_out) *path_out = path;
    try {
      LoadTaskLibrary(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  int counter_ = 0;
  test::ScratchDir scratch_{"cograsp_tasks"};  // unique per process: ctest runs tests in parallel
};

TEST_F(TaskFileTest, CustomTaskWithExplicitVertices) {
  const std::string path = Write(
      "tasks:\n  - name: lift\n    background: 0.25\n    vertices:\n"
      "      - [0, 1, 0, 0, 0, 0.5]\n      - [0, 1.5, 0, 0, 0, 0]\n");
  const TaskLibrary library = LoadTaskLibrary(path);
  ASSERT_EQ(library.size(), 1u);
  ASSERT_EQ(library[0].vertices.cols(), 14);
  EXPECT_DOUBLE_EQ(library[0].vertices(5, 12), 0.5);
  EXPECT_DOUBLE_EQ(library[0].vertices(1, 13), 1.5);
  EXPECT_DOUBLE_EQ(library[0].vertices(0, 0), 0.25);
}

TEST_F(TaskFileTest, ErrorsNameFileAndField) {
  std::string path;
  std::string error = ErrorOf("tasks:\n  - name: T1\n    force: [0, 1, 0]\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks[0].force:", 0), 0u) << error;
  error = ErrorOf(
      "tasks:\n  - name: T1\n    force: [0,1,0,0,0,0]\n    torque_axes: [tau_w]\n"
      "    torque: 1\n    background: 0.2\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks[0].torque_axes[0]:", 0), 0u) << error;
  error = ErrorOf(
      "tasks:\n  - name: T1\n    force: [0,1,0,0,0,0]\n    torque_axes: [tau_x]\n"
      "    torque: 1\n    background: -0.2\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks[0].background:", 0), 0u) << error;
  error = ErrorOf(
      "tasks:\n  - name: T1\n    force: [0,1,0,0,0,0]\n    torque_axes: [tau_x]\n"
      "    background: 0.2\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks[0].torque:", 0), 0u) << error;
  error = ErrorOf("tasks:\n  - name: a\n    background: 0.2\n    vertices:\n      - [0, x, 0, 0, 0, 0]\n",
                  &path);
  EXPECT_EQ(error.rfind(path + ": tasks[0].vertices[0][1]:", 0), 0u) << error;
  error = ErrorOf("tasks:\n  - background: 0.2\n    vertices: []\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks[0].name:", 0), 0u) << error;
  error = ErrorOf("tasks:\n  - {name: a, background: 0.2, vertices: []}\n"
                  "  - {name: a, background: 0.2, vertices: []}\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks[1].name: duplicate", 0), 0u) << error;
  error = ErrorOf("other: 1\n", &path);
  EXPECT_EQ(error.rfind(path + ": tasks:", 0), 0u) << error;
  error = ErrorOf("tasks: [\n", &path);
  EXPECT_EQ(error.rfind(path + ": yaml:", 0), 0u) << error;
  EXPECT_THROW(LoadTaskLibrary("/nonexistent/tasks.yaml"), std::runtime_error);
}

TEST(DefaultTaskLibraryPath, EnvironmentOverridesRepositoryFile) {
  ::unsetenv("COGRASP_TASKS");
  EXPECT_TRUE(std::filesystem::equivalent(DefaultTaskLibraryPath(),
                                          std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml"));
  ::setenv("COGRASP_TASKS", "/tmp/other.yaml", 1);
  EXPECT_EQ(DefaultTaskLibraryPath(), "/tmp/other.yaml");
  ::unsetenv("COGRASP_TASKS");
}

}  // namespace
}  // namespace cograsp
