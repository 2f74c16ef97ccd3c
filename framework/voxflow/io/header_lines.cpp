#include "voxflow/io/header_lines.h"

#include <stdexcept>

namespace voxflow::io {

bool readHeaderLine(std::istream& in, std::string& line, const std::filesystem::path& file, std::size_t& number,
                    std::size_t maxLength) {
  line.clear();
  std::streambuf* buffer = in.rdbuf();
  bool any = false;
  while (true) {
    const int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      break;
    }
    any = true;
    if (c == '\n') break;
    if (line.size() >= maxLength)
      throw std::runtime_error(file.string() + ": line " + std::to_string(number + 1) + " of the header is longer than " +
                               std::to_string(maxLength) + " bytes (not a text header?)");
    line.push_back(static_cast<char>(c));
  }
  if (!any) return false;
  ++number;
  return true;
}

}  // namespace voxflow::io
