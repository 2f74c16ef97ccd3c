#include "voxtext_reader.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace voxtext {
namespace {

struct Header {
  glm::ivec3 dims{0};
  glm::vec3 spacing{1.0f};
};

// Reads the header; leaves `in` at the first value. Every failure names the
// file and what was expected.
Header readHeader(std::istream& in, const std::filesystem::path& path) {
  auto fail = [&](const std::string& what) { throw std::runtime_error(path.string() + ": " + what); };
  std::string magic, word;
  int version = 0;
  if (!(in >> magic >> version) || magic != "VOXTEXT" || version != 1) fail("not a VOXTEXT 1 file");
  Header h;
  if (!(in >> word >> h.dims.x >> h.dims.y >> h.dims.z) || word != "dimensions")
    fail("expected 'dimensions X Y Z' after the first line");
  if (h.dims.x < 1 || h.dims.y < 1 || h.dims.z < 1 || h.dims.x > 1024 || h.dims.y > 1024 || h.dims.z > 1024)
    fail("dimensions must be 1..1024 each");
  if (!(in >> word >> h.spacing.x >> h.spacing.y >> h.spacing.z) || word != "spacing")
    fail("expected 'spacing X Y Z' after the dimensions");
  if (!(h.spacing.x > 0 && h.spacing.y > 0 && h.spacing.z > 0)) fail("spacing must be positive");
  return h;
}

}  // namespace

const voxflow::VolumeReaderInfo& VoxtextReader::info() const {
  static const voxflow::VolumeReaderInfo kInfo{"voxtext", {".vxt"}, "VOXTEXT 1: a made-up text volume format", false};
  return kInfo;
}

bool VoxtextReader::recognizes(std::span<const unsigned char> head) const {
  return head.size() >= 7 && std::memcmp(head.data(), "VOXTEXT", 7) == 0;
}

nlohmann::json VoxtextReader::describe(const std::filesystem::path& path, const voxflow::VolumeReadOptions&) const {
  std::ifstream in(path);
  const Header h = readHeader(in, path);
  return {{"format", "voxtext"},
          {"dimensions", {h.dims.x, h.dims.y, h.dims.z}},
          {"timesteps", 1},
          {"spacing", {h.spacing.x, h.spacing.y, h.spacing.z}},
          {"voxel_type", "float32"}};
}

voxflow::VolumeSequence VoxtextReader::read(const std::filesystem::path& path,
                                            const voxflow::VolumeReadOptions& options) const {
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
  voxflow::applyReadOptions(path, steps, options);
  return voxflow::VolumeSequence::withSharedDataRange(steps, {0.0});
}

}  // namespace voxtext
