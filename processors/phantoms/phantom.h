#pragma once
// The synthetic phantoms by name, for the PhantomSource processor, the CLI
// and workspaces. Each phantom's geometry (what is where, per time step) is
// in its own header: golf_ball.h, heart.h, vessels.h, channel_spheres.h.
#include <optional>
#include <string_view>

#include "voxflow/data/volume_sequence.h"

namespace voxflow {

enum class Phantom { GolfBall, Heart, Vessels, HeartLabels, HeartInfarct, Channels };

// "golfball", "heart", "vessels", "heart-labels", "heart-infarct", "channels".
std::string_view phantomName(Phantom p);
std::optional<Phantom> phantomFromName(std::string_view name);
// The names joined for messages: "golfball, heart, vessels, heart-labels, heart-infarct, channels".
std::string_view phantomNames();

// A `size`^3 uint8 phantom with its default geometry (vessels: one step;
// heart-labels: label maps, one per heart step; heart-infarct: those with a
// second layer holding an infarct in the myocardium; channels: three channels,
// one step).
// Throws std::invalid_argument for size < 8.
VolumeSequence makePhantom(Phantom p, int size = 128);

}  // namespace voxflow
