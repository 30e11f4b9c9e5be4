// vtloc-recorder records a test writer's Bottles with Stamps sent at a known rhythm; the files
// are checked line by line against what was sent (the expected lines written here from
// yarpdatadumper's rules: "<seq> <%.6f time> <Bottle text>", -1 and the receiver's time without
// an envelope); vtloc-player replays them into a reader: same contents, order and envelopes,
// inter-arrival times within a tolerance of the recorded ones, halved at speed 2; seek, pause,
// loop; bad lines skipped and counted in status; a half-written folder refused with its file
// and line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>

#include "../integration_ports/rpc_env.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/image.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::test {

namespace vp = vtloc::ports;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kMessages = 20;
constexpr double kPeriod = 0.05;     // s between the sent messages (and their stamps)
constexpr int kWithoutEnvelope = 2;  // the last messages go without one

// The senders' stamps: the wall clock at the first message, in ms, plus the rhythm, so that the
// receiver's stamps of the messages without envelope fall on the same timeline.
double g_base = 0;
double stamp_of(int i) { return g_base + i * kPeriod; }

vp::Bottle message_of(int i) {
  vp::Bottle b;
  b.addInt32(i);
  b.addString("hand " + std::to_string(i) + " says \"hi\"");
  vp::Bottle& l = b.addList();
  l.addFloat64(0.5 * i);
  l.addList().addFloat64(-0.25 * i);
  l.addString("x y");
  return b;
}

std::string fixed6(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Received {
  vp::Bottle message;
  bool has_envelope = false;
  vp::Stamp envelope;
  Clock::time_point at;
};

// A strict reader that notes when each message arrived.
class Reader {
 public:
  Reader(const std::string& name, const vp::PortOptions& o) {
    port_.setStrict();
    port_.open(name, o);
    port_.useCallback([this](vp::Bottle& b) {
      Received r{b, false, {}, Clock::now()};
      r.has_envelope = port_.getEnvelope(r.envelope);
      std::lock_guard<std::mutex> lock(m_);
      got_.push_back(std::move(r));
    });
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(m_);
    return got_.size();
  }
  bool wait_for(std::size_t n, int attempts = 400) {
    for (int i = 0; i < scaled_attempts(attempts); ++i) {
      if (count() >= n) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }
  std::vector<Received> take() {
    std::lock_guard<std::mutex> lock(m_);
    return std::exchange(got_, {});
  }

 private:
  vp::BufferedPort<vp::Bottle> port_;
  std::mutex m_;
  std::vector<Received> got_;
};

}  // namespace

class Dataset : public RpcEnv {
 protected:
  bool wait_state(vp::RpcClient& c, const std::string& state) {
    for (int i = 0; i < scaled_attempts(400); ++i) {
      if (call(c, "status").find("state").asString() == state) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }

  // Records kMessages from /test/src:o into home_/rec/s1 and returns the dataset folder; the
  // receiver's times of the messages without envelope are bounded by rx_lo / rx_hi.
  std::filesystem::path record(double& rx_lo, double& rx_hi) {
    auto recorder =
        start({"vtloc-recorder", "--ports", "/test/src:o", "--output_dir", (home_ / "rec").string(),
               "--session", "s1", "--connect_period", "0.1", "--flush_period", "0.1"});
    vp::BufferedPort<vp::Bottle> src;
    src.open("/test/src:o", port_options());
    EXPECT_TRUE(wait_registered("/vtloc-recorder/rpc"));
    EXPECT_TRUE(wait_connected(addr_, "/test/src:o", "/vtloc-recorder/test/src:o:i"));
    auto wall = [] {
      return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
          .count();
    };
    g_base = std::floor(wall() * 1e3) / 1e3;
    const auto t0 = Clock::now();
    for (int i = 0; i < kMessages; ++i) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(i * kPeriod)));
      if (i == kMessages - kWithoutEnvelope) rx_lo = wall();
      if (i < kMessages - kWithoutEnvelope)
        src.setEnvelope(vp::Stamp{100 + i, stamp_of(i)});
      else
        src.clearEnvelope();
      src.prepare() = message_of(i);
      src.writeStrict();
    }
    src.waitForWrite();
    auto c = rpc_client("/vtloc-recorder/rpc");
    for (int i = 0; i < scaled_attempts(200); ++i) {
      if (call(*c, "status").find("records").asInt64() >= kMessages) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    rx_hi = wall();
    const vp::Bottle stopped = call(*c, "stop");
    EXPECT_EQ(stopped.get(0).asString(), "ok") << stopped.toString();
    EXPECT_EQ(stopped.find("records").asInt64(), kMessages) << stopped.toString();
    call(*c, "quit");
    recorder->wait();
    return home_ / "rec" / "s1" / "test" / "src_o";
  }
};

