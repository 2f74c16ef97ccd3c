#include "voxflow/sortlast/composite_schedule.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "voxflow/sortlast/visibility_order.h"

namespace voxflow::sortlast {
namespace {

Rect fullImage(glm::ivec2 size) { return Rect{glm::ivec2(0), size}; }

// Halves along the longer side, so pieces stay compact.
std::pair<Rect, Rect> halve(const Rect& r) {
  Rect a = r, b = r;
  const glm::ivec2 s = r.empty() ? glm::ivec2(0) : r.hi - r.lo;
  if (s.y >= s.x) {
    a.hi.y = b.lo.y = r.lo.y + s.y / 2;
  } else {
    a.hi.x = b.lo.x = r.lo.x + s.x / 2;
  }
  return {a, b};
}

int floorLog2(int n) {
  int d = 0;
  while ((2 << d) <= n) ++d;
  return d;
}

// Binary swap, and radix-k with k = 4 where the tree allows (fourWay): a
// node with two binary levels below it merges its four grandchild groups in
// one round (each rank of a quadruple owns a quarter of what the four hold
// and gets it from the three others), any other node swaps: the two halves
// pair up rank by rank, each pair splits the part both hold and swaps
// halves. Rounds are numbered from the bottom: a merge comes after every
// merge below it. With N not a power of two the deepest sibling pairs first
// fold into one rank (round 0), so every group below is the same size.
struct SwapBuilder {
  const KdPartition& p;
  glm::vec3 eye;
  CompositePlan& plan;
  std::vector<Rect> held;
  int leafDepth;
  bool folds;
  bool fourWay;

  struct Groups {
    std::vector<int> ranks;  // in position order
    std::size_t nextRound = 0;
  };

  std::vector<Transfer>& round(std::size_t r) {
    if (plan.rounds.size() <= r) plan.rounds.resize(r + 1);
    return plan.rounds[r];
  }

  Groups visit(int index) {
    const KdNode& n = p.nodes[index];
    const std::size_t afterFolds = folds ? 1 : 0;
    if (n.isLeaf()) return {{n.rank}, afterFolds};
    const KdNode& l = p.nodes[n.left];
    const KdNode& r = p.nodes[n.right];
    if (folds && l.isLeaf() && r.isLeaf() && n.depth == leafDepth) {
      round(0).push_back({r.rank, l.rank, fullImage(plan.size), !leftInFront(n, eye)});
      held[r.rank] = Rect{};
      return {{l.rank}, afterFolds};
    }
    const int levelsBelow = leafDepth - n.depth;
    if (!fourWay || levelsBelow % 2 == 1) return swap(n);
    // Four groups in position order (left-left, left-right, right-left,
    // right-right) and their order front to back.
    const std::array<int, 4> nodes{l.left, l.right, r.left, r.right};
    std::array<Groups, 4> g;
    std::size_t at = 0;
    for (int k = 0; k < 4; ++k) {
      g[k] = visit(nodes[k]);
      at = std::max(at, g[k].nextRound);
    }
    const bool leftFirst = leftInFront(n, eye);
    const std::array<int, 2> inLeft = leftInFront(l, eye) ? std::array<int, 2>{0, 1} : std::array<int, 2>{1, 0};
    const std::array<int, 2> inRight = leftInFront(r, eye) ? std::array<int, 2>{2, 3} : std::array<int, 2>{3, 2};
    std::array<int, 4> order{};
    const auto& first = leftFirst ? inLeft : inRight;
    const auto& second = leftFirst ? inRight : inLeft;
    order = {first[0], first[1], second[0], second[1]};
    std::array<int, 4> position{};
    for (int k = 0; k < 4; ++k) position[order[k]] = k;
    for (std::size_t i = 0; i < g[0].ranks.size(); ++i) {
      std::array<int, 4> q{};
      for (int k = 0; k < 4; ++k) {
        if (g[k].ranks.size() != g[0].ranks.size())
          throw std::logic_error("radix-k: the k-d tree's quarters hold " + std::to_string(g[k].ranks.size()) + " and " +
                                 std::to_string(g[0].ranks.size()) + " groups");
        q[k] = g[k].ranks[i];
      }
      const auto [top, bottom] = halve(held[q[0]]);
      const auto [p0, p1] = halve(top);
      const auto [p2, p3] = halve(bottom);
      const std::array<Rect, 4> part{p0, p1, p2, p3};
      for (int owner = 0; owner < 4; ++owner) {
        // As direct send: those in front nearest first, then those behind,
        // so that what the owner holds is always a run of neighbours.
        for (int k = position[owner] - 1; k >= 0; --k) round(at).push_back({q[order[k]], q[owner], part[owner], true});
        for (int k = position[owner] + 1; k < 4; ++k) round(at).push_back({q[order[k]], q[owner], part[owner], false});
      }
      for (int k = 0; k < 4; ++k) held[q[k]] = part[k];
    }
    Groups out{{}, at + 1};
    for (const Groups& each : g) out.ranks.insert(out.ranks.end(), each.ranks.begin(), each.ranks.end());
    return out;
  }

