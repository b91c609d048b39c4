#pragma once
// Internal: the clock arithmetic both protocol nodes use for their waits and
// process time stamps.

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "cograsp/dds/endpoint.h"
#include "cograsp/dds/waitset.h"

namespace cograsp {

/// The monotonic clock of every deadline.
using Clock = std::chrono::steady_clock;

/// The longest single wait of a node without a nearer deadline (e.g. an agent
/// idle without an idle time-out); every event, signal or deadline ends a wait
/// sooner, this only bounds it.
inline constexpr std::chrono::milliseconds kLongestWait{1000};

/// Wall-clock time in milliseconds since the epoch.
inline std::int64_t WallClockMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// A duration in seconds.
inline double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

/// Reception minus source time stamp of a sample, in seconds.
inline double LatencySeconds(const dds::SampleMeta& meta) {
  return std::chrono::duration<double>(meta.reception_time - meta.source_time).count();
}

/// @p t plus @p seconds.
inline Clock::time_point After(Clock::time_point t, double seconds) {
  return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

/// Waits on @p news until one of its readers has samples or losses to take,
/// the participant is interrupted (a signal), or @p deadline (at most
/// kLongestWait from now). Take everything from the readers before calling
/// it: it returns at once while anything is left.
inline void WaitForNews(const dds::WaitSet& news, Clock::time_point deadline) {
  const Clock::time_point now = Clock::now();
  if (deadline <= now) return;
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
  news.Wait(std::min(left, kLongestWait));
}

}  // namespace cograsp
