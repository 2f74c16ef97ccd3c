// mpirun -np N sortlast_mpi_check [--bench WxH [SCHEDULE]]: composites
// layers over MPI with direct send, binary swap and radix-k, for every mode
// and several views, and
// checks on rank 0 that the picture is the one the same plan gives in one
// process (runPlan) and the one compositing every pixel in order gives.
// Every rank makes every rank's layer from one seed, so rank 0 knows them
// all. Exit 0 when all agree; 1 with what differs.
//
// --bench WxH [binary-swap|radix-k|direct-send]: times one "over" composite
// of full layers at that size by that schedule (default binary-swap) and
// prints rank 0's seconds, each rank's bytes and messages (JSON).
//
// --pingpong (2 ranks or more; ranks 0 and 1 take part): the per-message
// cost of this machine's MPI transport, measured: for messages of 8 bytes
// to 8 MiB, the best of 20 round trips halved; the latency is the 8-byte
// message's time, the bandwidth the slope between the two largest (JSON). The figures the
// model for many nodes in docs/scale.md starts from.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "distributed/mpi_compositor.h"
#include "sortlast_test_layers.h"
#include "voxflow/sortlast/visibility_order.h"

using namespace voxflow;
using namespace voxflow::sortlast;

namespace {

constexpr Schedule kSchedules[] = {Schedule::DirectSend, Schedule::BinarySwap, Schedule::RadixK};

int bench(glm::ivec2 size, int me, int n, Schedule schedule) {
  const KdPartition p = partitionVolume({256, 256, 256}, n);
  const glm::vec3 eye(128, -600, 128);
  Layer layer(size, CompositeOp::Over);
  for (std::size_t i = 0; i < layer.color.size(); ++i) {
    layer.color[i] = glm::vec4(0.1f, 0.1f, 0.1f, 0.25f);
    layer.key[i] = 0.5f;
  }
  const CompositePlan plan = planSchedule(schedule, p, eye, size);
  distributed::MpiTraffic t;
  MPI_Barrier(MPI_COMM_WORLD);
  distributed::compositeOverMpi(plan, layer, CompositeOp::Over, MPI_COMM_WORLD, &t);
  unsigned long long bytes = t.bytesSent;
  std::vector<unsigned long long> all(n);
  MPI_Gather(&bytes, 1, MPI_UNSIGNED_LONG_LONG, all.data(), 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  if (me == 0) {
    std::printf("{\"schedule\": \"%s\", \"ranks\": %d, \"rounds\": %zu, \"size\": [%d, %d], \"seconds\": %.6f, "
                "\"image_bytes\": %zu, \"bytes_sent\": [",
                std::string(scheduleName(schedule)).c_str(), n, plan.rounds.size(), size.x, size.y, t.seconds,
                static_cast<std::size_t>(size.x) * size.y * kBytesPerPixel);
    for (int r = 0; r < n; ++r) std::printf("%s%llu", r ? ", " : "", all[r]);
    std::printf("]}\n");
  }
  return 0;
}

int pingpong(int me) {
  std::vector<char> buffer(8u << 20);
  std::vector<double> sizes, times;
  for (std::size_t bytes = 8; bytes <= buffer.size(); bytes *= 4) {
    double best = 1e30;
    for (int trip = 0; trip < 20; ++trip) {
      MPI_Barrier(MPI_COMM_WORLD);
      const double start = MPI_Wtime();
      const int count = static_cast<int>(bytes);
      if (me == 0) {
        MPI_Send(buffer.data(), count, MPI_BYTE, 1, 7, MPI_COMM_WORLD);
        MPI_Recv(buffer.data(), count, MPI_BYTE, 1, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      } else if (me == 1) {
        MPI_Recv(buffer.data(), count, MPI_BYTE, 0, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Send(buffer.data(), count, MPI_BYTE, 0, 7, MPI_COMM_WORLD);
      }
      best = std::min(best, (MPI_Wtime() - start) / 2.0);
    }
    sizes.push_back(static_cast<double>(bytes));
    times.push_back(best);
  }
  if (me != 0) return 0;
  // t = a + b * bytes: a from the smallest message, b from the largest two
  // (a least-squares line is pulled by the large ones and gives a noisy a).
  const std::size_t last = sizes.size() - 1;
  const double a = times.front();
  const double b = (times[last] - times[last - 1]) / (sizes[last] - sizes[last - 1]);
  std::printf("{\"latency_us\": %.3f, \"bandwidth_gb_s\": %.3f, \"one_way\": [", a * 1e6, 1e-9 / b);
  for (std::size_t i = 0; i < sizes.size(); ++i)
    std::printf("%s[%.0f, %.3f]", i ? ", " : "", sizes[i], times[i] * 1e6);
  std::printf("]}\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int me = 0, n = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  int failures = 0;
  if (argc == 2 && std::strcmp(argv[1], "--pingpong") == 0) {
    if (n < 2) {
      std::fprintf(stderr, "--pingpong needs at least 2 ranks\n");
      MPI_Finalize();
      return 2;
    }
    pingpong(me);
    MPI_Finalize();
    return 0;
  }
  if ((argc == 3 || argc == 4) && std::strcmp(argv[1], "--bench") == 0) {
    int w = 0, h = 0;
    const std::optional<Schedule> schedule = scheduleFromName(argc == 4 ? argv[3] : "binary-swap");
    if (std::sscanf(argv[2], "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || !schedule) {
      if (me == 0) std::fprintf(stderr, "--bench expects WxH [binary-swap|radix-k|direct-send]\n");
      MPI_Finalize();
      return 2;
    }
    bench({w, h}, me, n, *schedule);
    MPI_Finalize();
    return 0;
  }
  const glm::ivec2 size(29, 19);
  const KdPartition p = partitionVolume({24, 20, 16}, n);
  const glm::vec3 eyes[] = {{12, 10, -90}, {-50, 40, 30}, {60, -20, 8}, {12, 10, 8}};
  unsigned seed = 1;
  for (CompositeOp op : {CompositeOp::Over, CompositeOp::Max, CompositeOp::Min, CompositeOp::NearestDepth})
    for (const glm::vec3& eye : eyes)
      for (Schedule schedule : kSchedules) {
        std::mt19937 random(seed++);
        const auto layers = test::randomLayers(n, size, op, random, 3);  // every third rank sees nothing
        const std::vector<int> order = frontToBack(p, eye);
        const CompositePlan plan = planSchedule(schedule, p, eye, size);
        const Layer got = distributed::compositeOverMpi(plan, layers[me], op, MPI_COMM_WORLD);
        if (me != 0) continue;
        Layer inOrder(size, op);
        for (int r : order) combine(inOrder, cut(layers[r], Rect{glm::ivec2(0), size}), op, false);
        const float vsPlan = test::largestDifference(got, runPlan(plan, layers, op));
        const float vsOrder = test::largestDifference(got, inOrder);
        // The same plan in one process does the same arithmetic in the same order.
        if (vsPlan != 0.0f || vsOrder > 1e-5f) {
          std::printf("FAIL: %d ranks, op %d, %s, eye (%g, %g, %g): differs from runPlan by %g, from in-order by %g\n",
                      n, static_cast<int>(op), std::string(scheduleName(schedule)).c_str(), eye.x, eye.y, eye.z, vsPlan,
                      vsOrder);
          ++failures;
        }
      }
  if (me == 0 && failures == 0) std::printf("ok: %d ranks: MPI compositing equals the plan run in one process\n", n);
  MPI_Bcast(&failures, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return failures ? 1 : 0;
}
