// SIGINT and SIGTERM during a long command (a scene render): the handler only records the
// signal, and the frame loop stops at the next frame, finishes what it wrote, and exits with
// 128 + the signal (130, 143).
#pragma once

namespace vantage::cli {

class InterruptScope {
 public:
  InterruptScope();   // installs the handlers (SIGINT's unless it was ignored)
  ~InterruptScope();  // restores the previous ones
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // The signal received since, or 0.
  static int received();
};

}  // namespace vantage::cli
