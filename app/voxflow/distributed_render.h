#pragma once
// `mpirun -np N voxflow render --distributed WORKSPACE`: every rank loads the
// same workspace, and before it is evaluated the network is rewired around
// its one RayCaster:
//
//   source -> KeepBrick -> RayCaster -> SortLastComposite -> (what followed)
//
// KeepBrick splits the volume among the ranks (sortlast/kd_partition.h).
// Where a VolumeSource feeds only the RayCaster, the source reads only this
// rank's brick and ghost layers (io/part_read.h) and the ranks agree on the
// data range; otherwise KeepBrick cuts that box out of the whole volume as a
// volume of its own. Either way the rank's memory and GPU texture are the
// box's. KeepBrick then sets the RayCaster's region to the brick, on the whole
// volume's lattice; SortLastComposite composites
// the ranks' pictures over MPI (binary swap, radix-k or direct send:
// --compositing; in visibility order from the
// camera), so that on rank 0 the processors after the ray caster (cross-hair,
// edges, legends) see the picture of the whole volume; rank 0 writes the PNGs.
// DVR by "over", isosurfaces by depth, MIP by the ray's maximum and MinIP
// by its minimum (RayCaster::regionKeys).
#include <optional>
#include <string>

#include "voxflow/sortlast/composite_schedule.h"

namespace voxflow {
class Network;
}

namespace voxflow::cli {

struct DistributedRender {
  int rank = 0;
  int ranks = 1;
  int ghost = 2;  // sortlast::kGhostForGradients
  sortlast::Schedule compositing = sortlast::Schedule::BinarySwap;  // --compositing
};

// Whether this voxflow was built with MPI.
bool distributedAvailable();

// MPI for the life of the object (MPI_Init, MPI_Finalize); throws
// std::runtime_error in a voxflow built without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }

 private:
  int rank_ = 0;
  int ranks_ = 1;
};

// Rewires `net` as above; returns why it cannot be (no RayCaster, two, ...).
std::optional<std::string> rewireForSortLast(Network& net, const DistributedRender& setup);

}  // namespace voxflow::cli
