#pragma once
// The editor's font: DejaVu Sans (Debian's fonts-dejavu-core), looked up at
// run time, with the glyphs the project's own texts use (Latin-1 and
// Latin Extended-A, Greek, punctuation, super- and subscripts, arrows,
// mathematical operators: "t±1", "µm", "≤", "…"). Without it Dear ImGui's
// built-in font is used, as before. VOXFLOW_EDITOR_FONT names another file.
#include <string>
#include <string_view>

struct ImFont;

namespace voxflow::editor {

// Adds the font to Dear ImGui's atlas (call before the first frame);
// returns what was loaded, for the log ("DejaVuSans.ttf at 15 px" or "the
// built-in font (no DejaVu Sans found)").
std::string loadEditorFont(float pixelSize = 15.0f);

// The characters of `text` (UTF-8) that `font` has no glyph for, as UTF-8.
std::string missingGlyphs(const ImFont& font, std::string_view text);

}  // namespace voxflow::editor
