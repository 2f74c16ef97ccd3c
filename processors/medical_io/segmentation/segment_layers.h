#pragma once
// Layers of segments: the one rule both segmentation readers follow when a
// file's segments overlap (Slicer .seg.nrrd stores its layers, a DICOM SEG's
// are grouped here by first fit). A layer holds one value per voxel, so
// segments that overlap cannot share one. Such a file is read whole as a
// label map of several layers, one per channel (label_table.h: a label is
// known by its layer and value), and every segment is drawn at once. One
// layer alone can still be chosen by VolumeReadOptions::series (`voxflow
// info --series N`, VolumeSource 'dicom_series'); it is then a label map of
// one layer.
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

// Throws std::runtime_error naming `path`, listing the layers, where a label
// map cannot hold `layers` layers at once (Volume::kMaxChannels).
void checkLayerCount(const std::filesystem::path& path, const std::vector<Label>& segments, int layers);

// The layer `series` names ("0", "1", ...), or -1 where it is empty. Throws
// std::runtime_error naming `path` and listing the layers for anything else.
int chooseSegmentLayer(const std::filesystem::path& path, const std::string& series,
                       const std::vector<Label>& segments, int layers);

// The labels of `layer`'s segments, as the one layer (0) of the label map
// read from it; all of them, each in its own layer, when layer < 0.
std::vector<Label> labelsOfLayer(const std::vector<Label>& segments, int layer);

}  // namespace voxflow
