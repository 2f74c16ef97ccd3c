#include "distributed/mpi_compositor.h"

#include <algorithm>
#include <memory>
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

// An MPI type for the pixels of `rect` in a picture of `size` pixels of
// `floats` floats each (the colours: 4, the keys: 1), rows top to bottom:
// a rectangle of the layer sent from or received into the layer itself.
class RectType {
 public:
  RectType(const Rect& rect, glm::ivec2 size, int floats) {
    const int sizes[2] = {size.y, size.x * floats};
    const int part[2] = {rect.hi.y - rect.lo.y, (rect.hi.x - rect.lo.x) * floats};
    const int starts[2] = {rect.lo.y, rect.lo.x * floats};
    check(MPI_Type_create_subarray(2, sizes, part, starts, MPI_ORDER_C, MPI_FLOAT, &type_), "Type_create_subarray");
    check(MPI_Type_commit(&type_), "Type_commit");
  }
  ~RectType() { MPI_Type_free(&type_); }
  RectType(const RectType&) = delete;
  RectType& operator=(const RectType&) = delete;
  MPI_Datatype get() const { return type_; }

 private:
  MPI_Datatype type_ = MPI_DATATYPE_NULL;
};

// A rectangle of a layer as one message straight from the layer: its
// colours, then its keys (the order of a Piece's data, compositing.h), as a
// struct of the two rectangles at their addresses (sent from MPI_BOTTOM).
class LayerRectType {
 public:
  LayerRectType(const Layer& layer, const Rect& rect)
      : colors_(rect, layer.size, 4), keys_(rect, layer.size, 1) {
    MPI_Aint addresses[2];
    check(MPI_Get_address(&layer.color[0].r, &addresses[0]), "Get_address");
    check(MPI_Get_address(layer.key.data(), &addresses[1]), "Get_address");
    const int lengths[2] = {1, 1};
    MPI_Datatype types[2] = {colors_.get(), keys_.get()};
    check(MPI_Type_create_struct(2, lengths, addresses, types, &type_), "Type_create_struct");
    check(MPI_Type_commit(&type_), "Type_commit");
  }
  ~LayerRectType() { MPI_Type_free(&type_); }
  LayerRectType(const LayerRectType&) = delete;
  LayerRectType& operator=(const LayerRectType&) = delete;
  MPI_Datatype get() const { return type_; }

 private:
  RectType colors_, keys_;
  MPI_Datatype type_ = MPI_DATATYPE_NULL;
};

// A transfer goes as bands of whole rows of at most kBandPixels pixels, and
// a receiver holds kRingSlots of them at a time (2 x 640 KB): enough to
// keep one band arriving while the last is combined.
constexpr std::size_t kBandPixels = 32768;
constexpr std::size_t kRingSlots = 2;

