#pragma once
// RLE Lossless (PS3.5 Annex G) decoded without GDCM, for colour images
// (dicom_colour.h says why). One fragment holds one frame: a 64-byte header
// (the number of segments and their 15 offsets) and the segments, one per
// byte of each sample, the most significant byte first, sample after sample
// (all of R, then G, then B), each PackBits-coded.
#include <cstddef>
#include <string>

namespace voxflow {

// Decodes one frame from its fragment (`bytes`, `length`) into `out`:
// `pixels` pixels of `samples` samples of `bytesPerSample` bytes, interleaved
// (pixel after pixel, the samples of a pixel side by side, each in the
// machine's byte order). Throws std::runtime_error prefixed by `where` (the
// file and fragment) when the header does not hold samples * bytesPerSample
// segments inside the fragment, or a segment decodes to another number of
// bytes than `pixels`.
void decodeRleFrame(const char* bytes, std::size_t length, std::size_t pixels, int samples, int bytesPerSample,
                    char* out, const std::string& where);

}  // namespace voxflow
