#include "distributed_render.h"

#include <stdexcept>

#include "voxflow/graph/network.h"

#if defined(VOXFLOW_WITH_MPI)
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "distributed/mpi_compositor.h"
#include "volume/volume_source/volume_source.h"
#include "voxflow/io/part_read.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/sortlast/brick_volume.h"
#include "voxflow/sortlast/visibility_order.h"
#endif

namespace voxflow::cli {

#if defined(VOXFLOW_WITH_MPI)
namespace {

// What KeepBrick learns from the volume and SortLastComposite needs.
struct Frame {
  sortlast::KdPartition partition;
  glm::mat4 modelToWorld{1.0f};
  // The VolumeSource's part read (null when the volume comes from elsewhere).
  std::shared_ptr<PartRead> part;
};

// The ranks' boxes cover the whole, so the whole's range is the smallest
// low and the largest high of theirs.
glm::dvec2 wholeRangeOverRanks(glm::dvec2 part) {
  double lo = part.x, hi = part.y;
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return {lo, hi};
}

std::string boxText(const sortlast::Box& b, glm::ivec3 dims) {
  const auto axis = [&](int a) { return std::to_string(b.lo[a]) + ".." + std::to_string(b.hi[a] - 1); };
  return "x " + axis(0) + ", y " + axis(1) + ", z " + axis(2) + " of " + std::to_string(dims.x) + "x" +
         std::to_string(dims.y) + "x" + std::to_string(dims.z);
}

class KeepBrick : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"KeepBrick", "Keep brick", "Distributed",
                                                  "Keeps this rank's brick of the volume (sort-last rendering)."};
  KeepBrick(DistributedRender setup, RayCaster* raycaster, std::shared_ptr<Frame> frame)
      : Processor(processorInfo), setup_(setup), raycaster_(raycaster), frame_(std::move(frame)) {
    addPort(in_);
    addPort(out_);
  }

 protected:
  void process(EvaluationContext&) override {
    const auto volume = in_.data();
    if (!volume) throw std::runtime_error("no volume");
    // The reader read only this rank's box (part_read.h), or the whole.
    const auto& partRead = frame_->part ? frame_->part->read() : std::nullopt;
    const bool isPart = partRead && volume->dimensions() == partRead->box.size();
    const glm::ivec3 wholeDims = isPart ? partRead->wholeDims : volume->dimensions();
    frame_->partition = sortlast::partitionVolume(wholeDims, setup_.ranks);
    frame_->modelToWorld = isPart ? partRead->wholeModelToWorld : volume->modelToWorld();
    const sortlast::Box& brick = frame_->partition.bricks[setup_.rank];
    const sortlast::Box kept = frame_->partition.withGhost(setup_.rank, setup_.ghost);
    if (isPart && !(partRead->box == kept))
      throw std::logic_error("KeepBrick: the reader read another box than this rank's");
    const glm::vec3 dims(wholeDims);
    // The region before the ray caster runs (it is downstream, so it has
    // not yet): the brick in the whole's cube, on the whole's lattice.
    raycaster_->setRegion(std::make_pair(glm::vec3(brick.lo) / dims, glm::vec3(brick.hi) / dims),
                          RayCaster::Lattice{frame_->modelToWorld, wholeDims});
    out_.setData(isPart ? volume : sortlast::cropBox(*volume, kept));
    if (!reported_) {
      reported_ = true;
      std::fprintf(stderr, "rank %d of %d holds %s: %s\n", setup_.rank, setup_.ranks, boxText(kept, wholeDims).c_str(),
                   isPart ? "read only that part" : "read the whole, kept that part");
    }
  }

 private:
  DistributedRender setup_;
  RayCaster* raycaster_;
  std::shared_ptr<Frame> frame_;
  bool reported_ = false;
  VolumeInport in_{"volume", "The whole volume, or this rank's part of it"};
  VolumeOutport out_{"volume", "This rank's brick and ghost layers"};
};

