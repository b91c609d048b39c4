#include "cograsp/config/config_reader.h"

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/config/config_path.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

const std::string kFile = "f.yaml";

// The message of what @p read throws, or "" when it does not throw.
std::string ErrorOf(const std::function<void(const ConfigReader&)>& read) {
  try {
    read(ConfigReader(kFile));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

YAML::Node Yaml(const std::string& text) { return YAML::Load(text); }

TEST(ConfigReader, EachProblemHasOneMessage) {
  struct Case {
    std::string name;
    std::function<void(const ConfigReader&)> read;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"missing number", [](const ConfigReader& r) { r.Number(Yaml("{}")["x"], "a.x"); },
       "f.yaml: a.x: missing"},
      {"list for a number", [](const ConfigReader& r) { r.Number(Yaml("[1]"), "a.x"); },
       "f.yaml: a.x: expected a number"},
      {"text for a number", [](const ConfigReader& r) { r.Number(Yaml("fast"), "a.x"); },
       "f.yaml: a.x: cannot read 'fast': not a number"},
      {"nan", [](const ConfigReader& r) { r.Number(Yaml(".nan"), "a.x"); },
       "f.yaml: a.x: not a finite number"},
      {"infinity", [](const ConfigReader& r) { r.Number(Yaml("-.inf"), "a.x"); },
       "f.yaml: a.x: not a finite number"},
      {"left-open range",
       [](const ConfigReader& r) { r.Number(Yaml("0"), "a.ps", Range::LeftOpen(0, 1)); },
       "f.yaml: a.ps: must be in (0, 1], got 0"},
      {"closed range",
       [](const ConfigReader& r) { r.Number(Yaml("1.5"), "a.ps", Range::Closed(0, 1)); },
       "f.yaml: a.ps: must be in [0, 1], got 1.5"},
      {"at least", [](const ConfigReader& r) { r.Integer(Yaml("0"), "a.n", Range::AtLeast(1)); },
       "f.yaml: a.n: must be >= 1, got 0"},
      {"above", [](const ConfigReader& r) { r.Number(Yaml("0"), "a.t", Range::Above(0)); },
       "f.yaml: a.t: must be > 0, got 0"},
      {"fraction for an integer",
       [](const ConfigReader& r) { r.Integer(Yaml("1.5"), "a.n", Range()); },
       "f.yaml: a.n: cannot read '1.5': not an integer"},
      {"short list", [](const ConfigReader& r) { r.Numbers(Yaml("[1, 2]"), "a.v", 3); },
       "f.yaml: a.v: expected a list of 3 numbers"},
      {"bad list item", [](const ConfigReader& r) { r.Numbers(Yaml("[1, x, 2]"), "a.v", 3); },
       "f.yaml: a.v[1]: cannot read 'x': not a number"},
      {"unknown choice",
       [](const ConfigReader& r) {
         r.Choice(Yaml("GO"), "a.m", "method", {"DI", "DA", "DE"});
       },
       "f.yaml: a.m: unknown method 'GO' (expected DI, DA or DE)"},
      {"unknown enum",
       [](const ConfigReader& r) {
         r.Enum<int>(Yaml("up"), "a.c", "limit", {{"upper", 1}, {"lower", 0}});
       },
       "f.yaml: a.c: unknown limit 'up' (expected upper or lower)"},
      {"unknown key",
       [](const ConfigReader& r) { r.CheckKeys(Yaml("{id: 1, colour: red}"), "trial", {"id"}); },
       "f.yaml: trial.colour: unknown key"},
      {"unknown top-level key",
       [](const ConfigReader& r) { r.CheckKeys(Yaml("{nme: x}"), "", {"name"}); },
       "f.yaml: nme: unknown key"},
      {"not a map", [](const ConfigReader& r) { r.RequireMap(Yaml("[1]"), "trial"); },
       "f.yaml: trial: expected a map"},
      {"empty list", [](const ConfigReader& r) { r.ScalarOrList(Yaml("[]"), "a.l"); },
       "f.yaml: a.l: empty list"},
      {"map for a list", [](const ConfigReader& r) { r.ScalarOrList(Yaml("{a: 1}"), "a.l"); },
       "f.yaml: a.l: expected a value or a list"},
      {"bad id", [](const ConfigReader& r) { r.Id(Yaml("'../../x'"), "trial.id"); },
       "f.yaml: trial.id: '../../x' is not a valid id (expected [A-Za-z0-9][A-Za-z0-9_.-]{0,63})"},
      {"no such file",
       [](const ConfigReader& r) { r.ExistingFile(std::string("nowhere/none.yaml"), "a.hand"); },
       "f.yaml: a.hand: no such file 'nowhere/none.yaml'"},
      {"malformed YAML", [](const ConfigReader& r) { r.Parse("a: [unclosed\n"); },
       "f.yaml: yaml: malformed YAML at line 2"},
      {"unreadable file", [](const ConfigReader& r) { r.ReadText(); },
       "f.yaml: file: cannot be read"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.read);
    EXPECT_EQ(error.rfind(c.expected, 0), 0u)
        << c.name << "\n got: " << error << "\nwanted: " << c.expected;
    EXPECT_EQ(error.find('\n'), std::string::npos) << c.name;
  }
}

TEST(ConfigReader, GoodValuesReadBack) {
  const ConfigReader r(kFile);
  const YAML::Node n = Yaml("{x: 0.25, n: 3, v: [1, 2, 3], m: DE, l: 4, b: true}");
  EXPECT_EQ(r.Number(n["x"], "x", Range::LeftOpen(0, 1)), 0.25);
  EXPECT_EQ(r.Number(n["absent"], "absent", 7.0, Range()), 7.0);
  EXPECT_EQ(r.Integer(n["n"], "n", Range::AtLeast(1)), 3);
  EXPECT_EQ(r.Numbers(n["v"], "v", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(r.Choice(n["m"], "m", "method", {"DI", "DA", "DE"}), "DE");
  EXPECT_EQ(r.Enum<int>(n["m"], "m", "method", {{"DI", 0}, {"DE", 2}}), 2);
  EXPECT_EQ(r.Enum<int>(n["absent"], "m", "method", {{"DI", 0}}, 5), 5);
  EXPECT_EQ(r.ScalarOrList(n["l"], "l").size(), 1u);
  EXPECT_TRUE(r.Scalar<bool>(n["b"], "b"));
  EXPECT_FALSE(r.Scalar<bool>(n["absent"], "b", false));
}

struct TrialLikeError : ConfigError {
  using ConfigError::ConfigError;
};

TEST(ConfigReader, ErrorPolicyChoosesTheException) {
  const ConfigReader r(kFile, [](const std::string& message) { throw TrialLikeError(message); });
  EXPECT_THROW(r.Fail("k", "p"), TrialLikeError);
  try {
    r.Fail("k", "p");
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "f.yaml: k: p");
  }
}

TEST(ConfigPath, RelativePathsResolveBesideTheNamingFile) {
  test::ScratchDir dir;
  const std::string anchor = dir.Write("trial.yaml", "");
  const std::string hand = dir.Write("hand_beside.yaml", "");
  EXPECT_EQ(std::filesystem::path(ResolveConfigPath("hand_beside.yaml", anchor)),
            std::filesystem::path(hand));
  EXPECT_EQ(ResolveConfigPath("/absolute/none.yaml", anchor), "/absolute/none.yaml");
  EXPECT_EQ(ResolveConfigPath("none_anywhere.yaml", anchor), "none_anywhere.yaml");
}

TEST(ConfigPath, EnvironmentFoldersComeFirst) {
  test::ScratchDir first, second;
  first.Write("only_first.yaml", "");
  second.Write("only_second.yaml", "");
  ::setenv("COGRASP_CONFIG_PATH", (first.path() + ":" + second.path()).c_str(), 1);
  const std::vector<std::string> folders = ConfigSearchPath();
  ASSERT_GE(folders.size(), 2u);
  EXPECT_EQ(folders[0], first.path());
  EXPECT_EQ(folders[1], second.path());
  EXPECT_EQ(FindConfigFile("only_second.yaml"), second.path() + "/only_second.yaml");
  EXPECT_EQ(ResolveConfigPath("only_first.yaml", "/elsewhere/t.yaml"),
            first.path() + "/only_first.yaml");
  ::unsetenv("COGRASP_CONFIG_PATH");
  EXPECT_EQ(FindConfigFile("only_second.yaml"), "");
}

TEST(ConfigPath, ProjectFolderIsFoundFromTheExecutable) {
  // The test runs from a build tree inside the source tree, which holds config/, or
  // outside it, where CMake links share/cograsp/config to the source tree's.
  ::unsetenv("COGRASP_CONFIG_PATH");
  const std::string tasks = FindConfigFile("config/tasks.yaml");
  ASSERT_FALSE(tasks.empty());
  EXPECT_TRUE(
      std::filesystem::equivalent(tasks, std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml"));
}

}  // namespace
}  // namespace cograsp
