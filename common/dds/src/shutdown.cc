#include "cograsp/dds/shutdown.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace cograsp {
namespace dds {

namespace {

// State the signal handler may touch: lock-free atomics only.
std::atomic<int> g_pipe_write{-1};
std::atomic<int> g_signal_number{0};
std::atomic<bool> g_instance_alive{false};
static_assert(std::atomic<int>::is_always_lock_free, "signal handler needs lock-free atomics");

constexpr char kRequestByte = 'r';
constexpr char kQuitByte = 'q';

struct sigaction g_previous_int;
struct sigaction g_previous_term;

void WriteByte(int fd, char byte) {
  if (fd < 0) return;
  ssize_t written;
  do {
    written = ::write(fd, &byte, 1);
  } while (written < 0 && errno == EINTR);
}

extern "C" void HandleShutdownSignal(int signal_number) {
  const int saved_errno = errno;
  g_signal_number.store(signal_number);
  WriteByte(g_pipe_write.load(), kRequestByte);
  errno = saved_errno;
}

void InstallHandler(int signal_number, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = HandleShutdownSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  if (::sigaction(signal_number, &action, previous) != 0) {
    throw std::runtime_error("shutdown: cannot install the signal handler");
  }
}

}  // namespace

ShutdownSignal::ShutdownSignal() {
  if (g_instance_alive.exchange(true)) {
    throw std::logic_error("shutdown: only one ShutdownSignal may exist at a time");
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    g_instance_alive.store(false);
    throw std::runtime_error("shutdown: cannot create the signal pipe");
  }
  pipe_read_ = fds[0];
  pipe_write_ = fds[1];
  g_signal_number.store(0);
  g_pipe_write.store(pipe_write_);
  watcher_ = std::thread([this] { Watch(); });
  InstallHandler(SIGINT, &g_previous_int);
  InstallHandler(SIGTERM, &g_previous_term);
}

ShutdownSignal::~ShutdownSignal() {
  ::sigaction(SIGINT, &g_previous_int, nullptr);
  ::sigaction(SIGTERM, &g_previous_term, nullptr);
  WriteByte(pipe_write_, kQuitByte);
  watcher_.join();
  g_pipe_write.store(-1);
  ::close(pipe_read_);
  ::close(pipe_write_);
  g_instance_alive.store(false);
}

bool ShutdownSignal::requested() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requested_;
}

int ShutdownSignal::signal_number() const { return g_signal_number.load(); }

bool ShutdownSignal::WaitFor(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return requested_; });
}

void ShutdownSignal::Request() { WriteByte(pipe_write_, kRequestByte); }

ShutdownSignal::Registration ShutdownSignal::OnRequest(std::function<void()> callback) {
  std::lock_guard<std::mutex> run_lock(callback_run_mutex_);  // not while callbacks run
  std::unique_lock<std::mutex> lock(mutex_);
  if (requested_) {
    lock.unlock();
    callback();
    return Registration();
  }
  const int id = next_id_++;
  callbacks_[id] = std::move(callback);
  return Registration(this, id);
}

void ShutdownSignal::Watch() {
  for (;;) {
    char byte = 0;
    const ssize_t got = ::read(pipe_read_, &byte, 1);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0 || byte == kQuitByte) return;
    Notify();
  }
}

void ShutdownSignal::Notify() {
  // Callbacks run first, so that once requested() is true every callback ran.
  std::lock_guard<std::mutex> run_lock(callback_run_mutex_);
  std::vector<std::function<void()>> to_run;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (requested_) return;
    for (auto& entry : callbacks_) to_run.push_back(entry.second);
  }
  for (auto& callback : to_run) callback();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requested_ = true;
  }
  changed_.notify_all();
}

void ShutdownSignal::Unregister(int id) {
  std::lock_guard<std::mutex> run_lock(callback_run_mutex_);
  std::lock_guard<std::mutex> lock(mutex_);
  callbacks_.erase(id);
}

ShutdownSignal::Registration::~Registration() {
  if (owner_ != nullptr) owner_->Unregister(id_);
}

ShutdownSignal::Registration::Registration(Registration&& other) noexcept
    : owner_(other.owner_), id_(other.id_) {
  other.owner_ = nullptr;
}

ShutdownSignal::Registration& ShutdownSignal::Registration::operator=(Registration&& other) noexcept {
  if (this != &other) {
    if (owner_ != nullptr) owner_->Unregister(id_);
    owner_ = other.owner_;
    id_ = other.id_;
    other.owner_ = nullptr;
  }
  return *this;
}

}  // namespace dds
}  // namespace cograsp
