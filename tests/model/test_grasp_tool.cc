// Runs the cograsp-grasp executable and checks its JSON against the library.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cograsp/model/grasp.h"
#include "cograsp/model/pose.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

struct ToolRun {
  int exit_code = -1;
  std::string out;
};

// Runs the tool with @p args (stderr to a file), returning exit code and stdout.
ToolRun RunTool(const std::string& args, std::string* err = nullptr) {
  test::ScratchDir dir;
  const std::string err_file = dir.path() + "/err.txt";
  const std::string command = std::string(COGRASP_GRASP_TOOL) + " " + args + " 2>" + err_file;
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (err) {
    FILE* f = fopen(err_file.c_str(), "r");
    err->clear();
    while (f && (n = fread(buffer.data(), 1, buffer.size(), f)) > 0) err->append(buffer.data(), n);
    if (f) fclose(f);
  }
  return run;
}

const std::string kBox = test::ConfigPath("objects/box.yaml");
const std::string kBarrett = test::ConfigPath("hands/barrett_bh8_280.yaml");

TEST(GraspTool, PrintsTheLibrarysGrasp) {
  const ToolRun run = RunTool("--object " + kBox + " --hand " + kBarrett +
                          " --pose '0.05 0 0.15 0 1 0 0' --task T3");
  ASSERT_EQ(run.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(run.out);
  const Object box = LoadObject(kBox);
  const Hand hand = LoadHand(kBarrett);
  const GraspResult r = AutoGrasp(hand, box, ParsePoseString("0.05 0 0.15 0 1 0 0"));
  EXPECT_EQ(json["status"], "ok");
  ASSERT_EQ(json["contacts"].size(), r.contacts.size());
  for (size_t i = 0; i < r.contacts.size(); ++i) {
    EXPECT_EQ(json["contacts"][i]["link"], r.contacts[i].link);
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(json["contacts"][i]["position"][k].get<double>(), r.contacts[i].contact.position[k]);
      EXPECT_DOUBLE_EQ(json["contacts"][i]["normal"][k].get<double>() + 0.0, r.contacts[i].contact.normal[k] + 0.0);
    }
  }
  for (size_t j = 0; j < hand.joints().size(); ++j) {
    EXPECT_DOUBLE_EQ(json["joints"][hand.joints()[j].name].get<double>(), r.state.joints[j]);
  }
  EXPECT_EQ(json["palm_pose"]["position"], nlohmann::json({0.05, 0.0, 0.15}));
  EXPECT_EQ(json["palm_pose"]["orientation"], nlohmann::json({0.0, 1.0, 0.0, 0.0}));
  EXPECT_TRUE(json["quality"]["force_closure"].get<bool>());
  EXPECT_GT(json["quality"]["epsilon"].get<double>(), 0.0);
  ASSERT_EQ(json["quality"]["tasks"].size(), 1u);
  EXPECT_GT(json["quality"]["tasks"]["T3"]["rho"].get<double>(), 0.0);
}

TEST(GraspTool, ApproachExportAndEveryTask) {
  test::ScratchDir dir;
  const std::string glb = dir.path() + "/scene.glb";
  const ToolRun run = RunTool("--object " + kBox + " --hand " + kBarrett +
                          " --pose '0 0 0.4 0 1 0 0' --approach --export " + glb);
  ASSERT_EQ(run.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["status"], "ok");
  EXPECT_LT(json["palm_pose"]["position"][2].get<double>(), 0.4);
  EXPECT_GE(json["quality"]["tasks"].size(), 6u);
  EXPECT_GT(std::filesystem::file_size(glb), 1000u);
}

TEST(GraspTool, StatusesWithoutContacts) {
  const ToolRun inside = RunTool("--object " + kBox + " --hand " + kBarrett + " --pose '0 0 0 1 0 0 0'");
  ASSERT_EQ(inside.exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(inside.out);
  EXPECT_EQ(json["status"], "start_in_collision");
  EXPECT_FALSE(json["quality"]["force_closure"].get<bool>());
  const ToolRun far = RunTool("--object " + kBox + " --hand " + kBarrett + " --pose '0 0 2 0 1 0 0'");
  EXPECT_EQ(nlohmann::json::parse(far.out)["status"], "no_contact");
}

TEST(GraspTool, BadArgumentsExitWithCode2AndOneLine) {
  const std::string good = "--object " + kBox + " --hand " + kBarrett;
  for (const std::string& args :
       {good + " --pose '0 0 0.15 0 1 0'", good + " --pose '0 0 x 0 1 0 0'",
        good + " --pose '0 0 0.15 0 0 0 0'", "--object " + kBox + " --pose '0 0 0.15 0 1 0 0'",
        good + " --pose '0 0 0.15 0 1 0 0' --task T99",
        good + " --pose '0 0 0.15 0 1 0 0' --preshape fist",
        "--object /nonexistent.yaml --hand " + kBarrett + " --pose '0 0 0.15 0 1 0 0'",
        "--object " + kBox + " --hand /nonexistent.yaml --pose '0 0 0.15 0 1 0 0'",
        good + " --pose '0 0 0.15 0 1 0 0' --bogus",
        good + " --pose '0 0 0.15 0 1 0 0' --log-level loud"}) {
    std::string err;
    const ToolRun run = RunTool(args, &err);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_TRUE(run.out.empty()) << args;
    ASSERT_FALSE(err.empty()) << args;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << args << ": " << err;
    EXPECT_EQ(err.rfind("cograsp-grasp: ", 0), 0u) << err;
  }
}

TEST(GraspTool, UnsafeObjectNameExitsWithCode2NamingFileAndField) {
  test::ScratchDir dir;
  const std::string object = dir.Write(
      "evil.yaml", "name: ../../escape\nmesh: " + test::ConfigPath("objects/box.obj") + "\n");
  std::string err;
  const ToolRun run =
      RunTool("--object " + object + " --hand " + kBarrett + " --pose '0 0 0.15 0 1 0 0'", &err);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(err.find(object + ": name: '../../escape' is not a valid id"), std::string::npos) << err;
}

TEST(GraspTool, MalformedMeshFilesExitWithCode2NamingTheFile) {
  // fuzz_mesh's two findings: assimp loops forever on the first and aborts on the second.
  test::ScratchDir dir;
  const std::string tet_lines = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n";
  const std::string ply =
      dir.Write("no_end_header.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                "property float z\nelement face 4\nproperty list uchar int vertex_indices\n" +
                    tet_lines + "3 1 2 3\n");
  const std::string off = dir.Write("few_faces.off", "OFF\n4 4 6\n" + tet_lines);
  for (const std::string& object : {ply, off}) {
    std::string err;
    const ToolRun run =
        RunTool("--object " + object + " --hand " + kBarrett + " --pose '0 0 0.15 0 1 0 0'", &err);
    EXPECT_EQ(run.exit_code, 2) << object;
    EXPECT_TRUE(run.out.empty()) << object;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
    EXPECT_NE(err.find(object + ": mesh: "), std::string::npos) << err;
  }
}

TEST(GraspTool, LogLevelDebugAddsLinesOnStderrOnly) {
  std::string err;
  const ToolRun run = RunTool("--object " + kBox + " --hand " + kBarrett +
                                  " --pose '0 0 0.15 0 1 0 0' --log-level debug",
                              &err);
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_TRUE(nlohmann::json::accept(run.out)) << run.out;
  EXPECT_EQ(err.rfind("cograsp-grasp: ", 0), 0u) << err;
  EXPECT_NE(err.find("contacts"), std::string::npos) << err;
}

}  // namespace
}  // namespace cograsp
