#include "labels/label_legend/label_legend.h"

#include <algorithm>
#include <stdexcept>

#include "perception/draw/draw.h"
#include "perception/draw/text.h"
#include "voxflow/image/premultiply.h"

namespace voxflow {

const ProcessorInfo LabelLegend::processorInfo{
    "LabelLegend", "Label Legend", "Annotation",
    "Draws the key of a label map over a picture: each label's colour and name, leaving out hidden labels."};

LabelLegend::LabelLegend() : Processor(processorInfo) {
  addPort(imageIn_);
  addPort(labelsIn_);
  addPort(imageOut_);
  for (Property* p : std::initializer_list<Property*>{&labelSettings_, &presentOnly_, &position_, &scale_, &title_,
                                                      &textColor_, &panelColor_})
    addProperty(*p);
  labelSettings_.document(
      "The same per-label changes as the renderer's label_settings (link them): hidden labels leave the key, a changed colour "
      "is the swatch's colour, so the key always names what the picture shows.");
  presentOnly_.document("On: only labels with at least one voxel in the label map are listed; off: every label of "
                        "its table.");
  position_.document("The corner of the picture the key is drawn in.");
  scale_.document("Text size: each glyph pixel drawn as scale x scale pixels.", "x (glyph pixels)");
  title_.document("A line above the swatches (e.g. the series or the step); empty: none.");
  textColor_.document("Colour of the names and the title (straight RGBA).");
  panelColor_.document("Colour of the panel behind the key (straight RGBA; alpha 0: no panel).");
}

void LabelLegend::process(EvaluationContext&) {
  const std::shared_ptr<const Image> in = imageIn_.data();
  const std::shared_ptr<const Volume> labels = labelsIn_.data();
  if (!in || !labels) throw std::runtime_error("no image or no label map");
  const std::string where = "LabelLegend 'label_settings'";
  if (presentVolume_.lock() != labels || !present_) {
    // Forgotten first: a volume that is no label map lists no labels.
    present_.reset();
    labelSettings_.setAvailable(nullptr);
    present_ = std::make_shared<const LabelTable>(LabelStyles::presentLabels(*labels, where));
    stored_.clear();
    for (int layer = 0; layer < labels->channels(); ++layer) stored_.push_back(labels->distinctValues(layer));
    presentVolume_ = labels;
    labelSettings_.setAvailable(present_);
  }
  const LabelStyles styles(*present_, labelSettings_.get(), where);
  std::vector<const LabelStyle*> rows;
  for (const LabelStyle& s : styles.styles()) {
    if (!s.visible || s.opacity <= 0.0f) continue;
    if (presentOnly_.get()) {
      const auto& layer = stored_.at(static_cast<std::size_t>(s.layer));
      if (!std::binary_search(layer.begin(), layer.end(), s.value)) continue;
    }
    rows.push_back(&s);
  }

  auto image = std::make_shared<Image>(*in);
  const int s = scale_.get();
  const int pad = 6 * s, gap = 6 * s, swatchWidth = 16 * s;
  const int lineHeight = draw::textSize("Ag", s).y;
  const int rowHeight = lineHeight + 2 * s;
  int nameWidth = 0;
  for (const LabelStyle* r : rows) nameWidth = std::max(nameWidth, draw::textSize(r->name, s).x);
  const glm::ivec2 titleSize = title_.get().empty() ? glm::ivec2(0) : draw::textSize(title_.get(), s);
  const int width = std::max(pad + swatchWidth + gap + nameWidth + pad, pad + titleSize.x + pad);
  const int height = pad + (titleSize.y > 0 ? titleSize.y + 2 * s : 0) + static_cast<int>(rows.size()) * rowHeight + pad;
  const int margin = 8 * s;
  glm::ivec2 at(margin, margin);
  if (position_.is("top_right") || position_.is("bottom_right")) at.x = image->width() - width - margin;
  if (position_.is("bottom_left") || position_.is("bottom_right")) at.y = image->height() - height - margin;
  panel_ = {at.x, at.y, width, height};

  draw::fillRect(*image, at, {width, height}, premultiply(panelColor_.get()));
  const glm::vec4 text = premultiply(textColor_.get());
  int y = at.y + pad;
  if (titleSize.y > 0) {
    draw::drawText(*image, {at.x + pad, y}, title_.get(), text, s);
    y += titleSize.y + 2 * s;
  }
  for (const LabelStyle* r : rows) {
    // An opaque swatch, so the key shows the label's colour itself.
    draw::fillRect(*image, {at.x + pad, y + s}, {swatchWidth, lineHeight - 2 * s}, glm::vec4(r->color, 1.0f));
    draw::drawText(*image, {at.x + pad + swatchWidth + gap, y}, r->name, text, s);
    y += rowHeight;
  }
  imageOut_.setData(std::move(image));
}

}  // namespace voxflow
