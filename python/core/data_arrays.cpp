#include "voxflow/image/premultiply.h"
#include "core/data_arrays.h"

#include <cstdint>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/python_arguments.h"
#include "core/volume_geometry.h"
#include "voxflow/data/volume_checks.h"
#include "voxflow/io/size_limits.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

// A base object for a view: keeps the shared data alive as long as the array.
template <class T>
py::capsule keepAlive(const std::shared_ptr<T>& data) {
  return py::capsule(new std::shared_ptr<T>(data), [](void* p) { delete static_cast<std::shared_ptr<T>*>(p); });
}

py::array readOnly(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

std::string typeName(py::handle h) { return py::str(py::type::of(h).attr("__name__")); }
std::string shapeText(const py::array& a) { return py::str(a.attr("shape")); }

py::dtype dtypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8: return py::dtype::of<std::uint8_t>();
    case VoxelType::Int16: return py::dtype::of<std::int16_t>();
    case VoxelType::UInt16: return py::dtype::of<std::uint16_t>();
    case VoxelType::Float32: return py::dtype::of<float>();
    case VoxelType::UInt32: return py::dtype::of<std::uint32_t>();
  }
  return py::dtype::of<float>();
}

std::optional<VoxelType> voxelTypeOf(const py::dtype& dt) {
  const char kind = dt.kind();
  const auto size = dt.itemsize();
  if (kind == 'u' && size == 1) return VoxelType::UInt8;
  if (kind == 'i' && size == 2) return VoxelType::Int16;
  if (kind == 'u' && size == 2) return VoxelType::UInt16;
  if (kind == 'f' && size == 4) return VoxelType::Float32;
  if (kind == 'u' && size == 4) return VoxelType::UInt32;
  return std::nullopt;
}

py::array asArray(py::handle h, const char* what) {
  if (!py::isinstance<py::array>(h))
    throw py::type_error(std::string(what) + " must be a numpy array, got " + typeName(h));
  return py::reinterpret_borrow<py::array>(h);
}

}  // namespace

py::array colorBytes(const std::shared_ptr<const Image>& image) {
  auto* bytes = new std::vector<unsigned char>(image->rgba8());
  py::capsule owner(bytes, [](void* p) { delete static_cast<std::vector<unsigned char>*>(p); });
  const py::ssize_t w = image->width(), h = image->height();
  return readOnly(py::array(py::dtype::of<std::uint8_t>(), {h, w, py::ssize_t(4)}, {w * 4, py::ssize_t(4), py::ssize_t(1)},
                            bytes->data(), owner));
}

py::array colorFloats(const std::shared_ptr<const Image>& image) {
  const py::ssize_t w = image->width(), h = image->height(), f = sizeof(float);
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
  return readOnly(py::array(py::dtype::of<float>(), {h, w, py::ssize_t(4)}, {w * 4 * f, 4 * f, f},
                            image->colors().data(), keepAlive(image)));
}

py::array depthArray(const std::shared_ptr<const Image>& image) {
  const py::ssize_t w = image->width(), h = image->height(), f = sizeof(float);
  return readOnly(py::array(py::dtype::of<float>(), {h, w}, {w * f, f}, image->depths().data(), keepAlive(image)));
}

std::shared_ptr<Image> imageFromArrays(py::handle colorObj, py::handle depthObj) {
  py::array color = asArray(colorObj, "an image's colour");
  const auto nd = color.ndim();
  const py::ssize_t channels = nd == 3 ? color.shape(2) : 1;
  if (!(nd == 2 || (nd == 3 && (channels == 3 || channels == 4))))
    throw py::value_error("an image's colour must be H x W x 4 (RGBA), H x W x 3 (RGB) or H x W (grey), got shape " +
                          shapeText(color));
  const int h = static_cast<int>(color.shape(0)), w = static_cast<int>(color.shape(1));
  auto image = std::make_shared<Image>(w, h);
  const std::size_t n = static_cast<std::size_t>(w) * h;
  auto& out = image->colors();
  const char kind = color.dtype().kind();
  if (kind == 'u' && color.dtype().itemsize() == 1) {
    // 8-bit is straight alpha (as Image.color gives it, and PNG files hold).
    auto c = py::array_t<std::uint8_t, py::array::c_style>::ensure(color);
    const std::uint8_t* p = c.data();
    for (std::size_t i = 0; i < n; ++i, p += channels) {
      glm::vec4 v = channels == 1 ? glm::vec4(glm::vec3(p[0] / 255.0f), 1.0f)
                                  : glm::vec4(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f,
                                              channels == 4 ? p[3] / 255.0f : 1.0f);
      out[i] = premultiply(v);
    }
  } else if (kind == 'f') {
    // Float is premultiplied (as stored, and as Image.color_float gives it).
    auto c = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(color);
    const float* p = c.data();
    for (std::size_t i = 0; i < n; ++i, p += channels)
      out[i] = channels == 1 ? glm::vec4(glm::vec3(p[0]), 1.0f)
                             : glm::vec4(p[0], p[1], p[2], channels == 4 ? p[3] : 1.0f);
  } else {
    throw py::type_error("an image's colour must be uint8 (straight alpha) or float (premultiplied), got dtype " +
                         std::string(py::str(color.dtype())));
  }
  if (!depthObj.is_none()) {
    py::array depth = asArray(depthObj, "an image's depth");
    if (depth.ndim() != 2 || depth.shape(0) != h || depth.shape(1) != w)
      throw py::value_error("an image's depth must be H x W like its colour (" + std::to_string(h) + ", " +
                            std::to_string(w) + "), got shape " + shapeText(depth));
    auto d = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(depth);
    std::memcpy(image->depths().data(), d.data(), n * sizeof(float));
  }
  return image;
}

