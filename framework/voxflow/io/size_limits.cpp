#include "voxflow/io/size_limits.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <unistd.h>

#include "voxflow/io/byte_count.h"

namespace voxflow::io {

std::optional<std::uint64_t> checkedProduct(std::initializer_list<std::uint64_t> factors) {
  std::uint64_t p = 1;
  for (std::uint64_t f : factors) {
    if (__builtin_mul_overflow(p, f, &p)) return std::nullopt;
  }
  return p;
}

std::optional<std::uint64_t> checkedSum(std::uint64_t a, std::uint64_t b) {
  std::uint64_t s;
  if (__builtin_add_overflow(a, b, &s)) return std::nullopt;
  return s;
}

std::optional<std::uint64_t> parseByteSize(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = text.substr(used);
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.back()))) unit.pop_back();
  double scale = 1.0;
  if (!unit.empty()) {
    switch (std::tolower(static_cast<unsigned char>(unit[0]))) {
      case 'k': scale = 1024.0; break;
      case 'm': scale = 1024.0 * 1024.0; break;
      case 'g': scale = 1024.0 * 1024.0 * 1024.0; break;
      case 't': scale = 1024.0 * 1024.0 * 1024.0 * 1024.0; break;
      default: return std::nullopt;
    }
    const std::string rest = unit.substr(1);
    if (!(rest.empty() || rest == "b" || rest == "B" || rest == "iB" || rest == "ib")) return std::nullopt;
  }
  const double bytes = value * scale;
  if (!std::isfinite(bytes) || bytes < 0.0 || bytes >= 1.8e19) return std::nullopt;
  return static_cast<std::uint64_t>(bytes);
}

std::uint64_t allocationLimit() {
  if (const char* env = std::getenv("VOXFLOW_MAX_ALLOCATION"); env && *env) {
    const auto parsed = parseByteSize(env);
    if (!parsed) {
      throw std::runtime_error(std::string("VOXFLOW_MAX_ALLOCATION='") + env +
                               "' is not a size (write e.g. 2G, 512M or a number of bytes)");
    }
    return *parsed;
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return std::uint64_t{4} << 30;  // unknown: a conservative 4 GiB
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) / 2;
}

void checkAllocation(const std::filesystem::path& file, std::uint64_t bytes, const std::string& what) {
  const std::uint64_t limit = allocationLimit();
  if (bytes <= limit) return;
  throw std::runtime_error(file.string() + ": " + what + " needs " + formatByteCount(bytes) +
                           ", more than the allocation limit of " + formatByteCount(limit) +
                           " (half the physical memory unless VOXFLOW_MAX_ALLOCATION says otherwise)");
}

}  // namespace voxflow::io