std::vector<Rect> bands(const Rect& r) {
  const int width = r.hi.x - r.lo.x;
  const int rows = std::max(1, static_cast<int>(kBandPixels) / width);
  std::vector<Rect> out;
  for (int y = r.lo.y; y < r.hi.y; y += rows) out.push_back(Rect{{r.lo.x, y}, {r.hi.x, std::min(r.hi.y, y + rows)}});
  return out;
}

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

  std::vector<float> ring;  // kRingSlots band buffers, used again every round
  int tag = 0;
  for (const auto& round : plan.rounds) {
    ++tag;
    std::vector<Rect> rects(round.size());
    for (std::size_t i = 0; i < round.size(); ++i) rects[i] = sortlast::intersect(visible[round[i].from], round[i].region);
    // Every transfer goes in bands of rows (bands()), so that a receiver
    // needs only a small ring of band buffers, touched once and used again
    // for every band: a buffer for a whole transfer is megabytes of fresh
    // memory, whose first touch cost more than its transfer
    // (docs/performance.md). Bands of one sender and tag arrive in the
    // order they were sent (MPI does not overtake).
    // Bands go straight from the layer, unless this rank also combines into
    // what it sends this round: then from copies cut first, so that nothing
    // waits for its sends before it receives (which could deadlock).
    bool overlaps = false;
    for (std::size_t i = 0; i < round.size(); ++i)
      for (std::size_t j = 0; j < round.size(); ++j)
        if (round[i].to == me && round[j].from == me && !sortlast::intersect(rects[i], rects[j]).empty()) overlaps = true;
    std::vector<MPI_Request> sends;
    std::vector<std::unique_ptr<LayerRectType>> outgoing;
    std::vector<sortlast::Piece> copies;
    std::vector<std::pair<std::size_t, Rect>> arriving;  // (transfer, band), in plan order
    for (std::size_t i = 0; i < round.size(); ++i) {
      const auto& tr = round[i];
      if (rects[i].empty() || (tr.from != me && tr.to != me)) continue;
      for (const Rect& band : bands(rects[i])) {
        if (tr.from == me) {
          sends.emplace_back();
          if (overlaps) {
            copies.push_back(sortlast::cut(layer, band));
            check(MPI_Isend(copies.back().data.data(), count(copies.back().data.size()), MPI_FLOAT, tr.to, tag, comm,
                            &sends.back()),
                  "Isend");
          } else {
            outgoing.push_back(std::make_unique<LayerRectType>(layer, band));
            check(MPI_Isend(MPI_BOTTOM, 1, outgoing.back()->get(), tr.to, tag, comm, &sends.back()), "Isend");
          }
          t.bytesSent += static_cast<std::size_t>(band.pixels()) * sortlast::kBytesPerPixel;
          ++t.messages;
        }
        if (tr.to == me) arriving.emplace_back(i, band);
      }
    }
    // The bands are combined in plan order ("over" of several senders
    // depends on it), each as soon as it is in.
    const std::size_t slots = std::min(kRingSlots, arriving.size());
    std::size_t slot = 0;  // floats: a band, at most kBandPixels unless a row is wider
    for (const auto& a : arriving) slot = std::max(slot, static_cast<std::size_t>(a.second.pixels()) * 5);
    if (ring.size() < slots * slot) ring.resize(slots * slot);
    std::vector<MPI_Request> receives(slots, MPI_REQUEST_NULL);
    const auto post = [&](std::size_t j) {
      const Rect& band = arriving[j].second;
      check(MPI_Irecv(ring.data() + (j % slots) * slot, count(static_cast<std::size_t>(band.pixels()) * 5),
                      MPI_FLOAT, round[arriving[j].first].from, tag, comm, &receives[j % slots]),
            "Irecv");
    };
    for (std::size_t j = 0; j < slots; ++j) post(j);
    for (std::size_t j = 0; j < arriving.size(); ++j) {
      check(MPI_Wait(&receives[j % slots], MPI_STATUS_IGNORE), "Wait");
      const auto& [i, band] = arriving[j];
      sortlast::combine(layer, band, ring.data() + (j % slots) * slot, op, round[i].senderInFront);
      if (j + slots < arriving.size()) post(j + slots);
    }
    check(MPI_Waitall(count(sends.size()), sends.data(), MPI_STATUSES_IGNORE), "Waitall");
    for (std::size_t i = 0; i < round.size(); ++i)
      if (!rects[i].empty()) visible[round[i].to] = sortlast::unite(visible[round[i].to], rects[i]);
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
  // Each final part goes straight from the sender's layer into the root's
  // result (where the result is empty, so the copy is the composite): two
  // messages a part, its colours and its keys, described by MPI types, so
  // nothing is cut or combined.
  std::vector<MPI_Request> requests;
  std::vector<std::unique_ptr<RectType>> types;
  for (int r = 0; r < size; ++r) {
    const Rect part = sortlast::intersect(visible[r], plan.finalRegion[r]);
    if (part.empty() || r == plan.root) continue;  // the root's own part is in place
    types.push_back(std::make_unique<RectType>(part, plan.size, 4));
    types.push_back(std::make_unique<RectType>(part, plan.size, 1));
    const RectType& colors = *types[types.size() - 2];
    const RectType& keys = *types.back();
    if (r == me) {
      requests.resize(requests.size() + 2);
      check(MPI_Isend(&layer.color[0].r, 1, colors.get(), plan.root, tag, comm, &requests[requests.size() - 2]), "Isend");
      check(MPI_Isend(layer.key.data(), 1, keys.get(), plan.root, tag + 1, comm, &requests.back()), "Isend");
      t.bytesSent += static_cast<std::size_t>(part.pixels()) * sortlast::kBytesPerPixel;
      ++t.messages;
    } else if (me == plan.root) {
      requests.resize(requests.size() + 2);
      check(MPI_Irecv(&result.color[0].r, 1, colors.get(), r, tag, comm, &requests[requests.size() - 2]), "Irecv");
      check(MPI_Irecv(result.key.data(), 1, keys.get(), r, tag + 1, comm, &requests.back()), "Irecv");
    }
  }
  check(MPI_Waitall(count(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "Waitall");
  t.seconds = MPI_Wtime() - start;
  return result;
}

}  // namespace voxflow::distributed
