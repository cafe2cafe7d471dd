#include "monitor/send_budget.h"

#include <algorithm>

namespace scorpius::cli {

SendBudget::SendBudget(double perSecond, double burst)
    : rate_(perSecond), burst_(std::max(1.0, burst)), tokens_(burst_) {}

bool SendBudget::admit(std::size_t datagrams, double now_s) {
  if (rate_ <= 0) return true;
  if (!started_) {
    started_ = true;
    last_s_ = now_s;
  }
  if (now_s > last_s_) {
    tokens_ = std::min(burst_, tokens_ + (now_s - last_s_) * rate_);
    last_s_ = now_s;
  }
  const double need = std::min(static_cast<double>(datagrams), burst_);
  if (tokens_ < need) return false;
  tokens_ -= static_cast<double>(datagrams);
  return true;
}

}  // namespace scorpius::cli
