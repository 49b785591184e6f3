#include "bus_monitor.hpp"

#include <fmt/format.h>

#include "bargepilot/messages/channels.hpp"

namespace bargepilot::tools {

BusMonitor::BusMonitor(LcmNode& node) {
  lcm::Subscription* sub = node.raw().subscribeFunction(
      ".*",
      +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, BusMonitor* self) {
        if (channel == "LCM_SELF_TEST") return;
        auto& c = self->channels_[channel];
        const double now = monotonic_s();
        if (c.first_s < 0) c.first_s = now;
        c.last_s = now;
        ++c.messages;
        c.bytes += rbuf->data_size;
      },
      this);
  if (sub != nullptr) sub->setQueueCapacity(LcmNode::kQueueCapacity);
  node.subscribe<heartbeat_t>(channels::kHeartbeat, [this](const heartbeat_t& hb) {
    auto& p = processes_[hb.process];
    const double now = monotonic_s();
    if (p.first_s < 0) p.first_s = now;
    p.last_s = now;
    ++p.heartbeats;
    p.last = hb;
  });
}

std::string BusMonitor::report() const {
  std::string out = fmt::format("{:<12} {:>10} {:>9} {:>10} {:>10} {:>10}  {}\n", "process", "state",
                                "uptime_s", "received", "rejected", "published", "detail");
  for (const auto& [name, p] : processes_) {
    out +=
        fmt::format("{:<12} {:>10} {:>9.1f} {:>10} {:>10} {:>10}  {}\n", name, p.last.state, p.last.uptime_s,
                    p.last.msgs_received, p.last.msgs_rejected, p.last.msgs_published, p.last.detail);
  }
  out += fmt::format("\n{:<18} {:>10} {:>10} {:>12}\n", "channel", "messages", "rate_hz", "bytes");
  for (const auto& [name, c] : channels_) {
    out += fmt::format("{:<18} {:>10} {:>10.1f} {:>12}\n", name, c.messages, c.rate_hz(), c.bytes);
  }
  return out;
}

}  // namespace bargepilot::tools
