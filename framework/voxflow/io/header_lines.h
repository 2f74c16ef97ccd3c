#pragma once
// Lines of a text header (MetaImage, Voreen .dat) read with a bound on each
// line: std::getline keeps reading until it meets a newline, so one
// "line" of gigabytes (a header followed by binary data with no newline, or
// a hostile file) would be held whole before any check on it could run.
#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>

namespace voxflow::io {

// Far longer than any real header line (a 4D TransformMatrix is ~200 bytes).
inline constexpr std::size_t kMaxHeaderLine = 64 * 1024;

// Reads the next line (without its '\n'; a '\r' before it stays, so that
// callers can count the bytes the header took) into `line`; false when
// the stream has ended. Throws std::runtime_error "<file>: line <n> of the
// header is longer than 65536 bytes" past maxLength; `number` counts lines.
bool readHeaderLine(std::istream& in, std::string& line, const std::filesystem::path& file, std::size_t& number,
                    std::size_t maxLength = kMaxHeaderLine);

}  // namespace voxflow::io
