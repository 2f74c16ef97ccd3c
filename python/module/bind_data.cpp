// voxflow.Image, voxflow.Volume, voxflow.VolumeSequence: the data of ports,
// with numpy views (see core/data_arrays.h for what is copied and when).
#include <png.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/data_arrays.h"
#include "module/bindings.h"
#include "voxflow/data/voxel_type.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

// The same encoding as writePng (libpng's simplified API, straight RGBA8).
py::bytes pngBytes(const Image& image) {
  if (image.empty()) raise(errors().voxflow, "cannot encode an empty image as PNG");
  const std::vector<unsigned char> pixels = image.rgba8();
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  std::string encoded;
  if (png_image_write_to_memory(&png, nullptr, &size, 0, pixels.data(), 0, nullptr)) {
    encoded.resize(size);
    if (png_image_write_to_memory(&png, encoded.data(), &size, 0, pixels.data(), 0, nullptr)) {
      encoded.resize(size);
      return py::bytes(encoded);
    }
  }
  std::string why = png.message;
  png_image_free(&png);
  raise(errors().voxflow, "cannot encode PNG: " + why);
}

glm::vec3 vec3From(py::handle h, const char* what) {
  auto v = h.cast<std::vector<float>>();
  if (v.size() != 3) throw py::value_error(std::string(what) + " needs 3 numbers (x, y, z)");
  return {v[0], v[1], v[2]};
}

std::optional<glm::mat4> optionalMatrix(py::handle h) {
  if (h.is_none()) return std::nullopt;
  return matrixFrom(h);
}

py::tuple tuple3(glm::vec3 v) { return py::make_tuple(v.x, v.y, v.z); }

}  // namespace

