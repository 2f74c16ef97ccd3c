#pragma once
// A walk over a DICOM file's top-level data elements before GDCM reads it:
// GDCM allocates what an element's length claims before it reads the
// element, so a file whose lengths lie (fuzz/findings: a mutated length made
// `voxflow info` peak near 1 GB) must be refused here, with the element and
// what it claims, and never handed to GDCM.
//
// The walk reads only element headers (tag, VR, length) and seeks over the
// values: the file meta group (explicit VR little endian; after a "DICM"
// prefix it must be there, with its Transfer Syntax UID, or GDCM guesses the
// encoding from the data set's first bytes), then the data set in the
// encoding its transfer syntax names (implicit or explicit VR, little or big
// endian), into sequences and their items (defined or undefined length,
// up to 16 levels deep) and the fragments of encapsulated pixel data.
// Explicit VRs of the groups GDCM's image code reads through gdcm::Attribute
// (0018, 0020, 0028, 0054) must be compatible with GDCM's dictionary (it
// asserts otherwise), and only SQ, UN and pixel data may have an undefined
// length. The items of a UN of undefined length are walked in implicit VR
// little endian, as PS3.5 6.2.2 says they are stored (and GDCM reads them),
// and refused when they are not. Every delimiter must have length 0. The
// walk stops at a deflated data set and at zero padding after the last
// element.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace voxflow::io {

// Where the walk found the top-level Pixel Data, and how its bytes are laid
// out there: what the reader needs to copy native pixels straight from the
// file (dicom_native.h), and where the header ends (GDCM's header scan
// reads no further). Deflated data sets have none (GDCM reads those).
struct DicomPixelDataSpan {
  std::uint64_t offset = 0, length = 0;  // the value's bytes in the file (length 0 when encapsulated)
  bool encapsulated = false;             // fragments of compressed data (undefined length): GDCM's to decode
  bool bigEndian = false;                // Explicit VR Big Endian
  bool words = false;                    // VR OW (16-bit words); implicit VR counts as OW
  std::string transferSyntax;            // the file meta information's UID, empty when there is none
};

// Why `file` must not be read as DICOM (a length beyond the end of the file,
// bytes that are no data element), or nullopt when its elements add up.
// `pixelData`, when given, is set where the walk passed Pixel Data.
std::optional<std::string> dicomElementProblem(const std::filesystem::path& file,
                                               std::optional<DicomPixelDataSpan>* pixelData = nullptr);

}  // namespace voxflow::io
