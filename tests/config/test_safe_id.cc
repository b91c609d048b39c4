#include "cograsp/config/safe_id.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace cograsp {
namespace {

TEST(SafeId, TableOfNames) {
  struct Case {
    std::string value;
    bool valid;
  };
  const std::vector<Case> cases = {
      {"a1", true},
      {"box-T3-DE", true},
      {"barrett_bh8_280", true},
      {"v1.2", true},
      {"0", true},
      {std::string(64, 'x'), true},
      {"", false},
      {std::string(65, 'x'), false},
      {".", false},
      {"..", false},
      {"../../x", false},
      {"../../escape", false},
      {"a/b", false},
      {"-a", false},
      {"_a", false},
      {".hidden", false},
      {"a b", false},
      {"a+b", false},
      {"a=b", false},
      {"caf\xc3\xa9", false},   // UTF-8 é
      {"\xe6\x89\x8b", false},  // UTF-8 手
      {std::string("a\0b", 3), false},
      {"a\n", false},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(IsValidId(c.value), c.valid) << "'" << c.value << "'";
    EXPECT_EQ(IdProblem(c.value).empty(), c.valid) << "'" << c.value << "'";
  }
}

TEST(SafeId, ValidateIdNamesTheField) {
  EXPECT_NO_THROW(ValidateId("--agent", "a1"));
  try {
    ValidateId("--agent", "../../escape");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "--agent: '../../escape' is not a valid id (expected [A-Za-z0-9][A-Za-z0-9_.-]{0,63})");
  }
}

}  // namespace
}  // namespace cograsp
