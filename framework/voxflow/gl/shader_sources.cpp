#include "voxflow/gl/shader_sources.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/shader.h"

namespace voxflow::gl {
namespace {

std::vector<std::filesystem::path> dirsFromEnvironment() {
  std::vector<std::filesystem::path> dirs;
  const char* env = std::getenv("VOXFLOW_SHADER_DIR");
  if (env == nullptr) return dirs;
  std::string_view list(env);
  while (!list.empty()) {
    const std::size_t colon = list.find(':');
    const std::string_view dir = list.substr(0, colon);
    if (!dir.empty()) dirs.emplace_back(std::string(dir));
    if (colon == std::string_view::npos) break;
    list.remove_prefix(colon + 1);
  }
  return dirs;
}

// "a/b/../c.glsl" -> "a/c.glsl", with '/' separators.
std::string normalName(const std::string& name) {
  return std::filesystem::path(name).lexically_normal().generic_string();
}

// `line` as `#include "x"`, giving x; false for any other line.
bool parseInclude(std::string_view line, std::string& target) {
  std::size_t i = 0;
  auto skipSpace = [&] {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  };
  skipSpace();
  if (i >= line.size() || line[i] != '#') return false;
  ++i;
  skipSpace();
  if (line.substr(i, 7) != "include") return false;
  i += 7;
  skipSpace();
  if (i >= line.size() || line[i] != '"') return false;
  const std::size_t close = line.find('"', i + 1);
  if (close == std::string_view::npos) return false;
  target = std::string(line.substr(i + 1, close - i - 1));
  return true;
}

bool isVersionLine(std::string_view line) {
  const std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line[i] != '#') return false;
  const std::size_t j = line.find_first_not_of(" \t", i + 1);
  return j != std::string_view::npos && line.substr(j, 7) == "version";
}

std::string defineLine(const std::string& define) {
  std::string d = define;
  const std::size_t eq = d.find('=');
  const std::size_t end = std::min(eq, d.find_first_of(" \t"));
  const std::string name = d.substr(0, end);
  bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok)
    throw ShaderError("bad shader define \"" + define +
                      "\": expected NAME, NAME VALUE or NAME=VALUE");
  if (eq == end && eq != std::string::npos) d[eq] = ' ';
  return "#define " + d + "\n";
}

class Assembler {
 public:
  explicit Assembler(const ShaderSources& sources) : sources_(sources) {}

  AssembledShader run(std::string_view name, const std::vector<std::string>& defines) {
    const std::string main = normalName(std::string(name));
    out_.fileNames.push_back(main);
    out_.text = "#version 450 core\n";
    if (!defines.empty()) {
      out_.fileNames.push_back("<defines>");
      out_.text += "#line 1 1\n";
      for (const std::string& d : defines) out_.text += defineLine(d);
    }
    out_.text += "#line 1 0\n";
    included_.insert(main);
    expand(main, 0, sources_.source(main));
    return std::move(out_);
  }

 private:
  void expand(const std::string& file, std::size_t number, const std::string& text) {
    std::istringstream in(text);
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo) {
      std::string target;
      if (isVersionLine(line)) {
        out_.text += "// " + line + "  (buildProgram sets the version)\n";
      } else if (parseInclude(line, target)) {
        const std::string found = resolve(file, lineNo, target);
        if (!included_.insert(found).second) {
          out_.text += "// #include \"" + target + "\" (already included)\n";
          continue;
        }
        const std::size_t n = out_.fileNames.size();
        out_.fileNames.push_back(found);
        out_.text += "#line 1 " + std::to_string(n) + "\n";
        expand(found, n, sources_.source(found));
        out_.text += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(number) + "\n";
      } else {
        out_.text += line;
        out_.text += '\n';
      }
    }
  }

  // The included file's name in the table: next to the including file
  // first, then from the root.
  std::string resolve(const std::string& file, int lineNo, const std::string& target) {
    const std::string parent = std::filesystem::path(file).parent_path().generic_string();
    std::vector<std::string> candidates;
    if (!parent.empty()) candidates.push_back(normalName(parent + "/" + target));
    candidates.push_back(normalName(target));
    for (const std::string& c : candidates)
      if (sources_.contains(c)) return c;
    std::string looked;
    for (const std::string& c : candidates) looked += (looked.empty() ? "" : " and ") + c;
    throw ShaderError(file + ":" + std::to_string(lineNo) + ": error: cannot #include \"" +
                      target + "\": no shader file " + looked);
  }

  const ShaderSources& sources_;
  AssembledShader out_;
  std::set<std::string> included_;
};

}  // namespace

