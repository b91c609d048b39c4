#pragma once
/// @file
/// SIGINT/SIGTERM turned into a flag others can wait on (signal-safe).

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

namespace cograsp {
namespace dds {

/// While alive, SIGINT and SIGTERM request shutdown instead of killing the
/// process. The handler only stores the signal number and writes one byte to a
/// pipe (both async-signal-safe); a watcher thread turns that into a condition
/// others wait on and runs the registered callbacks (e.g. Participant::Interrupt).
/// At most one instance per process.
class ShutdownSignal {
 public:
  /// Unregisters its callback when destroyed (RAII handle of OnRequest).
  class Registration {
   public:
    /// Empty registration.
    Registration() = default;
    /// Unregisters; waits for the callback if it is running.
    ~Registration();
    Registration(Registration&& other) noexcept;
    Registration& operator=(Registration&& other) noexcept;
    Registration(const Registration&) = delete;
    Registration& operator=(const Registration&) = delete;

   private:
    friend class ShutdownSignal;
    Registration(ShutdownSignal* owner, int id) : owner_(owner), id_(id) {}
    ShutdownSignal* owner_ = nullptr;
    int id_ = 0;
  };

  /// Installs the handlers; throws std::logic_error if another instance lives,
  /// std::runtime_error if the pipe or handlers cannot be set up.
  ShutdownSignal();
  /// Restores the previous handlers and stops the watcher thread.
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  /// True once a signal arrived or Request() was called and every callback
  /// registered with OnRequest has run.
  bool requested() const;
  /// The signal that requested shutdown (SIGINT/SIGTERM), 0 for Request() or none.
  int signal_number() const;
  /// Waits up to `timeout` for a request; true if shutdown is requested.
  bool WaitFor(std::chrono::milliseconds timeout) const;
  /// Requests shutdown as a signal would (thread-safe, also signal-safe).
  void Request();
  /// Runs `callback` on the watcher thread when shutdown is requested (at once,
  /// on the calling thread, if it already was). Keep the Registration alive as
  /// long as the callback's captures are, and no longer than this object. Do
  /// not call OnRequest from inside a callback.
  [[nodiscard]] Registration OnRequest(std::function<void()> callback);

 private:
  void Watch();
  void Notify();
  void Unregister(int id);

  int pipe_read_ = -1;
  int pipe_write_ = -1;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  bool requested_ = false;  // guarded by mutex_
  std::map<int, std::function<void()>> callbacks_;  // guarded by mutex_
  int next_id_ = 1;
  std::mutex callback_run_mutex_;  // held while callbacks run
  std::thread watcher_;
};

}  // namespace dds
}  // namespace cograsp
