// Dataset folders written by hand (as yarpdatadumper writes them) read back; bad and truncated
// lines skipped with their numbers; half-written folders refused with the file and line; the
// writer's files compared with the text the dumper would write; the folder naming rules.
#include "vtloc/dataset/dataset_reader.h"

#include <gtest/gtest.h>

#include "dataset_files.h"
#include "vtloc/dataset/dataset_error.h"
#include "vtloc/dataset/dataset_folder.h"
#include "vtloc/dataset/dataset_writer.h"

namespace vd = vtloc::dataset;
namespace vp = vtloc::ports;

using DatasetReader = vtloc::test::DatasetFiles;

namespace {
const std::string kInfo =
    "Type: Bottle;\nStamp: rx;\n[1712345677.000000] /robot/state:o [connected]\n";
}

TEST_F(DatasetReader, ReadsRecordsAndSkipsBadAndTruncatedLines) {
  write("rec/info.log", kInfo);
  write("rec/data.log",
        "0 1712345678.000000 (0.1 0.2 0.3) \"left hand\"\n"
        "1 1712345678.010000 (0.1 0.2 0.4) \"left hand\"\n"
        "2 1712345678.0200 (0.1 0.2\n"  // unbalanced: skipped
        "3 1712345678.030000 ((1 2) (3 4))\n"
        "4 1712345678.04");  // killed mid-write
  const vd::Dataset d = vd::load_dataset(root_ / "rec");
  EXPECT_EQ(d.info.source, "/robot/state:o");
  ASSERT_EQ(d.records.size(), 3u);
  EXPECT_EQ(d.records[0].seq, 0);
  EXPECT_EQ(d.records[1].message.get(1).asString(), "left hand");
  EXPECT_EQ(d.records[2].seq, 3);
  EXPECT_EQ(d.records[2].line, 4u);
  EXPECT_DOUBLE_EQ(d.records[2].stamps[0], 1712345678.03);
  ASSERT_EQ(d.skipped.size(), 2u);
  EXPECT_EQ(d.skipped[0].line, 3u);
  EXPECT_NE(d.skipped[0].reason.find("not Bottle text"), std::string::npos);
  EXPECT_EQ(d.skipped[1].line, 5u);
  EXPECT_NE(d.skipped[1].reason.find("truncated"), std::string::npos);
  EXPECT_TRUE(d.truncated);
}

TEST_F(DatasetReader, HalfWrittenFoldersNameTheFile) {
  write("a/info.log", kInfo);  // no data.log
  try {
    vd::load_dataset(root_ / "a");
    FAIL();
  } catch (const vd::DatasetError& e) {
    EXPECT_EQ(e.file(), root_ / "a" / "data.log");
    EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos);
  }
  write("b/info.log", "Type: Bottle;\nStamp: rx;\n");  // the source never connected
  write("b/data.log", "");
  try {
    vd::load_dataset(root_ / "b");
    FAIL();
  } catch (const vd::DatasetError& e) {
    EXPECT_EQ(e.file(), root_ / "b" / "info.log");
    EXPECT_EQ(e.line(), 3u);
  }
  write("c/info.log", "Type: Image:png;\nStamp: rx;\n[1.000000] /cam [connected]\n");
  write("c/data.log", "0 1.000000 00000000.png [rgb]\n");
  try {
    vd::load_dataset(root_ / "c");
    FAIL();
  } catch (const vd::DatasetError& e) {
    EXPECT_EQ(e.line(), 1u);
    EXPECT_NE(std::string(e.what()).find("Image:png"), std::string::npos);
  }
}

TEST_F(DatasetReader, TwoStampColumnsFromTheHeader) {
  write("r/info.log", "Type: Bottle;\nStamp: tx+rx;\n[1.000000] /a [connected]\n");
  write("r/data.log", "9 1.500000 1.500300 hello\n");
  const vd::Dataset d = vd::load_dataset(root_ / "r");
  ASSERT_EQ(d.records.size(), 1u);
  EXPECT_EQ(d.records[0].stamps.size(), 2u);
  EXPECT_EQ(d.records[0].message.toString(), "hello");
}

TEST_F(DatasetReader, TheWriterWritesWhatTheDumperWrites) {
  {
    vd::DatasetWriter w(root_ / "out" / "a_o", vd::kBottleType, vd::StampHeader::rx);
    w.connection(1712345677.5, "/a:o", true);
    w.record({4, {1712345678.25}}, "(1 2 3) \"a b\"");
    w.record({-1, {1712345678.5}}, "");
    w.connection(1712345679.0, "/a:o", false);
    w.flush();
    EXPECT_EQ(w.records(), 2u);
  }
  EXPECT_EQ(read(root_ / "out" / "a_o" / "info.log"),
            "Type: Bottle;\nStamp: rx;\n[1712345677.500000] /a:o [connected]\n"
            "[1712345679.000000] /a:o [disconnected]\n");
  EXPECT_EQ(read(root_ / "out" / "a_o" / "data.log"),
            "4 1712345678.250000 (1 2 3) \"a b\"\n-1 1712345678.500000 \n");
  const vd::Dataset d = vd::load_dataset(root_ / "out" / "a_o");
  ASSERT_EQ(d.records.size(), 2u);
  EXPECT_EQ(d.records[0].message.get(1).asString(), "a b");
  EXPECT_TRUE(d.records[1].message.empty());
}

TEST_F(DatasetReader, FolderNamesAndDiscovery) {
  EXPECT_EQ(vd::port_folder("/vtloc-simulator/cloud:o"), "vtloc-simulator/cloud_o");
  EXPECT_EQ(vd::port_folder("/a*b?c|d>e<f"), "a_b_c_d_e_f");
  EXPECT_THROW(vd::port_folder("/a/../b"), std::invalid_argument);
  EXPECT_THROW(vd::port_folder("/"), std::invalid_argument);
  std::filesystem::create_directories(root_ / "s");
  EXPECT_EQ(vd::unused_folder(root_, "s"), root_ / "s_00001");
  EXPECT_EQ(vd::unused_folder(root_, "t"), root_ / "t");
  write("rec/sim/cloud_o/info.log", kInfo);
  write("rec/sim/cloud_o/data.log", "");
  write("rec/a/info.log", kInfo);
  write("rec/a/data.log", "");
  write("rec/b/info.log", kInfo);  // no data.log: not a dataset
  const auto found = vd::find_datasets(root_ / "rec");
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], root_ / "rec" / "a");
  EXPECT_EQ(found[1], root_ / "rec" / "sim" / "cloud_o");
}