TEST_F(Dataset, RecordsLineByLineAsTheDumperAndReplaysWithTheRecordedTiming) {
  double rx_lo = 0, rx_hi = 0;
  const auto folder = record(rx_lo, rx_hi);

  // info.log: the dumper's header and the connection line.
  const std::vector<std::string> info = lines_of(file_text(folder / "info.log"));
  ASSERT_GE(info.size(), 4u) << file_text(folder / "info.log");
  EXPECT_EQ(info[0], "Type: Bottle;");
  EXPECT_EQ(info[1], "Stamp: rx;");
  EXPECT_EQ(info[2].front(), '[');
  EXPECT_NE(info[2].find("] /test/src:o [connected]"), std::string::npos) << info[2];
  EXPECT_NE(info.back().find("] /test/src:o [disconnected]"), std::string::npos) << info.back();

  // data.log: one line per message, as sent.
  const std::string data = file_text(folder / "data.log");
  const std::vector<std::string> lines = lines_of(data);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kMessages)) << data;
  EXPECT_EQ(data.back(), '\n');
  for (int i = 0; i < kMessages - kWithoutEnvelope; ++i)
    EXPECT_EQ(lines[i],
              std::to_string(100 + i) + " " + fixed6(stamp_of(i)) + " " + message_of(i).toString());
  EXPECT_EQ(lines[1], "101 " + fixed6(g_base + kPeriod) +
                          " 1 \"hand 1 says \\\"hi\\\"\" (0.5 (-0.25) \"x y\")");
  for (int i = kMessages - kWithoutEnvelope; i < kMessages; ++i) {
    const std::string head = "-1 ";
    ASSERT_EQ(lines[i].rfind(head, 0), 0u) << lines[i];
    const double rx = std::stod(lines[i].substr(head.size()));
    EXPECT_GE(rx, rx_lo - 1e-6);
    EXPECT_LE(rx, rx_hi + 1e-6);
    const std::string rest = lines[i].substr(lines[i].find(' ', head.size()) + 1);
    EXPECT_EQ(rest, message_of(i).toString());
  }

  // Replay on /replay/test/src:o beside the (still open) name of the source.
  auto player =
      start({"vtloc-player", "--dir", (home_ / "rec" / "s1").string(), "--prefix", "/replay"});
  ASSERT_TRUE(wait_registered("/vtloc-player/rpc"));
  Reader reader("/test/reader:i", port_options());
  ASSERT_TRUE(connect("/replay/test/src:o", "/test/reader:i"));
  auto c = rpc_client("/vtloc-player/rpc");
  const vp::Bottle help = call(*c, "help");
  for (const char* word : {"play", "pause", "stop", "seek", "speed", "loop", "status"})
    EXPECT_NE(help.toString().find(std::string("\"") + word), std::string::npos) << word;

  auto check_pass = [&](double speed, const char* label) {
    ASSERT_TRUE(reader.wait_for(kMessages)) << label << ": " << reader.count();
    ASSERT_TRUE(wait_state(*c, "stopped"));
    const std::vector<Received> got = reader.take();
    ASSERT_EQ(got.size(), static_cast<std::size_t>(kMessages)) << label;
    double worst = 0, sum = 0;
    for (int i = 0; i < kMessages; ++i) {
      EXPECT_EQ(got[i].message, message_of(i)) << label << " " << i;
      if (i < kMessages - kWithoutEnvelope) {
        ASSERT_TRUE(got[i].has_envelope) << label << " " << i;
        EXPECT_EQ(got[i].envelope.seq, 100 + i);
        EXPECT_NEAR(got[i].envelope.time, stamp_of(i), 1e-6);  // the dumper's %.6f
      } else {
        EXPECT_FALSE(got[i].has_envelope) << label << " " << i;
      }
      if (i == 0 || i >= kMessages - kWithoutEnvelope) continue;  // the rx stamps: not exact
      const double arrived = std::chrono::duration<double>(got[i].at - got[i - 1].at).count();
      const double error = std::abs(arrived - kPeriod / speed);
      worst = std::max(worst, error);
      sum += error;
    }
    const int intervals = kMessages - kWithoutEnvelope - 1;
    std::printf("[ timing ] %s: inter-arrival error mean %.3f ms, worst %.3f ms (period %.1f ms)\n",
                label, 1e3 * sum / intervals, 1e3 * worst, 1e3 * kPeriod / speed);
    EXPECT_LT(worst, 0.015 * timeout_scale()) << label;
  };

  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  check_pass(1.0, "speed 1");
  vp::Bottle s = call(*c, "status");
  EXPECT_EQ(s.find("sent").asInt64(), kMessages) << s.toString();
  EXPECT_EQ(s.find("finished").asInt64(), 1);
  EXPECT_EQ(s.find("skipped_lines").asInt64(), 0);

  EXPECT_EQ(call(*c, "speed 2").get(0).asString(), "ok");
  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  check_pass(2.0, "speed 2");
  EXPECT_EQ(call(*c, "speed 1").get(0).asString(), "ok");
  EXPECT_EQ(call(*c, "speed 0").get(0).asString(), "fail");

  // seek: the next message is the first at or after the position.
  EXPECT_EQ(call(*c, "seek 0.49").get(0).asString(), "ok");  // message 10 is at 0.5
  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  ASSERT_TRUE(reader.wait_for(kMessages - 10));
  ASSERT_TRUE(wait_state(*c, "stopped"));
  std::vector<Received> got = reader.take();
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kMessages - 10));
  EXPECT_EQ(got.front().envelope.seq, 110);
  EXPECT_EQ(got.front().message, message_of(10));
  EXPECT_EQ(call(*c, "seek -1").get(0).asString(), "fail");

  // pause holds the position; play resumes where it was.
  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  ASSERT_TRUE(reader.wait_for(5));
  EXPECT_EQ(call(*c, "pause").get(0).asString(), "ok");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // one in flight arrives
  const std::size_t at_pause = reader.count();
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_EQ(reader.count(), at_pause);  // nothing while paused
  ASSERT_LT(at_pause, static_cast<std::size_t>(kMessages));
  s = call(*c, "status");
  EXPECT_EQ(s.find("state").asString(), "paused");
  EXPECT_EQ(s.find("sent").asInt64(),
            2 * kMessages + (kMessages - 10) + static_cast<std::int64_t>(at_pause));
  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  ASSERT_TRUE(reader.wait_for(kMessages));
  ASSERT_TRUE(wait_state(*c, "stopped"));
  got = reader.take();
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kMessages));
  for (int i = 0; i < kMessages; ++i) EXPECT_EQ(got[i].message, message_of(i)) << i;
  const double gap = std::chrono::duration<double>(got[at_pause].at - got[at_pause - 1].at).count();
  EXPECT_GE(gap, 0.4) << "the pause is in the timing";

  // loop: after the last message the first comes again.
  EXPECT_EQ(call(*c, "loop on").get(0).asString(), "ok");
  EXPECT_EQ(call(*c, "loop maybe").get(0).asString(), "fail");
  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  ASSERT_TRUE(reader.wait_for(kMessages + 3));
  EXPECT_EQ(call(*c, "stop").get(0).asString(), "ok");
  got = reader.take();
  EXPECT_EQ(got[kMessages - 1].message, message_of(kMessages - 1));
  EXPECT_EQ(got[kMessages].message, message_of(0));
  EXPECT_EQ(got[kMessages + 2].message, message_of(2));
  EXPECT_GE(call(*c, "status").find("loops").asInt64(), 1);

  call(*c, "quit");
  EXPECT_EQ(player->wait(), 0);
}

