#include "perception/motion_legend/motion_legend.h"

#include <algorithm>
#include <optional>
#include <string>

#include "voxflow/image/image_rules.h"
#include "perception/draw/draw.h"
#include "perception/draw/text.h"
#include "voxflow/graph/network.h"

namespace voxflow {

namespace {

struct Entry {
  enum class Swatch { Line, Box, Outline } swatch;
  glm::vec4 color;  // straight
  float thickness;
  std::string label;
};

}  // namespace

const ProcessorInfo MotionLegend::processorInfo{
    "MotionLegend", "Motion Legend", "Annotation",
    "Draws the key of a motion image over it: which colour (and thickness) marks which time offset "
    "(t\xE2\x88\x92" "3 \xE2\x80\xA6 t+3), and the current-only / succeeding-only colours."};

MotionLegend::MotionLegend() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  for (Property* p : std::initializer_list<Property*>{
           &enabled_, &content_, &position_, &scale_, &title_, &current_, &stepFrom_, &preceding_, &succeeding_,
           &coldRamp_, &warmRamp_,
           &thickness_, &falloff_, &falloffSucceeding_, &currentColor_, &succeedingColor_, &intersection_,
           &textColor_, &panelColor_})
    addProperty(*p);
  enabled_.document("Off passes the image through unchanged.");
  content_.document(
      "edges: a row per time offset (t-N .. t+M) with its colour and thickness; difference: the current-only, "
      "succeeding-only and intersection colours of a difference image; both: all rows.");
  position_.document("The image corner the key is drawn in, 8 px (times scale) from the edges.");
  scale_.document("Size of the key: text 13 px high at 1, twice that at 2, and the panel with it.");
  title_.document(
      "Text above the key; {t} in it becomes the current step (\"current step t = {t}\"); empty: no title.");
  current_.document(
      "The step that {t} in the title shows: link it from MotionEdges.current or a TimeStepSelector's current, or let "
      "step_from follow the network's time.");
  stepFrom_.document(
      "current: the title shows current as set or linked; time: current follows the network's time (what Play and "
      "the time slider drive) before every evaluation, so no link is needed (one into current is overridden).");
  preceding_.document("How many preceding steps the key lists; link it from MotionEdges' preceding so that the key "
                      "says what the image shows.",
                      "steps");
  succeeding_.document("How many succeeding steps the key lists; link it from MotionEdges' succeeding.", "steps");
  coldRamp_.document("The preceding steps' colours, as MotionEdges' cold_ramp (position 0 = t-1, 1 = t-N).");
  warmRamp_.document("The succeeding steps' colours, as MotionEdges' warm_ramp (position 0 = t+1, 1 = t+M).");
  thickness_.document("Line width of the t-1 and t+1 swatches, as MotionEdges' thickness.", "px");
  falloff_.document("Each step farther from t multiplies its swatch's width by this, as MotionEdges' "
                    "thickness_falloff.",
                    "factor per step");
  falloffSucceeding_.document("The succeeding steps' swatches thin with the falloff too, as in MotionEdges.");
  currentColor_.document("The current-only colour listed, as DifferenceCompositor's current_color.");
  succeedingColor_.document("The succeeding-only colour listed, as DifferenceCompositor's succeeding_color.");
  intersection_.document("Which image the key says the intersection shows, as DifferenceCompositor's "
                         "intersection_shows.");
  textColor_.document("Colour of the title and the labels (straight RGBA).");
  panelColor_.document(
      "Colour of the panel behind the key (straight RGBA; the default translucent black lets the image show "
      "through).");
}

void MotionLegend::updateDerived() {
  // The network's time, read where it is driven: the first of the
  // properties that drive it (they are set together).
  if (!stepFrom_.is("time") || !network()) return;
  for (const Property* p : network()->timeProperties()) {
    const auto value = p->toJson();
    if (!value.is_number_integer()) continue;
    current_.set(value.get<int>());
    return;
  }
}

namespace {

// Where the series behind the network's time ends and what its steps past
// an end show: the last step is the time property's data range (set by the
// TimeStepSelector or MotionEdges that reads the series), the rule its
// owner's `boundary` (clamp: the end step again; wrap: cyclic data).
// Nothing where no time property says both.
struct SeriesEnds {
  int last = 0;
  bool wrap = false;
};

std::optional<SeriesEnds> seriesEnds(const Network* net) {
  if (!net) return std::nullopt;
  for (Property* p : net->timeProperties()) {
    const auto* step = dynamic_cast<const IntProperty*>(p);
    Processor* owner = p->owner();
    const auto* boundary = owner ? dynamic_cast<const OptionProperty*>(owner->property("boundary")) : nullptr;
    if (step && step->hasDataRange() && boundary) return SeriesEnds{step->sliderMax(), boundary->is("wrap")};
  }
  return std::nullopt;
}

// `plain`, the label of `offset` from step t, and where t + offset lies
// past an end of a clamped series, what the image shows there: the end
// step again. Without it, an edge of the last step drawn as "t+2" under
// the one of t+1 reads as a ball that stopped, where the series ended.
std::string boundedLabel(std::string plain, int offset, int t, const std::optional<SeriesEnds>& ends) {
  const int target = t + offset;
  if (!ends || ends->wrap || (target >= 0 && target <= ends->last)) return plain;
  return plain + ": past the " + (target < 0 ? "first" : "last") + " step, shows step " +
         std::to_string(std::clamp(target, 0, ends->last));
}

}  // namespace

