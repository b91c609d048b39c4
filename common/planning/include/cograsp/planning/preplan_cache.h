#pragma once
/// @file What pre-planning a hand on an object costs, computed once: the closed
/// grasps and each N's selection, in memory and optionally in a directory that
/// later processes of one run read back.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cograsp/planning/preplanner.h"

namespace cograsp {

/// A thread-safe cache of ClosedGrasps by (object, hand, sampler, seed if used),
/// and of SelectHypotheses by that key and N, so that many trials pre-plan each
/// hand on each object once. Neither depends on the trial's metric.
///
/// With a directory (PersistIn), every entry is also a JSON file there
/// (`closed-<FNV-1a 64 of the key>.json`, the key inside), written to a temporary
/// file and renamed, so an agent process started later in the same run reads what
/// an earlier one computed instead of closing the hand again. Doubles are written
/// in shortest round-trip form, so a read entry equals the computed one bit for
/// bit. A file that is unreadable, malformed or holds another key is recomputed
/// and rewritten; a directory that cannot be written leaves the cache in memory
/// only. Both are reported through the warning callback.
///
/// Processes may share one directory (the agents of one run do): an entry
/// depends on its key only, and the key names the hand, so a process reads
/// only what its own hand computes. While one process computes an entry (or a
/// selection of it) it holds an flock(2) on `closed-<hash>.lock`; another
/// process that needs the same entry waits for it (at most 10 minutes, then
/// computes it too) and reads the file, so two agents with the same hand, object,
/// sampler and seed close the hand once.
class PreplanCache {
 public:
  using WarnFn = std::function<void(const std::string&)>;

  /// Keeps entries in @p dir too (created when missing); @p warn hears about
  /// files that could not be read or written.
  void PersistIn(const std::filesystem::path& dir, WarnFn warn = {});

  /// The closed grasps for @p key, computing them with @p compute if absent.
  std::shared_ptr<const ClosedGrasps> Get(const std::string& key,
                                          const std::function<ClosedGrasps()>& compute);
  /// The selection of @p keep grasps from Get(@p key), computed with @p compute if
  /// absent. Get(@p key) must have been called first.
  HypothesisSelection Selection(const std::string& key, int keep,
                                const std::function<HypothesisSelection()>& compute);
  /// Closed-grasp entries held in memory.
  std::size_t size() const;
  /// Entries read from the directory rather than computed (for tests and logs).
  int loaded() const;

 private:
  struct Entry {
    std::shared_ptr<const ClosedGrasps> closed;
    std::map<int, HypothesisSelection> selections;
  };
  std::filesystem::path FileOf(const std::string& key) const;
  std::filesystem::path LockOf(const std::string& key) const;
  bool Load(const std::string& key, Entry* entry) const;
  void Save(const std::string& key, const Entry& entry) const;
  void Warn(const std::string& message) const;

  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::filesystem::path dir_;  // empty: memory only.
  WarnFn warn_;
  int loaded_ = 0;
};

}  // namespace cograsp
