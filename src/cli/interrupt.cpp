#include "cli/interrupt.hpp"

namespace ocmb::cli {

namespace {

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void OnInterrupt(int) { interrupted.store(true); }

}  // namespace

InterruptGuard::InterruptGuard() {
  interrupted.store(false);
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a write to a full pipe resumes instead of failing (a row cut in two);
  // SA_RESETHAND: the second Ctrl-C takes the default action.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_);
}

InterruptGuard::~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }

const std::atomic<bool>* InterruptGuard::flag() const { return &interrupted; }

bool InterruptGuard::raised() const { return interrupted.load(); }

}  // namespace ocmb::cli
