#include "interrupt.h"

#include <csignal>

namespace vantage::cli {
namespace {

volatile std::sig_atomic_t g_received = 0;
struct sigaction g_previousInt, g_previousTerm;

void record(int sig) {
  g_received = sig;
}

}  // namespace

InterruptScope::InterruptScope() {
  g_received = 0;
  struct sigaction sa {};
  sa.sa_handler = record;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes in progress complete; the loop checks between frames
  // A SIGINT ignored from the start (a job started with `&` by a script, nohup) stays ignored.
  sigaction(SIGINT, nullptr, &g_previousInt);
  if (g_previousInt.sa_handler != SIG_IGN) sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, &g_previousTerm);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_previousInt, nullptr);
  sigaction(SIGTERM, &g_previousTerm, nullptr);
}

int InterruptScope::received() {
  return g_received;
}

}  // namespace vantage::cli
