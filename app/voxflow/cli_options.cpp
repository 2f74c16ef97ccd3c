#include <algorithm>
#include <charconv>

#include "cli.h"

namespace voxflow::cli {
namespace {

glm::ivec2 parseSize(const std::string& text) {
  const auto x = text.find('x');
  glm::ivec2 size(0);
  if (x != std::string::npos) {
    auto a = std::from_chars(text.data(), text.data() + x, size.x);
    auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), size.y);
    if (a.ec == std::errc() && b.ec == std::errc() && a.ptr == text.data() + x &&
        b.ptr == text.data() + text.size() && size.x > 0 && size.y > 0 && size.x <= 16384 && size.y <= 16384)
      return size;
  }
  throw UsageError("--size expects WIDTHxHEIGHT in pixels (e.g. 800x600), got '" + text + "'");
}

}  // namespace

Options parseOptions(const std::vector<std::string>& args, const std::vector<std::string>& allowed) {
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
  }
  return o;
}

}  // namespace voxflow::cli
