#pragma once
// Sort-last rendering, step 4: who sends which part of the picture to whom.
// A plan is rounds of transfers, then a gather to the root; the same plan
// runs in one process (runPlan, for the tests and the benchmarks) and over
// MPI. What a transfer carries is decided from each rank's visible rectangle
// (compositing.h), which every rank knows once the ranks have exchanged those
// rectangles (16 bytes each): a transfer whose part holds nothing is not sent.
//
//   direct send   one round: rank s owns the s-th band of rows, every other
//                 rank sends it that band; N (N - 1) messages, each rank
//                 sending up to the whole image once.
//   binary swap   log2 N rounds over the k-d tree, deepest level first: the
//                 two halves of a node pair up rank by rank, each pair splits
//                 the part both hold and swaps halves, so each rank sends
//                 1/2 + 1/4 + ... of the image and ends with 1/N of it,
//                 composited over the whole subtree. With N not a power of
//                 two the deepest sibling pairs first fold into one rank
//                 (the k-d tree's leaves are at two depths at most).
//   radix-k       binary swap with k = 4 where the tree allows: two levels
//                 of the k-d tree merge in one round, each rank of a group
//                 of four owning a quarter of what the four hold and getting
//                 it from the other three (an odd level swaps in two). Half
//                 the rounds of binary swap (so half the latencies) for 1.5x
//                 its messages; the same bytes, each rank ending with 1/N.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/sortlast/compositing.h"
#include "voxflow/sortlast/kd_partition.h"

namespace voxflow::sortlast {

struct Transfer {
  int from = 0;
  int to = 0;
  Rect region;                // the part of the image sent (what of it the sender saw)
  bool senderInFront = false;  // for Over: the sender's layers are seen first
};

struct CompositePlan {
  glm::ivec2 size{0};
  int ranks = 1;
  // In each round every transfer reads the senders' layers as they were at
  // its start; a receiver combines what it gets in the listed order.
  std::vector<std::vector<Transfer>> rounds;
  // The part of the final image each rank holds at the end (empty: none);
  // the root gathers them.
  std::vector<Rect> finalRegion;
  int root = 0;
};

// `order` is the ranks front to back (visibility_order.h).
CompositePlan planDirectSend(int ranks, glm::ivec2 size, const std::vector<int>& order);
CompositePlan planBinarySwap(const KdPartition& partition, glm::vec3 eye, glm::ivec2 size);
CompositePlan planRadixK(const KdPartition& partition, glm::vec3 eye, glm::ivec2 size);

// The three by name: "binary-swap", "radix-k", "direct-send" (what
// `render --distributed --compositing` takes).
enum class Schedule { BinarySwap, RadixK, DirectSend };
std::optional<Schedule> scheduleFromName(std::string_view name);
std::string_view scheduleName(Schedule schedule);
CompositePlan planSchedule(Schedule schedule, const KdPartition& partition, glm::vec3 eye, glm::ivec2 size);

struct Traffic {
  std::vector<std::size_t> bytesSent;    // per rank, gather included
  std::vector<std::size_t> gatherBytes;  // per rank, to the root at the end
  std::vector<int> messages;           // per rank
};

Rect intersect(const Rect& a, const Rect& b);
Rect unite(const Rect& a, const Rect& b);

// Runs a plan on the ranks' layers in one process and returns the root's
// composited image; `traffic`, if given, counts what each rank sent.
Layer runPlan(const CompositePlan& plan, std::vector<Layer> layers, CompositeOp op, Traffic* traffic = nullptr);

}  // namespace voxflow::sortlast
