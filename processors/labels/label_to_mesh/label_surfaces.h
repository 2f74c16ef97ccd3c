#pragma once
// The surfaces of every label of a label map, as one mesh part per label
// (no GL): what LabelToMesh puts on its port, here so tests can measure it.
//
// Work: one pass over the volume finds each label's bounding box (not one
// full scan per label); then each label's mask is cut out of its box with a
// margin (the voxels outside the volume count as outside the label, so a
// label touching the border still gets a closed surface), smoothed with a
// Gaussian of `sigma` voxels (separable, radius ceil(3 sigma); 0: none) and
// turned into a surface by naive surface nets at 0.5
// (geometry/iso_surface_extractor/surface_nets.h), the same extraction the
// IsoSurfaceExtractor uses. The total work is the sum of the labels' boxes.
//
// Without smoothing the surface follows the voxel staircase, rounded by
// surface nets; with sigma about 1 it looks like an organ. A Gaussian at 0.5
// keeps a flat boundary in place and moves a curved one inwards by about
// sigma^2 / (2 r) (r the radius of curvature, in voxels): under 1% of the
// volume of a sphere of radius 12 voxels at sigma 1.
//
// Positions are in world mm (the volume's modelToWorld), normals point out
// of the label, triangles are wound counter-clockwise seen from outside.
#include <functional>

#include "voxflow/data/mesh.h"
#include "voxflow/data/volume.h"
#include "labels/label_styles.h"

namespace voxflow {

struct LabelSurface {
  std::uint32_t value = 0;
  int layer = 0;  // of a label map of several layers
  MeshPart part;  // named by the label, in its table colour
};

// The surface of each label of `labels` present in `volume` (visible or
// not: labelMesh picks), in layer and value order. `cancelled` is asked between labels (true: the
// work stops, the list holds what was done). Throws std::invalid_argument
// for sigma < 0 or not finite.
std::vector<LabelSurface> labelSurfaces(const Volume& volume, const LabelTable& labels, float sigma,
                                        const std::function<bool()>& cancelled = {});

// The mesh of `surfaces` as `styles` shows them: the visible labels' parts,
// named and coloured (rgb, opacity) by their style.
Mesh labelMesh(const std::vector<LabelSurface>& surfaces, const LabelStyles& styles);

}  // namespace voxflow
