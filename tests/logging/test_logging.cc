// cograsp_logging: the level names, which of option, variable and default wins, and the
// one line "PROGRAM: message" of every message.
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include "cograsp/logging/cli.h"
#include "cograsp/logging/logging.h"

namespace cograsp {
namespace {

struct NameCase {
  std::string name;
  spdlog::level::level_enum level;
};

TEST(Logging, AcceptsRos2NamesSpdlogSpellingsAndAnyCase) {
  for (const NameCase& c : std::vector<NameCase>{{"debug", spdlog::level::debug},
                                                 {"info", spdlog::level::info},
                                                 {"warn", spdlog::level::warn},
                                                 {"error", spdlog::level::err},
                                                 {"fatal", spdlog::level::critical},
                                                 {"trace", spdlog::level::trace},
                                                 {"off", spdlog::level::off},
                                                 {"warning", spdlog::level::warn},
                                                 {"critical", spdlog::level::critical},
                                                 {"DEBUG", spdlog::level::debug},
                                                 {"Fatal", spdlog::level::critical}}) {
    ASSERT_TRUE(ParseLogLevel(c.name).has_value()) << c.name;
    EXPECT_EQ(*ParseLogLevel(c.name), c.level) << c.name;
  }
  for (const char* bad : {"", "loud", "err", "information", " info"}) {
    EXPECT_FALSE(ParseLogLevel(bad).has_value()) << "'" << bad << "'";
  }
  EXPECT_EQ(LogLevelNames(), "debug, info, warn, error, fatal, trace, off");
}

// Each test starts without the variable and at level info.
class LoggingLevel : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv(kLogLevelVariable);
    ConfigureLogging("cograsp-test");
  }
  void TearDown() override { unsetenv(kLogLevelVariable); }
};

TEST_F(LoggingLevel, OptionThenVariableThenInfo) {
  SetLogLevel("");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::info);
  setenv(kLogLevelVariable, "debug", 1);
  SetLogLevel("");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::debug);
  SetLogLevel("error");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::err);
  setenv(kLogLevelVariable, "", 1);  // set but empty: as if unset
  SetLogLevel("");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::info);
}

TEST_F(LoggingLevel, UnknownNameNamesItsSourceAndKeepsTheLevel) {
  SetLogLevel("warn");
  try {
    SetLogLevel("loud");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--log-level: unknown level 'loud' (debug, info, warn, error, fatal, trace, off)");
  }
  setenv(kLogLevelVariable, "chatty", 1);
  try {
    SetLogLevel("");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("COGRASP_LOG_LEVEL: unknown level 'chatty' (", 0), 0u)
        << e.what();
  }
  SetLogLevel("info");  // a valid option wins over a bad variable
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::info);
  unsetenv(kLogLevelVariable);
  EXPECT_THROW(SetLogLevel("loud"), std::invalid_argument);
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::info);
}

TEST_F(LoggingLevel, OneLinePerMessageOnStderrFilteredByLevel) {
  SetLogLevel("warn");
  testing::internal::CaptureStderr();
  spdlog::info("hidden");
  spdlog::warn("seen {}", 1);
  spdlog::error("also seen");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "cograsp-test: seen 1\ncograsp-test: also seen\n");
  ConfigureLogging("cograsp-other");  // a second call replaces the logger, at info
  testing::internal::CaptureStderr();
  spdlog::info("shown");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "cograsp-other: shown\n");
}

TEST_F(LoggingLevel, CliOptionStoresTheTextForSetLogLevel) {
  CLI::App app{"test"};
  std::string level;
  AddLogLevelOption(app, &level);
  const char* argv[] = {"test", "--log-level", "FATAL"};
  app.parse(3, const_cast<char**>(argv));
  EXPECT_EQ(level, "FATAL");
  SetLogLevel(level);
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::critical);
}

}  // namespace
}  // namespace cograsp
