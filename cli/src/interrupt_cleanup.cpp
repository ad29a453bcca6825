#include "bm/cli/interrupt_cleanup.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace bm::cli {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Lock-free atomics are the only shared state a handler may touch. A slot
// holds a malloc'ed copy of the path, or null.
std::atomic<char*> g_paths[InterruptCleanup::kMaxPaths];
// Where the next free slot is looked for first, so that registering the
// outputs of a long run one by one stays linear.
std::atomic<int> g_hint{0};
// Set once a handler has started: from then on a released string is not
// freed, because the handler may be reading it on another thread (the
// process is about to die anyway).
std::atomic<bool> g_handling{false};
std::atomic<int> g_holds{0};
std::atomic<int> g_pending{0};
std::once_flag g_installed;

static_assert(std::atomic<char*>::is_always_lock_free, "signal handlers need lock-free atomics");
static_assert(std::atomic<int>::is_always_lock_free, "signal handlers need lock-free atomics");

void remove_registered() {
  for (std::atomic<char*>& slot : g_paths) {
    if (const char* path = slot.load()) ::unlink(path);
  }
}

// Blocked while a handler runs, so the signal is delivered, and fatal, when
// the handler returns; outside a handler it is delivered at once.
void raise_with_default_action(int signal) {
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  sigaction(signal, &default_action, nullptr);
  raise(signal);
}

extern "C" void on_interrupt(int signal) {
  g_handling.store(true);
  g_pending.store(signal);
  if (g_holds.load() > 0) return;  // the last Hold acts on it
  remove_registered();
  raise_with_default_action(signal);
}

void install_handlers() {
  for (const int signal : kSignals) {
    struct sigaction old {};
    if (sigaction(signal, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL) continue;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    for (const int other : kSignals) sigaddset(&action.sa_mask, other);
    action.sa_flags = SA_RESTART;
    sigaction(signal, &action, nullptr);
  }
}

}  // namespace

int InterruptCleanup::add(const std::string& path) {
  std::call_once(g_installed, install_handlers);
  char* copy = static_cast<char*>(std::malloc(path.size() + 1));
  if (copy == nullptr) throw std::bad_alloc();
  std::memcpy(copy, path.c_str(), path.size() + 1);
  const int start = g_hint.load();
  for (int k = 0; k < kMaxPaths; ++k) {
    const int slot = (start + k) % kMaxPaths;
    char* expected = nullptr;
    if (g_paths[slot].compare_exchange_strong(expected, copy)) {
      g_hint.store((slot + 1) % kMaxPaths);
      return slot;
    }
  }
  std::free(copy);
  throw std::length_error("more than " + std::to_string(kMaxPaths) + " temporary files at once");
}

void InterruptCleanup::release(int slot) {
  if (slot < 0 || slot >= kMaxPaths) return;
  char* path = g_paths[slot].exchange(nullptr);
  if (!g_handling.load()) std::free(path);
}

InterruptCleanup::Hold::Hold() { g_holds.fetch_add(1); }

InterruptCleanup::Hold::~Hold() {
  if (g_holds.fetch_sub(1) != 1) return;
  if (const int signal = g_pending.load()) {
    remove_registered();
    raise_with_default_action(signal);
    ::_exit(128 + signal);  // not reached: the default action ends the process
  }
}

}  // namespace bm::cli
