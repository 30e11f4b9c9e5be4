// Envelopes of any Portable: the text YARP's PortCore::setEnvelope sends, read back as the
// receiver's type asks (a Bottle envelope is what yarp::os::Header-like user types travel as).
#include "vtloc/ports/envelope.h"

#include <gtest/gtest.h>

#include "local_port_options.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/port.h"

using namespace vtloc::ports;

namespace {
PortOptions local() { return vtloc::ports::test::local_port_options(); }
}  // namespace

TEST(Envelope, TextOfStampBottleAndVector) {
  EXPECT_EQ(envelope_text(Stamp{7, 12.5}), "7 12.5");
  EXPECT_EQ(envelope_text(Bottle::fromString("(frame \"base link\") 3")),
            "(frame \"base link\") 3");
  EXPECT_EQ(envelope_text(Vector{{1.0, -2.5}}), "1.0 -2.5");
  EXPECT_THROW(envelope_text(PointCloudXYZ{1, 1, true, {{1, 2, 3}}}), std::invalid_argument);
}

TEST(Envelope, ReadAsTheReceiverAsks) {
  Stamp s;
  ASSERT_TRUE(envelope_from_text("7 12.5", s));
  EXPECT_EQ(s, (Stamp{7, 12.5}));
  Bottle b;
  ASSERT_TRUE(envelope_from_text("7 12.5", b));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.get(0).asInt32(), 7);
  EXPECT_EQ(b.get(1).asFloat64(), 12.5);
  Vector v;
  ASSERT_TRUE(envelope_from_text("1 2.5 -3", v));
  EXPECT_EQ(v.values, (std::vector<double>{1, 2.5, -3}));
  EXPECT_FALSE(envelope_from_text("", b));
  EXPECT_FALSE(envelope_from_text("frame base", s));  // not a Stamp
  EXPECT_FALSE(envelope_from_text("a b", v));
}

TEST(Envelope, BottleEnvelopeThroughPortAndBufferedPort) {
  BufferedPort<Bottle> r;
  r.setStrict();
  r.open("/r", local());
  Port w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(r.core().contact()));
  w.setEnvelope(Bottle::fromString("(frame \"base link\") 3"));
  ASSERT_TRUE(w.write(Bottle::fromString("hi")));
  ASSERT_NE(r.read(), nullptr);
  Bottle env;
  ASSERT_TRUE(r.getEnvelope(env));
  EXPECT_EQ(env.toString(), "(frame \"base link\") 3");
  EXPECT_EQ(env.findGroup("frame").get(1).asString(), "base link");
  Stamp s;
  EXPECT_FALSE(r.getEnvelope(s));  // that envelope is no Stamp

  // A Stamp envelope read as a Bottle, through a plain Port reader.
  Port pr;
  pr.open("/pr", local());
  BufferedPort<Bottle> bw;
  bw.open("/bw", local());
  ASSERT_TRUE(bw.addOutput(pr.core().contact()));
  bw.setEnvelope(Stamp{4, 0.25});
  bw.prepare() = Bottle::fromString("x");
  bw.writeStrict();
  Bottle got;
  ASSERT_TRUE(pr.read(got));
  Bottle env2;
  ASSERT_TRUE(pr.getEnvelope(env2));
  EXPECT_EQ(env2.toString(), "4 0.25");
  ASSERT_TRUE(pr.getEnvelope(s));
  EXPECT_EQ(s, (Stamp{4, 0.25}));
}