void MotionLegend::process(EvaluationContext&) {
  const auto input = in_.data();
  if (!enabled_.get()) {
    panel_ = glm::ivec4(0);
    labels_.clear();
    out_.setData(input);  // passed through, not copied
    return;
  }
  auto image = std::make_shared<Image>(*input);

  std::vector<Entry> entries;
  const auto ends = seriesEnds(network());
  const int t = current_.get();
  if (!content_.is("difference")) {
    const int n = preceding_.get(), m = succeeding_.get();
    for (int offset = -n; offset <= m; ++offset) {
      if (offset == 0) {
        entries.push_back({Entry::Swatch::Box, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), 0.0f, "t (rendered)"});
        continue;
      }
      entries.push_back({Entry::Swatch::Line,
                         motion::offsetColor(offset, n, m, coldRamp_.get(), warmRamp_.get()),
                         motion::offsetThickness(offset, thickness_.get(), falloff_.get(), falloffSucceeding_.get()),
                         boundedLabel(motion::offsetLabel(offset), offset, t, ends)});
    }
  }
  if (!content_.is("edges")) {
    const bool showsCurrent = intersection_.is("current");
    entries.push_back({Entry::Swatch::Box, currentColor_.get(), 0.0f, "current only (t)"});
    entries.push_back({Entry::Swatch::Box, succeedingColor_.get(), 0.0f, boundedLabel("succeeding only (t+1)", 1, t, ends)});
    entries.push_back({Entry::Swatch::Outline, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), 0.0f,
                       showsCurrent ? "both (image of t)" : "both (image of t+1)"});
  }

  labels_.clear();
  for (const auto& e : entries) labels_.push_back(e.label);

  const int s = scale_.get();
  const int pad = 6 * s, gap = 6 * s, swatchWidth = 22 * s;
  const int lineHeight = textSize("Ag", s).y;
  float maxThickness = 0.0f;
  for (const auto& e : entries) maxThickness = std::max(maxThickness, e.thickness);
  const int rowHeight = std::max(lineHeight, static_cast<int>(std::ceil(maxThickness)) + 2) + 2 * s;
  int labelWidth = 0;
  for (const auto& e : entries) labelWidth = std::max(labelWidth, textSize(e.label, s).x);
  std::string title = title_.get();
  for (auto at = title.find("{t}"); at != std::string::npos; at = title.find("{t}", at))
    title.replace(at, 3, std::to_string(current_.get()));
  const glm::ivec2 titleSize = title.empty() ? glm::ivec2(0) : textSize(title, s);
  const int width = std::max(pad + swatchWidth + gap + labelWidth + pad, pad + titleSize.x + pad);
  const int height = pad + (titleSize.y > 0 ? titleSize.y + 2 * s : 0) + static_cast<int>(entries.size()) * rowHeight + pad - 2 * s;

  const int margin = 8 * s;
  glm::ivec2 at(margin, margin);
  if (position_.is("top_right") || position_.is("bottom_right")) at.x = image->width() - width - margin;
  if (position_.is("bottom_left") || position_.is("bottom_right")) at.y = image->height() - height - margin;
  panel_ = {at.x, at.y, width, height};

  fillRect(*image, at, {width, height}, premultiply(panelColor_.get()));
  const glm::vec4 text = premultiply(textColor_.get());
  int y = at.y + pad;
  if (titleSize.y > 0) {
    drawText(*image, {at.x + pad, y}, title, text, s);
    y += titleSize.y + 2 * s;
  }
  for (const auto& e : entries) {
    const int cy = y + rowHeight / 2 - s;  // the row's centre line
    const glm::vec4 c = premultiply(e.color);
    const int sx = at.x + pad;
    switch (e.swatch) {
      case Entry::Swatch::Line:
        drawLine(*image, {float(sx), cy + 0.5f}, {float(sx + swatchWidth), cy + 0.5f}, c, e.thickness);
        break;
      case Entry::Swatch::Box:
        fillRect(*image, {sx, cy - lineHeight / 3}, {swatchWidth, 2 * (lineHeight / 3) + 1}, c);
        break;
      case Entry::Swatch::Outline:
        strokeRect(*image, {sx, cy - lineHeight / 3}, {swatchWidth, 2 * (lineHeight / 3) + 1}, c, s);
        break;
    }
    drawText(*image, {sx + swatchWidth + gap, cy - lineHeight / 2}, e.label, text, s);
    y += rowHeight;
  }
  out_.setData(std::move(image));
}

}  // namespace voxflow
