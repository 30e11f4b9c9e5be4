// info.log against text written by hand from yarpdatadumper's rules (DumpThread::threadInit and
// writeSource): "Type: Bottle;", "Stamp: rx;|tx;|tx+rx;", "[%.6f] <port> [connected]".
#include "vtloc/dataset/info_log.h"

#include <gtest/gtest.h>

#include "dataset_files.h"
#include "vtloc/dataset/dataset_error.h"

namespace vd = vtloc::dataset;

using InfoLog = vtloc::test::DatasetFiles;

TEST_F(InfoLog, HeaderAndConnectionLines) {
  EXPECT_EQ(vd::info_header("Bottle", vd::StampHeader::rx), "Type: Bottle;\nStamp: rx;\n");
  EXPECT_EQ(vd::info_header("Bottle", vd::stamp_header({.rx_time = true, .tx_time = true})),
            "Type: Bottle;\nStamp: tx+rx;\n");
  EXPECT_EQ(vd::info_header("Bottle", vd::stamp_header({.tx_time = true})),
            "Type: Bottle;\nStamp: tx;\n");
  EXPECT_EQ(vd::info_header("Bottle", vd::stamp_header({})), "Type: Bottle;\nStamp: rx;\n");
  EXPECT_EQ(vd::info_connection_line(1712345678.5, "/sim/cloud:o", true),
            "[1712345678.500000] /sim/cloud:o [connected]\n");
  EXPECT_EQ(vd::info_connection_line(2.0, "/a", false), "[2.000000] /a [disconnected]\n");
}

TEST_F(InfoLog, ReadsTypeStampAndTheFirstSource) {
  const auto f = write("info.log",
                       "Type: Bottle;\n"
                       "Stamp: tx+rx;\n"
                       "[1712345678.123456] /sim/cloud:o [connected]\n"
                       "[1712345690.000001] /sim/cloud:o [disconnected]\n"
                       "[1712345691.000001] /other [connected]\n");
  const vd::InfoLog info = vd::read_info_log(f);
  EXPECT_EQ(info.type, "Bottle");
  EXPECT_EQ(info.stamp, vd::StampHeader::tx_rx);
  EXPECT_EQ(info.source, "/sim/cloud:o");
  EXPECT_EQ(info.connections, 3u);
}

TEST_F(InfoLog, AnOlderDumperWithoutStampLineMeansOneStamp) {
  const vd::InfoLog info =
      vd::read_info_log(write("info.log", "Type: Image;\n[1.000000] /cam [connected]\n"));
  EXPECT_EQ(info.type, "Image");
  EXPECT_EQ(info.stamp, vd::StampHeader::rx);
  EXPECT_EQ(info.source, "/cam");
}

TEST_F(InfoLog, ErrorsNameTheFileAndLine) {
  auto error = [&](const std::string& text) {
    try {
      vd::read_info_log(write("info.log", text));
    } catch (const vd::DatasetError& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  const std::string file = (root_ / "info.log").string();
  EXPECT_EQ(error("").rfind(file + ":1: empty file", 0), 0u) << error("");
  EXPECT_EQ(error("Type Bottle\n").rfind(file + ":1: expected \"Type:", 0), 0u);
  EXPECT_EQ(error("Type: Bottle\n").rfind(file + ":1:", 0), 0u);  // no ';'
  EXPECT_EQ(error("Type: Bottle;\nStamp: sometimes;\n").rfind(file + ":2: expected \"Stamp:", 0),
            0u);
  EXPECT_EQ(error("Type: Bottle;\nStamp: rx;\n").rfind(file + ":3: no \"[<time>] /<port>", 0), 0u)
      << error("Type: Bottle;\nStamp: rx;\n");
  EXPECT_EQ(error("Type: Bottle;\nStamp: rx;\n[1.0] /a [conn").rfind(file + ":3: expected", 0), 0u);
  try {
    vd::read_info_log(root_ / "missing" / "info.log");
    FAIL();
  } catch (const vd::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/info.log: cannot be opened"), std::string::npos);
  }
}
