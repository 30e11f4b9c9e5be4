// Contact persistence against its definition: a point counts once a point within the radius was
// in each of the previous N − 1 sets; a single stray reading never counts; N = 1 passes all.
#include "vtloc/mupf/contact_persistence.h"

#include <gtest/gtest.h>

namespace vtloc::mupf {
namespace {

using geometry::Vector3;

TEST(ContactPersistence, OnlyPointsSeenInTheLastSetsCount) {
  ContactPersistence p({2, 0.005});
  const Vector3 a(0.1, 0, 0), b(0, 0.1, 0), stray(0, 0, 0.3);
  EXPECT_TRUE(p.filter({a, b}).empty());  // nothing before the first set
  // a moved by 3 mm (within the radius), b by 6 mm (not), a stray appears.
  const auto kept = p.filter({a + Vector3(0.003, 0, 0), b + Vector3(0, 0.006, 0), stray});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], a + Vector3(0.003, 0, 0));
  // The stray does not come back: it never counts; the moved b now persisted.
  const auto next = p.filter({a + Vector3(0.003, 0, 0), b + Vector3(0, 0.006, 0)});
  EXPECT_EQ(next.size(), 2u);
}

TEST(ContactPersistence, ThreeReadingsNeedTwoPreviousSetsAndOneIsNoFilter) {
  ContactPersistence three({3, 0.005});
  const Vector3 a(0.1, 0, 0);
  EXPECT_TRUE(three.filter({a}).empty());
  EXPECT_TRUE(three.filter({a}).empty());
  EXPECT_EQ(three.filter({a}).size(), 1u);
  EXPECT_TRUE(three.filter({}).empty());
  EXPECT_TRUE(three.filter({a}).empty());  // the gap breaks the run
  ContactPersistence one({1, 0.005});
  EXPECT_EQ(one.filter({a, Vector3(0, 0, 1)}).size(), 2u);
  EXPECT_THROW(ContactPersistence({0, 0.005}), std::invalid_argument);
  EXPECT_THROW(ContactPersistence({2, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::mupf