void bindData(py::module_& m) {
  py::class_<PyImage>(m, "Image", R"(A rendered image: colour and depth, row 0 at the top.

Image(color, depth=None): color is H x W x 4 (or x 3, or H x W grey); uint8
is straight alpha (as .color gives it), float is premultiplied (as
.color_float gives it). depth is H x W, 0 near .. 1 far (1 = background).)")
      .def(py::init([](py::handle color, py::handle depth) {
             return PyImage{imageFromArrays(color, depth)};
           }),
           py::arg("color"), py::arg("depth") = py::none())
      .def_property_readonly("width", [](const PyImage& i) { return i.image->width(); })
      .def_property_readonly("height", [](const PyImage& i) { return i.image->height(); })
      .def_property_readonly("shape", [](const PyImage& i) { return py::make_tuple(i.image->height(), i.image->width()); })
      .def_property_readonly(
          "color",
          [](const PyImage& i) { return i.floatColor ? colorFloats(i.image) : colorBytes(i.image); },
          "H x W x 4: uint8 straight alpha (the bytes of `voxflow render`'s PNG), or float32 premultiplied "
          "when rendered with float_color=True")
      .def_property_readonly("color8", [](const PyImage& i) { return colorBytes(i.image); },
                             "H x W x 4 uint8, straight alpha (a copy)")
      .def_property_readonly("color_float", [](const PyImage& i) { return colorFloats(i.image); },
                             "H x W x 4 float32, premultiplied, as stored (a read-only view)")
      .def_property_readonly("depth", [](const PyImage& i) { return depthArray(i.image); },
                             "H x W float32 normalised depth (a read-only view)")
      .def_property_readonly("depth_range", [](const PyImage& i) {
        return py::make_tuple(i.image->depthRange().x, i.image->depthRange().y);
      }, "(near, far) in world units: depth 0 and 1")
      .def("png", [](const PyImage& i) { return pngBytes(*i.image); }, "The image as PNG file bytes")
      .def("_repr_png_", [](const PyImage& i) { return pngBytes(*i.image); })
      .def("save", [](const PyImage& i, const std::filesystem::path& path) {
        try {
          writePng(*i.image, path);
        } catch (const std::runtime_error& e) {
          raise(errors().voxflow, e.what());
        }
      }, py::arg("path"), "Writes a PNG (atomically), as `voxflow render` does")
      .def("__repr__", [](const PyImage& i) {
        return "<voxflow.Image " + std::to_string(i.image->width()) + "x" + std::to_string(i.image->height()) + ">";
      });

  py::class_<PyVolume>(m, "Volume", R"(A scalar volume on a regular grid.

Volume(array, spacing=(1, 1, 1), model_to_world=None, data_range=None):
array is 3-D (z, y, x) of uint8, int16, uint16 or float32, copied once.
model_to_world (4 x 4) maps the unit cube onto the world; by default the
volume is centred at the origin with its physical size (shape * spacing).)")
      .def(py::init([](py::handle array, py::handle spacing, py::handle modelToWorld, py::handle dataRange) {
             auto v = volumeFromArray(array, vec3From(spacing, "spacing"), optionalMatrix(modelToWorld));
             if (!dataRange.is_none()) {
               auto r = dataRange.cast<std::pair<double, double>>();
               v->setDataRange({r.first, r.second});
             }
             return PyVolume{std::move(v)};
           }),
           py::arg("array"), py::arg("spacing") = py::make_tuple(1.0, 1.0, 1.0), py::arg("model_to_world") = py::none(),
           py::arg("data_range") = py::none())
      .def_property_readonly("array", [](const PyVolume& v) { return voxelArray(v.volume); },
                             "The voxels, z x y x x (a read-only view)")
      .def_property_readonly("shape", [](const PyVolume& v) {
        auto d = v.volume->dimensions();
        return py::make_tuple(d.z, d.y, d.x);
      })
      .def_property_readonly("dtype", [](const PyVolume& v) { return std::string(voxelTypeName(v.volume->voxelType())); })
      .def_property_readonly("spacing", [](const PyVolume& v) { return tuple3(v.volume->spacing()); })
      .def_property_readonly("model_to_world", [](const PyVolume& v) { return matrixArray(v.volume->modelToWorld()); })
      .def_property_readonly("value_range", [](const PyVolume& v) {
        return py::make_tuple(v.volume->valueRange().x, v.volume->valueRange().y);
      }, "The smallest and largest stored value")
      .def_property_readonly("data_range", [](const PyVolume& v) {
        return py::make_tuple(v.volume->dataRange().x, v.volume->dataRange().y);
      }, "The range mapped onto [0, 1] for transfer functions")
      .def("__repr__", [](const PyVolume& v) {
        auto d = v.volume->dimensions();
        return "<voxflow.Volume " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z) + " " +
               std::string(voxelTypeName(v.volume->voxelType())) + ">";
      });

  py::class_<PySequence>(m, "VolumeSequence", R"(Time steps of a volume sharing one grid.

VolumeSequence(steps, times=None, spacing=(1, 1, 1), model_to_world=None):
steps are 3-D arrays (copied once each) or Volumes (copied); every step gets
the shared data range of the series, as for a 4-D file.)")
      .def(py::init([](py::handle steps, py::handle times, py::handle spacing, py::handle modelToWorld) {
             return PySequence{sequenceFrom(steps, vec3From(spacing, "spacing"), optionalMatrix(modelToWorld), times)};
           }),
           py::arg("steps"), py::arg("times") = py::none(), py::arg("spacing") = py::make_tuple(1.0, 1.0, 1.0),
           py::arg("model_to_world") = py::none())
      .def("__len__", [](const PySequence& s) { return s.sequence->size(); })
      .def("__getitem__", [](const PySequence& s, std::size_t i) {
        if (i >= s.sequence->size()) throw py::index_error("no step " + std::to_string(i));
        return PyVolume{s.sequence->step(i)};
      })
      .def_property_readonly("times", [](const PySequence& s) {
        std::vector<double> t;
        for (std::size_t i = 0; i < s.sequence->size(); ++i) t.push_back(s.sequence->time(i));
        return t;
      });
}

}  // namespace voxflow::python
