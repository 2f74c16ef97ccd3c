// A volume with a side beyond GL_MAX_3D_TEXTURE_SIZE is refused before the
// upload with a message naming both sizes (not a bare GL error), and one
// at the limit still uploads.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxflow/data/volume.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::gl {
namespace {

TEST(GlVolumeTextureLimit, ASideBeyondTheLimitIsAClearError) {
  auto context = createHeadlessContext();
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  ASSERT_GT(maxSize, 0);
  VolumeTextures cache;
  const auto atLimit = std::make_shared<const Volume>(glm::ivec3(maxSize, 1, 1), VoxelType::UInt8,
                                                      std::vector<std::byte>(static_cast<std::size_t>(maxSize)));
  EXPECT_NO_THROW(cache.get(atLimit));
  const auto beyond = std::make_shared<const Volume>(glm::ivec3(1, maxSize + 1, 1), VoxelType::UInt8,
                                                     std::vector<std::byte>(static_cast<std::size_t>(maxSize) + 1));
  std::string message;
  try {
    cache.get(beyond);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("1x" + std::to_string(maxSize + 1) + "x1"), std::string::npos) << message;
  EXPECT_NE(message.find("limit of " + std::to_string(maxSize)), std::string::npos) << message;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "nothing was sent to GL";
}

}  // namespace
}  // namespace voxflow::gl