TEST_F(Dataset, BadLinesAreSkippedAndCountedAndHalfWrittenFoldersRefused) {
  // Written by hand as yarpdatadumper writes (YARP's own files replay the same way).
  const auto dir = home_ / "hand";
  std::filesystem::create_directories(dir / "a");
  std::ofstream(dir / "a" / "info.log")
      << "Type: Bottle;\nStamp: rx;\n[1712345677.000000] /robot/a:o [connected]\n";
  std::ofstream(dir / "a" / "data.log") << "0 10.000000 (1 2 3) \"left hand\"\n"
                                           "1 10.050000 (1 2\n"  // unbalanced
                                           "zz 10.060000 4\n"    // no sequence number
                                           "3 10.100000 ((4 5) (6 7))\n"
                                           "4 10.15";  // killed mid-write
  auto player =
      start({"vtloc-player", "--dir", dir.string(), "--autoplay", "true", "--prefix", "/replay"});
  // The reader connects after the start: the first message may be gone, so loop.
  ASSERT_TRUE(wait_registered("/vtloc-player/rpc"));
  Reader reader("/test/reader:i", port_options());
  ASSERT_TRUE(connect("/replay/robot/a:o", "/test/reader:i"));
  auto c = rpc_client("/vtloc-player/rpc");
  const vp::Bottle s = call(*c, "status");
  EXPECT_EQ(s.find("skipped_lines").asInt64(), 3) << s.toString();
  EXPECT_EQ(s.find("truncated").asInt64(), 1) << s.toString();
  EXPECT_EQ(s.find("messages").asInt64(), 2) << s.toString();
  ASSERT_TRUE(wait_state(*c, "stopped"));
  // "stopped" is reported once the last write is issued: its message may still be on its way
  // (got 3 messages below once in five runs under ctest -j2 without this wait).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  reader.take();
  EXPECT_EQ(call(*c, "play").get(0).asString(), "ok");
  ASSERT_TRUE(reader.wait_for(2));
  ASSERT_TRUE(wait_state(*c, "stopped"));
  const std::vector<Received> got = reader.take();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].message.toString(), "(1 2 3) \"left hand\"");
  EXPECT_EQ(got[1].message.toString(), "((4 5) (6 7))");
  EXPECT_EQ(got[1].envelope.seq, 3);
  call(*c, "quit");
  player->wait();

  // A half-written folder (its source never connected): a located error, no start.
  std::filesystem::create_directories(dir / "b");
  std::ofstream(dir / "b" / "info.log") << "Type: Bottle;\nStamp: rx;\n";
  std::ofstream(dir / "b" / "data.log") << "";
  ChildOptions o;
  o.env = {{"YARP_CONFIG_HOME", home_.string()}};
  o.stderr_path = (home_ / "bad.txt").string();
  ChildProcess bad({(bin_ / "vtloc-player").string(), "--dir", dir.string()}, o);
  EXPECT_NE(bad.wait(), 0);
  const std::string line = file_text(home_ / "bad.txt");
  EXPECT_NE(line.find((dir / "b" / "info.log").string() + ":3: no \"[<time>] /<port>"),
            std::string::npos)
      << line;
}

