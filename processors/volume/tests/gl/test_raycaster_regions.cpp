// Sort-last rendering with the RayCaster: each "rank" renders only the
// samples of its k-d brick (setRegion, on the whole's lattice) from a volume
// cut out of the whole that holds nothing but its brick and ghost layers, and the bricks' pictures, composited in
// visibility order (framework/voxflow/sortlast/), are the picture of the
// whole volume within 2/255. With too few ghost layers the seams show, so
// the check can fail.
#include <gtest/gtest.h>

#include <algorithm>

#include "phantoms/phantom.h"
#include "volume/tests/gl/test_raycaster_support.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/sortlast/brick_volume.h"
#include "voxflow/sortlast/composite_schedule.h"
#include "voxflow/sortlast/visibility_order.h"

namespace voxflow::test {
namespace {

using namespace voxflow::sortlast;

Layer layerOf(const Image& image, CompositeOp op) {
  Layer l(image.size(), op);
  l.color = image.colors();
  l.key = image.depths();
  return l;
}

class RayCasterRegions : public RayCasterGlTest {
 protected:
  // The largest channel difference (of 1) between the whole volume's picture
  // and the composite of `ranks` bricks with `ghost` layers.
  float compositeError(const std::string& mode, const std::string& shading, int ranks, int ghost) {
    const std::shared_ptr<const Volume> whole = makePhantom(Phantom::Heart, 40).step(0);
    build(whole, 56);
    set("mode", mode);
    set("shading", shading);
    set("early_termination", 1.0);  // a ray stops nowhere, neither whole nor in parts
    Camera camera = static_cast<CameraProperty*>(raycaster_->property("camera"))->get();
    camera.eye = glm::vec3(150.0f, 110.0f, 260.0f);  // oblique: every brick plane is seen at an angle
    set("camera", camera);
    const auto reference = render();
    if (!reference) return 1.0f;
    const Image full = *reference;

    const KdPartition p = partitionVolume(whole->dimensions(), ranks);
    const glm::vec3 eyeModel = glm::vec3(glm::inverse(whole->modelToWorld()) * glm::vec4(camera.eye, 1.0f));
    const glm::vec3 eyeVoxel = eyeModel * glm::vec3(whole->dimensions());
    const CompositeOp op = mode == "iso" ? CompositeOp::NearestDepth : CompositeOp::Over;
    std::vector<Layer> layers;
    for (int r = 0; r < ranks; ++r) {
      source_->setVolume(cropBox(*whole, p.withGhost(r, ghost)));
      const glm::vec3 dims(whole->dimensions());
      raycaster_->setRegion(std::make_pair(glm::vec3(p.bricks[r].lo) / dims, glm::vec3(p.bricks[r].hi) / dims),
                            RayCaster::Lattice{whole->modelToWorld(), whole->dimensions()});
      const auto part = render();
      if (!part) return 1.0f;
      layers.push_back(layerOf(*part, op));
    }
    const Layer composite = runPlan(planBinarySwap(p, eyeVoxel, full.size()), layers, op);
    float largest = 0.0f;
    int visible = 0;
    for (std::size_t i = 0; i < full.colors().size(); ++i) {
      const glm::vec4 e = glm::abs(full.colors()[i] - composite.color[i]);
      largest = std::max({largest, e.r, e.g, e.b, e.a});
      visible += full.colors()[i].a > 0.1f;
    }
    EXPECT_GT(visible, 200) << "the picture is nearly empty: the comparison proves nothing";
    return largest;
  }
};

TEST_F(RayCasterRegions, ShadedDvrBricksWithTwoGhostLayersCompositeIntoTheWholePicture) {
  for (int ranks : {2, 3, 4})
    EXPECT_LE(compositeError("dvr", "phong", ranks, kGhostForGradients), 2.0f / 255.0f) << ranks << " ranks";
}

TEST_F(RayCasterRegions, ARankHoldsOnlyItsBoxOnTheGpuAndSamplesAsTheWholeDoes) {
  // MIP takes each ray's maximum of the very samples: a brick's picture is
  // the whole picture's wherever the brick holds the maximum, to the bit.
  const std::shared_ptr<const Volume> whole = makePhantom(Phantom::Heart, 40).step(0);
  build(whole, 48);
  set("mode", "mip");
  const auto full = render();
  ASSERT_TRUE(full);
  const Image reference = *full;
  const KdPartition p = partitionVolume(whole->dimensions(), 4);
  const glm::vec3 dims(whole->dimensions());
  for (int r = 0; r < 4; ++r) {
    const Box kept = p.withGhost(r, kGhostForGradients);
    textures_.clear();
    source_->setVolume(cropBox(*whole, kept));
    raycaster_->setRegion(std::make_pair(glm::vec3(p.bricks[r].lo) / dims, glm::vec3(p.bricks[r].hi) / dims),
                          RayCaster::Lattice{whole->modelToWorld(), whole->dimensions()});
    const auto part = render();
    ASSERT_TRUE(part);
    // The volume texture (one byte a voxel) is the box's, not the whole's.
    EXPECT_LE(textures_.residentBytes(), static_cast<std::size_t>(kept.voxels())) << "rank " << r;
    EXPECT_LT(kept.voxels(), whole->voxelCount() / 2) << "rank " << r;
    int same = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x)
        if (part->color(x, y).a > 0.0f && part->color(x, y) == reference.color(x, y)) ++same;
    EXPECT_GT(same, 50) << "rank " << r << ": the pixels whose maximum is in the brick";
  }
}

TEST_F(RayCasterRegions, UnshadedDvrNeedsOneGhostLayer) {
  EXPECT_LE(compositeError("dvr", "none", 3, kGhostForValues), 2.0f / 255.0f);
}

TEST_F(RayCasterRegions, IsoBricksCompositeIntoTheWholePicture) {
  EXPECT_LE(compositeError("iso", "phong", 3, kGhostForGradients), 2.0f / 255.0f);
}

TEST_F(RayCasterRegions, WithTooFewGhostLayersTheSeamShows) {
  // No ghost: the values at the brick's faces are interpolated with nothing.
  EXPECT_GT(compositeError("dvr", "none", 2, 0), 4.0f / 255.0f);
  // One ghost layer: the values are right, the gradients at the faces are not.
  EXPECT_GT(compositeError("dvr", "phong", 2, 1), 4.0f / 255.0f);
}

}  // namespace
}  // namespace voxflow::test
