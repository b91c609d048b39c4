#pragma once
// Internal: the clock arithmetic both protocol nodes use for their waits.

#include <chrono>

#include "cograsp/dds/endpoint.h"

namespace cograsp {

/// The monotonic clock of every deadline.
using Clock = std::chrono::steady_clock;

/// How long one wait slice lasts before a node re-checks for a signal, a newer
/// spec, a result, a lost peer.
inline constexpr std::chrono::milliseconds kWaitSlice{100};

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

}  // namespace cograsp