py::array voxelArray(const std::shared_ptr<const Volume>& volume) {
  const glm::ivec3 d = volume->dimensions();
  const py::ssize_t s = static_cast<py::ssize_t>(voxelSize(volume->voxelType()));
  const py::ssize_t c = volume->channels();
  if (c == 1)
    return readOnly(py::array(dtypeOf(volume->voxelType()), {py::ssize_t(d.z), py::ssize_t(d.y), py::ssize_t(d.x)},
                              {s * d.x * d.y, s * d.x, s}, volume->bytes().data(), keepAlive(volume)));
  return readOnly(py::array(dtypeOf(volume->voxelType()),
                            {py::ssize_t(d.z), py::ssize_t(d.y), py::ssize_t(d.x), c},
                            {s * c * d.x * d.y, s * c * d.x, s * c, s}, volume->bytes().data(), keepAlive(volume)));
}

Placement placementFrom(py::handle spacing, py::handle modelToWorld, py::handle origin, py::handle direction,
                        py::handle unset) {
  Placement p;
  if (!spacing.is(unset)) {
    if (spacing.is_none())
      throw py::type_error("spacing must be 3 numbers (mm per voxel along x, y, z), got None; leave it out to take "
                           "the spacing model_to_world implies (1 mm without one)");
    p.spacing = vec3Argument(spacing, "spacing", "mm per voxel along x, y, z");
    const glm::dvec3 s = *p.spacing;
    if (!(s.x > 0 && s.y > 0 && s.z > 0) || !std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z))
      throw py::value_error("spacing must be positive and finite (mm per voxel along x, y, z), got " + vectorText(s));
  }
  if (!modelToWorld.is_none()) {
    if (!origin.is_none() || !direction.is_none())
      throw py::value_error("give model_to_world or origin/direction, not both: the matrix already holds them");
    p.modelToWorld = matrixFrom(modelToWorld);
    if (auto why = whyNotPlacement(*p.modelToWorld)) throw py::value_error(*why);
  }
  if (!origin.is_none()) p.origin = vec3Argument(origin, "origin", "the world position of voxel (0, 0, 0)'s centre, mm");
  if (!direction.is_none()) {
    p.direction = mat3Argument(direction, "direction");
    for (int a = 0; a < 3; ++a) {
      const double length = glm::length((*p.direction)[a]);
      if (std::fabs(length - 1.0) > 1e-3)
        throw py::value_error("direction's column " + std::to_string(a) + " " + vectorText((*p.direction)[a]) +
                              " is not a unit vector (length " + std::to_string(length) +
                              "): columns are directions; the spacing gives the lengths");
    }
    if (std::fabs(glm::determinant(*p.direction)) < 1e-6)
      throw py::value_error("direction is degenerate (its columns do not span 3-D space)");
  }
  return p;
}

namespace {

// The spacing and model-to-world of a grid of `dims` voxels placed by `p`.
std::pair<glm::vec3, std::optional<glm::mat4>> resolve(const Placement& p, glm::ivec3 dims) {
  if (p.modelToWorld) {
    if (p.spacing) {
      if (auto why = whySpacingDisagrees(glm::vec3(*p.spacing), *p.modelToWorld, dims)) throw py::value_error(*why);
      return {glm::vec3(*p.spacing), p.modelToWorld};
    }
    return {glm::vec3(geometryOf(*p.modelToWorld, dims).spacing), p.modelToWorld};
  }
  const glm::dvec3 spacing = p.spacing.value_or(glm::dvec3(1.0));
  if (!p.origin && !p.direction) return {glm::vec3(spacing), std::nullopt};
  VolumeGeometry g;
  g.spacing = spacing;
  g.direction = p.direction.value_or(glm::dmat3(1.0));
  // Without an origin the centre goes to the world origin, as by default.
  g.origin = p.origin.value_or(-(g.direction * (spacing * (glm::dvec3(dims) - 1.0) * 0.5)));
  const glm::mat4 m = modelToWorldOf(g, dims);
  if (auto why = whyNotPlacement(m)) throw py::value_error(*why);
  return {glm::vec3(spacing), m};
}

}  // namespace

