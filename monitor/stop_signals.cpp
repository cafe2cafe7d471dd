#include "monitor/stop_signals.h"

#include <pthread.h>

#include <ctime>

namespace scorpius::cli {

StopSignals::StopSignals() {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set_, &previous_);
}

StopSignals::~StopSignals() {
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

bool StopSignals::requested() {
  if (signal_ != 0) return true;
  const timespec zero{0, 0};
  const int got = sigtimedwait(&set_, nullptr, &zero);
  if (got > 0) signal_ = got;
  return signal_ != 0;
}

}  // namespace scorpius::cli
