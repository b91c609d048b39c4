#include "cograsp/experiment/shard.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace cograsp {
namespace fs = std::filesystem;
namespace {

bool ParseCount(const std::string& text, int* value) {
  if (text.empty() || text.size() > 6) return false;
  if (!std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  *value = std::stoi(text);
  return true;
}

// The trial's unit: its tags without the method.
std::string UnitKey(const PlannedTrial& t) {
  nlohmann::json tags = t.tags;
  if (tags.is_object()) tags.erase("method");
  return tags.dump();
}

// The records of a journal file as their canonical one-line JSON, in order.
std::vector<std::string> RecordLines(const std::string& path, const JournalLog& log) {
  std::vector<std::string> lines;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    try {
      if (j.is_discarded() || !j.is_object()) throw std::runtime_error("not a JSON object");
      TrialRecordFromJson(j);
    } catch (const std::exception&) {
      if (log)
        log(path + ": line " + std::to_string(number) + " is not a complete record: skipped");
      continue;
    }
    lines.push_back(j.dump());
  }
  return lines;
}

void MoveTrialFolders(const fs::path& shard_dir, const fs::path& out, const JournalLog& log,
                      MergeSummary* summary) {
  for (const auto& entry : fs::directory_iterator(shard_dir)) {
    if (!entry.is_directory() || !fs::exists(entry.path() / "result.json")) continue;
    const fs::path target = out / entry.path().filename();
    if (fs::exists(target)) {
      if (log)
        log(target.string() + " exists: kept; the shard's copy stays in " + entry.path().string());
      continue;
    }
    fs::rename(entry.path(), target);
    ++summary->folders_moved;
  }
}

}  // namespace

Shard ParseShard(const std::string& text, const std::string& source) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !ParseCount(text.substr(0, slash), &s.index) ||
      !ParseCount(text.substr(slash + 1), &s.count) || s.count < 1 || s.index < 1 ||
      s.index > s.count) {
    throw ExperimentError(source + ": '" + text + "' is not K/N with 1 <= K <= N");
  }
  return s;
}

std::string ShardDirectory(const std::string& out_dir, const Shard& shard) {
  return (fs::path(out_dir) / "shards" /
          (std::to_string(shard.index) + "-of-" + std::to_string(shard.count)))
      .string();
}

std::vector<PlannedTrial> SelectShard(const std::vector<PlannedTrial>& trials, const Shard& shard) {
  std::map<std::string, int> unit_of;  // unit key -> its number in first-trial order
  std::vector<PlannedTrial> out;
  for (const PlannedTrial& t : trials) {
    const int unit = unit_of.emplace(UnitKey(t), static_cast<int>(unit_of.size())).first->second;
    if (unit % shard.count == shard.index - 1) out.push_back(t);
  }
  return out;
}

MergeSummary MergeShards(const std::string& out_dir, const JournalLog& log) {
  MergeSummary summary;
  const fs::path out(out_dir);
  const fs::path shards = out / "shards";
  if (!fs::is_directory(shards)) return summary;
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(shards)) {
    if (entry.is_directory() && fs::exists(entry.path() / "results.jsonl"))
      dirs.push_back(entry.path());
  }
  std::sort(dirs.begin(), dirs.end());
  const std::string main_path = (out / "results.jsonl").string();
  const std::vector<std::string> held = RecordLines(main_path, log);
  std::set<std::string> present(held.begin(), held.end());
  for (const fs::path& dir : dirs) {
    ++summary.shards;
    for (const std::string& line : RecordLines((dir / "results.jsonl").string(), log)) {
      if (!present.insert(line).second) continue;
      AppendJsonLine(main_path, nlohmann::json::parse(line));
      ++summary.records_added;
    }
    MoveTrialFolders(dir, out, log, &summary);
  }
  return summary;
}

}  // namespace cograsp
