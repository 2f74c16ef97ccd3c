#include <algorithm>
#include <charconv>

#include "cli.h"
#include "voxflow/data/image_size_limit.h"

namespace voxflow::cli {
namespace {

glm::ivec2 parseSize(const std::string& text) {
  const auto x = text.find('x');
  glm::ivec2 size(0);
  if (x != std::string::npos) {
    auto a = std::from_chars(text.data(), text.data() + x, size.x);
    auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), size.y);
    // from_chars refuses what overflows an int, so nothing wraps.
    if (a.ec == std::errc() && b.ec == std::errc() && a.ptr == text.data() + x && b.ptr == text.data() + text.size()) {
      if (size.x > 0 && size.y > 0 && size.x <= kMaxImageSide && size.y <= kMaxImageSide) return size;
      throw UsageError("--size " + text + ": each side must be between 1 and " + std::to_string(kMaxImageSide) +
                       " pixels (and within what the OpenGL implementation allows)");
    }
    if (a.ec == std::errc::result_out_of_range || b.ec == std::errc::result_out_of_range)
      throw UsageError("--size " + text + ": each side must be between 1 and " + std::to_string(kMaxImageSide) +
                       " pixels");
  }
  throw UsageError("--size expects WIDTHxHEIGHT in pixels (e.g. 800x600), got '" + text + "'");
}

}  // namespace

Options parseOptions(const std::vector<std::string>& args, const std::vector<std::string>& allowed,
                     const std::vector<std::string>& flags) {
  Options o;
  auto takes = [&](const std::string& name) {
    return std::find(allowed.begin(), allowed.end(), name) != allowed.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      o.help = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      o.positional.push_back(a);
      continue;
    }
    std::string name = a, value;
    bool inlineValue = false;
    if (auto eq = a.find('='); eq != std::string::npos) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
      inlineValue = true;
    }
    if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
      if (inlineValue) throw UsageError("option " + name + " takes no value");
      o.flags.insert(name);
      continue;
    }
    if (!takes(name)) throw UsageError("unknown option '" + name + "'");
    if (!inlineValue) {
      if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
      value = args[++i];
    }
    if (name == "--plugin") o.plugins.emplace_back(value);
    else if (name == "--out") o.out = value;
    else if (name == "--size") o.size = parseSize(value);
    else if (name == "--set") o.sets.push_back(value);
    else if (name == "--python") o.python.emplace_back(value);
    else if (name == "--inputs-within") o.inputsWithin.emplace_back(value);
    else o.values[name] = value;
  }
  return o;
}

}  // namespace voxflow::cli
