// Where a filament's capsules go when nodes are inserted (segment_remap.hpp), on the layout a
// beam growing by injection makes: the split capsule [a, b] becomes [a, n], [n, b] (or more
// pieces after several splits) in place, every other capsule keeps its ends.
#include <gtest/gtest.h>

#include "segment_remap.hpp"

namespace {

using tendril::hertz_coulomb::remap_segments;

TEST(SegmentRemap, UnchangedCapsulesAreFoundByTheirEndsAndSplitOnesAsTheirPieces) {
  // A ring of four nodes; capsule 1 = [1, 2] split at the new node 4, capsules after it renumbered.
  const std::vector<std::array<int, 2>> before = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  const std::vector<std::array<int, 2>> after = {{0, 1}, {1, 4}, {4, 2}, {2, 3}, {3, 0}};
  const auto m = remap_segments(before, after, 4);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], (std::vector<int>{0}));
  EXPECT_EQ(m[1], (std::vector<int>{1, 2}));
  EXPECT_EQ(m[2], (std::vector<int>{3}));
  EXPECT_EQ(m[3], (std::vector<int>{4}));
}

TEST(SegmentRemap, SeveralSplitsOfOneCapsuleGiveTheChainInOrder) {
  // [0, 1] split twice in one round (new nodes 3, then 4 between 0 and 3): 0-4-3-1.
  const std::vector<std::array<int, 2>> before = {{0, 1}, {1, 2}};
  const std::vector<std::array<int, 2>> after = {{0, 4}, {4, 3}, {3, 1}, {1, 2}};
  const auto m = remap_segments(before, after, 3);
  EXPECT_EQ(m[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m[1], (std::vector<int>{3}));
}

TEST(SegmentRemap, ACapsuleThatIsGoneOrTurnedAroundHasNoPieces) {
  const std::vector<std::array<int, 2>> before = {{0, 1}, {1, 2}};
  const std::vector<std::array<int, 2>> after = {{1, 0}, {1, 2}};  // [0, 1] reversed: not an insertion
  const auto m = remap_segments(before, after, 3);
  EXPECT_TRUE(m[0].empty());
  EXPECT_EQ(m[1], (std::vector<int>{1}));
  // A chain through an old node is not a split of [0, 2] (only inserted nodes are followed).
  const auto m2 = remap_segments({{0, 2}}, {{0, 1}, {1, 2}}, 3);
  EXPECT_TRUE(m2[0].empty());
}

}  // namespace
