// cograsp-plan as a user runs it: bad input gives one line naming the file and
// key and exit code 2; a good trial writes result.json and the CSVs.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int code = -1;
  std::string err;
};

ToolRun Plan(const std::string& args) {
  // One file per test process: ctest -j runs this file's tests side by side.
  const std::string err =
      (fs::temp_directory_path() / ("cograsp-plan-test-" + std::to_string(::getpid()) + ".err"))
          .string();
  const std::string cmd = std::string(COGRASP_PLAN) + " " + args + " >/dev/null 2>" + err;
  const int status = std::system(cmd.c_str());
  ToolRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path =
      (fs::temp_directory_path() / (std::to_string(::getpid()) + "-" + name)).string();
  std::ofstream(path) << text;
  return path;
}

TEST(PlanTool, BadInputIsOneLineAndExitTwo) {
  const std::string unknown_key = Write("plan-bad1.yaml", "trial:\n  id: x\n  colour: red\n");
  const std::string bad_metric = Write(
      "plan-bad2.yaml",
      "trial:\n  id: x\n  object: config/objects/box.yaml\n  metric: T42\n  method: DE\n"
      "  seed: 1\n  agents:\n    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}\n"
      "    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--trial " + unknown_key + " --out /tmp/x", "trial.colour: unknown key"},
      {"--trial " + bad_metric + " --out /tmp/x", "trial.metric: unknown task 'T42'"},
      {"--trial /nonexistent.yaml --out /tmp/x", "/nonexistent.yaml: file: cannot be read"},
      {"--out /tmp/x", "--trial"},
  };
  for (const auto& [args, expected] : cases) {
    const ToolRun r = Plan(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(PlanTool, WritesResultHypothesesAndMatrices) {
  const std::string trial = Write(
      "plan-good.yaml",
      "trial:\n  id: good\n  object: config/objects/box.yaml\n  metric: T3\n  method: DE\n"
      "  seed: 1\n  hypotheses: 6\n"
      "  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 6, rolls: 2}\n"
      "  agents:\n    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}\n"
      "    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}\n");
  const std::string out =
      (fs::temp_directory_path() / ("plan-good-out-" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  ASSERT_EQ(Plan("--trial " + trial + " --out " + out + " --export-matrices").code, 0);
  std::ifstream in(out + "/result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r["trial"], "good");
  EXPECT_LE(r["achieved_quality"].get<double>(), r["go_quality"].get<double>());
  for (const char* f : {"hypotheses/a1.csv", "hypotheses/a2.csv", "matrices/QT.csv",
                        "matrices/status_QT.csv", "matrices/Q_a1.csv", "matrices/Q_a2.csv",
                        "heatmap_QT.png", "scene.glb"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  // QT.csv: 6 rows of 6 values; the GO cell holds go_quality.
  std::ifstream qt(out + "/matrices/QT.csv");
  std::vector<std::vector<double>> m;
  for (std::string line; std::getline(qt, line);) {
    m.emplace_back();
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) m.back().push_back(std::stod(cell));
  }
  ASSERT_EQ(m.size(), 6u);
  ASSERT_EQ(m[0].size(), 6u);
  const int i = r["go"]["a1"], j = r["go"]["a2"];
  EXPECT_DOUBLE_EQ(m[i][j], r["go_quality"].get<double>());
  for (const auto& row : m) {
    for (double v : row) EXPECT_LE(v, r["go_quality"].get<double>());
  }
}

}  // namespace
