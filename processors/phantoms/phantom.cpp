#include "phantoms/phantom.h"

#include "phantoms/golf_ball.h"
#include "phantoms/heart.h"
#include "phantoms/vessels.h"

namespace voxflow {

std::string_view phantomName(Phantom p) {
  switch (p) {
    case Phantom::GolfBall: return "golfball";
    case Phantom::Heart: return "heart";
    case Phantom::Vessels: return "vessels";
  }
  return "unknown";
}

std::optional<Phantom> phantomFromName(std::string_view name) {
  for (Phantom p : {Phantom::GolfBall, Phantom::Heart, Phantom::Vessels}) {
    if (phantomName(p) == name) return p;
  }
  return std::nullopt;
}

std::string_view phantomNames() { return "golfball, heart, vessels"; }

VolumeSequence makePhantom(Phantom p, int size) {
  switch (p) {
    case Phantom::GolfBall: return makeGolfBall(size);
    case Phantom::Heart: return makeHeart(size);
    case Phantom::Vessels: return makeVessels(size);
  }
  return makeVessels(size);
}

}  // namespace voxflow
