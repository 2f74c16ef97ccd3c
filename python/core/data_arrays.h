#pragma once
// The data types as Python sees them, and their numpy forms.
//
// Python holds the same std::shared_ptr<const T> that ports carry, so an
// image taken from a canvas or a volume handed to a network is shared, not
// copied. Arrays that show stored data (depth, float colour, voxels) are
// read-only views kept alive by that pointer; the only conversions that copy
// are those that must change the layout: numpy -> Volume/Image (once) and
// the 8-bit straight-alpha colour (the bytes `voxflow render` writes as PNG).
#include <memory>
#include <optional>

#include <glm/glm.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "voxflow/data/image.h"
#include "voxflow/data/volume.h"
#include "voxflow/data/volume_sequence.h"

namespace voxflow::python {

struct PyImage {
  std::shared_ptr<const Image> image;
  bool floatColor = false;  // what .color returns: float32 premultiplied instead of uint8 straight
};
struct PyVolume {
  std::shared_ptr<const Volume> volume;
};
struct PySequence {
  std::shared_ptr<const VolumeSequence> sequence;
};

// H x W x 4 uint8, straight alpha: Image::rgba8(), exactly what writePng encodes.
pybind11::array colorBytes(const std::shared_ptr<const Image>& image);
// H x W x 4 float32, premultiplied, as stored (a read-only view).
pybind11::array colorFloats(const std::shared_ptr<const Image>& image);
// H x W float32 normalised depth (a read-only view).
pybind11::array depthArray(const std::shared_ptr<const Image>& image);
// From H x W x 4, H x W x 3 or H x W: uint8 is straight alpha (as .color
// gives it), float is premultiplied in [0,1] (as .color with float_color).
// Depth: H x W (default 1 = background). Throws pybind11::value_error /
// type_error saying what shape or dtype was expected.
std::shared_ptr<Image> imageFromArrays(pybind11::handle color, pybind11::handle depth);

// Z x Y x X (x fastest, as stored) view of the voxels; Z x Y x X x C for
// a volume of C > 1 channels (interleaved, as stored).
pybind11::array voxelArray(const std::shared_ptr<const Volume>& volume);

// Where a volume made from an array goes, as the keyword arguments of
// Volume(), VolumeSequence() and set_volume() give it: spacing and a
// model_to_world matrix, or spacing with origin and direction (see
// volume_geometry.h), each optional. Left out: the spacing the matrix
// implies (else 1 mm), the default placement (centred at the origin).
struct Placement {
  std::optional<glm::dvec3> spacing;
  std::optional<glm::mat4> modelToWorld;
  std::optional<glm::dvec3> origin;
  std::optional<glm::dmat3> direction;
};
// Parses and checks those arguments (`unset` is the object spacing's
// default is: left out). Throws pybind11::type_error / value_error naming
// the argument: spacing=None, a matrix that places nothing, both a matrix
// and origin/direction.
Placement placementFrom(pybind11::handle spacing, pybind11::handle modelToWorld, pybind11::handle origin,
                        pybind11::handle direction, pybind11::handle unset);

// A 3-D (z, y, x) or 4-D (z, y, x, channel) uint8/int16/uint16/float32
// array (any strides) copied once into a Volume placed by `placement`
// (spacing checked against its matrix). Throws pybind11::type_error /
// value_error.
std::shared_ptr<Volume> volumeFromArray(pybind11::handle array, const Placement& placement = {});

// Steps from arrays or voxflow.Volume objects; every step gets the shared
// data range of the series (as readers make time series). Times default to
// 0, 1, 2... `placement` places the arrays (Volumes keep their own).
std::shared_ptr<const VolumeSequence> sequenceFrom(pybind11::handle steps, const Placement& placement,
                                                   pybind11::handle times);

// glm <-> numpy (4x4, row = math row).
pybind11::array matrixArray(const glm::mat4& m);
glm::mat4 matrixFrom(pybind11::handle array);

}  // namespace voxflow::python
