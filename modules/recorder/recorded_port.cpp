#include "recorded_port.h"

#include <chrono>

#include "vtloc/dataset/info_log.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/portable.h"

namespace vtloc::recorder {

std::string payload_kind_name(PayloadKind k) {
  return k == PayloadKind::point_cloud ? "point_cloud" : "bottle";
}

std::optional<PayloadKind> payload_kind_from(const std::string& name) {
  if (name == "bottle") return PayloadKind::bottle;
  if (name == "point_cloud") return PayloadKind::point_cloud;
  return std::nullopt;
}

std::string message_text(PayloadKind kind, std::string_view bytes, ports::Dialect d,
                         const ports::BottleLimits& limits) {
  ports::Bottle b;
  if (kind == PayloadKind::point_cloud) {
    ports::PointCloudXYZ cloud;
    ports::read_wire(cloud, bytes, d, limits);
    for (const ports::PointXYZ& p : cloud.points) {
      ports::Bottle& point = b.addList();
      point.addFloat64(p.x);
      point.addFloat64(p.y);
      point.addFloat64(p.z);
    }
    return b.toString();
  }
  ports::read_wire(b, bytes, d, limits);
  return b.toString();
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

RecordedPort::RecordedPort(std::string source, PayloadKind kind, const std::string& local,
                           std::filesystem::path folder, dataset::StampFlags flags,
                           const ports::PortOptions& options, ArrivalHandler on_arrival)
    : source_(std::move(source)),
      local_(local),
      kind_(kind),
      folder_(std::move(folder)),
      flags_(flags),
      dialect_(options.dialect),
      on_arrival_(std::move(on_arrival)),
      writer_(folder_, dataset::kBottleType,
              dataset::stamp_header(flags)) {  // the cloud is recorded as a Bottle too
  limits_.max_bytes = options.max_message_bytes;
  port_.setReader([this](const ports::Message& msg, ports::Bottle*) {
    Arrival a{wall_now(), msg.envelope, msg.object};
    on_arrival_(*this, std::move(a));
  });
  port_.open(local_, options);
}

RecordedPort::~RecordedPort() { port_.close(); }

bool RecordedPort::maintain(const ports::NameClient& names) {
  if (!port_.isOpen()) return false;
  if (connected_) {
    if (ports::connection_carrier(names, source_, local_)) return true;
    connected_ = false;
    std::lock_guard<std::mutex> lock(mutex_);
    writer_.connection(wall_now(), source_, false);
  }
  const ports::AdminResult r = ports::connect_ports(names, source_, local_, "tcp");
  if (!r.ok) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_error_ = r.message;
    return false;
  }
  connected_ = true;
  std::lock_guard<std::mutex> lock(mutex_);
  last_error_.clear();
  writer_.connection(wall_now(), source_, true);
  return true;
}

void RecordedPort::close(const ports::NameClient& names) {
  if (connected_) {
    (void)ports::disconnect_ports(names, source_, local_);
    connected_ = false;
    std::lock_guard<std::mutex> lock(mutex_);
    writer_.connection(wall_now(), source_, false);
  }
  port_.close();
}

std::string RecordedPort::write(const Arrival& a) {
  std::optional<ports::Stamp> envelope;
  if (!a.envelope.empty()) {
    try {
      envelope = ports::Stamp::fromText(a.envelope);
    } catch (const std::exception&) {
      // not a Stamp: recorded as a message without one, as the dumper's getEnvelope fails
    }
  }
  std::string text;
  try {
    text = message_text(kind_, a.object, dialect_, limits_);
  } catch (const std::exception& e) {
    ++undecodable_;
    return std::string("not a ") + (kind_ == PayloadKind::bottle ? "Bottle" : "point cloud") +
           ": " + e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  writer_.record(dataset::line_stamps(flags_, envelope, a.rx_time), text);
  return "";
}

void RecordedPort::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  writer_.flush();
}

std::uint64_t RecordedPort::records() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writer_.records();
}

std::string RecordedPort::last_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

}  // namespace vtloc::recorder
