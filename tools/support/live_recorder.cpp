#include "live_recorder.hpp"

#include <algorithm>

#include "bargepilot/messages/channels.hpp"

namespace bargepilot::tools {

LiveRecorder::LiveRecorder(LcmNode& node) : builder_("own") {
  lcm::Subscription* sub = node.raw().subscribeFunction(
      ".*",
      +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, LiveRecorder* self) {
        self->on_event(channel, rbuf->data, rbuf->data_size);
      },
      this);
  // Same queue as the node's own subscriptions: a lockstep burst must not drop states.
  if (sub != nullptr) sub->setQueueCapacity(LcmNode::kQueueCapacity);
  node.subscribe<route_t>(channels::kRoute, [this](const route_t& m) {
    last_route = m;
    have_route = true;
  });
}

void LiveRecorder::on_event(const std::string& channel, const void* data, std::uint32_t size) {
  if (channel == "LCM_SELF_TEST") return;
  const analysis::RunRecord& r = builder_.record();
  const std::size_t own_before = r.own.size();
  const std::size_t status_before = r.autopilot.size();
  if (builder_.add_event(channel, data, size) != analysis::RunRecordBuilder::Result::kDecoded) return;
  if (r.own.size() > own_before) {
    sim_time_s = std::max(sim_time_s, r.own.back().t_s - time_zero_s);
    own_updated = true;
  }
  if (r.autopilot.size() > status_before) {
    last_mode = r.autopilot.back().mode;
    last_status_wall_s = monotonic_s();
  }
}

}  // namespace bargepilot::tools
