#pragma once
// The pipeline the rendering benchmarks time (and the options they take): a given volume -> a renderer
// -> a canvas of a given size, with property setting and a frame that
// exits with the renderer's status when it fails (a benchmark of an error
// measures nothing).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "base/canvas/canvas.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/graph/processor.h"
#include "voxflow/ports/volume_port.h"

namespace voxflow::bench {

// Hands a given volume to the renderer, so the bench decides which Volume
// (and texture) is drawn.
class FixedVolume : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  explicit FixedVolume(std::shared_ptr<const Volume> v) : Processor(processorInfo), volume_(std::move(v)) {
    addPort(out_);
  }

 protected:
  void process(EvaluationContext&) override { out_.setData(volume_); }

 private:
  std::shared_ptr<const Volume> volume_;
  VolumeOutport out_{"volume"};
};
inline const ProcessorInfo FixedVolume::processorInfo{"FixedVolume", "Fixed volume", "Bench", "a given volume"};

// volume -> renderer -> canvas.
struct Pipeline {
  std::unique_ptr<Network> network;
  Processor* renderer = nullptr;
  std::unique_ptr<Evaluator> evaluator;

  Pipeline(std::shared_ptr<const Volume> volume, std::unique_ptr<Processor> r, glm::ivec2 size)
      : network(std::make_unique<Network>()) {
    network->add(std::make_unique<FixedVolume>(std::move(volume)), "source");
    renderer = &network->add(std::move(r), "renderer");
    auto* canvas = static_cast<Canvas*>(&network->add(std::make_unique<Canvas>(), "canvas"));
    network->connect("source.volume", "renderer.volume");
    network->connect("renderer.image", "canvas.image");
    canvas->setSize(size);
    evaluator = std::make_unique<Evaluator>(*network);
  }
  void set(const std::string& prop, const nlohmann::json& value) {
    Property* p = renderer->property(prop);
    if (p == nullptr) {
      std::fprintf(stderr, "%s has no property %s\n", renderer->info().type.c_str(), prop.c_str());
      std::exit(1);
    }
    if (auto err = p->fromJson(value)) {
      std::fprintf(stderr, "%s: %s\n", prop.c_str(), err->c_str());
      std::exit(1);
    }
  }
  void frame(EvaluationContext& ctx) {
    evaluator->evaluate(ctx);
    if (!renderer->status().isReady()) {
      std::fprintf(stderr, "%s: %s\n", renderer->info().type.c_str(), renderer->status().toString().c_str());
      std::exit(1);
    }
  }
};

// The options every rendering bench takes: --rounds N, --size S (the
// volume's n^3), --image PIXELS (a square picture), --tsv FILE. Exits 2 with
// the usage on anything else or on a value out of range.
struct Options {
  int rounds = 5, volumeSize = 256, imageSide = 512;
  std::string tsvPath;
};
inline Options parseOptions(int argc, char** argv, int smallestVolume) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) o.rounds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc) o.volumeSize = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--image") && i + 1 < argc) o.imageSide = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--tsv") && i + 1 < argc) o.tsvPath = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--rounds N] [--size S] [--image PIXELS] [--tsv FILE]\n", argv[0]);
      std::exit(2);
    }
  }
  if (o.rounds < 1 || o.volumeSize < smallestVolume || o.imageSide < 1) {
    std::fprintf(stderr, "%s: rounds must be at least 1, size at least %d, image at least 1\n", argv[0],
                 smallestVolume);
    std::exit(2);
  }
  return o;
}

}  // namespace voxflow::bench
