#include "recorded_port.h"

#include <chrono>
#include <stdexcept>

#include "vtloc/dataset/image_files.h"
#include "vtloc/dataset/info_log.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/image.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/portable.h"
#include "vtloc/ports/time.h"

namespace vtloc::recorder {

std::string payload_kind_name(PayloadKind k) {
  switch (k) {
    case PayloadKind::point_cloud:
      return "point_cloud";
    case PayloadKind::image:
      return "image";
    case PayloadKind::depth:
      return "depth";
    default:
      return "bottle";
  }
}

std::optional<PayloadKind> payload_kind_from(const std::string& name) {
  for (PayloadKind k :
       {PayloadKind::bottle, PayloadKind::point_cloud, PayloadKind::image, PayloadKind::depth}) {
    if (name == payload_kind_name(k)) return k;
  }
  return std::nullopt;
}

std::string dataset_type(PayloadKind kind) {
  if (kind == PayloadKind::image) return dataset::kImageType;
  if (kind == PayloadKind::depth) return dataset::kDepthType;
  return dataset::kBottleType;  // a cloud is recorded as a Bottle too
}

namespace {

// The image to write for an image or depth message: as it came when the file format holds its
// pixels, converted (by the port layer's rules) otherwise.
ports::Image recorded_image(PayloadKind kind, std::string_view bytes, ports::Dialect d,
                            const ports::BottleLimits& limits) {
  ports::Image any;
  ports::read_wire(any, bytes, d, limits);
  if (kind == PayloadKind::depth) {
    if (any.pixel_code != ports::VOCAB_PIXEL_MONO_FLOAT)
      throw std::invalid_argument("a depth port must send float images (dec), not " +
                                  ports::pixel_code_name(any.pixel_code));
    return any;
  }
  if (any.pixel_code == ports::VOCAB_PIXEL_MONO || any.pixel_code == ports::VOCAB_PIXEL_RGB)
    return any;
  ports::ImageRgb rgb;
  ports::read_wire(rgb, bytes, d, limits);  // bgr, rgba, bgra; refuses the rest
  ports::Image out{ports::VOCAB_PIXEL_RGB, rgb.width, rgb.height, {}};
  out.bytes.resize(rgb.pixels.size() * 3);
  for (std::size_t i = 0; i < rgb.pixels.size(); ++i) {
    out.bytes[3 * i] = rgb.pixels[i].r;
    out.bytes[3 * i + 1] = rgb.pixels[i].g;
    out.bytes[3 * i + 2] = rgb.pixels[i].b;
  }
  return out;
}

}  // namespace

std::string message_text(PayloadKind kind, std::string_view bytes, ports::Dialect d,
                         const ports::BottleLimits& limits, const std::filesystem::path& folder,
                         std::uint64_t number) {
  ports::Bottle b;
  if (kind == PayloadKind::image || kind == PayloadKind::depth) {
    const ports::Image image = recorded_image(kind, bytes, d, limits);
    const std::string file =
        dataset::image_file_name(number, dataset::image_extension(image.pixel_code));
    dataset::write_image_file(folder / file, image);
    return file + " [" + ports::pixel_code_name(image.pixel_code) + "]";
  }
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

double receiver_now() { return ports::Time::now(); }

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
      writer_(folder_, dataset_type(kind), dataset::stamp_header(flags)) {
  limits_.max_bytes = options.max_message_bytes;
  port_.setReader([this](const ports::Message& msg, ports::Bottle*) {
    Arrival a{receiver_now(), msg.envelope, msg.object};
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
    writer_.connection(receiver_now(), source_, false);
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
  writer_.connection(receiver_now(), source_, true);
  return true;
}

void RecordedPort::close(const ports::NameClient& names) {
  if (connected_) {
    (void)ports::disconnect_ports(names, source_, local_);
    connected_ = false;
    std::lock_guard<std::mutex> lock(mutex_);
    writer_.connection(receiver_now(), source_, false);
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
  std::lock_guard<std::mutex> lock(mutex_);
  std::string text;
  try {
    text = message_text(kind_, a.object, dialect_, limits_, folder_, writer_.records());
  } catch (const std::exception& e) {
    ++undecodable_;
    return "not recorded as " + payload_kind_name(kind_) + ": " + e.what();
  }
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
