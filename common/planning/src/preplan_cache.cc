#include "cograsp/planning/preplan_cache.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "cograsp/planning/trial_cache.h"

namespace cograsp {
namespace {

constexpr const char* kFormat = "cograsp-closed-grasps";
constexpr int kVersion = 1;
// How long a process waits for another one computing the same entry.
constexpr std::chrono::milliseconds kEntryLockLimit = std::chrono::minutes(10);

nlohmann::json ToJson(const std::string& key, const ClosedGrasps& closed,
                      const std::map<int, HypothesisSelection>& selections) {
  nlohmann::json poses = nlohmann::json::array(), joints = nlohmann::json::array();
  for (const PoseVector& p : closed.poses)
    poses.push_back(std::vector<double>(p.data(), p.data() + 7));
  for (const Eigen::VectorXd& q : closed.joints) {
    joints.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  }
  nlohmann::json chosen = nlohmann::json::object();
  for (const auto& [keep, selection] : selections) chosen[std::to_string(keep)] = selection;
  return {{"format", kFormat},
          {"version", kVersion},
          {"key", key},
          {"candidates", closed.candidates},
          {"closes", closed.closes},
          {"poses", poses},
          {"joints", joints},
          {"epsilon_bound", closed.epsilon_bound},
          {"selections", chosen}};
}

// Throws nlohmann::json::exception or std::runtime_error on any shape problem.
void FromJson(const nlohmann::json& j, ClosedGrasps* closed,
              std::map<int, HypothesisSelection>* selections) {
  if (j.at("format") != kFormat || j.at("version") != kVersion) {
    throw std::runtime_error("not a version-1 closed-grasps file");
  }
  closed->candidates = j.at("candidates").get<int>();
  closed->closes = j.at("closes").get<int>();
  for (const auto& p : j.at("poses")) {
    const auto v = p.get<std::vector<double>>();
    if (v.size() != 7) throw std::runtime_error("a pose without 7 values");
    closed->poses.push_back(Eigen::Map<const PoseVector>(v.data()));
  }
  for (const auto& q : j.at("joints")) {
    const auto v = q.get<std::vector<double>>();
    closed->joints.push_back(
        Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<long>(v.size())));
  }
  closed->epsilon_bound = j.at("epsilon_bound").get<std::vector<double>>();
  const std::size_t n = closed->poses.size();
  if (closed->joints.size() != n || closed->epsilon_bound.size() != n) {
    throw std::runtime_error("poses, joints and bounds differ in length");
  }
  for (const auto& [keep, selection] : j.at("selections").items()) {
    HypothesisSelection s = selection.get<HypothesisSelection>();
    for (const auto& [index, epsilon] : s) {
      (void)epsilon;
      if (index < 0 || static_cast<std::size_t>(index) >= n) {
        throw std::runtime_error("a selection index outside the grasps");
      }
    }
    (*selections)[std::stoi(keep)] = std::move(s);
  }
}

// An exclusive flock(2) on one entry's lock file, held while that entry is
// computed and written, so that processes sharing the directory compute an
// entry once: the others wait here, then read the file. The kernel drops the
// lock of a process that dies. Waiting ends after @p limit; the caller then
// computes the entry itself (the same value: an entry depends on its key only).
class EntryLock {
 public:
  EntryLock(const std::filesystem::path& path, std::chrono::milliseconds limit,
            const std::function<void(const std::string&)>& warn) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      warn(path.string() + ": cannot open the lock file (" + std::strerror(errno) +
           "); computing without it");
      return;
    }
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if ((errno != EWOULDBLOCK && errno != EINTR) || std::chrono::steady_clock::now() >= deadline) {
        warn(path.string() + ": another process held the entry for " +
             std::to_string(limit.count() / 1000) + " s; computing it here too");
        ::close(fd_);
        fd_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  ~EntryLock() {
    if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock.
  }
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

void PreplanCache::PersistIn(const std::filesystem::path& dir, WarnFn warn) {
  std::lock_guard<std::mutex> lock(mutex_);
  dir_ = dir;
  warn_ = std::move(warn);
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) Warn(dir_.string() + ": cannot create the pre-planning cache: " + ec.message());
}

std::filesystem::path PreplanCache::FileOf(const std::string& key) const {
  return dir_ / ("closed-" + BytesChecksum(key) + ".json");
}

std::filesystem::path PreplanCache::LockOf(const std::string& key) const {
  return dir_ / ("closed-" + BytesChecksum(key) + ".lock");
}

void PreplanCache::Warn(const std::string& message) const {
  if (warn_) warn_(message);
}

bool PreplanCache::Load(const std::string& key, Entry* entry) const {
  const std::filesystem::path path = FileOf(key);
  std::ifstream in(path);
  if (!in) return false;  // not computed yet.
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("key") != key) {
      Warn(path.string() + ": holds another key; recomputing");
      return false;
    }
    auto closed = std::make_shared<ClosedGrasps>();
    FromJson(j, closed.get(), &entry->selections);
    entry->closed = std::move(closed);
    return true;
  } catch (const std::exception& e) {
    Warn(path.string() + ": unreadable (" + e.what() + "); recomputing");
    entry->selections.clear();
    return false;
  }
}

