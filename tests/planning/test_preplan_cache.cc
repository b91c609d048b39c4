// PreplanCache: closed grasps and selections computed once, in memory and in a
// directory that a later cache (a later process) reads back bit for bit.
#include "cograsp/planning/preplan_cache.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/planning/trial_cache.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

// Values whose decimal forms are awkward: a read-back that rounds any of them fails.
ClosedGrasps Awkward() {
  ClosedGrasps c;
  c.candidates = 7;
  c.closes = 21;
  for (int k = 0; k < 3; ++k) {
    PoseVector p;
    p << 1.0 / 3.0 + k, -0.0, 1e-300, std::nextafter(1.0, 2.0), M_PI, -std::sqrt(2.0) / 2,
        std::numeric_limits<double>::denorm_min();
    c.poses.push_back(p);
    Eigen::VectorXd q(4);
    q << 0.1 * k, 2.0 / 7.0, -1e-17, 1.5707963267948966;
    c.joints.push_back(q);
    c.epsilon_bound.push_back(0.1 + 0.2 * k);
  }
  return c;
}

void ExpectSame(const ClosedGrasps& a, const ClosedGrasps& b) {
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.closes, b.closes);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    for (int i = 0; i < 7; ++i) {
      // Bit for bit, including the sign of -0.0.
      EXPECT_EQ(std::signbit(a.poses[k][i]), std::signbit(b.poses[k][i])) << k << " " << i;
      EXPECT_EQ(a.poses[k][i], b.poses[k][i]) << k << " " << i;
    }
    EXPECT_EQ(a.joints[k], b.joints[k]) << k;
  }
  EXPECT_EQ(a.epsilon_bound, b.epsilon_bound);
}

const std::string kKey = "object/hand/primitive/density=1";
const HypothesisSelection kChosen = {{2, 0.25}, {0, 1.0 / 3.0}};

// The one entry file of @p dir (entries are .json; .lock files sit beside them).
std::string OnlyFile(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  EXPECT_EQ(files.size(), 1u);
  return files.empty() ? "" : files[0];
}

TEST(PreplanCache, InMemoryComputesEachKeyAndSelectionOnce) {
  PreplanCache cache;
  int closes = 0, selections = 0;
  auto close = [&] {
    ++closes;
    return Awkward();
  };
  auto select = [&] {
    ++selections;
    return kChosen;
  };
  const auto a = cache.Get(kKey, close);
  const auto b = cache.Get(kKey, close);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(cache.Selection(kKey, 2, select), kChosen);
  EXPECT_EQ(cache.Selection(kKey, 2, select), kChosen);
  EXPECT_EQ(closes, 1);
  EXPECT_EQ(selections, 1);
  cache.Get(kKey + "/seed=3", close);
  EXPECT_EQ(closes, 2);
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.loaded(), 0);
}

TEST(PreplanCache, SelectionBeforeGetIsALogicError) {
  PreplanCache cache;
  EXPECT_THROW(cache.Selection(kKey, 2, [] { return kChosen; }), std::logic_error);
}

TEST(PreplanCache, ALaterCacheReadsTheDirectoryBitForBit) {
  test::ScratchDir dir;
  {
    PreplanCache first;
    first.PersistIn(dir.path());
    first.Get(kKey, Awkward);
    first.Selection(kKey, 2, [] { return kChosen; });
  }
  PreplanCache second;
  std::vector<std::string> warnings;
  second.PersistIn(dir.path(), [&](const std::string& w) { warnings.push_back(w); });
  bool computed = false;
  const auto got = second.Get(kKey, [&] {
    computed = true;
    return ClosedGrasps();
  });
  EXPECT_FALSE(computed);
  EXPECT_EQ(second.loaded(), 1);
  ExpectSame(*got, Awkward());
  EXPECT_EQ(second.Selection(kKey, 2,
                             [&] {
                               computed = true;
                               return HypothesisSelection();
                             }),
            kChosen);
  EXPECT_FALSE(computed);
  // A selection the file lacks is computed and added to it.
  const HypothesisSelection one = {{1, 0.5}};
  EXPECT_EQ(second.Selection(kKey, 1, [&] { return one; }), one);
  PreplanCache third;
  third.PersistIn(dir.path());
  third.Get(kKey, [&] {
    computed = true;
    return ClosedGrasps();
  });
  EXPECT_EQ(third.Selection(kKey, 1,
                            [&] {
                              computed = true;
                              return HypothesisSelection();
                            }),
            one);
  EXPECT_FALSE(computed);
  EXPECT_TRUE(warnings.empty());
}

