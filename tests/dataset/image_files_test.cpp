// Image files of a dataset folder against bytes written here from YARP's rules (ImageFile.cpp:
// "P6\n<w> <h>\n255\n" + rows, "P5" for grey, and for depth two size_t (height, width) then the
// floats), and every refusal: other netpbm kinds, maxval, comments, sizes that do not match the
// file (declared sizes never allocated), unknown extensions.
#include "vtloc/dataset/image_files.h"

#include <cstring>

#include "dataset_files.h"
#include "vtloc/dataset/dataset_error.h"

namespace vtloc::test {
namespace {

namespace vd = vtloc::dataset;
namespace vp = vtloc::ports;

class ImageFiles : public DatasetFiles {};

TEST_F(ImageFiles, NamesAndExtensionsAreTheDumpers) {
  EXPECT_EQ(vd::image_file_name(12, ".ppm"), "00000012.ppm");
  EXPECT_EQ(vd::image_file_name(123456789, ".float"), "123456789.float");
  EXPECT_EQ(vd::image_extension(vp::VOCAB_PIXEL_RGB), ".ppm");
  EXPECT_EQ(vd::image_extension(vp::VOCAB_PIXEL_MONO), ".pgm");
  EXPECT_EQ(vd::image_extension(vp::VOCAB_PIXEL_MONO_FLOAT), ".float");
  EXPECT_THROW(vd::image_extension(vp::VOCAB_PIXEL_BGR), std::invalid_argument);
}

TEST_F(ImageFiles, WritesTheBytesYarpWrites) {
  const vp::Image rgb{vp::VOCAB_PIXEL_RGB, 2, 1, {1, 2, 3, 4, 5, 6}};
  vd::write_image_file(root_ / "a.ppm", rgb);
  EXPECT_EQ(read(root_ / "a.ppm"), std::string("P6\n2 1\n255\n\x01\x02\x03\x04\x05\x06", 17));
  const vp::Image grey{vp::VOCAB_PIXEL_MONO, 1, 2, {9, 10}};
  vd::write_image_file(root_ / "b.pgm", grey);
  EXPECT_EQ(read(root_ / "b.pgm"), std::string("P5\n1 2\n255\n\x09\x0a", 13));
  vp::Image depth{vp::VOCAB_PIXEL_MONO_FLOAT, 3, 1, {}};
  const float values[3] = {0.5f, 1.25f, -2.0f};
  depth.bytes.resize(sizeof values);
  std::memcpy(depth.bytes.data(), values, sizeof values);
  vd::write_image_file(root_ / "c.float", depth);
  std::string expected(16, '\0');
  expected[0] = 1;  // height
  expected[8] = 3;  // width
  expected.append(reinterpret_cast<const char*>(values), sizeof values);
  EXPECT_EQ(read(root_ / "c.float"), expected);
  for (const auto* name : {"a.ppm", "b.pgm", "c.float"}) {
    const vp::Image back = vd::read_image_file(root_ / name);
    const vp::Image& sent = name[0] == 'a' ? rgb : name[0] == 'b' ? grey : depth;
    EXPECT_EQ(back, sent) << name;
  }
}

TEST_F(ImageFiles, ReadsHeadersWithCommentsAndAnyWhitespace) {
  const auto path = write("x.pgm", "P5 # from a camera tool\n2\t1\n255\n\x07\x08");
  const vp::Image image = vd::read_image_file(path);
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.bytes, (std::vector<std::uint8_t>{7, 8}));
}

TEST_F(ImageFiles, RefusesWhatItCannotReadNamingTheFile) {
  const auto refused = [&](const std::string& name, const std::string& bytes,
                           const std::string& why) {
    const auto path = write(name, bytes);
    try {
      vd::read_image_file(path);
      ADD_FAILURE() << name << " was read";
    } catch (const vd::DatasetError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused("ascii.ppm", "P3\n1 1\n255\n1 2 3\n", "not a binary");
  refused("deep.pgm", "P5\n1 1\n65535\n\x01\x02", "maxval");
  refused("short.ppm", "P6\n2 2\n255\nabc", "needs 12");
  refused("long.pgm", "P5\n1 1\n255\nab", "needs 1");
  refused("cut.ppm", "P6\n2", "malformed");
  // A header declaring a huge image over a few bytes: refused without allocating it.
  refused("huge.ppm", "P6\n60000 60000\n255\nxyz", "needs 10800000000");
  refused("huge.float", std::string("\xff\xff\xff\xff\x00\x00\x00\x00", 8) + std::string(8, '\1'),
          "is not an image's");
  refused("image.png", "\x89PNG", "not an image file");
  EXPECT_THROW(vd::read_image_file(root_ / "missing.ppm"), vd::DatasetError);
}

}  // namespace
}  // namespace vtloc::test