std::shared_ptr<Volume> volumeFromArray(py::handle arrayObj, const Placement& placement) {
  py::array array = asArray(arrayObj, "a volume");
  if (array.ndim() != 3 && array.ndim() != 4)
    throw py::value_error("a volume must be a 3-D array (z, y, x), got shape " + shapeText(array) +
                          " (or 4-D (z, y, x, channel) for 1 to " + std::to_string(Volume::kMaxChannels) +
                          " channels)");
  const py::ssize_t channels = array.ndim() == 4 ? array.shape(3) : 1;
  if (channels < 1 || channels > Volume::kMaxChannels)
    throw py::value_error("a 4-D volume array is (z, y, x, channel) with 1 to " + std::to_string(Volume::kMaxChannels) +
                          " channels, got shape " + shapeText(array));
  auto type = voxelTypeOf(array.dtype());
  if (!type)
    throw py::type_error("dtype " + std::string(py::str(array.dtype())) +
                         " is not a voxel type: use uint8, int16, uint16, float32 or uint32 (e.g. array.astype(numpy.float32))");
  // Each extent must fit Volume's int before it is cast (a broadcast array
  // of shape (1, 1, 2^31) used to wrap to a negative size), and the bytes
  // are a checked product before anything is allocated.
  for (int a = 0; a < 3; ++a)
    if (array.shape(a) > std::numeric_limits<std::int32_t>::max())
      throw py::value_error("a volume's extents must be at most 2^31 - 1 voxels, got shape " + shapeText(array));
  const glm::ivec3 dims(static_cast<int>(array.shape(2)), static_cast<int>(array.shape(1)),
                        static_cast<int>(array.shape(0)));
  if (dims.x == 0 || dims.y == 0 || dims.z == 0)
    throw py::value_error("a volume must not be empty, got shape " + shapeText(array));
  const auto [spacing, modelToWorld] = resolve(placement, dims);
  const std::size_t size = voxelSize(*type) * static_cast<std::size_t>(channels);
  std::size_t bytes = 0;
  if (__builtin_mul_overflow(static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y),
                             static_cast<std::size_t>(dims.z) * size, &bytes))
    throw py::value_error("a volume of shape " + shapeText(array) + " needs more than 2^64 bytes");
  io::checkAllocation("numpy array", bytes, "a volume of shape " + shapeText(array));
  std::vector<std::byte> voxels(bytes);
  // The one copy: numpy writes straight into the volume's storage, whatever
  // the source's strides or byte order.
  const py::ssize_t s = static_cast<py::ssize_t>(voxelSize(*type));
  std::vector<py::ssize_t> shape{array.shape(0), array.shape(1), array.shape(2)};
  std::vector<py::ssize_t> strides{s * channels * dims.x * dims.y, s * channels * dims.x, s * channels};
  if (array.ndim() == 4) {
    shape.push_back(channels);
    strides.push_back(s);
  }
  py::array target(dtypeOf(*type), shape, strides, voxels.data(), py::str(""));
  py::module_::import("numpy").attr("copyto")(target, array, py::arg("casting") = "equiv");
  auto volume = std::make_shared<Volume>(dims, *type, static_cast<int>(channels), std::move(voxels), spacing);
  if (modelToWorld) volume->setModelToWorld(*modelToWorld);
  return volume;
}

std::shared_ptr<const VolumeSequence> sequenceFrom(py::handle steps, const Placement& placement, py::handle times) {
  std::vector<std::shared_ptr<Volume>> volumes;
  for (auto step : steps) {
    if (py::isinstance<PyVolume>(step)) {
      // A Volume is immutable once made; the series needs its own steps to
      // give them the shared range, so it copies them (arrays are cheaper).
      const Volume& v = *step.cast<const PyVolume&>().volume;
      std::vector<std::byte> copy(v.bytes().begin(), v.bytes().end());
      auto c = std::make_shared<Volume>(v.dimensions(), v.voxelType(), v.channels(), std::move(copy), v.spacing());
      c->setModelToWorld(v.modelToWorld());
      if (v.labels()) c->setLabels(v.labels());
      volumes.push_back(std::move(c));
    } else {
      volumes.push_back(volumeFromArray(step, placement));
    }
  }
  if (volumes.empty()) throw py::value_error("a volume sequence needs at least one step");
  std::vector<double> t;
  if (times.is_none()) {
    for (std::size_t i = 0; i < volumes.size(); ++i) t.push_back(static_cast<double>(i));
  } else {
    std::size_t i = 0;
    for (auto x : times) t.push_back(numberArgument(x, "times[" + std::to_string(i++) + "]"));
  }
  try {
    return std::make_shared<VolumeSequence>(VolumeSequence::withSharedDataRange(std::move(volumes), std::move(t)));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

py::array matrixArray(const glm::mat4& m) {
  py::array_t<double> out({4, 4});
  auto r = out.mutable_unchecked<2>();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) r(row, col) = m[col][row];
  return out;
}

glm::mat4 matrixFrom(py::handle h) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error("model_to_world must be a 4 x 4 matrix");
  glm::mat4 m(1.0f);
  auto r = a.unchecked<2>();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = static_cast<float>(r(row, col));
  return m;
}

}  // namespace voxflow::python
