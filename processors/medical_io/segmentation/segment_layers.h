#pragma once
// Layers of segments: the one rule both segmentation readers follow when a
// file's segments overlap (Slicer .seg.nrrd stores its layers, a DICOM SEG's
// are grouped here by first fit). A Volume holds one label map, one value
// per voxel, so segments that overlap cannot share it: such a file is read
// one layer at a time, the layer chosen by VolumeReadOptions::series
// (`voxflow info --series N`, VolumeSource 'dicom_series'), and without a
// choice it is refused with the list of the layers: no segment is dropped
// without the user having chosen its layer away.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "voxflow/data/label_table.h"

namespace voxflow {

// The layer of each of `count` segments, grouped first fit: segment i (in
// the order given, callers pass segment-number order so the grouping is the
// same on every read) goes to the lowest layer none of whose segments it
// overlaps, else to a new layer. `overlap(i, j)` is asked for i > j only.
std::vector<int> firstFitLayers(std::size_t count, const std::function<bool(std::size_t, std::size_t)>& overlap);

// "layer 0: 1 liver, 3 spleen; layer 1: 2 tumour": each layer's segments
// (value and name, Label::layer says the layer), "no segments" for an empty one.
std::string segmentLayerList(const std::vector<Label>& segments, int layers);

// How to choose, for the refusal messages.
inline constexpr const char* kChooseLayerHint =
    "choose a layer by index (voxflow info --series N, VolumeSource 'dicom_series')";

// The layer `series` names ("0", "1", ...), or -1 where it is empty. Throws
// std::runtime_error naming `path` and listing the layers for anything else.
int chooseSegmentLayer(const std::filesystem::path& path, const std::string& series,
                       const std::vector<Label>& segments, int layers);

// The labels of `layer`'s segments (all of them when layer < 0).
std::vector<Label> labelsOfLayer(const std::vector<Label>& segments, int layer);

}  // namespace voxflow
