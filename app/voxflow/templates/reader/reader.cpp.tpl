#include "@SNAKE@.h"

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace reader {
namespace {

constexpr const char* kMagic = "@MAGIC@";

struct Header {
  glm::ivec3 dims{0};
  glm::vec3 spacing{1.0f};
};

// Reads the header and leaves `in` at the first value.
Header readHeader(std::istream& in, const std::filesystem::path& path) {
  auto fail = [&](const std::string& what) { throw std::runtime_error(path.string() + ": " + what); };
  std::string magic, word;
  if (!(in >> magic) || magic != kMagic) fail(std::string("not a @EXT@ file (it does not start with ") + kMagic + ")");
  Header h;
  if (!(in >> word >> h.dims.x >> h.dims.y >> h.dims.z) || word != "dimensions")
    fail("expected 'dimensions X Y Z' after the first line");
  if (h.dims.x < 1 || h.dims.y < 1 || h.dims.z < 1 || h.dims.x > 4096 || h.dims.y > 4096 || h.dims.z > 4096)
    fail("dimensions must be 1..4096 each");
  if (!(in >> word >> h.spacing.x >> h.spacing.y >> h.spacing.z) || word != "spacing")
    fail("expected 'spacing X Y Z' after the dimensions");
  if (!(h.spacing.x > 0 && h.spacing.y > 0 && h.spacing.z > 0)) fail("spacing must be positive");
  return h;
}

}  // namespace

const voxflow::VolumeReaderInfo& @NAME@::info() const {
  static const voxflow::VolumeReaderInfo kInfo{"@SNAKE@", {"@EXT@"}, "@TITLE@ (@EXT@)", false};
  return kInfo;
}

bool @NAME@::recognizes(std::span<const unsigned char> head) const {
  const std::size_t n = std::strlen(kMagic);
  return head.size() >= n && std::memcmp(head.data(), kMagic, n) == 0;
}

nlohmann::json @NAME@::describe(const std::filesystem::path& path, const voxflow::VolumeReadOptions&) const {
  std::ifstream in(path);
  const Header h = readHeader(in, path);
  return {{"format", "@SNAKE@"},
          {"dimensions", {h.dims.x, h.dims.y, h.dims.z}},
          {"timesteps", 1},
          {"spacing", {h.spacing.x, h.spacing.y, h.spacing.z}},
          {"voxel_type", "float32"}};
}

voxflow::VolumeSequence @NAME@::read(const std::filesystem::path& path, const voxflow::VolumeReadOptions& options) const {
  std::ifstream in(path);
  const Header h = readHeader(in, path);
  const std::size_t count = static_cast<std::size_t>(h.dims.x) * h.dims.y * h.dims.z;
  std::vector<std::byte> bytes(count * sizeof(float));
  for (std::size_t i = 0; i < count; ++i) {
    float v = 0;
    if (!(in >> v))
      throw std::runtime_error(path.string() + ": value " + std::to_string(i + 1) + " of " + std::to_string(count) +
                               " is missing or not a number");
    std::memcpy(bytes.data() + i * sizeof(float), &v, sizeof v);
  }
  std::string extra;
  if (in >> extra) throw std::runtime_error(path.string() + ": more values than the dimensions hold");
  auto volume = std::make_shared<voxflow::Volume>(h.dims, voxflow::VoxelType::Float32, std::move(bytes), h.spacing);
  std::vector<std::shared_ptr<voxflow::Volume>> steps{volume};
  voxflow::applyReadOptions(path, steps, options);  // `placement` (centred or as in the file), a label table
  return voxflow::VolumeSequence::withSharedDataRange(steps, {0.0});
}

}  // namespace reader