class SortLastComposite : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"SortLastComposite", "Sort-last composite", "Distributed",
                                                  "Composites the ranks' pictures over MPI (binary swap, radix-k or direct send)."};
  SortLastComposite(DistributedRender setup, RayCaster* raycaster, std::shared_ptr<Frame> frame)
      : Processor(processorInfo), setup_(setup), raycaster_(raycaster), frame_(std::move(frame)) {
    addPort(in_);
    addPort(out_);
  }

 protected:
  void process(EvaluationContext&) override {
    const auto image = in_.data();
    if (!image) throw std::runtime_error("no image");
    const auto* mode = static_cast<const OptionProperty*>(raycaster_->property("mode"));
    // MIP by the ray's maximum, MinIP by the maximum of the negated values
    // (RayCaster::regionKeys), the others by depth.
    const sortlast::CompositeOp op = mode->is("iso")         ? sortlast::CompositeOp::NearestDepth
                                     : raycaster_->hasRegionKeys() ? sortlast::CompositeOp::Max
                                                                   : sortlast::CompositeOp::Over;
    const Camera camera = static_cast<const CameraProperty*>(raycaster_->property("camera"))->get();
    const glm::vec3 eyeModel = glm::vec3(glm::inverse(frame_->modelToWorld) * glm::vec4(camera.eye, 1.0f));
    const glm::vec3 eyeVoxel = eyeModel * glm::vec3(frame_->partition.dims);
    const auto plan = sortlast::planSchedule(setup_.compositing, frame_->partition, eyeVoxel, image->size());
    sortlast::Layer layer(image->size(), op);
    layer.color = image->colors();
    // MIP composites by the ray's maximum, the others by depth.
    layer.key = op == sortlast::CompositeOp::Max ? raycaster_->regionKeys() : image->depths();
    if (layer.key.size() != layer.color.size())
      throw std::runtime_error("the RayCaster gave no keys for its MIP picture");
    // MIP: the winner's depth too, as the colour of a second composite by
    // the same keys (a max only selects, so the depth comes through exact).
    sortlast::Layer depthLayer;
    if (op == sortlast::CompositeOp::Max) {
      depthLayer = sortlast::Layer(image->size(), op);
      depthLayer.key = layer.key;
      for (std::size_t i = 0; i < depthLayer.color.size(); ++i)
        if (layer.key[i] != sortlast::emptyKey(op)) depthLayer.color[i] = glm::vec4(image->depths()[i], 0, 0, 0);
    }
    // The wait for the slowest rank's render is measured apart from the
    // composite (docs/performance.md reports both).
    const double arrived = MPI_Wtime();
    MPI_Barrier(MPI_COMM_WORLD);
    const double started = MPI_Wtime();
    distributed::MpiTraffic traffic, depthTraffic;
    const sortlast::Layer whole = distributed::compositeOverMpi(plan, std::move(layer), op, MPI_COMM_WORLD, &traffic);
    sortlast::Layer wholeDepth;
    if (op == sortlast::CompositeOp::Max)
      wholeDepth = distributed::compositeOverMpi(plan, std::move(depthLayer), op, MPI_COMM_WORLD, &depthTraffic);
    const double composite = MPI_Wtime() - started;
    const double render = std::chrono::duration<double>(raycaster_->stats().lastRunTime).count();
    std::fprintf(stderr, "rank %d of %d: rendered its brick in %.3f s, waited %.3f s for the others, composited in "
                 "%.3f s (%s, %zu bytes sent)\n", setup_.rank, setup_.ranks, render, started - arrived, composite,
                 std::string(sortlast::scheduleName(setup_.compositing)).c_str(),
                 traffic.bytesSent + depthTraffic.bytesSent);
    if (setup_.rank != plan.root) {
      out_.setData(image);  // not written: only rank 0's pictures are
      return;
    }
    auto out = std::make_shared<Image>(image->size().x, image->size().y);
    out->colors() = whole.color;
    if (op == sortlast::CompositeOp::Max) {
      for (std::size_t i = 0; i < whole.color.size(); ++i)
        out->depths()[i] = whole.key[i] != sortlast::emptyKey(op) && whole.color[i].a > 0.0f ? wholeDepth.color[i].r : 1.0f;
    } else {
      out->depths() = whole.key;
    }
    out->setDepthRange(image->depthRange());
    out_.setData(std::move(out));
  }

 private:
  DistributedRender setup_;
  RayCaster* raycaster_;
  std::shared_ptr<Frame> frame_;
  ImageInport in_{"image", "This rank's picture of its brick"};
  ImageOutport out_{"image", "On rank 0, the picture of the whole volume"};
};

}  // namespace

