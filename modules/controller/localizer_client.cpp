#include "localizer_client.h"

#include <cmath>

namespace vtloc::controller {

LocalizerClient::LocalizerClient(std::string local_name, std::string server,
                                 ports::PortOptions options)
    : local_name_(std::move(local_name)), server_(std::move(server)), options_(options) {}

LocalizerClient::~LocalizerClient() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (open_) client_.close();
}

LocalizerReply LocalizerClient::call(const std::string& request,
                                     std::chrono::milliseconds timeout) {
  std::lock_guard<std::mutex> lock(mutex_);
  LocalizerReply r;
  if (!open_) {
    client_.open(local_name_, options_);
    open_ = true;
  }
  std::string why;
  if (!connected_) {
    connected_ = client_.connect(server_, &why);
    if (!connected_) {
      r.why = "localizer not reachable at " + server_ + (why.empty() ? "" : " (" + why + ")");
      return r;
    }
  }
  client_.setTimeout(timeout);
  if (!client_.write(ports::Bottle::fromString(request), r.reply, &why)) {
    connected_ = false;  // connect again next time (the localizer may have restarted)
    r.why = "localizer not reachable at " + server_ + (why.empty() ? "" : " (" + why + ")");
    return r;
  }
  r.reachable = true;
  const std::string head = r.reply.get(0).asString();
  r.ok = head == "ok";
  if (!r.ok) {
    r.why = r.reply.size() > 1 ? r.reply.get(1).asString() : r.reply.toString();
    if (r.why.empty()) r.why = r.reply.toString();
  }
  return r;
}

std::optional<LocalizerEstimate> LocalizerClient::estimate(std::string& why, bool& reachable) {
  const LocalizerReply r = call("get-estimate", std::chrono::milliseconds(5000));
  reachable = r.reachable;
  if (!r.ok) {
    why = r.why;
    return std::nullopt;
  }
  // [ok] x y z qx qy qz qw phi theta psi steps
  const ports::Bottle& b = r.reply;
  if (b.size() < 12) {
    why = "unexpected get-estimate reply: " + b.toString();
    return std::nullopt;
  }
  double v[7];
  for (int i = 0; i < 7; ++i) {
    v[i] = b.get(static_cast<std::size_t>(i + 1)).asFloat64();
    if (!std::isfinite(v[i])) {
      why = "non-finite estimate: " + b.toString();
      return std::nullopt;
    }
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (!(q.norm() > 0.5)) {
    why = "estimate with a degenerate quaternion: " + b.toString();
    return std::nullopt;
  }
  LocalizerEstimate e;
  e.pose.position = {v[0], v[1], v[2]};
  e.pose.orientation = q.normalized();
  e.steps = b.get(11).asInt64();
  return e;
}

}  // namespace vtloc::controller
