#pragma once
// Sizes that come from a file's header or a raw description are claims, not
// facts: every product of them is computed with overflow checks, and what
// the claim would make the process allocate is compared with one limit
// before anything is allocated.
//
// The limit is half the physical memory unless the environment variable
// VOXFLOW_MAX_ALLOCATION says otherwise ("2G", "512M", "1000000", "0.5T";
// binary units, case-insensitive). A claim beyond it is refused with a
// message naming the file, the size claimed and the limit.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>

namespace voxflow::io {

// a * b * ..., or nullopt when the product does not fit in 64 bits.
std::optional<std::uint64_t> checkedProduct(std::initializer_list<std::uint64_t> factors);
std::optional<std::uint64_t> checkedSum(std::uint64_t a, std::uint64_t b);

// The allocation limit in bytes (see above). Throws std::runtime_error when
// VOXFLOW_MAX_ALLOCATION is set but not a size.
std::uint64_t allocationLimit();
// Parses "2G", "512m", "1000000"; nullopt when it is not a size.
std::optional<std::uint64_t> parseByteSize(const std::string& text);

// Throws std::runtime_error "<file>: <what> needs <bytes> (<n> GB), more than
// the allocation limit of <limit> (set VOXFLOW_MAX_ALLOCATION to change it)"
// when `bytes` exceeds allocationLimit().
void checkAllocation(const std::filesystem::path& file, std::uint64_t bytes, const std::string& what);

}  // namespace voxflow::io
