// Shards of an experiment: parsing K/N, the partition of the trials (each in
// exactly one shard, method variants together), and merging the shards'
// journals and trial folders into the experiment's folder.
#include "cograsp/experiment/shard.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

namespace fs = std::filesystem;

struct ShardText {
  std::string text;
  bool ok;
  int index, count;
};

class ParseShardTest : public ::testing::TestWithParam<ShardText> {};

TEST_P(ParseShardTest, AcceptsOnlyKOverNWithKInRange) {
  const ShardText& c = GetParam();
  if (c.ok) {
    const Shard s = ParseShard(c.text, "--shard");
    EXPECT_EQ(s.index, c.index);
    EXPECT_EQ(s.count, c.count);
  } else {
    try {
      ParseShard(c.text, "--shard");
      FAIL() << c.text << " was accepted";
    } catch (const ExperimentError& e) {
      EXPECT_EQ(std::string(e.what()), "--shard: '" + c.text + "' is not K/N with 1 <= K <= N");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Texts, ParseShardTest,
    ::testing::Values(ShardText{"1/1", true, 1, 1}, ShardText{"3/8", true, 3, 8},
                      ShardText{"8/8", true, 8, 8}, ShardText{"0/4", false, 0, 0},
                      ShardText{"5/4", false, 0, 0}, ShardText{"1/0", false, 0, 0},
                      ShardText{"3", false, 0, 0}, ShardText{"-1/2", false, 0, 0},
                      ShardText{"1/2/3", false, 0, 0}, ShardText{"a/b", false, 0, 0},
                      ShardText{"", false, 0, 0}, ShardText{" 1/2", false, 0, 0},
                      ShardText{"1/9999999", false, 0, 0}));

std::vector<PlannedTrial> SmallTrials() {
  return ExpandExperiment(LoadExperiment(test::SourcePath("tests/experiment/small.yaml")));
}

std::string WithoutMethod(const PlannedTrial& t) {
  nlohmann::json tags = t.tags;
  tags.erase("method");
  return tags.dump();
}

class SelectShardTest : public ::testing::TestWithParam<int> {};

TEST_P(SelectShardTest, EveryTrialInOneShardWithItsMethodVariants) {
  const std::vector<PlannedTrial> all = SmallTrials();
  const int count = GetParam();
  std::map<std::string, int> shard_of_trial, shard_of_unit;
  std::vector<std::size_t> sizes;
  for (int k = 1; k <= count; ++k) {
    const std::vector<PlannedTrial> part = SelectShard(all, Shard{k, count});
    sizes.push_back(part.size());
    for (const PlannedTrial& t : part) {
      EXPECT_TRUE(shard_of_trial.emplace(t.id, k).second) << t.id << " in two shards";
      const auto unit = shard_of_unit.emplace(WithoutMethod(t), k).first;
      EXPECT_EQ(unit->second, k) << t.id << ": its method variants are in shard " << unit->second;
    }
  }
  EXPECT_EQ(shard_of_trial.size(), all.size());
  // small.yaml: units of 3 (main) and 2 (sweep) trials, dealt in turn: shard
  // sizes differ by at most two units' worth.
  const auto [lo, hi] = std::minmax_element(sizes.begin(), sizes.end());
  EXPECT_LE(*hi - *lo, 6u);
  // The same shard twice is the same list, in expansion order.
  const std::vector<PlannedTrial> again = SelectShard(all, Shard{1, count});
  std::vector<std::string> ids;
  for (const auto& t : again) ids.push_back(t.id);
  std::vector<std::string> in_order;
  for (const auto& t : all) {
    if (shard_of_trial[t.id] == 1) in_order.push_back(t.id);
  }
  EXPECT_EQ(ids, in_order);
}

INSTANTIATE_TEST_SUITE_P(Counts, SelectShardTest, ::testing::Values(1, 2, 3, 5, 26, 40));

TrialRecord Record(const std::string& trial, const std::string& status, double seconds) {
  TrialRecord r;
  r.trial = trial;
  r.status = status;
  if (status != "ok") r.reason = "agent a2 vanished";
  r.method = "DI";
  r.metric = "T3";
  r.object = "box";
  r.seconds = seconds;
  return r;
}

std::vector<std::string> Lines(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

class MergeShardsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("cograsp_merge_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    fs::create_directories(out_);
  }
  void TearDown() override { fs::remove_all(out_); }

  void Write(const std::string& shard, const std::vector<TrialRecord>& records) {
    ResultsJournal j((out_ / "shards" / shard / "results.jsonl").string());
    for (TrialRecord r : records) j.Append(&r);
  }
  void Folder(const fs::path& dir, const std::string& content) {
    fs::create_directories(dir);
    std::ofstream(dir / "result.json") << content;
  }

  fs::path out_;
};

TEST_F(MergeShardsTest, NoShardsIsNothing) {
  const MergeSummary m = MergeShards(out_.string(), {});
  EXPECT_EQ(m.shards, 0);
  EXPECT_FALSE(fs::exists(out_ / "results.jsonl"));
}

TEST_F(MergeShardsTest, AddsEachRecordOnceAndMovesFolders) {
  {
    ResultsJournal own((out_ / "results.jsonl").string());
    TrialRecord early = Record("t0", "ok", 1.0);
    own.Append(&early);
  }
  Write("1-of-2", {Record("t1", "aborted", 2.0), Record("t1", "ok", 3.0)});
  Write("2-of-2", {Record("t2", "ok", 4.0)});
  Folder(out_ / "shards" / "1-of-2" / "t1", "shard");
  Folder(out_ / "shards" / "2-of-2" / "t2", "shard");
  Folder(out_ / "t2", "own");  // already there: kept
  std::vector<std::string> log;
  const MergeSummary m =
      MergeShards(out_.string(), [&](const std::string& l) { log.push_back(l); });
  EXPECT_EQ(m.shards, 2);
  EXPECT_EQ(m.records_added, 3);
  EXPECT_EQ(m.folders_moved, 1);
  EXPECT_TRUE(fs::exists(out_ / "t1" / "result.json"));
  EXPECT_FALSE(fs::exists(out_ / "shards" / "1-of-2" / "t1"));
  EXPECT_EQ(Lines(out_ / "t2" / "result.json"), std::vector<std::string>{"own"});
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("exists: kept"), std::string::npos) << log[0];

  const ResultsJournal merged((out_ / "results.jsonl").string());
  EXPECT_EQ(merged.done_ids(), (std::set<std::string>{"t0", "t1", "t2"}));
  ASSERT_EQ(merged.records().size(), 4u);
  EXPECT_EQ(merged.records()[1].status, "aborted");
  EXPECT_EQ(merged.records()[2].attempt, 2);  // the shard's numbering travels with the record
  EXPECT_EQ(merged.records()[3].seconds, 4.0);

  // Merging again adds nothing.
  const std::vector<std::string> before = Lines(out_ / "results.jsonl");
  const MergeSummary again = MergeShards(out_.string(), {});
  EXPECT_EQ(again.records_added, 0);
  EXPECT_EQ(again.folders_moved, 0);
  EXPECT_EQ(Lines(out_ / "results.jsonl"), before);
}

TEST_F(MergeShardsTest, ATornShardLineIsSkippedWithALogLine) {
  Write("1-of-1", {Record("t1", "ok", 1.0), Record("t2", "ok", 2.0)});
  const fs::path file = out_ / "shards" / "1-of-1" / "results.jsonl";
  std::vector<std::string> lines = Lines(file);
  std::ofstream(file, std::ios::trunc) << lines[0] << "\n" << lines[1].substr(0, 30);
  std::vector<std::string> log;
  const MergeSummary m =
      MergeShards(out_.string(), [&](const std::string& l) { log.push_back(l); });
  EXPECT_EQ(m.records_added, 1);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("line 2 is not a complete record"), std::string::npos) << log[0];
}

