#include "scaffold.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <regex>
#include <span>
#include <stdexcept>

#include "cli.h"
#include "voxflow/gl/shader_file.h"
#include "voxflow/io/atomic_file.h"

#ifndef VOXFLOW_VERSION
#define VOXFLOW_VERSION "0.0.0"
#endif

namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> scaffoldTemplates();  // embedded by app/CMakeLists.txt
}

namespace voxflow::cli {
namespace {

const char* templateText(const std::string& name) {
  for (const auto& f : generated::scaffoldTemplates())
    if (name == f.name) return f.source;
  throw std::logic_error("no embedded template '" + name + "'");  // a build error, not a user's
}

std::string fill(std::string text, const TemplateValues& values) {
  for (const auto& [key, value] : values) {
    const std::string tag = "@" + key + "@";
    for (auto pos = text.find(tag); pos != std::string::npos; pos = text.find(tag, pos + value.size()))
      text.replace(pos, tag.size(), value);
  }
  return text;
}

}  // namespace

ScaffoldArgs parseScaffoldArgs(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions) {
  ScaffoldArgs out;
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool known = a == "--dir" || std::find(valueOptions.begin(), valueOptions.end(), a) != valueOptions.end();
    if (a == "-h" || a == "--help") {
      out.help = true;
    } else if (known) {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      out.options[a] = args[++i];
    } else if (a.rfind("--", 0) == 0) {
      throw UsageError("unknown option '" + a + "'");
    } else {
      positional.push_back(a);
    }
  }
  if (out.help) return out;
  if (positional.size() != 1) throw UsageError("expects exactly one NAME");
  out.name = positional.front();
  requireClassName(out.name);
  return out;
}

std::string snakeCase(const std::string& camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const char c = camel[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0 && !std::isupper(static_cast<unsigned char>(camel[i - 1]))) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

std::string titleCase(const std::string& camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    if (i > 0 && std::isupper(static_cast<unsigned char>(camel[i])) &&
        !std::isupper(static_cast<unsigned char>(camel[i - 1])))
      out += ' ';
    out += camel[i];
  }
  return out;
}

void requireClassName(const std::string& name) {
  if (!std::regex_match(name, std::regex("[A-Z][A-Za-z0-9]*")))
    throw UsageError("NAME must be a C++ class name in CamelCase (a capital letter, then letters and digits), got '" +
                     name + "'");
}

std::string sdkVersion() {
  const std::string version = VOXFLOW_VERSION;
  return version.substr(0, version.rfind('.'));
}

bool writeScaffold(const std::string& command, const std::filesystem::path& dir,
                   const std::vector<ScaffoldFile>& files, const TemplateValues& values) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) &&
      (!std::filesystem::is_directory(dir, ec) || !std::filesystem::is_empty(dir, ec))) {
    std::cerr << "voxflow " << command << ": '" << dir.string() << "' exists and is not an empty folder; "
              << "choose another --dir\n";
    return false;
  }
  for (const auto& f : files) {
    const auto path = dir / f.path;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      std::cerr << "voxflow " << command << ": cannot create '" << path.parent_path().string()
                << "': " << ec.message() << "\n";
      return false;
    }
    writeFileAtomically(path, fill(templateText(f.templateName), values));
    std::cout << path.string() << "\n";
  }
  return true;
}

}  // namespace voxflow::cli
