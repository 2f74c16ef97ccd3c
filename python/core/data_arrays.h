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

// Z x Y x X (x fastest, as stored) view of the voxels.
pybind11::array voxelArray(const std::shared_ptr<const Volume>& volume);
// A 3-D uint8/int16/uint16/float32 array (any strides) copied once into a
// Volume. Throws pybind11::type_error / value_error.
std::shared_ptr<Volume> volumeFromArray(pybind11::handle array, glm::vec3 spacing,
                                        const std::optional<glm::mat4>& modelToWorld);

// Steps from arrays or voxflow.Volume objects; every step gets the shared
// data range of the series (as readers make time series). Times default to
// 0, 1, 2...
std::shared_ptr<const VolumeSequence> sequenceFrom(pybind11::handle steps, glm::vec3 spacing,
                                                   const std::optional<glm::mat4>& modelToWorld,
                                                   pybind11::handle times);

// glm <-> numpy (4x4, row = math row).
pybind11::array matrixArray(const glm::mat4& m);
glm::mat4 matrixFrom(pybind11::handle array);

}  // namespace voxflow::python