bool distributedAvailable() { return true; }

MpiSession::MpiSession() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::optional<std::string> rewireForSortLast(Network& net, const DistributedRender& setup) {
  RayCaster* raycaster = nullptr;
  for (const auto& p : net.processors())
    if (auto* r = dynamic_cast<RayCaster*>(p.get())) {
      if (raycaster) return "--distributed renders a workspace with one RayCaster; this one has '" + raycaster->id() +
                            "' and '" + r->id() + "'";
      raycaster = r;
    }
  if (!raycaster) return "--distributed needs a RayCaster in the workspace, and it has none";
  Inport* volumeIn = raycaster->inport("volume");
  Outport* imageOut = raycaster->outport("image");
  Outport* source = nullptr;
  std::vector<Inport*> consumers;
  for (const Connection& c : net.connections()) {
    if (c.to == volumeIn) source = c.from;
    if (c.from == imageOut) consumers.push_back(c.to);
  }
  if (!source) return "the RayCaster '" + raycaster->id() + "' has no volume connected";
  if (!static_cast<const OptionProperty*>(raycaster->property("opacity"))->is("transfer_function"))
    return "--distributed renders with the transfer function's opacity, and the RayCaster '" + raycaster->id() +
           "' makes its opacity from the whole volume's histogram, which no rank holds: set " + raycaster->id() +
           ".opacity=transfer_function";
  auto frame = std::make_shared<Frame>();
  // A VolumeSource that feeds only the RayCaster reads only each rank's
  // box; anything else (a phantom, a filter between them, other consumers
  // that need the whole) gives the whole volume, and KeepBrick cuts the box.
  auto* volumeSource = dynamic_cast<VolumeSource*>(source->owner());
  const auto connections = net.connections();
  const auto consumerCount = [&](const Outport* out) {
    return std::count_if(connections.begin(), connections.end(), [&](const Connection& c) { return c.from == out; });
  };
  if (volumeSource && source == volumeSource->outport("volume") && consumerCount(source) == 1 &&
      consumerCount(volumeSource->outport("sequence")) == 0) {
    frame->part = std::make_shared<PartRead>(
        [setup](glm::ivec3 dims) { return sortlast::partitionVolume(dims, setup.ranks).withGhost(setup.rank, setup.ghost); },
        wholeRangeOverRanks);
    volumeSource->readOnlyPart(frame->part);
  }
  auto& keep = net.add(std::make_unique<KeepBrick>(setup, raycaster, frame), net.uniqueId("keep_brick"));
  auto& composite = net.add(std::make_unique<SortLastComposite>(setup, raycaster, frame), net.uniqueId("sort_last"));
  net.disconnect(*source, *volumeIn);
  net.connect(*source, *keep.inport("volume"));
  net.connect(*keep.outport("volume"), *volumeIn);
  for (Inport* to : consumers) {
    net.disconnect(*imageOut, *to);
    net.connect(*composite.outport("image"), *to);
  }
  net.connect(*imageOut, *composite.inport("image"));
  return std::nullopt;
}

#else

bool distributedAvailable() { return false; }

MpiSession::MpiSession() {
  throw std::runtime_error("--distributed: this voxflow was built without MPI (install libopenmpi-dev and configure again)");
}

MpiSession::~MpiSession() = default;

std::optional<std::string> rewireForSortLast(Network&, const DistributedRender&) {
  return "this voxflow was built without MPI (install libopenmpi-dev and configure again)";
}

#endif

}  // namespace voxflow::cli
