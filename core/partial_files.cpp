#include "core/partial_files.h"

#include <array>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace chute {
namespace {

// Fixed storage: the handler may only read memory that is never reallocated.
constexpr int slots = 16;
constexpr std::size_t max_path = 4096;
std::array<std::array<char, max_path>, slots> paths{};
// 0 free, 1 claimed (its path being copied), 2 registered (the handler removes its file).
std::array<std::atomic<int>, slots> state{};
std::atomic<bool> installed{false};
// DeferSignals scopes alive, and the first signal they deferred (0: none).
std::atomic<int> deferring{0};
volatile std::sig_atomic_t deferred = 0;
static_assert(std::atomic<int>::is_always_lock_free, "the handler reads a lock-free atomic");

void remove_registered() {
  for (int k = 0; k < slots; ++k)
    if (state[static_cast<std::size_t>(k)].load(std::memory_order_acquire) == 2)
      ::unlink(paths[static_cast<std::size_t>(k)].data()); // async-signal-safe
}

extern "C" void remove_and_reraise(int signal_number) {
  if (deferring.load() > 0 && deferred == 0) {
    deferred = signal_number; // the computation polls it and stops cleanly
    return;
  }
  remove_registered();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

} // namespace

int register_partial_file(const char* path) {
  if (std::strlen(path) >= max_path)
    return -1;
  for (int k = 0; k < slots; ++k) {
    int expected = 0;
    auto& st = state[static_cast<std::size_t>(k)];
    if (!st.compare_exchange_strong(expected, 1, std::memory_order_acq_rel))
      continue;
    std::strncpy(paths[static_cast<std::size_t>(k)].data(), path, max_path - 1);
    st.store(2, std::memory_order_release);
    return k;
  }
  return -1;
}

void release_partial_file(int slot) {
  if (slot >= 0 && slot < slots)
    state[static_cast<std::size_t>(slot)].store(0, std::memory_order_release);
}

void remove_partial_files_on_signals() {
  if (installed.exchange(true))
    return;
  for (const int s : {SIGTERM, SIGINT, SIGHUP})
    std::signal(s, remove_and_reraise);
}

DeferSignals::DeferSignals() {
  remove_partial_files_on_signals();
  deferring.fetch_add(1);
}

DeferSignals::~DeferSignals() {
  deferring.fetch_sub(1);
}

int stop_signal() {
  return deferring.load() > 0 ? static_cast<int>(deferred) : 0;
}

const char* signal_name(int signal_number) {
  switch (signal_number) {
  case SIGTERM:
    return "SIGTERM";
  case SIGINT:
    return "SIGINT";
  case SIGHUP:
    return "SIGHUP";
  default:
    return "a signal";
  }
}

void end_by_signal(int signal_number) {
  remove_registered();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
  // Not reached for a terminating signal; the status a shell gives one otherwise.
  std::_Exit(128 + signal_number);
}

} // namespace chute
