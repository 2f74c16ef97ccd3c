// voxflow.Image, voxflow.Volume, voxflow.VolumeSequence: the data of ports,
// with numpy views (see core/data_arrays.h for what is copied and when).
#include <png.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>

#include "core/data_arrays.h"
#include "core/json_python.h"
#include "core/label_values.h"
#include "core/python_arguments.h"
#include "core/volume_geometry.h"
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

// A volume's placement is a float32 matrix: what is derived from it (origin,
// spacing, direction) holds float32 precision, shown as the shortest
// decimal of that float32 (0.859375, not 0.8593749791687296), as property
// values are (json_python.h).
double f32(double d) { return std::isfinite(d) ? shortestDouble(static_cast<float>(d)) : d; }

py::tuple tuple3(glm::dvec3 v) { return py::make_tuple(f32(v.x), f32(v.y), f32(v.z)); }

template <int N, class M>
py::array squareArray(const M& m) {
  py::array_t<double> out({N, N});
  auto r = out.mutable_unchecked<2>();
  for (int row = 0; row < N; ++row)
    for (int col = 0; col < N; ++col) r(row, col) = f32(m[col][row]);
  return out;
}

std::string dimsText(glm::ivec3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

std::string volumeRepr(const Volume& v) {
  const VolumeGeometry g = geometryOf(v.modelToWorld(), v.dimensions());
  std::string s = "<voxflow.Volume " + dimsText(v.dimensions()) + " " + std::string(voxelTypeName(v.voxelType()));
  if (v.channels() > 1) s += " x " + std::to_string(v.channels()) + " channels";
  s += ", spacing " + vectorText(g.spacing) + " mm, origin " + vectorText(g.origin) + " mm, " +
       orientationCode(g.direction);
  if (v.isLabelMap()) s += ", label map of " + std::to_string(v.labels()->size()) + " labels";
  return s + ">";
}

void applyExtras(Volume& v, py::handle dataRange, py::handle labels) {
  if (!dataRange.is_none()) {
    if (py::isinstance<py::str>(dataRange) || !py::hasattr(dataRange, "__len__") || py::len(dataRange) != 2)
      throw py::type_error("data_range must be (low, high), got " + pythonRepr(dataRange));
    v.setDataRange({numberArgument(dataRange[py::int_(0)], "data_range[0]"),
                    numberArgument(dataRange[py::int_(1)], "data_range[1]")});
  }
  if (!labels.is_none()) v.setLabels(labelsFromPython(labels));
}

// A slice of a sequence: the same steps (shared, not copied) and times.
PySequence sliceOf(const VolumeSequence& seq, const py::slice& slice) {
  py::ssize_t start = 0, stop = 0, step = 0, count = 0;
  if (!slice.compute(static_cast<py::ssize_t>(seq.size()), &start, &stop, &step, &count)) throw py::error_already_set();
  if (count == 0) throw py::index_error("an empty slice of a VolumeSequence: a sequence has at least one step");
  std::vector<std::shared_ptr<const Volume>> steps;
  std::vector<double> times;
  for (py::ssize_t i = 0, at = start; i < count; ++i, at += step) {
    steps.push_back(seq.step(static_cast<std::size_t>(at)));
    times.push_back(seq.time(static_cast<std::size_t>(at)));
  }
  return PySequence{std::make_shared<VolumeSequence>(std::move(steps), std::move(times))};
}

std::size_t stepIndex(const VolumeSequence& seq, py::handle index) {
  if (py::isinstance<py::bool_>(index) || !PyIndex_Check(index.ptr()))
    throw py::type_error("VolumeSequence indices must be integers or slices, not " + pythonTypeName(index));
  const long long n = static_cast<long long>(seq.size());
  long long i = integerArgument(index, "the index");
  if (i < 0) i += n;
  if (i < 0 || i >= n)
    throw py::index_error("step " + std::to_string(integerArgument(index, "the index")) + " of a VolumeSequence of " +
                          std::to_string(n) + " steps (valid: 0.." + std::to_string(n - 1) + ", or -" +
                          std::to_string(n) + "..-1 from the end)");
  return static_cast<std::size_t>(i);
}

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

  // What spacing= defaults to: "left out", told apart from an explicit None.
  py::object unset = py::module_::import("builtins").attr("object")();
  m.attr("_UNSET") = unset;
  auto spacingArg = [&] { return py::arg_v("spacing", unset, "(from model_to_world, else 1 mm)"); };

  py::class_<PyVolume>(m, "Volume", R"(A volume on a regular grid: scalar, or up to 8 interleaved channels.

Volume(array, spacing=..., model_to_world=None, data_range=None, origin=None,
       direction=None, labels=None)

array: (z, y, x), or (z, y, x, channel), of uint8, int16, uint16, float32 or uint32 (label maps beyond 16 bits),
copied once; voxel (i, j, k) is array[k, j, i].

Geometry (world millimetres; patient LPS where a reader placed the volume:
+x left, +y posterior, +z superior). The centre of voxel (i, j, k) is

    origin + direction @ (spacing * (i, j, k))

origin is the centre of the first voxel, not a corner: the grid reaches
half a voxel beyond its outer voxel centres. direction's columns are the
unit directions of the i, j and k axes, and orientation names where they
point ("LPS": +x, +y, +z). index_to_world is the same as one 4 x 4 matrix
from (i, j, k, 1), nibabel's "affine" but in LPS. model_to_world is
Voxflow's own form (architecture.md): it maps the unit cube [0, 1]^3 over the
grid's whole extent onto the world, so voxel centres are at
((i + 0.5) / nx, (j + 0.5) / ny, (k + 0.5) / nz) in it and its corners are
the outer faces of the outer voxels.

Give spacing with model_to_world, with origin and direction, or alone (the
volume centred at the world origin). Left out, spacing is what
model_to_world implies (1 mm without one); given with it, the two must agree.
labels (a list of {"value", "name", "color", ...} or {value: name}) makes an
integer volume a label map.)")
      .def(py::init([unset](py::handle array, py::handle spacing, py::handle modelToWorld, py::handle dataRange,
                            py::handle origin, py::handle direction, py::handle labels) {
             auto v = volumeFromArray(array, placementFrom(spacing, modelToWorld, origin, direction, unset));
             applyExtras(*v, dataRange, labels);
             return PyVolume{std::move(v)};
           }),
           py::arg("array"), spacingArg(), py::arg("model_to_world") = py::none(),
           py::arg("data_range") = py::none(), py::arg("origin") = py::none(), py::arg("direction") = py::none(),
           py::arg("labels") = py::none())
      .def_static("like", [](const PyVolume& reference, py::handle array, py::handle dataRange, py::handle labels) {
        const Volume& ref = *reference.volume;
        Placement p;
        p.spacing = glm::dvec3(ref.spacing());
        p.modelToWorld = ref.modelToWorld();
        py::array a = py::isinstance<py::array>(array) ? py::reinterpret_borrow<py::array>(array) : py::array();
        if (a && a.ndim() >= 3) {
          const glm::ivec3 d = ref.dimensions();
          if (a.shape(0) != d.z || a.shape(1) != d.y || a.shape(2) != d.x)
            throw py::value_error("Volume.like: the array's grid " + std::string(py::str(a.attr("shape"))) +
                                  " is not the reference's (z, y, x) = (" + std::to_string(d.z) + ", " +
                                  std::to_string(d.y) + ", " + std::to_string(d.x) + ")");
        }
        auto v = volumeFromArray(array, p);
        applyExtras(*v, dataRange, labels);
        return PyVolume{std::move(v)};
      }, py::arg("reference"), py::arg("array"), py::arg("data_range") = py::none(), py::arg("labels") = py::none(),
         "A new volume of `array` (the reference's grid, any voxel type) placed exactly as `reference`: same "
         "spacing, origin and direction. Labels are not copied: pass labels= for a label map.")
      .def_property_readonly("array", [](const PyVolume& v) { return voxelArray(v.volume); },
                             "The voxels, z x y x x (x channel when there are several; a read-only view)")
      .def_property_readonly("shape", [](const PyVolume& v) {
        auto d = v.volume->dimensions();
        return py::make_tuple(d.z, d.y, d.x);
      }, "(z, y, x): the grid, as array.shape (without the channel axis)")
      .def_property_readonly("dtype", [](const PyVolume& v) { return std::string(voxelTypeName(v.volume->voxelType())); })
      .def_property_readonly("channels", [](const PyVolume& v) { return v.volume->channels(); },
                             "Values per voxel: 1 for scalar data, 3 for a colour DICOM, up to 8")
      .def_property_readonly("spacing", [](const PyVolume& v) {
        // From the placement, so that origin + direction @ (spacing * index) holds (Volume's own
        // spacing is checked against it for volumes made here; a file's header may disagree).
        return tuple3(geometryOf(v.volume->modelToWorld(), v.volume->dimensions()).spacing);
      }, "(x, y, z): mm between neighbouring voxel centres along i, j, k (as placed)")
      .def_property_readonly("origin", [](const PyVolume& v) {
        return tuple3(geometryOf(v.volume->modelToWorld(), v.volume->dimensions()).origin);
      }, "(x, y, z): the world position of the centre of voxel (0, 0, 0), mm (not the grid's corner)")
      .def_property_readonly("direction", [](const PyVolume& v) {
        return squareArray<3>(geometryOf(v.volume->modelToWorld(), v.volume->dimensions()).direction);
      }, "3 x 3: column a is the unit world direction of voxel axis a (i = x, j = y, k = z)")
      .def_property_readonly("orientation", [](const PyVolume& v) {
        return orientationCode(geometryOf(v.volume->modelToWorld(), v.volume->dimensions()).direction);
      }, "Where the i, j, k axes point, one letter each: L/R (+x/-x), P/A (+y/-y), S/I (+z/-z); 'LPS' for identity")
      .def_property_readonly("model_to_world", [](const PyVolume& v) { return squareArray<4>(v.volume->modelToWorld()); },
                             "4 x 4: the unit cube over the grid's extent -> world (see the class doc)")
      .def_property_readonly("index_to_world", [](const PyVolume& v) {
        return squareArray<4>(indexToWorld(v.volume->modelToWorld(), v.volume->dimensions()));
      }, "4 x 4: voxel index (i, j, k, 1) -> world position of that voxel's centre (mm)")
      .def_property_readonly("value_range", [](const PyVolume& v) {
        return py::make_tuple(v.volume->valueRange().x, v.volume->valueRange().y);
      }, "The smallest and largest stored value")
      .def_property_readonly("data_range", [](const PyVolume& v) {
        return py::make_tuple(v.volume->dataRange().x, v.volume->dataRange().y);
      }, "The range mapped onto [0, 1] for transfer functions")
      .def_property_readonly("labels", [](const PyVolume& v) -> py::object {
        if (!v.volume->isLabelMap()) return py::none();
        return labelsToPython(*v.volume->labels());
      }, "A label map's table: [{'value', 'name', 'color' (r, g, b, a in 0..1), 'visible', 'terminology', "
         "'layer'}], sorted by layer, then value (a label map of several layers holds overlapping segments, "
         "one layer per channel); None for intensity data")
      .def_property_readonly("is_label_map", [](const PyVolume& v) { return v.volume->isLabelMap(); })
      .def("__repr__", [](const PyVolume& v) { return volumeRepr(*v.volume); });

  py::class_<PySequence>(m, "VolumeSequence", R"(Time steps of a volume sharing one grid: a Python sequence of Volumes.

VolumeSequence(steps, times=None, spacing=..., model_to_world=None,
               origin=None, direction=None): steps are arrays (copied once
each, placed as for Volume) or Volumes (copied, keeping their placement);
every step gets the shared data range of the series, as for a 4-D file.
len(), seq[i] (negative from the end), seq[a:b] (a VolumeSequence of the
same steps, not copied) and iteration work as for a list.)")
      .def(py::init([unset](py::handle steps, py::handle times, py::handle spacing, py::handle modelToWorld,
                            py::handle origin, py::handle direction) {
             if (py::isinstance<py::str>(steps) || !py::hasattr(steps, "__iter__"))
               throw py::type_error("steps must be a list of 3-D arrays or Volumes, got " + pythonTypeName(steps));
             return PySequence{sequenceFrom(steps, placementFrom(spacing, modelToWorld, origin, direction, unset), times)};
           }),
           py::arg("steps"), py::arg("times") = py::none(), spacingArg(), py::arg("model_to_world") = py::none(),
           py::arg("origin") = py::none(), py::arg("direction") = py::none())
      .def("__len__", [](const PySequence& s) { return s.sequence->size(); })
      .def("__getitem__", [](const PySequence& s, py::handle index) -> py::object {
        if (py::isinstance<py::slice>(index)) return py::cast(sliceOf(*s.sequence, py::reinterpret_borrow<py::slice>(index)));
        return py::cast(PyVolume{s.sequence->step(stepIndex(*s.sequence, index))});
      }, py::arg("index"))
      .def("__iter__", [](const PySequence& s) {
        py::list steps;
        for (const auto& v : s.sequence->steps()) steps.append(py::cast(PyVolume{v}));
        return py::iter(steps);
      })
      .def_property_readonly("times", [](const PySequence& s) {
        std::vector<double> t;
        for (std::size_t i = 0; i < s.sequence->size(); ++i) t.push_back(s.sequence->time(i));
        return t;
      }, "Each step's time stamp (seconds where the file says; else 0, 1, 2, ...)")
      .def("__repr__", [](const PySequence& s) {
        const auto& seq = *s.sequence;
        const Volume& first = *seq.step(0);
        char range[64];
        std::snprintf(range, sizeof range, "%.6g .. %.6g", seq.time(0), seq.time(seq.size() - 1));
        return "<voxflow.VolumeSequence " + std::to_string(seq.size()) + (seq.size() == 1 ? " step" : " steps") +
               " of " + dimsText(first.dimensions()) + " " + std::string(voxelTypeName(first.voxelType())) +
               ", times " + range + ">";
      });
}

}  // namespace voxflow::python
