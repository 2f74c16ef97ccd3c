#pragma once
// Sort-last compositing over MPI: runs a CompositePlan
// (voxflow/sortlast/composite_schedule.h) with one layer per rank, the same
// plan runPlan runs in one process, so the two give the same picture (the
// tests hold them equal). Only what a rank saw is sent: the ranks first
// exchange their visible rectangles (16 bytes each), after which every rank
// knows every transfer's rectangle, and one that holds nothing is neither
// sent nor waited for.
#include <mpi.h>

#include "voxflow/sortlast/composite_schedule.h"

namespace voxflow::distributed {

struct MpiTraffic {
  std::size_t bytesSent = 0;  // this rank's, gather included
  int messages = 0;
  double seconds = 0;  // wall time of the whole composite on this rank
};

// Every rank of `comm` calls this with its own layer (all the plan's size).
// Returns the composited picture on plan.root, an empty Layer elsewhere.
sortlast::Layer compositeOverMpi(const sortlast::CompositePlan& plan, sortlast::Layer layer, sortlast::CompositeOp op,
                                 MPI_Comm comm, MpiTraffic* traffic = nullptr);

}  // namespace voxflow::distributed
