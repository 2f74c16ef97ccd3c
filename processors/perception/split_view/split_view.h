#pragma once
// SplitView: the paper's split view (section 4.2, Figs. 3 and 6 right). Two
// views side by side: on the left the front view, on the right a side view
// whose camera is the front camera turned 90 degrees about its up axis
// through the focus, showing only what lies behind a vertical cutting plane.
// The plane is spanned by the ray from the eye through the cursor and the
// camera's up vector, so in the front view it is the vertical line through
// the cursor; everything on the right of that line (in front of the plane,
// as the side camera sees it) is cut away, and the cut is marked red by the
// side renderer. A horizontal line continues the cursor's row through the
// side view.
//
// Design. SplitView is a composite processor (voxflow/composite_processor.h)
// that owns the side renderer: a RayCaster ("side") inside it, whose
// properties (mode, transfer function, sampling, shading, ...) are
// SplitView's own (exposed, saved once). SplitView derives what that
// renderer must show, so it never writes a property of a processor it
// depends on:
//
//   source -> front RayCaster [-> DepthCrosshair] -> SplitView.front
//   source -> SplitView.volume  (inside: -> side RayCaster, clipped)
//   SplitView.image -> Canvas
//
//   links: front.camera <-> split.camera          (both ways: linked cameras)
//          [split.cursor <-> crosshair.position]   (both ways)
//
// side_camera and side_clip_plane are DERIVED properties (read-only,
// never saved): computed from `camera`, `cursor` and the front view's
// aspect in the evaluator's derived stage (updateDerived), after the size
// pass has told SplitView its size, and set on the inner side renderer.
// A workspace may link them one way to other processors that do not feed
// SplitView (to draw the cut elsewhere, say).
//
// Moving the cursor therefore re-runs the side renderer and the split view
// (and a cross-hair in the front path), never the front renderer. Rotating
// the front camera re-runs both renderers.
//
// Inports:  front (Image)   the front view, asked for the left half of the size
//           volume (Volume) what the side renderer renders
// Outports: image (Image)   both side by side; the side view's depth is
//                           re-expressed in the front view's depth range
//           side (Image)    the clipped side view alone
// Properties:
//   cursor           vec2, normalised position in the FRONT view, (0,0) top-left
//                    (--set split.cursor=0.55,0.4)
//   camera           the front camera (link it both ways to the front renderer)
//   side_camera      derived: `camera` turned +90 deg about its up axis through
//                    the focus (the eye moves to the front view's right)
//   side_clip_plane  derived: (n, w) with n the plane normal pointing to the
//                    kept (left) part and w = n . eye; the side renderer
//                    removes samples with dot(n, p) < w
//   crosshair        draw a plain cross-hair in the front view (off when a
//                    DepthCrosshair draws one upstream)
//   line_color, line_thickness   the cross-hair and its continuation
//   separator_width  a dark gap between the views, drawn over their edge pixels
//   background_color what the side view is composited over
//   mode, transfer_function, sampling_rate, iso_value, shading,
//   dvr_depth_threshold, early_termination, plane_highlight (on),
//   plane_highlight_thickness, plane_highlight_color
//                    the side renderer's (RayCaster); its camera and clip
//                    plane are the derived ones above
//
// Events: a mouse move without a button over the left half sets `cursor`
// (over the right half only its height, which the horizontal line shares)
// and is handled here. Presses, drags, releases and the wheel are rewritten
// into the coordinates of the half where the press began
// (MouseEvent::setView). In the front half they go upstream through the
// front inport only, to the front renderer's trackball (a DepthCrosshair on
// the way follows the mouse, and through its link moves the cut). In the
// side half they drive this processor's own `camera` trackball, which the
// link passes to the front renderer. Either way the front camera turns, and
// the side camera with it.
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/composite/composite_processor.h"

namespace voxflow {

class SplitView : public CompositeProcessor {
 public:
  static const ProcessorInfo processorInfo;
  SplitView();
  // With another side renderer than a RayCaster (tests use a stand-in): a
  // processor with an inport `volume`, an outport `image` and properties
  // `camera` and `clip_plane` (and, if it has them, `clip_enabled` and
  // `plane_highlight`, switched on).
  explicit SplitView(std::unique_ptr<Processor> sideRenderer);

  // The side camera of a front camera (turned +90 deg about up).
  static Camera sideCamera(const Camera& front);
  // The cutting plane through the eye, the ray through `cursor` (normalised
  // front-view position) and the camera's up vector, as (n, w): n points to
  // the part that is kept, the front view's left.
  static glm::vec4 cuttingPlane(const Camera& front, glm::vec2 cursor, float aspect);

  void setCursor(glm::vec2 cursor) { cursor_.set(cursor); }
  glm::vec2 cursor() const { return cursor_.get(); }

  // Each half asks for half the width (the front the smaller half when odd).
  void updateRequestedSizes() override;
  // side_camera and side_clip_plane, and the inner renderer's camera and plane.
  void updateDerived() override;

 protected:
  void process(EvaluationContext& ctx) override;
  void handleEvent(Event& event) override;
  void forwardEvent(Event& event) override;
  glm::ivec2 innerRequestFor(const Outport& exposed) const override;

 private:
  enum class View { Front, Side };
  // Which half an event belongs to, and its position and size there.
  View viewAt(float x, int width) const;
  static int frontWidth(int width) { return width / 2; }

  ImageInport frontIn_{"front", "The front view (left half)"};
  ImageOutport imageOut_{"image", "Front and side view side by side"};
  Vec2Property cursor_{"cursor", "Cursor (normalised, front view)", {0.5f, 0.5f}, {0.0f, 0.0f}, {1.0f, 1.0f}};
  CameraProperty camera_{"camera", "Front camera"};
  CameraProperty sideCamera_{"side_camera", "Side camera (derived)", sideCamera(Camera{})};
  Vec4Property sideClipPlane_{"side_clip_plane", "Side clip plane (derived)",
                              cuttingPlane(Camera{}, {0.5f, 0.5f}, 1.0f), {-1.0f, -1.0f, -1.0f, -1e6f},
                              {1.0f, 1.0f, 1.0f, 1e6f}};
  BoolProperty crosshair_{"crosshair", "Draw a cross-hair in the front view", true};
  ColorProperty lineColor_{"line_color", "Line colour", {0.85f, 0.85f, 0.85f, 1.0f}};
  IntProperty lineThickness_{"line_thickness", "Line thickness (pixels)", 3, 1, 64};
  IntProperty separatorWidth_{"separator_width", "Separator width (pixels)", 2, 0, 32};
  ColorProperty background_{"background_color", "Side view background", glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)};

  glm::ivec2 sideSize_{0};
  float frontAspect_ = 1.0f;
  bool dragging_ = false;
  View dragView_ = View::Front;
};

}  // namespace voxflow
