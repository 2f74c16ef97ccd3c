#include "editor_font.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

namespace voxflow::editor {
namespace {

std::vector<std::filesystem::path> candidates() {
  std::vector<std::filesystem::path> files;
  if (const char* own = std::getenv("VOXFLOW_EDITOR_FONT"); own && *own) files.emplace_back(own);
  // The XDG data folders (where Debian's font packages install), then the usual one.
  std::string dirs = std::getenv("XDG_DATA_DIRS") ? std::getenv("XDG_DATA_DIRS") : "";
  if (dirs.empty()) dirs = "/usr/local/share:/usr/share";
  std::istringstream in(dirs);
  for (std::string dir; std::getline(in, dir, ':');)
    if (!dir.empty()) files.push_back(std::filesystem::path(dir) / "fonts/truetype/dejavu/DejaVuSans.ttf");
  files.emplace_back("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  return files;
}

}  // namespace

std::string loadEditorFont(float pixelSize) {
  // Ranges the atlas keeps (pairs, zero-terminated): must outlive the atlas build.
  static const ImWchar kRanges[] = {
      0x0020, 0x017F,  // Basic Latin, Latin-1, Latin Extended-A
      0x0370, 0x03FF,  // Greek (µ, σ, Δ)
      0x2000, 0x206F,  // punctuation (– — … •)
      0x2070, 0x209F,  // super- and subscripts
      0x2190, 0x21FF,  // arrows
      0x2200, 0x22FF,  // mathematical operators (− ≤ ≥ ≈ ×)
      0x25A0, 0x25FF,  // geometric shapes (▲ ▼ ●)
      0,
  };
  ImGuiIO& io = ImGui::GetIO();
  std::error_code ec;
  for (const auto& file : candidates()) {
    if (!std::filesystem::is_regular_file(file, ec)) continue;
    ImFontConfig config;
    config.OversampleH = 2;
    if (io.Fonts->AddFontFromFileTTF(file.string().c_str(), pixelSize, &config, kRanges))
      return file.filename().string() + " at " + std::to_string(static_cast<int>(pixelSize)) + " px";
  }
  io.Fonts->AddFontDefault();
  return "the built-in font (no DejaVu Sans found: Debian's fonts-dejavu-core)";
}

std::string missingGlyphs(const ImFont& font, std::string_view text) {
  std::string missing;
  const char* s = text.data();
  const char* end = s + text.size();
  while (s < end) {
    unsigned int c = 0;
    const int n = ImTextCharFromUtf8(&c, s, end);
    if (n <= 0) break;
    if (c >= 0x20 && !font.FindGlyphNoFallback(static_cast<ImWchar>(c)) && missing.find(std::string(s, n)) == std::string::npos)
      missing.append(s, n);
    s += n;
  }
  return missing;
}

}  // namespace voxflow::editor