ShaderSources::ShaderSources(std::span<const ShaderFile> files)
    : ShaderSources(files, dirsFromEnvironment()) {}

ShaderSources::ShaderSources(std::span<const ShaderFile> files,
                             std::vector<std::filesystem::path> overrideDirs)
    : overrideDirs_(std::move(overrideDirs)) {
  addBuiltins();
  for (const ShaderFile& f : files)
    if (f.name != nullptr && f.source != nullptr) files_[f.name] = f.source;
}

ShaderSources ShaderSources::fromStrings(std::map<std::string, std::string> files) {
  ShaderSources s;
  s.addBuiltins();
  for (auto& [name, text] : files) s.files_[name] = std::move(text);
  return s;
}

void ShaderSources::addBuiltins() {
  files_[std::string(kFullscreenVertexShader)] = std::string(fullscreenVertexSource());
}

bool ShaderSources::contains(std::string_view name) const {
  if (files_.find(name) != files_.end()) return true;
  std::error_code ec;
  for (const auto& dir : overrideDirs_)
    if (std::filesystem::is_regular_file(dir / name, ec)) return true;
  return false;
}

std::string ShaderSources::source(std::string_view name) const {
  for (const auto& dir : overrideDirs_) {
    const std::filesystem::path path = dir / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) continue;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ShaderError("cannot read shader file " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  if (auto it = files_.find(name); it != files_.end()) return it->second;
  std::string known;
  for (const auto& [n, text] : files_) known += (known.empty() ? "" : ", ") + n;
  throw ShaderError("no shader file " + std::string(name) + " (known: " + known + ")");
}

std::vector<std::string> ShaderSources::names() const {
  std::vector<std::string> out;
  for (const auto& [n, text] : files_) out.push_back(n);
  return out;
}

AssembledShader assembleShader(const ShaderSources& sources, std::string_view name,
                               const std::vector<std::string>& defines) {
  return Assembler(sources).run(name, defines);
}

Program buildProgram(const ShaderSources& sources, std::span<const ShaderStage> stages,
                     const std::vector<std::string>& defines) {
  if (stages.empty()) throw ShaderError("a program needs at least one shader stage");
  std::vector<Shader> shaders;
  std::string label;
  for (const ShaderStage& s : stages) {
    AssembledShader a = assembleShader(sources, s.name, defines);
    shaders.push_back(Shader::compile(s.stage, a.text, a.fileNames));
    label += (label.empty() ? "" : " + ") + a.fileNames[0];
  }
  std::vector<const Shader*> pointers;
  for (const Shader& s : shaders) pointers.push_back(&s);
  return Program::link(pointers, label);
}

Program buildProgram(const ShaderSources& sources, std::string_view vertexName,
                     std::string_view fragmentName, const std::vector<std::string>& defines) {
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, std::string(vertexName)},
                                {GL_FRAGMENT_SHADER, std::string(fragmentName)}};
  return buildProgram(sources, stages, defines);
}

Program buildComputeProgram(const ShaderSources& sources, std::string_view computeName,
                            const std::vector<std::string>& defines) {
  const ShaderStage stages[] = {{GL_COMPUTE_SHADER, std::string(computeName)}};
  return buildProgram(sources, stages, defines);
}

}  // namespace voxflow::gl
