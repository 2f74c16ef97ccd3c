// voxflow.read_volume and voxflow.read_series: a file or folder read with
// the session's volume readers (every module's formats, as `voxflow
// formats` lists them), without building a network.
#include <filesystem>

#include "core/data_arrays.h"
#include "core/python_arguments.h"
#include "module/bindings.h"
#include "module/suggestions.h"
#include "voxflow/io/volume_file.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

std::filesystem::path pathArgument(py::handle path) {
  if (!py::isinstance<py::str>(path) && !py::hasattr(path, "__fspath__"))
    throw py::type_error("path must be a file or folder name (str or os.PathLike), got " + pythonRepr(path) + " (" +
                         pythonTypeName(path) + ")");
  py::object text = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(text))
    throw py::type_error("path must name a file as text, got " + pythonTypeName(text));
  return std::filesystem::path(text.cast<std::string>());
}

VolumeReadOptions optionsFrom(py::handle series, py::handle placement) {
  VolumeReadOptions options;
  if (!series.is_none()) {
    if (py::isinstance<py::str>(series)) {
      options.series = series.cast<std::string>();
    } else {
      const long long index = integerArgument(series, "series (an index into `voxflow info`'s list, or a UID)");
      if (index < 0) throw py::value_error("series must be an index >= 0 or a series UID, got " + std::to_string(index));
      options.series = std::to_string(index);
    }
  }
  if (!py::isinstance<py::str>(placement))
    throw py::type_error("placement must be 'file' or 'centred', got " + pythonRepr(placement));
  const std::string p = placement.cast<std::string>();
  if (p != "file" && p != "centred")
    throw py::value_error("placement must be 'file' (the file's patient coordinates, LPS mm) or 'centred' (its "
                          "orientation, its centre at the world origin), got '" + p + "'" +
                          didYouMean(p, {"file", "centred"}));
  options.centred = p == "centred";
  return options;
}

std::shared_ptr<const VolumeSequence> read(Session& session, py::handle pathObj, py::handle series,
                                           py::handle placement) {
  const std::filesystem::path path = pathArgument(pathObj);
  const VolumeReadOptions options = optionsFrom(series, placement);
  std::shared_ptr<const VolumeSequence> seq;
  std::string failure;
  {
    py::gil_scoped_release release;  // a DICOM folder takes a while; other threads go on
    try {
      seq = std::make_shared<VolumeSequence>(loadVolumeFile(session.modules.volumeReaders(), path, options));
    } catch (const std::exception& e) {
      failure = e.what();  // the readers' messages name the file
    }
  }
  if (!seq) raise(errors().read, failure);
  return seq;
}

}  // namespace

void bindReading(py::module_& m, const std::shared_ptr<Session>& session) {
  m.def("read_series", [session](py::handle path, py::handle series, py::handle placement) {
    return PySequence{read(*session, path, series, placement)};
  }, py::arg("path"), py::arg("series") = py::none(), py::arg("placement") = "file",
     R"(Reads a volume file or folder (NIfTI, DICOM series, MetaImage, ...: see `voxflow formats`) into a
VolumeSequence of its time steps (one for a 3-D file).

series: which series of a DICOM folder holding several: its index in `voxflow info`'s list or its UID
(None: the only one; several raise ReadError listing them). placement: "file" keeps the file's patient
coordinates (LPS mm: origin, direction and spacing as the file says); "centred" keeps its orientation and
moves its centre to the world origin, as VolumeSource does by default. Raises ReadError naming the file
and what is wrong with it.)");
  m.def("read_volume", [session](py::handle path, py::handle series, py::handle placement) {
    auto seq = read(*session, path, series, placement);
    if (seq->size() != 1)
      throw py::value_error(std::string(py::str(path)) + " holds " + std::to_string(seq->size()) +
                            " time steps: read it with voxflow.read_series (read_series(path)[i] is step i)");
    return PyVolume{seq->step(0)};
  }, py::arg("path"), py::arg("series") = py::none(), py::arg("placement") = "file",
     R"(Reads a 3-D volume file or folder: voxflow.read_volume("head.nii.gz").

The Volume has .array (z, y, x), .spacing, .origin (the first voxel's centre), .direction, .orientation
("LPS" ...), .channels and, for a label map, .labels: see help(voxflow.Volume) for the half-voxel
convention. series and placement as for read_series; a file of several time steps raises ValueError
(use read_series). Raises ReadError naming the file and what is wrong with it.)");
}

}  // namespace voxflow::python
