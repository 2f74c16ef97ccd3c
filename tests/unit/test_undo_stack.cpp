// The editor's undo history is bounded by bytes as well as by count (issue
// 20, class B): a count alone let 200 snapshots of a 50 MB workspace hold
// 10 GB. The oldest states go first, the current one always stays, and what
// is kept still undoes and redoes in order.
#include <gtest/gtest.h>

#include <string>

#include "undo_stack.h"

using voxflow::editor::UndoStack;

namespace {
std::string state(char c, std::size_t bytes) { return std::string(bytes, c); }
}  // namespace

TEST(UndoStack, KeepsAtMostItsByteBudgetDroppingTheOldestFirst) {
  UndoStack undo(/*capacity=*/100, /*maxBytes=*/1000);
  undo.reset(state('a', 300));
  undo.push(state('b', 300));
  undo.push(state('c', 300));
  EXPECT_EQ(undo.size(), 3u);
  EXPECT_EQ(undo.bytes(), 900u);
  undo.push(state('d', 300));  // 1200 bytes: 'a' goes
  EXPECT_EQ(undo.size(), 3u);
  EXPECT_EQ(undo.bytes(), 900u);
  EXPECT_LE(undo.bytes(), 1000u);
  EXPECT_EQ(undo.current(), state('d', 300));
  EXPECT_EQ(*undo.undo(), state('c', 300));
  EXPECT_EQ(*undo.undo(), state('b', 300));
  EXPECT_FALSE(undo.canUndo());  // 'a' is gone, not restorable
  EXPECT_EQ(*undo.redo(), state('c', 300));
}

TEST(UndoStack, AStateLargerThanTheBudgetIsStillTheCurrentOne) {
  UndoStack undo(100, 1000);
  undo.reset(state('a', 100));
  undo.push(state('b', 5000));
  EXPECT_EQ(undo.size(), 1u);  // everything else went; the current stays
  EXPECT_EQ(undo.current(), state('b', 5000));
  EXPECT_FALSE(undo.canUndo());
  undo.push(state('c', 100));  // the big one goes as soon as it is not current
  EXPECT_EQ(undo.size(), 1u);
  EXPECT_EQ(undo.bytes(), 100u);
}

TEST(UndoStack, ManyLargeSnapshotsStayWithinTheBudget) {
  // 200 snapshots of 1 MB under a 16 MB budget: at most 16 are kept.
  UndoStack undo(200, std::size_t(16) << 20);
  undo.reset(state('x', 1 << 20));
  for (int i = 0; i < 200; ++i) {
    std::string s = state('x', 1 << 20);
    s[0] = static_cast<char>('a' + i % 26);
    s[1] = static_cast<char>('a' + i / 26);
    ASSERT_TRUE(undo.push(std::move(s)));
    ASSERT_LE(undo.bytes(), std::size_t(16) << 20);
  }
  EXPECT_EQ(undo.size(), 16u);
  EXPECT_EQ(undo.index(), 15u);
}

TEST(UndoStack, DroppedRedoStatesGiveBackTheirBytes) {
  UndoStack undo(100, 1000);
  undo.reset(state('a', 200));
  undo.push(state('b', 200));
  undo.push(state('c', 200));
  undo.undo();
  undo.undo();
  EXPECT_EQ(undo.bytes(), 600u);
  undo.push(state('d', 400));  // 'b' and 'c' could be redone; now they cannot
  EXPECT_EQ(undo.size(), 2u);
  EXPECT_EQ(undo.bytes(), 600u);
  EXPECT_FALSE(undo.canRedo());
}

TEST(UndoStack, TheCountStillBoundsSmallStates) {
  UndoStack undo(3, 1 << 20);
  undo.reset("0");
  for (char c = '1'; c <= '9'; ++c) undo.push(std::string(1, c));
  EXPECT_EQ(undo.size(), 3u);
  EXPECT_EQ(undo.current(), "9");
  EXPECT_EQ(*undo.undo(), "8");
}
