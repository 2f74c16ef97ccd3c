#pragma once
// Small processors for the core tests: numbers flow from sources through
// adders into sinks, so what ran and with what is easy to check.
#include <memory>
#include <stdexcept>
#include <string>

#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/graph/data_port.h"
#include "voxflow/graph/event.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/graph/processor.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/properties/string_property.h"
#include "voxflow/properties/file_path_property.h"

namespace voxflow::test {

struct Number {
  double value;
};
struct Text {
  std::string value;
};

}  // namespace voxflow::test

namespace voxflow {
template <>
struct DataTraits<test::Number> {
  static std::string_view name() { return "Number"; }
  static glm::vec3 color() { return {1, 0, 0}; }
};
template <>
struct DataTraits<test::Text> {
  static std::string_view name() { return "Text"; }
  static glm::vec3 color() { return {0, 1, 0}; }
};
}  // namespace voxflow

namespace voxflow::test {

class NumberSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"NumberSource", "Number Source", "Test", "Emits a number."};
  NumberSource() : Processor(processorInfo) {
    addPort(out);
    addProperty(value);
    addProperty(mode);
    addProperty(file);
    addProperty(fail);
  }
  DataOutport<Number> out{"value"};
  IntProperty value{"value", "Value", 1, -100, 100};
  OptionProperty mode{"mode", "Mode", {{"plain", "Plain"}, {"negated", "Negated"}}, "plain"};
  FilePathProperty file{"file", "File"};
  BoolProperty fail{"fail", "Fail", false};

 protected:
  void process(EvaluationContext&) override {
    if (fail.get()) throw std::runtime_error("cannot read 'missing.nii': no such file");
    double v = value.get();
    out.setData(std::make_shared<Number>(Number{mode.is("negated") ? -v : v}));
  }
};

class AddNumbers : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"AddNumbers", "Add Numbers", "Test", "Adds two numbers."};
  AddNumbers() : Processor(processorInfo) {
    addPort(a);
    addPort(b);
    addPort(sum);
    addProperty(offset);
  }
  DataInport<Number> a{"a"};
  DataInport<Number> b{"b", "", /*optional=*/true};
  DataOutport<Number> sum{"sum"};
  FloatProperty offset{"offset", "Offset", 0.0f, -10.0f, 10.0f};

 protected:
  void process(EvaluationContext&) override {
    double v = a.data()->value + offset.get();
    if (b.data()) v += b.data()->value;
    sum.setData(std::make_shared<Number>(Number{v}));
  }
};

class SumAll : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"SumAll", "Sum All", "Test", "Sums any number of inputs."};
  SumAll() : Processor(processorInfo) {
    addPort(in);
    addPort(sum);
  }
  DataInport<Number> in{"in", "", false, Inport::Kind::Multi};
  DataOutport<Number> sum{"sum"};

 protected:
  void process(EvaluationContext&) override {
    double v = 0;
    for (auto& d : in.allData()) v += d->value;
    sum.setData(std::make_shared<Number>(Number{v}));
  }
};

class NumberSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"NumberSink", "Number Sink", "Test", "Shows a number.", true};
  NumberSink() : Processor(processorInfo) {
    addPort(in);
    addProperty(label);
  }
  DataInport<Number> in{"in"};
  StringProperty label{"label", "Label", "sum"};
  double last = 0;

 protected:
  void process(EvaluationContext&) override { last = in.data()->value; }
};

class TextSource : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"TextSource", "Text Source", "Test", "Emits text."};
  TextSource() : Processor(processorInfo) { addPort(out); }
  DataOutport<Text> out{"text"};

 protected:
  void process(EvaluationContext&) override { out.setData(std::make_shared<Text>(Text{"hello"})); }
};

// Counts mouse presses that reach it; marks them handled when `consume`.
class ClickCounter : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"ClickCounter", "Click Counter", "Test", "Counts clicks."};
  ClickCounter() : Processor(processorInfo) {
    addPort(in);
    addPort(out);
    addProperty(consume);
    addProperty(camera);
  }
  DataInport<Number> in{"in", "", true};
  DataOutport<Number> out{"value"};
  BoolProperty consume{"consume", "Consume", false};
  CameraProperty camera{"camera", "Camera"};
  int clicks = 0;
  glm::vec2 lastPosition{-1.0f};

 protected:
  void process(EvaluationContext&) override { out.setData(std::make_shared<Number>(Number{double(clicks)})); }
  void handleEvent(Event& e) override {
    auto* m = dynamic_cast<MouseEvent*>(&e);
    if (m && m->action() == MouseEvent::Action::Press && m->button() == MouseButton::None) {
      ++clicks;
      lastPosition = m->position();
      if (consume.get()) e.markHandled();
      return;
    }
    Processor::handleEvent(e);  // the camera's trackball
  }
};

inline void registerTestProcessors(ProcessorRegistry& r) {
  r.add<NumberSource>();
  r.add<AddNumbers>();
  r.add<SumAll>();
  r.add<NumberSink>();
  r.add<TextSource>();
  r.add<ClickCounter>();
}

}  // namespace voxflow::test
