#pragma once
// A walk over a DICOM file's top-level data elements before GDCM reads it:
// GDCM allocates what an element's length claims before it reads the
// element, so a file whose lengths lie (fuzz/findings: a mutated length made
// `voxflow info` peak near 1 GB) must be refused here, with the element and
// what it claims, and never handed to GDCM.
//
// The walk reads only element headers (tag, VR, length) and seeks over the
// values: the file meta group (explicit VR little endian), then the data
// set in the encoding its transfer syntax names (implicit or explicit VR,
// little or big endian). It stops at the first element of undefined length
// (a sequence, encapsulated pixel data: GDCM reads those item by item), at a
// deflated data set and at zero padding after the last element.
#include <filesystem>
#include <optional>
#include <string>

namespace voxflow::io {

// Why `file` must not be read as DICOM (a length beyond the end of the file,
// bytes that are no data element), or nullopt when its elements add up.
std::optional<std::string> dicomElementProblem(const std::filesystem::path& file);

}  // namespace voxflow::io