  Groups swap(const KdNode& n) {
    Groups a = visit(n.left), b = visit(n.right);
    if (a.ranks.size() != b.ranks.size())
      throw std::logic_error("binary swap: the k-d tree's halves hold " + std::to_string(a.ranks.size()) + " and " +
                             std::to_string(b.ranks.size()) + " groups");
    const bool leftFront = leftInFront(n, eye);
    const std::size_t at = std::max(a.nextRound, b.nextRound);
    for (std::size_t i = 0; i < a.ranks.size(); ++i) {
      const auto [keepA, keepB] = halve(held[a.ranks[i]]);
      held[a.ranks[i]] = keepA;
      held[b.ranks[i]] = keepB;
      round(at).push_back({b.ranks[i], a.ranks[i], keepA, !leftFront});
      round(at).push_back({a.ranks[i], b.ranks[i], keepB, leftFront});
    }
    a.ranks.insert(a.ranks.end(), b.ranks.begin(), b.ranks.end());
    return {a.ranks, at + 1};
  }
};

}  // namespace

Rect intersect(const Rect& a, const Rect& b) {
  Rect r{glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
  return r.empty() ? Rect{} : r;
}

Rect unite(const Rect& a, const Rect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return Rect{glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)};
}

CompositePlan planDirectSend(int ranks, glm::ivec2 size, const std::vector<int>& order) {
  CompositePlan plan;
  plan.size = size;
  plan.ranks = ranks;
  plan.rounds.resize(1);
  plan.finalRegion.resize(ranks);
  std::vector<int> position(ranks);
  for (int i = 0; i < ranks; ++i) position[order[i]] = i;
  for (int s = 0; s < ranks; ++s) {
    const Rect band{glm::ivec2(0, static_cast<int>(static_cast<long long>(size.y) * s / ranks)),
                    glm::ivec2(size.x, static_cast<int>(static_cast<long long>(size.y) * (s + 1) / ranks))};
    plan.finalRegion[s] = band;
    // The owner holds its own layer; those in front come nearest first, each
    // in front of what it holds, then those behind, nearest first: what it
    // holds is always a run of neighbours in the order, as "over" needs.
    for (int k = position[s] - 1; k >= 0; --k) plan.rounds[0].push_back({order[k], s, band, true});
    for (int k = position[s] + 1; k < ranks; ++k) plan.rounds[0].push_back({order[k], s, band, false});
  }
  return plan;
}

static CompositePlan planSwaps(const KdPartition& partition, glm::vec3 eye, glm::ivec2 size, bool fourWay) {
  const int n = partition.rankCount();
  CompositePlan plan;
  plan.size = size;
  plan.ranks = n;
  const int leafDepth = floorLog2(n);
  const bool folds = (1 << leafDepth) != n;
  SwapBuilder b{partition, eye, plan, std::vector<Rect>(n, fullImage(size)), leafDepth, folds, fourWay};
  b.visit(0);
  plan.finalRegion = b.held;
  return plan;
}

CompositePlan planBinarySwap(const KdPartition& partition, glm::vec3 eye, glm::ivec2 size) {
  return planSwaps(partition, eye, size, false);
}

CompositePlan planRadixK(const KdPartition& partition, glm::vec3 eye, glm::ivec2 size) {
  return planSwaps(partition, eye, size, true);
}

std::optional<Schedule> scheduleFromName(std::string_view name) {
  for (Schedule s : {Schedule::BinarySwap, Schedule::RadixK, Schedule::DirectSend})
    if (name == scheduleName(s)) return s;
  return std::nullopt;
}

std::string_view scheduleName(Schedule schedule) {
  switch (schedule) {
    case Schedule::BinarySwap: return "binary-swap";
    case Schedule::RadixK: return "radix-k";
    case Schedule::DirectSend: return "direct-send";
  }
  return "binary-swap";
}

CompositePlan planSchedule(Schedule schedule, const KdPartition& partition, glm::vec3 eye, glm::ivec2 size) {
  switch (schedule) {
    case Schedule::RadixK: return planRadixK(partition, eye, size);
    case Schedule::DirectSend: return planDirectSend(partition.rankCount(), size, frontToBack(partition, eye));
    case Schedule::BinarySwap: break;
  }
  return planBinarySwap(partition, eye, size);
}

Layer runPlan(const CompositePlan& plan, std::vector<Layer> layers, CompositeOp op, Traffic* traffic) {
  if (static_cast<int>(layers.size()) != plan.ranks)
    throw std::invalid_argument("runPlan: " + std::to_string(layers.size()) + " layers for a plan of " +
                                std::to_string(plan.ranks) + " ranks");
  Traffic local;
  Traffic& t = traffic ? *traffic : local;
  t.bytesSent.assign(plan.ranks, 0);
  t.messages.assign(plan.ranks, 0);
  t.gatherBytes.assign(plan.ranks, 0);
  // What each rank may hold that is not empty: known to every rank from the
  // rectangles exchanged up front and the plan, so sender and receiver agree
  // on what is sent (and on sending nothing) without asking.
  std::vector<Rect> visible(plan.ranks);
  for (int r = 0; r < plan.ranks; ++r) visible[r] = visibleRect(layers[r], fullImage(plan.size), op);
  for (const auto& round : plan.rounds) {
    std::vector<Piece> pieces;
    pieces.reserve(round.size());
    for (const auto& tr : round) {
      pieces.push_back(cut(layers[tr.from], intersect(visible[tr.from], tr.region)));
      if (!pieces.back().rect.empty()) {
        t.bytesSent[tr.from] += pieces.back().bytes();
        ++t.messages[tr.from];
      }
    }
    for (std::size_t i = 0; i < round.size(); ++i) {
      combine(layers[round[i].to], pieces[i], op, round[i].senderInFront);
      visible[round[i].to] = unite(visible[round[i].to], pieces[i].rect);
    }
  }
  Layer result(plan.size, op);
  for (int r = 0; r < plan.ranks; ++r) {
    const Piece piece = cut(layers[r], intersect(visible[r], plan.finalRegion[r]));
    if (piece.rect.empty()) continue;
    if (r != plan.root) {
      t.bytesSent[r] += piece.bytes();
      t.gatherBytes[r] += piece.bytes();
      ++t.messages[r];
    }
    combine(result, piece, op, true);
  }
  return result;
}

}  // namespace voxflow::sortlast
