#include "phantoms/phantom.h"

#include "phantoms/channel_spheres.h"
#include "phantoms/golf_ball.h"
#include "phantoms/heart.h"
#include "phantoms/heart_labels.h"
#include "phantoms/vessels.h"

namespace voxflow {

std::string_view phantomName(Phantom p) {
  switch (p) {
    case Phantom::GolfBall: return "golfball";
    case Phantom::Heart: return "heart";
    case Phantom::Vessels: return "vessels";
    case Phantom::HeartLabels: return "heart-labels";
    case Phantom::HeartInfarct: return "heart-infarct";
    case Phantom::Channels: return "channels";
  }
  return "unknown";
}

std::optional<Phantom> phantomFromName(std::string_view name) {
  for (Phantom p : {Phantom::GolfBall, Phantom::Heart, Phantom::Vessels, Phantom::HeartLabels, Phantom::HeartInfarct,
                    Phantom::Channels}) {
    if (phantomName(p) == name) return p;
  }
  return std::nullopt;
}

std::string_view phantomNames() { return "golfball, heart, vessels, heart-labels, heart-infarct, channels"; }

VolumeSequence makePhantom(Phantom p, int size) {
  switch (p) {
    case Phantom::GolfBall: return makeGolfBall(size);
    case Phantom::Heart: return makeHeart(size);
    case Phantom::Vessels: return makeVessels(size);
    case Phantom::HeartLabels: return makeHeartLabels(size);
    case Phantom::HeartInfarct: return makeHeartInfarctLabels(size);
    case Phantom::Channels: return makeChannelSpheres(size);
  }
  return makeVessels(size);
}

}  // namespace voxflow