// Each way a file can be wrong: recomputed, one warning naming the file, rewritten.
// Two caches on one directory (two agent processes of one run; flock(2) locks
// of separate opens exclude each other within a process too): while the first
// computes an entry or a selection, the second waits and reads it instead of
// computing it again.
TEST(PreplanCache, ACacheWaitsForAnotherComputingTheSameEntry) {
  test::ScratchDir dir;
  PreplanCache first, second;
  first.PersistIn(dir.path());
  second.PersistIn(dir.path());
  int first_computed = 0, second_computed = 0;
  std::promise<void> started;
  std::future<void> release_started = started.get_future();
  std::thread computing([&] {
    first.Get(kKey, [&] {
      ++first_computed;
      started.set_value();
      // Long enough that the second Get below starts while this one computes.
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      return Awkward();
    });
  });
  ASSERT_EQ(release_started.wait_for(std::chrono::seconds(30)), std::future_status::ready);
  const auto got = second.Get(kKey, [&] {
    ++second_computed;
    return ClosedGrasps();
  });
  computing.join();
  EXPECT_EQ(first_computed, 1);
  EXPECT_EQ(second_computed, 0);
  EXPECT_EQ(second.loaded(), 1);
  ExpectSame(*got, Awkward());

  // The same for a selection: the second reads the first's.
  std::promise<void> selecting;
  std::future<void> selecting_started = selecting.get_future();
  std::thread choosing([&] {
    first.Selection(kKey, 2, [&] {
      ++first_computed;
      selecting.set_value();
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      return kChosen;
    });
  });
  ASSERT_EQ(selecting_started.wait_for(std::chrono::seconds(30)), std::future_status::ready);
  EXPECT_EQ(second.Selection(kKey, 2,
                             [&] {
                               ++second_computed;
                               return HypothesisSelection();
                             }),
            kChosen);
  choosing.join();
  EXPECT_EQ(first_computed, 2);
  EXPECT_EQ(second_computed, 0);
  // Both selections and the grasps are in the one file.
  PreplanCache third;
  third.PersistIn(dir.path());
  third.Get(kKey, [&] {
    ++second_computed;
    return ClosedGrasps();
  });
  const HypothesisSelection one = {{1, 0.5}};
  EXPECT_EQ(second.Selection(kKey, 1, [&] { return one; }), one);
  PreplanCache fourth;
  fourth.PersistIn(dir.path());
  fourth.Get(kKey, [&] {
    ++second_computed;
    return ClosedGrasps();
  });
  EXPECT_EQ(fourth.Selection(kKey, 2, [&] {
    ++second_computed;
    return HypothesisSelection();
  }),
            kChosen);
  EXPECT_EQ(fourth.Selection(kKey, 1, [&] {
    ++second_computed;
    return HypothesisSelection();
  }),
            one);
  EXPECT_EQ(second_computed, 0);
}

TEST(PreplanCache, ABadFileIsRecomputedAndRewritten) {
  struct Case {
    std::string name;
    std::string contents;  // replaces the file's text; "{KEY}" is the real key
  };
  const std::vector<Case> cases = {
      {"not JSON", "{\"format\": "},
      {"another key", "OTHER"},
      {"wrong format", "{\"format\": \"x\", \"version\": 1, \"key\": \"{KEY}\"}"},
      {"short pose",
       "{\"format\": \"cograsp-closed-grasps\", \"version\": 1, \"key\": \"{KEY}\", "
       "\"candidates\": 1, \"closes\": 1, \"poses\": [[1, 2]], \"joints\": [[0]], "
       "\"epsilon_bound\": [0], \"selections\": {}}"},
      {"selection outside",
       "{\"format\": \"cograsp-closed-grasps\", \"version\": 1, \"key\": \"{KEY}\", "
       "\"candidates\": 1, \"closes\": 1, \"poses\": [[1, 0, 0, 1, 0, 0, 0]], \"joints\": [[0]], "
       "\"epsilon_bound\": [0], \"selections\": {\"1\": [[5, 0.1]]}}"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    test::ScratchDir dir;
    {
      PreplanCache writer;
      writer.PersistIn(dir.path());
      writer.Get(kKey, Awkward);
    }
    const std::string file = OnlyFile(dir.path());
    std::string text = c.contents;
    if (text == "OTHER") {
      // A well-formed file for another key under this key's name.
      PreplanCache other;
      test::ScratchDir elsewhere;
      other.PersistIn(elsewhere.path());
      other.Get("another key", Awkward);
      std::ifstream in(OnlyFile(elsewhere.path()));
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const auto at = text.find("{KEY}");
    if (at != std::string::npos) text.replace(at, 5, kKey);
    std::ofstream(file) << text;

    PreplanCache reader;
    std::vector<std::string> warnings;
    reader.PersistIn(dir.path(), [&](const std::string& w) { warnings.push_back(w); });
    int computed = 0;
    ExpectSame(*reader.Get(kKey,
                           [&] {
                             ++computed;
                             return Awkward();
                           }),
               Awkward());
    EXPECT_EQ(computed, 1);
    EXPECT_EQ(reader.loaded(), 0);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find(file), std::string::npos) << warnings[0];

    PreplanCache again;  // the rewritten file reads back
    again.PersistIn(dir.path());
    again.Get(kKey, [&] {
      ++computed;
      return ClosedGrasps();
    });
    EXPECT_EQ(computed, 1);
  }
}

TEST(PreplanCache, AnUnwritableDirectoryLeavesTheCacheInMemory) {
  test::ScratchDir dir;
  const std::string not_a_dir = dir.Write("file", "x");
  PreplanCache cache;
  std::vector<std::string> warnings;
  cache.PersistIn(not_a_dir + "/cache", [&](const std::string& w) { warnings.push_back(w); });
  int computed = 0;
  cache.Get(kKey, [&] {
    ++computed;
    return Awkward();
  });
  cache.Get(kKey, [&] {
    ++computed;
    return Awkward();
  });
  EXPECT_EQ(computed, 1);
  EXPECT_GE(warnings.size(), 1u);
}

}  // namespace
}  // namespace cograsp
