// The referee resumes a results directory by the journal's rule: only an ok
// record makes a trial done, so an aborted trial runs again.
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cograsp/protocol/referee_node.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

TEST(RefereeResume, AnAbortedTrialIsNotDone) {
  const test::ScratchDir scratch("cograsp_referee_resume");
  const std::string path = scratch.path() + "/results.jsonl";
  {
    std::ofstream out(path);
    out << R"({"trial": "a", "status": "ok"})" << "\n"
        << R"({"trial": "b", "status": "aborted", "reason": "agent a2 lost"})" << "\n";
  }
  EXPECT_EQ(RecordedTrials(path), std::set<std::string>({"a"}));
}

}  // namespace
}  // namespace cograsp