// Images as the dumper's --type image and --type depth record them: one file per message
// (.ppm for colour, .pgm for grey, .float for depth) named in data.log with the pixel code; the
// player sends them back on their port as images, with their envelopes, and a file that has
// gone bad is skipped and counted.
TEST_F(Dataset, ImagesAreRecordedAsFilesAndReplayedAsImages) {
  const auto out = home_ / "rec";
  auto recorder = start({"vtloc-recorder", "--image_ports", "/test/rgb:o /test/mono:o",
                         "--depth_ports", "/test/depth:o", "--output_dir", out.string(),
                         "--session", "img", "--connect_period", "0.1", "--flush_period", "0.1"});
  vp::BufferedPort<vp::ImageRgb> rgb;
  vp::BufferedPort<vp::ImageMono> mono;
  vp::BufferedPort<vp::ImageFloat> depth;
  rgb.open("/test/rgb:o", port_options());
  mono.open("/test/mono:o", port_options());
  depth.open("/test/depth:o", port_options());
  ASSERT_TRUE(wait_registered("/vtloc-recorder/rpc"));
  for (const char* p : {"/test/rgb:o", "/test/mono:o", "/test/depth:o"})
    ASSERT_TRUE(wait_connected(addr_, p, std::string("/vtloc-recorder") + p + ":i")) << p;
  // Three frames each, every pixel different.
  for (int i = 0; i < 3; ++i) {
    vp::ImageRgb& c = rgb.prepare();
    c.resize(5, 3);
    for (std::size_t k = 0; k < c.pixels.size(); ++k)
      c.pixels[k] = {static_cast<std::uint8_t>(k + i), static_cast<std::uint8_t>(2 * k),
                     static_cast<std::uint8_t>(255 - k)};
    rgb.setEnvelope({10 + i, 100.0 + i});
    rgb.writeStrict();
    vp::ImageMono& m = mono.prepare();
    m.resize(4, 2);
    for (std::size_t k = 0; k < m.pixels.size(); ++k)
      m.pixels[k] = static_cast<std::uint8_t>(7 * k + i);
    mono.setEnvelope({20 + i, 100.0 + i});
    mono.writeStrict();
    vp::ImageFloat& d = depth.prepare();
    d.resize(3, 2);
    for (std::size_t k = 0; k < d.pixels.size(); ++k) d.pixels[k] = 0.5f + 0.125f * k + i;
    depth.setEnvelope({30 + i, 100.0 + i});
    depth.writeStrict();
  }
  rgb.waitForWrite();
  mono.waitForWrite();
  depth.waitForWrite();
  auto c = rpc_client("/vtloc-recorder/rpc");
  for (int i = 0; i < scaled_attempts(200); ++i) {
    if (call(*c, "status").find("records").asInt64() >= 9) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  EXPECT_EQ(call(*c, "stop").find("records").asInt64(), 9);
  call(*c, "quit");
  recorder->wait();

  // The files, as the dumper names and writes them.
  const auto session = out / "img" / "test";
  EXPECT_NE(file_text(session / "rgb_o" / "info.log").find("Type: Image;"), std::string::npos);
  EXPECT_NE(file_text(session / "depth_o" / "info.log").find("Type: Depth;"), std::string::npos);
  const auto rgb_lines = lines_of(file_text(session / "rgb_o" / "data.log"));
  ASSERT_EQ(rgb_lines.size(), 3u);
  EXPECT_EQ(rgb_lines[1], "11 101.000000 00000001.ppm [rgb]");
  EXPECT_EQ(lines_of(file_text(session / "mono_o" / "data.log"))[0],
            "20 100.000000 00000000.pgm [mono]");
  EXPECT_EQ(lines_of(file_text(session / "depth_o" / "data.log"))[2],
            "32 102.000000 00000002.float [dec]");
  const std::string ppm = file_text(session / "rgb_o" / "00000000.ppm");
  ASSERT_EQ(ppm.size(), std::string("P6\n5 3\n255\n").size() + 45);
  EXPECT_EQ(ppm.substr(0, 11), "P6\n5 3\n255\n");
  EXPECT_EQ(static_cast<unsigned char>(ppm[11 + 3 * 4 + 2]), 255 - 4);  // pixel 4's blue
  const std::string flt = file_text(session / "depth_o" / "00000000.float");
  ASSERT_EQ(flt.size(), 16u + 6 * 4);
  std::uint64_t dims[2];
  std::memcpy(dims, flt.data(), 16);
  EXPECT_EQ(dims[0], 2u);  // height first, as YARP's SaveFloatRaw
  EXPECT_EQ(dims[1], 3u);

  // Spoil the second rgb file: the player skips it and says so.
  std::ofstream(session / "rgb_o" / "00000001.ppm", std::ios::trunc) << "P6\n5 3\n255\nshort";
  auto player = start({"vtloc-player", "--dir", (out / "img").string(), "--prefix", "/replay"});
  ASSERT_TRUE(wait_registered("/vtloc-player/rpc"));
  vp::BufferedPort<vp::ImageRgb> rgb_in;
  vp::BufferedPort<vp::ImageFloat> depth_in;
  rgb_in.setStrict();
  depth_in.setStrict();
  rgb_in.open("/test/rgb:i", port_options());
  depth_in.open("/test/depth:i", port_options());
  ASSERT_TRUE(connect("/replay/test/rgb:o", "/test/rgb:i"));
  ASSERT_TRUE(connect("/replay/test/depth:o", "/test/depth:i"));
  auto p = rpc_client("/vtloc-player/rpc");
  EXPECT_EQ(call(*p, "play").get(0).asString(), "ok");
  std::vector<int> rgb_seqs;
  for (int i = 0; i < 2; ++i) {
    const vp::ImageRgb* got = rgb_in.read(true);
    ASSERT_NE(got, nullptr);
    vp::Stamp st;
    ASSERT_TRUE(rgb_in.getEnvelope(st));
    rgb_seqs.push_back(st.seq);
    ASSERT_EQ(got->width, 5);
    ASSERT_EQ(got->height, 3);
    const int frame = st.seq - 10;
    EXPECT_EQ(got->pixels[4].r, 4 + frame);
    EXPECT_EQ(got->pixels[4].b, 255 - 4);
  }
  EXPECT_EQ(rgb_seqs, (std::vector<int>{10, 12}));  // 11 was spoilt
  for (int i = 0; i < 3; ++i) {
    const vp::ImageFloat* got = depth_in.read(true);
    ASSERT_NE(got, nullptr);
    ASSERT_EQ(got->pixels.size(), 6u);
    EXPECT_FLOAT_EQ(got->pixels[5], 0.5f + 0.125f * 5 + i);
  }
  ASSERT_TRUE(wait_state(*p, "stopped"));
  EXPECT_EQ(call(*p, "status").find("bad_images").asInt64(), 1);
  call(*p, "quit");
  player->wait();
}

}  // namespace vtloc::test