void PreplanCache::Save(const std::string& key, const Entry& entry) const {
  static std::atomic<int> counter{0};
  const std::filesystem::path path = FileOf(key);
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  {
    std::ofstream out(tmp);
    out << ToJson(key, *entry.closed, entry.selections).dump();
    if (!out.flush()) {
      Warn(tmp.string() + ": cannot write the pre-planning cache");
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    Warn(path.string() + ": cannot write the pre-planning cache: " + ec.message());
    std::filesystem::remove(tmp, ec);
  }
}

std::shared_ptr<const ClosedGrasps> PreplanCache::Get(
    const std::string& key, const std::function<ClosedGrasps()>& compute) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it != entries_.end()) return it->second.closed;
  }
  Entry entry;
  const bool persist = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    return !dir_.empty();
  }();
  // Under the entry's lock: a process computing it now has written it when
  // the lock is ours.
  std::unique_ptr<EntryLock> file_lock;
  if (persist) {
    file_lock = std::make_unique<EntryLock>(LockOf(key), kEntryLockLimit,
                                            [this](const std::string& w) { Warn(w); });
  }
  const bool loaded = persist && Load(key, &entry);
  if (!loaded) entry.closed = std::make_shared<const ClosedGrasps>(compute());
  std::lock_guard<std::mutex> lock(mutex_);
  const auto [it, inserted] = entries_.emplace(key, std::move(entry));
  if (inserted && loaded) ++loaded_;
  if (inserted && persist && !loaded) Save(key, it->second);
  return it->second.closed;
}

HypothesisSelection PreplanCache::Selection(const std::string& key, int keep,
                                            const std::function<HypothesisSelection()>& compute) {
  bool persist = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it == entries_.end()) throw std::logic_error("PreplanCache::Selection before Get");
    const auto s = it->second.selections.find(keep);
    if (s != it->second.selections.end()) return s->second;
    persist = !dir_.empty();
  }
  std::unique_ptr<EntryLock> file_lock;
  if (persist) {
    file_lock = std::make_unique<EntryLock>(LockOf(key), kEntryLockLimit,
                                            [this](const std::string& w) { Warn(w); });
    // Another process may have added this N's selection while this one waited.
    // Its selections join this one's, so that the file written below keeps them.
    Entry on_disk;
    if (Load(key, &on_disk)) {
      std::lock_guard<std::mutex> lock(mutex_);
      Entry& entry = entries_.at(key);
      for (auto& [n, selection] : on_disk.selections) entry.selections.emplace(n, selection);
      const auto s = entry.selections.find(keep);
      if (s != entry.selections.end()) return s->second;
    }
  }
  HypothesisSelection selection = compute();
  std::lock_guard<std::mutex> lock(mutex_);
  Entry& entry = entries_.at(key);
  const auto [s, inserted] = entry.selections.emplace(keep, std::move(selection));
  if (inserted && persist) Save(key, entry);
  return s->second;
}

std::size_t PreplanCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

int PreplanCache::loaded() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return loaded_;
}

}  // namespace cograsp
