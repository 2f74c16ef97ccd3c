#pragma once
// The heart phantom's tissues as a label map: the segmentation that goes
// with makeHeart, made from the same geometry (heart.h), so that label
// renderers, label meshes and label statistics have ground truth to be
// measured against.
//
// Label values are the HeartTissue numbers (1 body, 2 lung, 3 liver, 4 bone,
// 5 disc, 6 blood, 7 myocardium; 0 background, not in the table). A voxel
// takes the tissue painted last whose shape contains its centre (the order
// of makeHeart, without its partial-volume edge: a label map has none), so
// every voxel equals HeartGeometry::tissueAt at its centre.
#include <memory>

#include "voxflow/data/label_table.h"
#include "voxflow/data/volume_sequence.h"
#include "phantoms/heart.h"

namespace voxflow {

// The tissues' names and colours (value = HeartTissue number).
std::shared_ptr<const LabelTable> heartLabelTable();

// A `size`^3 uint8 label map per step of `geometry` (the same grid, spacing,
// placement and times as makeHeart), each carrying heartLabelTable().
// Throws std::invalid_argument for size < 8 or no steps.
VolumeSequence makeHeartLabels(int size = 128, const HeartGeometry& geometry = {});

}  // namespace voxflow
