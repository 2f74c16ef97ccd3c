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

// makeHeartLabels with a second layer of overlapping segments, as a
// segmentation stores an infarct drawn inside the myocardium it lies in
// (label_table.h): layer 0 holds the tissues as above, layer 1 the
// infarct, value 1 there (Slicer numbers each layer from 1, so value 1 is
// the body in layer 0 and the infarct in layer 1). The infarct is the left
// ventricle's lateral wall (myocardium from 45% of the outer x radius out,
// along +x, within 60% of the outer y radius of the centre): every infarct
// voxel is a myocardium voxel of layer 0.
VolumeSequence makeHeartInfarctLabels(int size = 128, const HeartGeometry& geometry = {});
// heartLabelTable() and the infarct (value 1, layer 1).
std::shared_ptr<const LabelTable> heartInfarctLabelTable();

}  // namespace voxflow
