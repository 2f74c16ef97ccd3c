// bench_vtk_peer: the peer of bench_raycaster. Renders the case that
// bench_raycaster renders (heart phantom 256^3 uint8, 512 x 512, the same
// camera, sample distance and transfer functions) with VTK's
// vtkGPUVolumeRayCastMapper, and times it the same way: `--rounds` rounds,
// each case in each round an untimed frame (after the switch of case) and a
// timed one (Render and the read-back of the pixels, which waits for the
// GPU), best of rounds, wall and process CPU time (llvmpipe's threads
// included). Not a test and not built by default: only
// with -DVOXFLOW_BUILD_VTK_PEER=ON and VTK installed (scripts/bench.sh does
// both). Needs an X display for VTK's GLX window, e.g.
//
//   xvfb-run -a -s "-screen 0 1024x768x24" build/bin/bench_vtk_peer
//                [--rounds N] [--size S] [--image PIXELS] [--tsv FILE] [--images DIR]
//
// --tsv appends "vtk <case><TAB>wall ms<TAB>cpu ms" per case (the format
// scripts/bench.sh reads); --images saves each case's last picture as
// DIR/vtk-<slug>.png, the slug of the matching RayCaster case (bench_raycaster
// writes DIR/raycaster-<slug>.png), so the two can be put side by side; where
// the RayCaster's is already there, it prints how far apart the two are.
//
// What is matched, and what cannot be, is in docs/performance.md ("The VTK
// peer"). In short: the volume's voxel centres, the view, the sample
// distance (smallest voxel side * 256/400), the transfer function's keys on
// the same normalised value range, opacity per voxel length (VTK's
// ScalarOpacityUnitDistance = one voxel, as the RayCaster's step
// correction), Phong coefficients; AutoAdjustSampleDistances and jittering
// off. VTK's rays end on its bounding box (first to last voxel centre, half a
// voxel shorter at each side), its light is its own headlight, its gradients
// and its transfer-function table are its own.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "voxflow/data/image.h"
#include "voxflow/data/volume.h"
#include "phantoms/phantom.h"
#include "voxflow/properties/transfer_function.h"

#include "bench_timing.h"

using namespace voxflow;

namespace {

using bench::measure;
using bench::Timing;

// The "every sample" transfer function of bench_raycaster.cpp (keep the two
// equal): too faint for any ray to reach an opacity that would end it, so
// every sample is taken and composited.
TransferFunction faintTransferFunction() {
  return TransferFunction({TransferKey{0.0f, {0.0f, 0.0f, 0.0f, 0.0f}}, TransferKey{0.1f, {0.8f, 0.6f, 0.5f, 0.001f}},
                           TransferKey{1.0f, {1.0f, 1.0f, 1.0f, 0.004f}}});
}

// VTK's image data with the volume's voxels. vtkImageData places point i at
// origin + i * spacing; the Volume's voxel centres are at
// -extent/2 + (i + 0.5) * spacing (centred at the origin), so the origin is
// the first voxel centre.
vtkSmartPointer<vtkImageData> toImageData(const Volume& volume) {
  const glm::ivec3 dims = volume.dimensions();
  const glm::vec3 spacing = volume.spacing();
  const glm::vec3 origin = -0.5f * volume.worldExtent() + 0.5f * spacing;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims.x, dims.y, dims.z);
  image->SetSpacing(spacing.x, spacing.y, spacing.z);
  image->SetOrigin(origin.x, origin.y, origin.z);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetName("values");
  scalars->SetNumberOfComponents(1);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(volume.voxelCount()));
  const auto bytes = volume.bytes();  // x fastest, as VTK's point order
  std::memcpy(scalars->GetPointer(0), bytes.data(), bytes.size());
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// A case: VTK's blend mode and shading, and which transfer function.
struct Case {
  std::string name;  // in the table and the TSV ("vtk " + name)
  std::string slug;  // the image name of the matching RayCaster case
  bool mip = false;
  bool shade = false;
  TransferFunction tf;
  Timing best;
};

// The transfer function's keys on the scalar axis. The RayCaster maps the
// volume's dataRange() onto [0,1] (gl::VolumeTextures::valueMapping), so key
// position p sits at the scalar min + p * (max - min). Opacity is per unit
// distance (set on the property) and is stored as it is.
void setTransferFunction(vtkVolumeProperty& property, const TransferFunction& tf, glm::dvec2 range) {
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& k : tf.keys()) {
    const double scalar = range.x + static_cast<double>(k.position) * (range.y - range.x);
    color->AddRGBPoint(scalar, k.color.r, k.color.g, k.color.b);
    opacity->AddPoint(scalar, k.color.a);
  }
  color->ClampingOn();  // held outside the first and last key, as TransferFunction::evaluate
  opacity->ClampingOn();
  property.SetColor(color);
  property.SetScalarOpacity(opacity);
}

