#pragma once
// One recorded source port: a local input port of vtloc-recorder connected from the source
// through the name server, and the dataset folder its messages go to (libs/dataset's writer).
//
// Arrivals are handed to a callback at once (in the connection's thread, as cheap as a copy) and
// written later by write(), from the recorder's writer thread: the dumper's split between its
// port's onRead and its DumpThread, so that a slow disk never slows the sender.
//
// Payloads: PayloadKind::bottle records any message that decodes as a Bottle (Vectors, Stamps,
// lists...) as its toString(); point_cloud decodes a yarp::sig::PointCloud<DataXYZ> (not a
// Bottle on the wire) and records it as the Bottle of (x y z) points that the localizer and the
// viewer accept too, so that the replay is a Bottle any YARP player can send; image and depth
// write each image to a file of the folder and the dumper's "00000012.ppm [rgb]" line, as its
// --type image and --type depth do (libs/dataset image_files.h): image records mono images as
// .pgm and colour ones (rgb, or bgr, rgba, bgra converted) as .ppm, depth float images as .float.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vtloc/dataset/dataset_writer.h"
#include "vtloc/dataset/stamp_policy.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port.h"

namespace vtloc::recorder {

enum class PayloadKind { bottle, point_cloud, image, depth };
std::string payload_kind_name(PayloadKind k);
std::optional<PayloadKind> payload_kind_from(const std::string& name);

/// The info.log type of a kind's folder ("Bottle", "Image", "Depth").
std::string dataset_type(PayloadKind kind);

/// The data.log text of one message body (throws ports::ParseError when it does not decode);
/// an image or depth message is written as file `number` of `folder` first.
std::string message_text(PayloadKind kind, std::string_view bytes, ports::Dialect d,
                         const ports::BottleLimits& limits, const std::filesystem::path& folder,
                         std::uint64_t number);

/// A message as it arrived: the receiver's time, its envelope text and its body.
struct Arrival {
  double rx_time = 0;
  std::string envelope;
  std::string object;
};

/// The receiver's clock as yarp::os::Time::now() (s: the system clock, or $YARP_CLOCK's).
double receiver_now();

class RecordedPort {
 public:
  using ArrivalHandler = std::function<void(RecordedPort&, Arrival&&)>;

  /// Creates `folder` with its info.log and data.log and opens `local` (an input port).
  RecordedPort(std::string source, PayloadKind kind, const std::string& local,
               std::filesystem::path folder, dataset::StampFlags flags,
               const ports::PortOptions& options, ArrivalHandler on_arrival);
  ~RecordedPort();
  RecordedPort(const RecordedPort&) = delete;
  RecordedPort& operator=(const RecordedPort&) = delete;

  /// Connects from the source when not connected (the source may start later), notices a lost
  /// connection; each change is a line in info.log. Returns whether it is connected.
  bool maintain(const ports::NameClient& names);
  /// Disconnects from the source (if connected) and closes the local port: no more arrivals.
  void close(const ports::NameClient& names);

  /// Decodes and writes one arrival (a message that does not decode is counted and skipped;
  /// its reason is returned, "" when written).
  std::string write(const Arrival& a);
  void flush();

  const std::string& source() const { return source_; }
  const std::string& local() const { return local_; }
  PayloadKind kind() const { return kind_; }
  const std::filesystem::path& folder() const { return folder_; }
  bool connected() const { return connected_.load(); }
  std::uint64_t records() const;
  std::uint64_t undecodable() const { return undecodable_.load(); }
  std::string last_error() const;

 private:
  std::string source_, local_;
  PayloadKind kind_;
  std::filesystem::path folder_;
  dataset::StampFlags flags_;
  ports::Dialect dialect_;
  ports::BottleLimits limits_;
  ArrivalHandler on_arrival_;

  mutable std::mutex mutex_;  // guards writer_ and last_error_
  dataset::DatasetWriter writer_;
  std::string last_error_;
  ports::Port port_;
  std::atomic<bool> connected_{false};
  std::atomic<std::uint64_t> undecodable_{0};
};

}  // namespace vtloc::recorder
