#pragma once
// Ctrl-C during a long scan (docs/scan.md): while an InterruptGuard
// lives, SIGINT raises its flag instead of ending the process, so the scan can
// stop between sets and write what it has (exit code 130). A second Ctrl-C
// ends the process as usual.
#include <atomic>
#include <csignal>

namespace ocmb::cli {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// For ScanOptions::interrupt.
  const std::atomic<bool>* flag() const;
  bool raised() const;

 private:
  struct sigaction previous_ {};
};

}  // namespace ocmb::cli