// The window's pixels as a voxflow Image (rows top to bottom). The window is
// cleared to transparent black with alpha planes, so the pixels are what the
// RayCaster's images hold: premultiplied colour and coverage.
Image readImage(vtkUnsignedCharArray& pixels, int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = pixels.GetPointer(static_cast<vtkIdType>(height - 1 - y) * width * 4);
    for (int x = 0; x < width; ++x)
      image.color(x, y) = glm::vec4(row[4 * x], row[4 * x + 1], row[4 * x + 2], row[4 * x + 3]) / 255.0f;
  }
  return image;
}

// How far VTK's picture is from the RayCaster's of the same case (its PNG
// from bench_raycaster --images, when there): mean and 99th percentile of
// the absolute difference of premultiplied colour per channel, in 1/255,
// and VTK's total brightness over the RayCaster's. Printed, not judged:
// what differs by design is in docs/performance.md.
void comparePictures(const Image& vtk, const std::filesystem::path& raycasterPng, const std::string& name) {
  if (!std::filesystem::exists(raycasterPng)) return;
  const Image ours = readPng(raycasterPng);
  if (ours.size() != vtk.size()) {
    std::printf("picture %s: %s is %dx%d, VTK's %dx%d: not compared\n", name.c_str(), raycasterPng.c_str(),
                ours.width(), ours.height(), vtk.width(), vtk.height());
    return;
  }
  std::vector<float> differences;
  differences.reserve(ours.colors().size() * 3);
  double sumVtk = 0.0, sumOurs = 0.0, sumDifference = 0.0;
  for (std::size_t i = 0; i < ours.colors().size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const float a = vtk.colors()[i][k], b = ours.colors()[i][k];
      differences.push_back(std::abs(a - b));
      sumDifference += std::abs(a - b);
      sumVtk += a;
      sumOurs += b;
    }
  const std::size_t p99 = differences.size() * 99 / 100;
  std::nth_element(differences.begin(), differences.begin() + static_cast<std::ptrdiff_t>(p99), differences.end());
  std::printf("picture %s vs %s: mean |difference| %.2f/255, 99th percentile %.1f/255, brightness VTK/RayCaster %.3f\n",
              name.c_str(), raycasterPng.filename().c_str(), 255.0 * sumDifference / differences.size(),
              255.0 * differences[p99], sumOurs > 0.0 ? sumVtk / sumOurs : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 5;
  int volumeSize = 256;
  int imageSide = 512;
  std::string tsvPath, imageDir;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc) volumeSize = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--image") && i + 1 < argc) imageSide = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--tsv") && i + 1 < argc) tsvPath = argv[++i];
    else if (!std::strcmp(argv[i], "--images") && i + 1 < argc) imageDir = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--rounds N] [--size S] [--image PIXELS] [--tsv FILE] [--images DIR]\n",
                   argv[0]);
      return 2;
    }
  }
  if (rounds < 1 || volumeSize < 8 || imageSide < 1) {
    std::fprintf(stderr, "%s: --rounds must be >= 1, --size >= 8, --image >= 1\n", argv[0]);
    return 2;
  }
  if (!std::getenv("DISPLAY")) {
    std::fprintf(stderr,
                 "%s: no X display (VTK's GPU mapper renders through GLX); run it under\n"
                 "  xvfb-run -a -s \"-screen 0 1024x768x24\" %s ...\n",
                 argv[0], argv[0]);
    return 1;
  }

  const float rate = 400.0f / static_cast<float>(volumeSize);  // 400 samples along the axis, as bench_raycaster
  const auto volume = makePhantom(Phantom::Heart, volumeSize).step(0);
  const glm::vec3 spacing = volume->spacing();
  const float voxel = std::min({spacing.x, spacing.y, spacing.z});
  const float step = voxel / rate;  // RayCaster::stepLength for this volume
  std::printf("volume: heart phantom %d^3 uint8, %.0f mm; image %dx%d; sample distance %.4f mm (rate %.4f/voxel)\n",
              volumeSize, volume->worldExtent().x, imageSide, imageSide, step, rate);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);  // into VTK's framebuffer object; the X window only carries the context
  window->SetSize(imageSide, imageSide);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetBackgroundAlpha(0.0);
  window->AddRenderer(renderer);

  // bench_raycaster's camera: along -z, fovY 5 degrees, the volume's front
  // face just fills the view.
  const float half = 0.5f * volume->worldExtent().x;
  const double eyeZ = half + half / std::tan(2.5 * std::numbers::pi / 180.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, eyeZ);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(5.0);
  camera->SetClippingRange(1.0, 20000.0);  // Camera's default near plane, bench_raycaster's far plane

  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(toImageData(*volume));
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetLockSampleDistanceToInputSpacing(0);
  mapper->SetSampleDistance(step);
  mapper->SetImageSampleDistance(1.0f);  // one ray per pixel
  mapper->SetUseJittering(0);            // the RayCaster does not jitter either

  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  property->SetIndependentComponents(1);
  property->SetScalarOpacityUnitDistance(voxel);  // opacity per voxel, as the RayCaster's step correction
  // raycaster/shading.glsl's coefficients (used when shading is on).
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.35);
  property->SetSpecularPower(32.0);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  renderer->AddVolume(actor);

  std::vector<Case> cases;
  cases.push_back(Case{"MIP", "mip", true, false, TransferFunction::preset("phantom"), {}});
  cases.push_back(Case{"DVR unshaded, every sample", "dvr-none-every-sample", false, false, faintTransferFunction(), {}});
  cases.push_back(Case{"DVR shaded, every sample", "dvr-phong-every-sample", false, true, faintTransferFunction(), {}});
  const glm::dvec2 range = volume->dataRange();
  auto configure = [&](const Case& c) {
    if (c.mip) mapper->SetBlendModeToMaximumIntensity();
    else mapper->SetBlendModeToComposite();
    property->SetShade(c.shade ? 1 : 0);
    setTransferFunction(*property, c.tf, range);
  };

  // One frame: render, then read the pixels back (glReadPixels waits for
  // the rendering to finish: the glFinish of bench_raycaster's frames).
  vtkNew<vtkUnsignedCharArray> pixels;
  auto frame = [&] {
    window->Render();
    window->GetRGBACharPixelData(0, 0, imageSide - 1, imageSide - 1, 0, pixels);
  };

  configure(cases.front());
  const auto t0 = std::chrono::steady_clock::now();
  frame();  // creates the context, uploads the volume, builds the shader
  std::printf("first frame (context, upload, shader): %.0f ms\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (glWindow) {
    // The GL implementation VTK got: must be llvmpipe here, as for bench_raycaster.
    const std::string caps = glWindow->ReportCapabilities();
    for (std::size_t at = 0; at < caps.size();) {
      const std::size_t end = std::min(caps.find('\n', at), caps.size());
      const std::string line = caps.substr(at, end - at);
      if (line.find("OpenGL vendor") != std::string::npos || line.find("OpenGL renderer") != std::string::npos ||
          line.find("OpenGL version") != std::string::npos)
        std::printf("GL: %s\n", line.c_str());
      at = end + 1;
    }
  }
  // vtkGPUVolumeRayCastMapper::New() returns the OpenGL2 implementation only
  // when the factory override is registered, and a mapper that cannot render
  // draws nothing; say which one runs.
  std::printf("mapper: %s, render supported: %s\n", mapper->GetClassName(),
              mapper->IsRenderSupported(window, property) ? "yes" : "NO");
  if (!mapper->IsRenderSupported(window, property)) {
    std::fprintf(stderr, "%s: VTK's GPU volume mapper cannot render in this context\n", argv[0]);
    return 1;
  }

  // Each round, each case: one untimed frame after switching (VTK rebuilds
  // the shader when the blend mode or shading changed, and the transfer
  // function's tables), then the timed one. The last round's timed frames
  // are the saved pictures.
  std::ofstream tsv;
  if (!tsvPath.empty()) {
    tsv.open(tsvPath, std::ios::app);
    if (!tsv) {
      std::fprintf(stderr, "%s: cannot append to %s\n", argv[0], tsvPath.c_str());
      return 1;
    }
  }
  if (!imageDir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(imageDir, error);
    if (error) {
      std::fprintf(stderr, "%s: cannot create %s: %s\n", argv[0], imageDir.c_str(), error.message().c_str());
      return 1;
    }
  }
  for (int r = 0; r < rounds; ++r) {
    for (auto& c : cases) {
      configure(c);
      frame();
      measure(c.best, frame);
      if (r + 1 == rounds && !imageDir.empty()) {
        const auto path = std::filesystem::path(imageDir) / ("vtk-" + c.slug + ".png");
        try {
          const Image picture = readImage(*pixels, imageSide, imageSide);
          writePng(picture, path);
          std::printf("image: %s\n", path.c_str());
          comparePictures(picture, std::filesystem::path(imageDir) / ("raycaster-" + c.slug + ".png"), "vtk-" + c.slug);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
          return 1;
        }
      }
    }
    std::fprintf(stderr, "round %d/%d done\n", r + 1, rounds);
  }

  std::printf("\n%-38s %11s %11s\n", "case (best of rounds)", "frame wall", "frame cpu");
  for (const auto& c : cases) {
    std::printf("%-38s %8.1f ms %8.1f ms\n", ("VTK " + c.name).c_str(), c.best.wallMs, c.best.cpuMs);
    if (tsv.is_open()) tsv << "vtk " << c.name << '\t' << c.best.wallMs << '\t' << c.best.cpuMs << '\n';
  }

  return 0;
}
