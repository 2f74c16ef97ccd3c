#pragma once
// GeometryRenderer: draws meshes (context geometry around a volume) with
// tone shading (Gooch cool-to-warm, as medical illustrations shade organs),
// Phong or flat colour, into an Image with colour AND depth in the same
// camera and depth space as the RayCaster, so that the two compose by depth
// (the RayCaster's `geometry` inport, or a Compositor in depth_test mode).
//
// Inports:
//   mesh (Mesh, any number)  drawn together; each part in its base colour,
//                            its alpha the part's opacity
//   clip (ClipPlane, optional) cuts the meshes: what lies on the negative
//                            side is not drawn; the inside of a cut closed
//                            mesh (its back faces, seen through the cut) is
//                            drawn as a cut face: flat (unlit), in cut_color,
//                            its image depth where the
//                            pixel's ray meets the plane (the GL depth test
//                            among meshes uses the back face's own depth)
// Outports:
//   image (Image)  premultiplied RGBA + linear normalised depth, at the size
//                  asked for (512x512 when nobody asks); transparent
//                  (0,0,0,0) and depth 1 where no mesh is
// Properties:
//   camera         CameraProperty: link it with the RayCaster's camera
//                  (mouse events drive its trackball as in the RayCaster)
//   shading        tone | phong | none, default tone; the formulas are the
//                  RayCaster's (raycaster/shading.glsl, shadeSurface), so a
//                  volume's isosurface and a mesh look alike
//   light_direction vec3 in camera space (x right, y up, z towards the
//                  viewer), default the RayCaster's headlight
//                  (-0.25, 0.35, 1): tone shading colours surfaces facing it
//                  warm and those facing away cool
//   opacity        float 0..1, default 1: multiplies every part's opacity
//   cut_color      colour of the cut faces, default (0, 0, 0, 0): its alpha
//                  mixes from the part's own colour darkened (0.8 x; alpha
//                  0) to cut_color's rgb (alpha 1)
//
// Depth: like RayCaster, the distance from the eye along the pixel's ray,
// normalised by depthRange() = the eye distances of the front and back of
// the meshes' bounding sphere (near >= the camera's near plane); the Image
// carries that range, so Image::worldDepth gives millimetres and images of
// different renderers compare in millimetres. The depth is that of the
// nearest OPAQUE surface (opacity 1): translucent parts are blended over
// the opaque ones (drawn after them, far to near by part, not writing
// depth) but leave the depth as it is, so that they never hide a volume.
//
// GPU resources: one vertex and index buffer per part, uploaded when a new
// mesh arrives (a mesh is kept while it is unchanged: moving the camera
// uploads nothing). `shading` and whether a clip plane is present choose
// the shader variant (a rebuild); everything else only re-renders.
// Shader files: geometry_renderer/geometry.vert, geometry_renderer/geometry.frag.
#include <memory>
#include <vector>

#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/data/mesh.h"
#include "voxflow/gl/buffer.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/vertex_array.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/clip_plane_port.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class GeometryRenderer : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  GeometryRenderer();
  ~GeometryRenderer() override;

  // How many times mesh data went to the GPU (tests of caching).
  int uploadCount() const { return uploads_; }

  // (near, far) eye distances of the front and back of the sphere around
  // `bounds` (near >= camera.nearPlane, far > near).
  static glm::vec2 depthRange(const Camera& camera, const Bounds& bounds);

 protected:
  void initializeResources(EvaluationContext& ctx) override;
  void process(EvaluationContext& ctx) override;

 private:
  struct GpuPart {
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::VertexArray vao;
    GLsizei indexCount = 0;
    glm::vec4 color{1.0f};
    glm::vec3 center{0.0f};
  };
  void upload(const std::vector<std::shared_ptr<const Mesh>>& meshes);
  void buildProgram();

  MeshInport meshIn_{"mesh", "The meshes to draw", false, Inport::Kind::Multi};
  ClipPlaneInport clipIn_{"clip", "Cuts the meshes (optional)", true};
  ImageOutport imageOut_{"image", "Premultiplied colour and linear depth"};

  CameraProperty camera_{"camera", "Camera", Camera{}};
  OptionProperty shading_{"shading", "Shading",
                          {{"tone", "Tone (cool to warm)"}, {"phong", "Phong"}, {"none", "None"}},
                          "tone", InvalidationLevel::InvalidResources};
  Vec3Property lightDirection_{"light_direction", "Light direction (camera space)", {-0.25f, 0.35f, 1.0f},
                               {-1e3f, -1e3f, -1e3f}, {1e3f, 1e3f, 1e3f}};
  FloatProperty opacity_{"opacity", "Opacity", 1.0f, 0.0f, 1.0f};
  ColorProperty cutColor_{"cut_color", "Cut face colour", glm::vec4(0.0f)};

  gl::Program program_;
  bool programClips_ = false;
  std::unique_ptr<gl::RenderTarget> target_;
  std::vector<std::weak_ptr<const Mesh>> uploaded_;
  std::vector<GpuPart> parts_;
  Bounds bounds_;
  int uploads_ = 0;
};

}  // namespace voxflow