TEST(ShardJournal, AShardSkipsWhatTheExperimentsJournalHasDone) {
  const fs::path dir = fs::temp_directory_path() / ("cograsp_shardj_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    ResultsJournal own((dir / "results.jsonl").string());
    TrialRecord a = Record("a", "ok", 1.0), b = Record("b", "aborted", 1.0);
    own.Append(&a);
    own.Append(&b);
  }
  const std::string shard = ShardDirectory(dir.string(), Shard{2, 3});
  EXPECT_EQ(shard, (dir / "shards" / "2-of-3").string());
  ResultsJournal j(shard + "/results.jsonl", {(dir / "results.jsonl").string()}, {});
  EXPECT_TRUE(j.done("a"));
  EXPECT_FALSE(j.done("b"));
  EXPECT_EQ(j.NextAttempt("b"), 2);
  EXPECT_TRUE(j.records().empty());
  TrialRecord b2 = Record("b", "ok", 2.0);
  j.Append(&b2);
  EXPECT_EQ(b2.attempt, 2);
  EXPECT_EQ(Lines(shard + "/results.jsonl").size(), 1u);
  fs::remove_all(dir);
}

// The experiment's journal belongs to another writer (the single run, or the
// merge): a shard reads it and never writes it, not even the newline that ends
// a torn last line (its own journal's torn line it does end).
TEST(ShardJournal, AShardLeavesATornExperimentJournalAsItIs) {
  const fs::path dir = fs::temp_directory_path() / ("cograsp_shardt_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    ResultsJournal own((dir / "results.jsonl").string());
    TrialRecord a = Record("a", "ok", 1.0);
    own.Append(&a);
  }
  std::ofstream((dir / "results.jsonl").string(), std::ios::app) << "{\"trial\": \"b\", \"sta";
  std::ifstream before_in((dir / "results.jsonl").string(), std::ios::binary);
  const std::string before((std::istreambuf_iterator<char>(before_in)), {});
  const std::string shard = ShardDirectory(dir.string(), Shard{1, 2});
  fs::create_directories(shard);
  std::ofstream(shard + "/results.jsonl", std::ios::binary) << "{\"trial\": \"c\"";
  std::vector<std::string> log;
  ResultsJournal j(shard + "/results.jsonl", {(dir / "results.jsonl").string()},
                   [&](const std::string& line) { log.push_back(line); });
  EXPECT_TRUE(j.done("a"));
  EXPECT_EQ(log.size(), 2u);  // one torn line in each journal
  std::ifstream after_in((dir / "results.jsonl").string(), std::ios::binary);
  const std::string after((std::istreambuf_iterator<char>(after_in)), {});
  EXPECT_EQ(after, before);
  std::ifstream shard_in(shard + "/results.jsonl", std::ios::binary);
  const std::string shard_text((std::istreambuf_iterator<char>(shard_in)), {});
  EXPECT_EQ(shard_text, "{\"trial\": \"c\"\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cograsp
