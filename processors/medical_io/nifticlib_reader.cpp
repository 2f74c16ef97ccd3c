#include "medical_io/nifticlib_reader.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <nifti/nifti2_io.h>

#include "voxflow/io/gzip_reader.h"
#include "voxflow/io/input_file.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

namespace voxflow {
namespace {

struct Free {
  void operator()(nifti_image* n) const { nifti_image_free(n); }
};
using Image = std::unique_ptr<nifti_image, Free>;

std::string lowerName(const std::filesystem::path& p) {
  std::string s = p.filename().string();
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

const char* typeName(int datatype) {
  switch (datatype) {
    case DT_UINT8: return "uint8";
    case DT_INT16: return "int16";
    case DT_INT32: return "int32";
    case DT_FLOAT32: return "float32";
    case DT_FLOAT64: return "float64";
    case DT_INT8: return "int8";
    case DT_UINT16: return "uint16";
    case DT_UINT32: return "uint32";
    case DT_INT64: return "int64";
    case DT_UINT64: return "uint64";
    default: return nullptr;
  }
}

Image readHeader(const std::filesystem::path& path) {
  io::requireRegularFile(path);
  nifti_set_debug_level(0);
  Image image(nifti_image_read(path.string().c_str(), 0));
  if (!image) fail(path, "nifticlib cannot read this NIfTI header (or its .img/.hdr partner is missing)");
  return image;
}

NiftiHeaderInfo infoOf(const std::filesystem::path& path, const nifti_image& n) {
  NiftiHeaderInfo h;
  if (n.ndim < 1 || n.ndim > 4) fail(path, "has " + std::to_string(n.ndim) + " dimensions; only 3D and 4D are read");
  for (int i = 1; i <= 4; ++i) {
    if (n.dim[i] < 1 || n.dim[i] > 2147483647) fail(path, "header has dim[" + std::to_string(i) + "] = " + std::to_string(n.dim[i]));
  }
  h.dimensions = {static_cast<int>(n.nx), static_cast<int>(n.ny), static_cast<int>(n.nz)};
  h.timesteps = static_cast<int>(n.nt);
  const char* type = typeName(n.datatype);
  if (!type) fail(path, std::string("has datatype ") + nifti_datatype_string(n.datatype) + "; supported are uint8, int8, int16, uint16, int32, uint32, int64, uint64, float32, float64");
  h.storedType = type;
  h.scaled = std::isfinite(n.scl_slope) && std::isfinite(n.scl_inter) && n.scl_slope != 0.0 &&
             (n.scl_slope != 1.0 || n.scl_inter != 0.0);
  h.sclSlope = n.scl_slope;
  h.sclInter = n.scl_inter;
  if (h.scaled) h.voxelType = VoxelType::Float32;
  else if (n.datatype == DT_UINT8) h.voxelType = VoxelType::UInt8;
  else if (n.datatype == DT_INT16 || n.datatype == DT_INT8) h.voxelType = VoxelType::Int16;
  else if (n.datatype == DT_UINT16) h.voxelType = VoxelType::UInt16;
  else h.voxelType = VoxelType::Float32;
  const double toMm = n.xyz_units == NIFTI_UNITS_METER ? 1000.0 : n.xyz_units == NIFTI_UNITS_MICRON ? 0.001 : 1.0;
  const double d[3] = {n.dx, n.dy, n.dz};
  for (int a = 0; a < 3; ++a) {
    const double s = std::fabs(d[a]) * toMm;
    h.spacing[a] = std::isfinite(s) && s > 0.0 ? static_cast<float>(s) : 1.0f;
  }
  const double toS = n.time_units == NIFTI_UNITS_MSEC ? 1e-3 : n.time_units == NIFTI_UNITS_USEC ? 1e-6 : 1.0;
  const double tr = n.dt * toS;
  h.timeStep = std::isfinite(tr) && tr > 0.0 ? tr : 1.0;
  h.compressed = nifti_is_gzfile(n.iname) != 0;
  h.bigEndian = n.byteorder == 2;  // MSB_FIRST in nifti1_io.h
  h.dataOffset = static_cast<std::uint64_t>(std::max<std::int64_t>(n.iname_offset, 0));
  h.description = std::string(n.descrip, strnlen(n.descrip, sizeof n.descrip));
  const nifti_dmat44* m = n.sform_code > 0 ? &n.sto_xyz : n.qform_code > 0 ? &n.qto_xyz : nullptr;
  if (m) {
    glm::dmat4 ras(1.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) ras[c][r] = m->m[r][c] * toMm;
    const glm::dmat4 rasToLps(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                              glm::dvec4(0, 0, 0, 1));
    h.indexToLps = rasToLps * ras;
    h.orientation = n.sform_code > 0 ? "sform" : "qform";
    if (!(std::fabs(glm::determinant(glm::dmat3(h.indexToLps))) > 1e-12)) {
      h.orientation = "none";
      h.indexToLps = glm::dmat4(1.0);
    }
  }
  return h;
}

template <typename T>
T loadAs(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

double valueAt(int datatype, const std::byte* p) {
  switch (datatype) {
    case DT_UINT8: return loadAs<std::uint8_t>(p);
    case DT_INT16: return loadAs<std::int16_t>(p);
    case DT_INT32: return loadAs<std::int32_t>(p);
    case DT_FLOAT32: return loadAs<float>(p);
    case DT_FLOAT64: return loadAs<double>(p);
    case DT_INT8: return loadAs<std::int8_t>(p);
    case DT_UINT16: return loadAs<std::uint16_t>(p);
    case DT_UINT32: return loadAs<std::uint32_t>(p);
    case DT_INT64: return static_cast<double>(loadAs<std::int64_t>(p));
    case DT_UINT64: return static_cast<double>(loadAs<std::uint64_t>(p));
    default: return 0.0;
  }
}

}  // namespace

bool needsNifticlib(const std::filesystem::path& path) {
  const std::string name = lowerName(path);
  if (endsWith(name, ".hdr") || endsWith(name, ".img") || endsWith(name, ".hdr.gz") || endsWith(name, ".img.gz"))
    return true;
  try {
    io::GzipReader in(path);
    unsigned char head[4] = {};
    if (in.read(head, 4) < 4) return false;
    std::int32_t size;
    std::memcpy(&size, head, 4);
    const std::int32_t swapped = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(size)));
    return size == 540 || swapped == 540;
  } catch (const std::exception&) {
    return false;
  }
}

NiftiHeaderInfo readNiftiHeaderWithNifticlib(const std::filesystem::path& path) {
  const Image image = readHeader(path);
  return infoOf(path, *image);
}

VolumeSequence readNiftiWithNifticlib(const std::filesystem::path& path, const VolumeReadOptions& options) {
  const Image image = readHeader(path);
  const NiftiHeaderInfo h = infoOf(path, *image);
  const std::filesystem::path data = image->iname ? std::filesystem::path(image->iname) : path;
  const auto stored = io::checkedProduct({static_cast<std::uint64_t>(image->nvox), static_cast<std::uint64_t>(image->nbyper)});
  if (!stored) fail(path, "the header's size overflows");
  const std::uint64_t dataSize = io::requireRegularFile(data);
  if (!h.compressed && dataSize < h.dataOffset + *stored) {
    fail(path, "header says " + std::to_string(h.dimensions.x) + "x" + std::to_string(h.dimensions.y) + "x" +
                   std::to_string(h.dimensions.z) + (h.timesteps > 1 ? "x" + std::to_string(h.timesteps) : "") + " " +
                   h.storedType + " but " + data.filename().string() + " holds only " + std::to_string(dataSize) + " bytes");
  }
  if (h.compressed && *stored > dataSize * 1032 + 65536) fail(path, "the header claims more than its gzip data can hold");
  // nifticlib holds the stored data while the output is made: both count.
  const std::uint64_t outStep = static_cast<std::uint64_t>(h.dimensions.x) * h.dimensions.y * h.dimensions.z * voxelSize(h.voxelType);
  io::checkAllocation(path, *stored + outStep * h.timesteps, "the voxels as stored and as read");
  if (nifti_image_load(image.get()) != 0 || !image->data) fail(path, "nifticlib cannot read its voxels (truncated?)");
  const auto* src = static_cast<const std::byte*>(image->data);
  const std::size_t perStep = static_cast<std::size_t>(h.dimensions.x) * h.dimensions.y * h.dimensions.z;
  std::vector<std::shared_ptr<Volume>> steps;
  std::vector<double> times;
  for (int t = 0; t < h.timesteps; ++t) {
    std::vector<std::byte> out = io::voxelBuffer(perStep * voxelSize(h.voxelType));
    const std::byte* s = src + static_cast<std::size_t>(t) * perStep * image->nbyper;
    for (std::size_t i = 0; i < perStep; ++i) {
      double v = valueAt(image->datatype, s + i * image->nbyper);
      if (h.scaled) v = v * h.sclSlope + h.sclInter;
      switch (h.voxelType) {
        case VoxelType::UInt8: out[i] = static_cast<std::byte>(static_cast<std::uint8_t>(v)); break;
        case VoxelType::Int16: { const auto x = static_cast<std::int16_t>(v); std::memcpy(&out[2 * i], &x, 2); break; }
        case VoxelType::UInt16: { const auto x = static_cast<std::uint16_t>(v); std::memcpy(&out[2 * i], &x, 2); break; }
        case VoxelType::Float32: { const auto x = static_cast<float>(v); std::memcpy(&out[4 * i], &x, 4); break; }
      }
    }
    auto volume = std::make_shared<Volume>(h.dimensions, h.voxelType, std::move(out), h.spacing);
    if (h.orientation != "none") volume->setModelToWorld(glm::mat4(indexToModelToWorld(h.indexToLps, h.dimensions)));
    steps.push_back(std::move(volume));
    times.push_back(t * h.timeStep);
  }
  applyPlacement(steps, options);
  return VolumeSequence::withSharedDataRange(std::move(steps), std::move(times));
}

}  // namespace voxflow
