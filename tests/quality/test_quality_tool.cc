// Runs the built cograsp-quality binary on good and bad inputs.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cograsp/quality/report.h"

namespace cograsp {
namespace {

using nlohmann::json;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string ReadAll(const std::string& path) {
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

// Runs the tool with @p args (shell words); @p stdin_text is fed on stdin.
RunResult RunTool(const std::string& args, const std::string& stdin_text = "") {
  static int counter = 0;
  // The pid keeps parallel test processes (ctest -j) from sharing files.
  const std::string base = ::testing::TempDir() + "/quality_tool_" + std::to_string(::getpid()) +
                           "_" + std::to_string(counter++);
  std::ofstream(base + ".in") << stdin_text;
  const std::string command = std::string(COGRASP_QUALITY_TOOL) + " " + args + " < " + base +
                              ".in > " + base + ".out 2> " + base + ".err";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadAll(base + ".out");
  result.err = ReadAll(base + ".err");
  return result;
}

// Runs the tool on @p input given as a file.
RunResult RunOnText(const std::string& input) {
  static int counter = 0;
  const std::string path =
      ::testing::TempDir() + "/quality_input_" + std::to_string(::getpid()) + "_" +
      std::to_string(counter++) + ".json";
  std::ofstream(path) << input;
  return RunTool(path);
}

json GoodInput() {
  json contacts = json::array();
  const double p[6][3] = {{0.1, 0, 0}, {-0.1, 0, 0}, {0, 0.1, 0},
                          {0, -0.1, 0}, {0, 0, 0.1}, {0, 0, -0.1}};
  for (const auto& q : p) {
    contacts.push_back({{"position", {q[0], q[1], q[2]}},
                        {"normal", {-q[0] * 20, -q[1] * 20, -q[2] * 20}}});  // not unit
  }
  return {{"friction", 0.5}, {"cone_edges", 8}, {"max_radius", 0.2},
          {"center", {0, 0, 0}}, {"contacts", contacts}};
}

// Expects exit code 2 and one stderr line that contains @p field.
void ExpectBadInput(const std::string& input, const std::string& field) {
  const RunResult result = RunOnText(input);
  EXPECT_EQ(result.exit_code, 2) << input;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_EQ(result.err.rfind("cograsp-quality: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find(field), std::string::npos) << "want '" << field << "' in: " << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

TEST(QualityTool, GoodInputMatchesLibrary) {
  const json input = GoodInput();
  const RunResult result = RunOnText(input.dump());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json output = json::parse(result.out);
  // The same computation through the library.
  std::vector<Contact> contacts;
  for (const json& c : input["contacts"]) {
    Contact contact;
    contact.position = Eigen::Vector3d(c["position"][0], c["position"][1], c["position"][2]);
    contact.normal =
        Eigen::Vector3d(c["normal"][0], c["normal"][1], c["normal"][2]).normalized();
    contact.friction = 0.5;
    contacts.push_back(contact);
  }
  WrenchFrame frame;
  frame.max_radius = 0.2;
  const TaskLibrary tasks = LoadTaskLibrary(DefaultTaskLibraryPath());
  const QualityReport report = EvaluateGrasp(PrimitiveWrenches(contacts, frame), tasks);
  EXPECT_TRUE(output["force_closure"].get<bool>());
  EXPECT_DOUBLE_EQ(output["epsilon"].get<double>(), report.epsilon.epsilon);
  ASSERT_EQ(output["tasks"].size(), 6u);
  for (const auto& [name, quality] : report.tasks) {
    EXPECT_DOUBLE_EQ(output["tasks"][name]["rho"].get<double>(), quality.rho) << name;
    EXPECT_DOUBLE_EQ(output["tasks"][name]["signed"].get<double>(), quality.signed_quality);
  }
  EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), 1);
}

TEST(QualityTool, StdinTaskListAndPerContactOverrides) {
  json input = GoodInput();
  input["tasks"] = {"T3", "T1"};
  input["contacts"][0]["friction"] = 0.2;
  input["contacts"][1]["cone_edges"] = 4;
  input["contacts"][2]["tangent"] = {0, 0, 1};
  input.erase("center");
  const RunResult result = RunTool("-", input.dump());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json output = json::parse(result.out);
  ASSERT_EQ(output["tasks"].size(), 2u);
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < 6; ++i) {
    const json& c = input["contacts"][i];
    Contact contact;
    contact.position = Eigen::Vector3d(c["position"][0], c["position"][1], c["position"][2]);
    contact.normal =
        Eigen::Vector3d(c["normal"][0], c["normal"][1], c["normal"][2]).normalized();
    contact.friction = i == 0 ? 0.2 : 0.5;
    contact.cone_edges = i == 1 ? 4 : 8;
    if (i == 2) contact.tangent = Eigen::Vector3d(0, 0, 1);
    contacts.push_back(contact);
  }
  WrenchFrame frame;
  frame.max_radius = 0.2;
  const TaskLibrary library = LoadTaskLibrary(DefaultTaskLibraryPath());
  const WrenchMatrix w = PrimitiveWrenches(contacts, frame);
  EXPECT_DOUBLE_EQ(output["epsilon"].get<double>(), ComputeEpsilon(w).epsilon);
  EXPECT_NEAR(output["tasks"]["T3"]["rho"].get<double>(),
              TaskRhoLp(w, FindTask(library, "T3")), 1e-12);
  EXPECT_NEAR(output["tasks"]["T1"]["rho"].get<double>(),
              TaskRhoLp(w, FindTask(library, "T1")), 1e-12);
  // The per-contact overrides matter: without them epsilon differs.
  std::vector<Contact> plain = contacts;
  for (Contact& c : plain) {
    c.friction = 0.5;
    c.cone_edges = 8;
    c.tangent.reset();
  }
  EXPECT_GT(std::abs(output["epsilon"].get<double>() -
                     ComputeEpsilon(PrimitiveWrenches(plain, frame)).epsilon), 1e-6);
}

TEST(QualityTool, CustomTasksAndNonClosure) {
  json input = GoodInput();
  // Keep only the three contacts on the +x, +y, +z side: not force closure.
  input["contacts"] = {input["contacts"][0], input["contacts"][2], input["contacts"][4]};
  input["tasks"] = {{"lift", {{"background", 0.2}, {"wrenches", {{0, 1, 0, 0, 0, 0}}}}}};
  const RunResult result = RunOnText(input.dump());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json output = json::parse(result.out);
  EXPECT_FALSE(output["force_closure"].get<bool>());
  EXPECT_EQ(output["epsilon"].get<double>(), 0.0);
  EXPECT_EQ(output["tasks"]["lift"]["rho"].get<double>(), 0.0);
  std::vector<Contact> contacts;
  for (const json& c : input["contacts"]) {
    Contact contact;
    contact.position = Eigen::Vector3d(c["position"][0], c["position"][1], c["position"][2]);
    contact.normal =
        Eigen::Vector3d(c["normal"][0], c["normal"][1], c["normal"][2]).normalized();
    contacts.push_back(contact);
  }
  WrenchFrame frame;
  frame.max_radius = 0.2;
  WrenchMatrix lift(6, 1);
  lift << 0, 1, 0, 0, 0, 0;
  const double d_plus = TaskDistancePlus(PrimitiveWrenches(contacts, frame),
                                         MakeCustomTask("lift", lift, 0.2));
  EXPECT_GT(d_plus, 0.0);
  EXPECT_DOUBLE_EQ(output["tasks"]["lift"]["signed"].get<double>(), -d_plus);
}

TEST(QualityTool, ShippedExampleIsTheBarrettBoxGrasp) {
  const RunResult result =
      RunTool(std::string(COGRASP_SOURCE_DIR) + "/config/examples/quality_box_grasp.json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json output = json::parse(result.out);
  EXPECT_TRUE(output["force_closure"].get<bool>());
  // GraspIt!'s value for its grasp (DESIGN §5.2) is 0.0619; the contacts are reconstructed
  // (20 mm pads), so agreement within 1 % is what can be asked.
  EXPECT_NEAR(output["epsilon"].get<double>(), 0.0619, 0.01 * 0.0619);
}

TEST(QualityTool, TasksFileOption) {
  const std::string path =
      ::testing::TempDir() + "/tool_tasks_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "tasks:\n  - {name: only, background: 0.3, vertices: [[0,1,0,0,0,0]]}\n";
  const RunResult result = RunTool("--tasks " + path + " -", GoodInput().dump());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json output = json::parse(result.out);
  ASSERT_EQ(output["tasks"].size(), 1u);
  EXPECT_TRUE(output["tasks"].contains("only"));
  const RunResult bad = RunTool("--tasks /nonexistent.yaml -", GoodInput().dump());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/nonexistent.yaml"), std::string::npos) << bad.err;
}

TEST(QualityTool, BadInputsNameTheField) {
  ExpectBadInput("{\"friction\": 0.5,", "invalid JSON");
  ExpectBadInput("[1, 2]", "input");
  const json good = GoodInput();
  auto without = [&](const std::string& key) {
    json j = good;
    j.erase(key);
    return j.dump();
  };
  ExpectBadInput(without("friction"), "friction: missing");
  ExpectBadInput(without("cone_edges"), "cone_edges: missing");
  ExpectBadInput(without("max_radius"), "max_radius: missing");
  ExpectBadInput(without("contacts"), "contacts: missing");
  auto with = [&](const json::json_pointer& pointer, const json& value) {
    json j = good;
    j[pointer] = value;
    return j.dump();
  };
  ExpectBadInput(with(json::json_pointer("/contacts"), json::array()), "contacts: no contacts");
  ExpectBadInput(with(json::json_pointer("/contacts/2/normal"), {0, 0, 0}),
                 "contacts[2].normal: zero vector");
  ExpectBadInput(with(json::json_pointer("/contacts/1/position"), {0, 0}), "contacts[1].position");
  ExpectBadInput(with(json::json_pointer("/contacts/3/position/1"), nullptr),
                 "contacts[3].position[1]");
  ExpectBadInput(with(json::json_pointer("/contacts/0/normal/0"), "x"), "contacts[0].normal[0]");
  ExpectBadInput(with(json::json_pointer("/max_radius"), 0.0), "max_radius: must be > 0");
  ExpectBadInput(with(json::json_pointer("/max_radius"), -1.0), "max_radius");
  ExpectBadInput(with(json::json_pointer("/cone_edges"), 0), "cone_edges");
  ExpectBadInput(with(json::json_pointer("/cone_edges"), 2.5), "cone_edges");
  ExpectBadInput(with(json::json_pointer("/friction"), -0.1), "friction");
  ExpectBadInput(with(json::json_pointer("/contacts/4/friction"), -1), "contacts[4].friction");
  ExpectBadInput(with(json::json_pointer("/contacts/4/cone_edges"), 0), "contacts[4].cone_edges");
  ExpectBadInput(with(json::json_pointer("/contacts/5/tangent"), {0, 0, 5}),
                 "contacts[5].tangent");  // parallel to the normal (0, 0, 1)
  ExpectBadInput(with(json::json_pointer("/center"), {0, 0}), "center");
  ExpectBadInput(with(json::json_pointer("/tasks"), {"T1", "T9"}), "tasks[1]: unknown task 'T9'");
  ExpectBadInput(with(json::json_pointer("/tasks"), 3), "tasks");
  ExpectBadInput(with(json::json_pointer("/tasks"),
                      {{"lift", {{"wrenches", {{0, 1, 0, 0, 0, 0}}}}}}),
                 "tasks.lift.background");
  ExpectBadInput(with(json::json_pointer("/tasks"),
                      {{"lift", {{"background", 0.2}, {"wrenches", {{0, 1, 0}}}}}}),
                 "tasks.lift.wrenches[0]");
  // Numbers JSON cannot hold as doubles: 1e400 overflows to infinity; NaN is not JSON.
  std::string huge = good.dump();
  huge.replace(huge.find("\"max_radius\":0.2"), 16, "\"max_radius\":1e400");
  ExpectBadInput(huge, "number overflow parsing '1e400'");
  std::string nan = good.dump();
  nan.replace(nan.find("\"friction\":0.5"), 14, "\"friction\":NaN");
  ExpectBadInput(nan, "invalid JSON");
  // Missing and unreadable input files, and bad arguments.
  const RunResult missing = RunTool("/nonexistent/input.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/input.json"), std::string::npos);
  EXPECT_EQ(RunTool("").exit_code, 2);
  EXPECT_EQ(RunTool("a.json b.json").exit_code, 2);
}

// --repeat K: the same quality as one run, plus the median step times.
TEST(QualityTool, RepeatAddsTimingAndKeepsTheOutput) {
  const std::string input = GoodInput().dump();
  const RunResult once = RunTool("-", input);
  ASSERT_EQ(once.exit_code, 0) << once.err;
  const json single = json::parse(once.out);
  EXPECT_FALSE(single.contains("timing"));
  for (const std::string k : {"1", "3", "4"}) {
    const RunResult repeated = RunTool("--repeat " + k + " -", input);
    ASSERT_EQ(repeated.exit_code, 0) << repeated.err;
    json output = json::parse(repeated.out);
    ASSERT_TRUE(output.contains("timing")) << k;
    EXPECT_GT(output["timing"]["epsilon_s"].get<double>(), 0.0) << k;
    EXPECT_GT(output["timing"]["tasks_s"].get<double>(), 0.0) << k;
    EXPECT_EQ(output["timing"].size(), 2u) << k;
    output.erase("timing");
    EXPECT_EQ(output.dump(), single.dump()) << k;
  }
}

struct BadArgumentCase {
  std::string args;
  std::string field;
};

TEST(QualityTool, BadRepeatAndLogLevelArguments) {
  const std::vector<BadArgumentCase> cases = {
      {"--repeat 0 -", "--repeat"},
      {"--repeat -3 -", "--repeat"},
      {"--repeat x -", "--repeat"},
      {"--repeat 2.5 -", "--repeat"},
      {"- --repeat", "--repeat"},
      {"--log-level loud -", "--log-level: unknown level 'loud'"},
      {"- --log-level", "--log-level"},
  };
  for (const BadArgumentCase& c : cases) {
    const RunResult result = RunTool(c.args, GoodInput().dump());
    EXPECT_EQ(result.exit_code, 2) << c.args;
    EXPECT_TRUE(result.out.empty()) << c.args;
    EXPECT_EQ(result.err.rfind("cograsp-quality: ", 0), 0u) << result.err;
    EXPECT_NE(result.err.find(c.field), std::string::npos) << c.args << ": " << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
}

struct LogLevelCase {
  std::string level;
  bool debug_lines;  // the debug summary appears on stderr
};

TEST(QualityTool, LogLevelFiltersMessagesNotOutput) {
  const std::string input = GoodInput().dump();
  const std::string expected = RunTool("-", input).out;
  for (const LogLevelCase& c : std::vector<LogLevelCase>{
           {"trace", true}, {"debug", true}, {"info", false}, {"warning", false},
           {"error", false}, {"off", false}, {"warn", false}, {"fatal", false},
           {"DEBUG", true}}) {
    const RunResult result = RunTool("--log-level " + c.level + " -", input);
    ASSERT_EQ(result.exit_code, 0) << c.level << ": " << result.err;
    EXPECT_EQ(result.out, expected) << c.level;
    EXPECT_EQ(result.err.find("wrenches") != std::string::npos, c.debug_lines) << c.level;
  }
  // Input errors are logged at error level: one line at the default level and at "error".
  const RunResult bad = RunTool("--log-level error -", "{\"friction\": 0.5}");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("cograsp-quality: ", 0), 0u) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

// COGRASP_LOG_LEVEL sets the level of a run without --log-level (common/logging).
TEST(QualityTool, LogLevelFromTheEnvironmentUnlessGiven) {
  const std::string input = GoodInput().dump();
  setenv("COGRASP_LOG_LEVEL", "debug", 1);
  const RunResult from_variable = RunTool("-", input);
  const RunResult from_option = RunTool("--log-level info -", input);
  setenv("COGRASP_LOG_LEVEL", "loud", 1);
  const RunResult bad = RunTool("-", input);
  unsetenv("COGRASP_LOG_LEVEL");
  ASSERT_EQ(from_variable.exit_code, 0) << from_variable.err;
  EXPECT_NE(from_variable.err.find("wrenches"), std::string::npos) << from_variable.err;
  ASSERT_EQ(from_option.exit_code, 0) << from_option.err;
  EXPECT_EQ(from_option.err.find("wrenches"), std::string::npos) << from_option.err;
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("cograsp-quality: COGRASP_LOG_LEVEL: unknown level 'loud'", 0), 0u)
      << bad.err;
}

}  // namespace
}  // namespace cograsp
