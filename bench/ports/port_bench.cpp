// vtloc-port-bench: loopback throughput (msgs/s, MB/s) and one-way latency (median, p99) of
// Port and BufferedPort for 100-byte Bottles and 100 kB point clouds, with 1 and 4 readers.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/port.h"

using namespace vtloc::ports;
using Clock = std::chrono::steady_clock;

namespace {

const char* kHelp =
    "Usage: vtloc-port-bench [--messages N] [--cloud-messages N] [--samples N] [--json]\n"
    "Loopback benchmark of vtloc ports (in one process, over TCP on 127.0.0.1):\n"
    "throughput (messages/s, MB/s) and one-way latency (median, p99) for 100-byte Bottles\n"
    "and 100 kB XYZ point clouds, 1 and 4 readers, Port (lockstep) and BufferedPort\n"
    "(strict writes to strict readers). Progress goes to stderr.\n"
    "  --messages N        small messages per throughput run (default 20000)\n"
    "  --cloud-messages N  clouds per throughput run (default 2000)\n"
    "  --samples N         latency samples per run (default 2000)\n"
    "  --json              print the results as JSON instead of a table\n";

// Time since start in ns, stored in messages so readers can compute one-way latency.
std::int64_t now_ns() {
  static const Clock::time_point t0 = Clock::now();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
}

void stamp(Bottle& b, std::int64_t t) { b[0] = Value::makeInt64(t); }
std::int64_t stamp_of(const Bottle& b) { return b.get(0).asInt64(); }
void stamp(PointCloudXYZ& c, std::int64_t t) {
  // The time travels in the first two points (exactly representable halves of 32 bits).
  c.points[0].x = static_cast<float>(t & 0xFFFF);
  c.points[0].y = static_cast<float>((t >> 16) & 0xFFFF);
  c.points[0].z = static_cast<float>((t >> 32) & 0xFFFF);
}
std::int64_t stamp_of(const PointCloudXYZ& c) {
  return static_cast<std::int64_t>(c.points[0].x) |
         (static_cast<std::int64_t>(c.points[0].y) << 16) |
         (static_cast<std::int64_t>(c.points[0].z) << 32);
}

Bottle small_message() {
  Bottle b;
  b.add(Value::makeInt64(0));
  b.addString(std::string(76, 'x'));  // 8 + 12 + 4+4+76 = 104 bytes on the wire
  return b;
}
PointCloudXYZ cloud_message() {
  PointCloudXYZ c;
  c.width = 6250;  // 100 kB of points
  for (int i = 0; i < c.width; ++i) c.points.push_back({i * 0.001f, -i * 0.002f, 0.5f});
  return c;
}

PortOptions local() {
  PortOptions o;
  o.register_name = false;
  o.max_pending = 64;
  return o;
}

struct Sink {
  std::atomic<long> received{0};
  std::mutex m;
  std::condition_variable cv;
  std::vector<double> latencies_us;
  bool record = false;
  void got(std::int64_t sent) {
    if (record) {
      std::lock_guard<std::mutex> lk(m);
      latencies_us.push_back((now_ns() - sent) / 1000.0);
    }
    received.fetch_add(1);
    std::lock_guard<std::mutex> lk(m);
    cv.notify_all();
  }
  void wait_for(long n) {
    std::unique_lock<std::mutex> lk(m);
    cv.wait(lk, [&] { return received.load() >= n; });
  }
};

struct Result {
  std::string payload, port;
  int readers = 0;
  std::size_t bytes = 0;
  double msgs_per_s = 0, mb_per_s = 0, median_us = 0, p99_us = 0;
};

template <typename T>
std::size_t wire_size(const T& v) {
  std::string s;
  write_wire(v, s, default_dialect());
  return s.size();
}

// One configuration: `buffered` selects BufferedPort on both ends.
template <typename T>
Result run(const T& proto, const std::string& payload, bool buffered, int readers, long messages,
           long samples) {
  Sink sink;
  std::vector<std::unique_ptr<Port>> plain;
  std::vector<std::unique_ptr<BufferedPort<T>>> buf;
  std::vector<Contact> contacts;
  for (int k = 0; k < readers; ++k) {
    std::string name = "/bench/in" + std::to_string(k);
    if (buffered) {
      auto p = std::make_unique<BufferedPort<T>>();
      p->setStrict();
      p->open(name, local());
      p->useCallback([&](T& v) { sink.got(stamp_of(v)); });
      contacts.push_back(p->core().contact());
      buf.push_back(std::move(p));
    } else {
      auto p = std::make_unique<Port>();
      p->setReader([&](const Message& m, Bottle*) {
        T v;
        read_wire(v, m.object, default_dialect(), {});
        sink.got(stamp_of(v));
      });
      p->open(name, local());
      contacts.push_back(p->core().contact());
      plain.push_back(std::move(p));
    }
  }
  Port wplain;
  BufferedPort<T> wbuf;
  if (buffered) {
    wbuf.open("/bench/out", local());
    for (auto& c : contacts) wbuf.addOutput(c);
  } else {
    wplain.open("/bench/out", local());
    for (auto& c : contacts) wplain.addOutput(c);
  }
  T msg = proto;
  auto send = [&] {
    if (buffered) {
      wbuf.prepare() = msg;
      stamp(wbuf.prepare(), now_ns());
      wbuf.writeStrict();
    } else {
      stamp(msg, now_ns());
      wplain.write(msg);
    }
  };
  // Throughput: back to back, every reader must receive every message.
  long warm = std::min<long>(100, messages);
  for (long i = 0; i < warm; ++i) send();
  sink.wait_for(warm * readers);
  long base = sink.received.load();
  auto t0 = Clock::now();
  for (long i = 0; i < messages; ++i) send();
  sink.wait_for(base + messages * readers);
  double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  // Latency: one message in flight at a time.
  sink.record = true;
  for (long i = 0; i < samples; ++i) {
    long before = sink.received.load();
    send();
    sink.wait_for(before + readers);
  }
  sink.record = false;
  Result r;
  r.payload = payload;
  r.port = buffered ? "BufferedPort" : "Port";
  r.readers = readers;
  r.bytes = wire_size(proto);
  r.msgs_per_s = messages / secs;
  r.mb_per_s = r.msgs_per_s * r.bytes * readers / 1e6;
  std::vector<double> lat = sink.latencies_us;
  std::sort(lat.begin(), lat.end());
  if (!lat.empty()) {
    r.median_us = lat[lat.size() / 2];
    r.p99_us = lat[std::min(lat.size() - 1, lat.size() * 99 / 100)];
  }
  if (buffered) {
    wbuf.close();
    for (auto& p : buf) p->close();
  } else {
    wplain.close();
    for (auto& p : plain) p->close();
  }
  return r;
}

long parse_count(const char* s, const char* what) {
  char* end = nullptr;
  long v = std::strtol(s, &end, 10);
  if (*end != '\0' || v <= 0) {
    std::fprintf(stderr, "vtloc-port-bench: %s needs a positive integer, got '%s'\n", what, s);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  long messages = 20000, cloud_messages = 2000, samples = 2000;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "vtloc-port-bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--messages") {
      messages = parse_count(next(), "--messages");
    } else if (a == "--cloud-messages") {
      cloud_messages = parse_count(next(), "--cloud-messages");
    } else if (a == "--samples") {
      samples = parse_count(next(), "--samples");
    } else if (a == "--json") {
      json = true;
    } else {
      std::fprintf(stderr, "vtloc-port-bench: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  set_log_level(LogLevel::quiet);
  std::vector<Result> results;
  const Bottle small = small_message();
  const PointCloudXYZ cloud = cloud_message();
  for (bool buffered : {false, true}) {
    for (int readers : {1, 4}) {
      std::fprintf(stderr, "vtloc-port-bench: %s, %d reader(s), bottle...\n",
                   buffered ? "BufferedPort" : "Port", readers);
      results.push_back(run(small, "bottle100B", buffered, readers, messages, samples));
      std::fprintf(stderr, "vtloc-port-bench: %s, %d reader(s), cloud...\n",
                   buffered ? "BufferedPort" : "Port", readers);
      results.push_back(
          run(cloud, "cloud100kB", buffered, readers, cloud_messages, std::min(samples, 500L)));
    }
  }
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (auto& r : results)
      j.push_back({{"payload", r.payload},
                   {"port", r.port},
                   {"readers", r.readers},
                   {"bytes", r.bytes},
                   {"msgs_per_s", r.msgs_per_s},
                   {"mb_per_s", r.mb_per_s},
                   {"latency_median_us", r.median_us},
                   {"latency_p99_us", r.p99_us}});
    std::cout << j.dump(2) << std::endl;
    return 0;
  }
  std::printf("%-11s %-13s %7s %8s %12s %10s %12s %10s\n", "payload", "port", "readers", "bytes",
              "msgs/s", "MB/s", "median us", "p99 us");
  for (auto& r : results)
    std::printf("%-11s %-13s %7d %8zu %12.0f %10.1f %12.1f %10.1f\n", r.payload.c_str(),
                r.port.c_str(), r.readers, r.bytes, r.msgs_per_s, r.mb_per_s, r.median_us,
                r.p99_us);
  std::printf(
      "(MB/s counts the bytes delivered to all readers; latency is one-way, writer to reader "
      "callback)\n");
  return 0;
}
