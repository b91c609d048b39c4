#include "cograsp/planning/trial_cache.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cograsp/quality/task.h"

namespace cograsp {

std::string BytesChecksum(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis.
  for (const unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::string FileChecksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return BytesChecksum(bytes.str());
}

Object LoadTrialObject(const TrialSpec& spec) {
  try {
    return LoadObject(spec.object_path);
  } catch (const std::exception& e) {
    throw TrialError(spec.source + ": trial.object: " + e.what());
  }
}

Hand LoadTrialHand(const TrialSpec& spec, int k) {
  try {
    return LoadHand(spec.agents.at(static_cast<std::size_t>(k)).hand_path);
  } catch (const std::exception& e) {
    throw TrialError(spec.source + ": trial.agents[" + std::to_string(k) + "].hand: " + e.what());
  }
}

const Object& TrialCache::ObjectOf(const TrialSpec& spec) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = objects_[spec.object_path];
  if (!slot) slot = std::make_unique<Object>(LoadTrialObject(spec));
  return *slot;
}

const Hand& TrialCache::HandOf(const TrialSpec& spec, int k) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = hands_[spec.agents.at(static_cast<std::size_t>(k)).hand_path];
  if (!slot) slot = std::make_unique<Hand>(LoadTrialHand(spec, k));
  return *slot;
}

const GraspMetric& TrialCache::Metric(const std::string& name, const std::string& tasks_path) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = metrics_[{name, tasks_path}];
  if (!slot) slot = std::make_unique<GraspMetric>(MakeMetric(name, tasks_path));
  return *slot;
}

const std::string& TrialCache::TasksChecksum(const std::string& tasks_path) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = tasks_checksums_.find(tasks_path);
  if (it == tasks_checksums_.end()) {
    it = tasks_checksums_.emplace(tasks_path, FileChecksum(tasks_path)).first;
  }
  return it->second;
}

const std::vector<std::string>& TrialCache::TaskNames(const std::string& tasks_path) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = task_names_.find(tasks_path);
  if (it == task_names_.end()) {
    std::vector<std::string> names;
    for (const Task& t : LoadTaskLibrary(tasks_path)) names.push_back(t.name);
    it = task_names_.emplace(tasks_path, std::move(names)).first;
  }
  return it->second;
}

std::shared_ptr<const HypothesisSet> TrialCache::Hypotheses(
    const HypothesisKey& key, const std::function<HypothesisSet()>& compute) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = sets_.find(key);
    if (it != sets_.end()) return it->second;
  }
  auto set = std::make_shared<const HypothesisSet>(compute());
  std::lock_guard<std::mutex> lock(mutex_);
  return sets_.emplace(key, std::move(set)).first->second;
}

std::optional<PostPlanningDecision> TrialCache::FirstDecision(const FirstDecisionKey& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = first_decisions_.find(key);
  if (it == first_decisions_.end()) return std::nullopt;
  return it->second;
}

void TrialCache::KeepFirstDecision(const FirstDecisionKey& key, const PostPlanningDecision& d) {
  std::lock_guard<std::mutex> lock(mutex_);
  first_decisions_.emplace(key, d);
}

std::optional<GoEntry> TrialCache::Go(const GoKey& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = go_.find(key);
  if (it == go_.end()) return std::nullopt;
  return it->second;
}

void TrialCache::KeepGo(const GoKey& key, const GoEntry& entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  go_.emplace(key, entry);
}

std::size_t TrialCache::hypothesis_sets() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sets_.size();
}

HypothesisKey MakeHypothesisKey(const TrialSpec& spec, int k, const Object& object,
                                const Hand& hand, TrialCache* cache) {
  const std::unique_ptr<PrePlanner> planner = MakePrePlanner(TrialPreplanner(spec));
  HypothesisKey key;
  key.object_checksum = object.checksum();
  key.hand_checksum = hand.checksum();
  key.preplanner = planner->signature();
  if (planner->uses_seed()) {
    key.seed = PreplanSeedOf(spec, k);
  }
  key.metric = spec.metric;
  if (!spec.metric_is_epsilon()) key.tasks_checksum = cache->TasksChecksum(spec.tasks_path);
  key.hypotheses = spec.hypotheses;
  return key;
}

}  // namespace cograsp
