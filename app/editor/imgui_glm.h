#pragma once
// Conversions between ImGui's and GLM's 2D vectors and colours.
#include <imgui.h>

#include <glm/glm.hpp>

namespace voxflow::editor {

inline ImVec2 iv(glm::vec2 v) { return {v.x, v.y}; }
inline glm::vec2 gv(ImVec2 v) { return {v.x, v.y}; }
inline ImU32 rgba(glm::vec3 c, float alpha = 1.0f) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, alpha)); }
inline ImU32 rgba(glm::vec4 c) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, c.a)); }

}  // namespace voxflow::editor
