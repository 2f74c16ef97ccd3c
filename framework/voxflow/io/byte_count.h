#pragma once
// Human-readable byte counts for error messages ("7.1 MB"), so that a user
// comparing what a header claims with what a file holds sees sizes, not
// thirteen-digit numbers.
#include <cstdint>
#include <string>

namespace voxflow::io {

// Decimal units (1 MB = 10^6 bytes, as `ls -lh --si` and file managers show),
// one decimal: "512 bytes", "3.2 kB", "7.1 MB", "1.4 GB".
std::string formatByteCount(std::uint64_t bytes);

}  // namespace voxflow::io
