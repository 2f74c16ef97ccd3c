#include "distributed/mpi_compositor.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace voxflow::distributed {
namespace {

using sortlast::Layer;
using sortlast::Piece;
using sortlast::Rect;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI ") + what + " failed (error " + std::to_string(code) + ")");
}

// Pieces can exceed 2^31 floats only for pictures far beyond kMaxImageSide.
int count(std::size_t n) { return static_cast<int>(n); }

// Every pixel of `layer` outside `keep` made empty.
void clearOutside(Layer& layer, const Rect& keep, sortlast::CompositeOp op) {
  const float empty = sortlast::emptyKey(op);
  for (int y = 0; y < layer.size.y; ++y) {
    const bool rowKept = !keep.empty() && y >= keep.lo.y && y < keep.hi.y;
    const int from = rowKept ? keep.lo.x : layer.size.x, to = rowKept ? keep.hi.x : layer.size.x;
    const std::size_t row = layer.at(0, y);
    for (int x = 0; x < layer.size.x; ++x) {
      if (x == from) x = to;
      if (x >= layer.size.x) break;
      layer.color[row + x] = glm::vec4(0.0f);
      layer.key[row + x] = empty;
    }
  }
}

}  // namespace

Layer compositeOverMpi(const sortlast::CompositePlan& plan, Layer layer, sortlast::CompositeOp op, MPI_Comm comm,
                       MpiTraffic* traffic) {
  const double start = MPI_Wtime();
  int me = 0, size = 0;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &size);
  if (size != plan.ranks)
    throw std::invalid_argument("the plan is for " + std::to_string(plan.ranks) + " ranks, the communicator has " +
                                std::to_string(size));
  MpiTraffic local;
  MpiTraffic& t = traffic ? *traffic : local;
  t = MpiTraffic{};
  const Rect full{glm::ivec2(0), plan.size};

  // Everyone's visible rectangle, so that sender and receiver agree on each
  // transfer without a word more (composite_schedule.cpp does the same).
  const Rect mine = sortlast::visibleRect(layer, full, op);
  int own[4] = {mine.lo.x, mine.lo.y, mine.hi.x, mine.hi.y};
  std::vector<int> all(4 * static_cast<std::size_t>(size));
  check(MPI_Allgather(own, 4, MPI_INT, all.data(), 4, MPI_INT, comm), "Allgather");
  std::vector<Rect> visible(size);
  for (int r = 0; r < size; ++r) visible[r] = Rect{{all[4 * r], all[4 * r + 1]}, {all[4 * r + 2], all[4 * r + 3]}};

  int tag = 0;
  for (const auto& round : plan.rounds) {
    ++tag;
    std::vector<MPI_Request> requests;
    std::vector<Piece> outgoing, incoming(round.size());
    std::vector<Rect> rects(round.size());
    for (std::size_t i = 0; i < round.size(); ++i) {
      const auto& tr = round[i];
      rects[i] = sortlast::intersect(visible[tr.from], tr.region);
      if (rects[i].empty()) continue;
      if (tr.from == me) {
        // Moving a Piece keeps its buffer where it is, so a pending send stays valid.
        outgoing.push_back(sortlast::cut(layer, rects[i]));
        requests.emplace_back();
        check(MPI_Isend(outgoing.back().data.data(), count(outgoing.back().data.size()), MPI_FLOAT, tr.to, tag, comm,
                        &requests.back()),
              "Isend");
        t.bytesSent += outgoing.back().bytes();
        ++t.messages;
      }
      if (tr.to == me) {
        incoming[i].rect = rects[i];
        incoming[i].data.resize(static_cast<std::size_t>(rects[i].pixels()) * 5);
        requests.emplace_back();
        check(MPI_Irecv(incoming[i].data.data(), count(incoming[i].data.size()), MPI_FLOAT, tr.from, tag, comm,
                        &requests.back()),
              "Irecv");
      }
    }
    check(MPI_Waitall(count(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "Waitall");
    for (std::size_t i = 0; i < round.size(); ++i) {
      if (rects[i].empty()) continue;
      if (round[i].to == me) sortlast::combine(layer, incoming[i], op, round[i].senderInFront);
      visible[round[i].to] = sortlast::unite(visible[round[i].to], rects[i]);
    }
  }

  // The gather: every rank's final part to the root. The root's own layer
  // becomes the result, its final part already in place and the rest made
  // empty: no new picture-sized buffer, whose first touch (page faults) cost
  // more than the compositing itself (docs/performance.md).
  ++tag;
  Layer result;
  if (me == plan.root) {
    result = std::move(layer);
    clearOutside(result, plan.finalRegion[me], op);
  }
  std::vector<MPI_Request> requests;
  std::vector<Piece> incoming(size);
  Piece outgoing;
  std::vector<Rect> rects(size);
  for (int r = 0; r < size; ++r) {
    rects[r] = sortlast::intersect(visible[r], plan.finalRegion[r]);
    if (rects[r].empty()) continue;
    if (r == me && me == plan.root) {
      // in place already
    } else if (r == me) {
      outgoing = sortlast::cut(layer, rects[r]);
      requests.emplace_back();
      check(MPI_Isend(outgoing.data.data(), count(outgoing.data.size()), MPI_FLOAT, plan.root, tag, comm,
                      &requests.back()),
            "Isend");
      t.bytesSent += outgoing.bytes();
      ++t.messages;
    } else if (me == plan.root) {
      incoming[r].rect = rects[r];
      incoming[r].data.resize(static_cast<std::size_t>(rects[r].pixels()) * 5);
      requests.emplace_back();
      check(MPI_Irecv(incoming[r].data.data(), count(incoming[r].data.size()), MPI_FLOAT, r, tag, comm,
                      &requests.back()),
            "Irecv");
    }
  }
  check(MPI_Waitall(count(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "Waitall");
  if (me == plan.root)
    for (int r = 0; r < size; ++r)
      if (r != me && !rects[r].empty()) sortlast::combine(result, incoming[r], op, true);
  t.seconds = MPI_Wtime() - start;
  return result;
}

}  // namespace voxflow::distributed
