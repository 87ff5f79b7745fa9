// Off-screen OpenGL (OSMesa) renderer for any Simbody system's decorative geometry.
#pragma once

#include <Simbody.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "biomech/retina/camera.h"
#include "biomech/retina/image.h"

namespace causact {

/// Appearance of a lit picture made by OffscreenRenderer::render(). Colours are RGB in [0, 1].
struct RenderStyle {
  int supersample = 3;                           ///< SSAA factor per axis (render larger, box-filter down)
  SimTK::Vec3 backgroundTop{0.70, 0.77, 0.86};   ///< background colour at the top of the image
  SimTK::Vec3 backgroundBottom{0.95, 0.95, 0.96};///< background colour at the bottom of the image
  SimTK::Vec3 defaultColor{0.80, 0.80, 0.82};    ///< colour of geometry that sets none
  /// Direction from the scene *towards* the key light, W; zero = above, behind-left of the camera.
  SimTK::Vec3 keyLightDir_W{0, 0, 0};
  double keyLight = 0.70;     ///< key light diffuse intensity
  double fillLight = 0.30;    ///< fill light (opposite side, from below-ish) diffuse intensity
  double ambient = 0.28;      ///< global ambient intensity
  double specular = 0.30;     ///< specular intensity (shininess 40)
  bool shadows = true;        ///< planar drop shadows from the key light
  double shadowPlaneZ = 0.0;  ///< height of the table plane receiving shadows, W z [m]
  double shadowOpacity = 0.35;///< darkening of shadowed table pixels, [0, 1]
  bool drawLines = true;      ///< draw DecorativeLine/Points (springs, markers)
  bool drawFrames = false;    ///< draw DecorativeFrame as three coloured axis lines
  double tessellation = 1.0;  ///< multiplier on curved-surface subdivision
  double zNear = 0.01;        ///< near clip distance [m]
  double zFar = 100.0;        ///< far clip distance [m]
};

/// Draws any Simbody MultibodySystem from a Camera, without knowing what is in it.
///
/// Geometry is what `System::calcDecorativeGeometryAndAppend()` lists for Stage::Topology
/// and Stage::Position, each item posed in Ground by its body's transform (X_GB * X_BD),
/// with its scale factors, colour, opacity and representation. Supported: brick, cylinder
/// (axis = local y), sphere, ellipsoid, mesh, mesh file, torus, cone, arrow, circle, line,
/// point, frame (optional); text is skipped. The triangle lists come from tessellateSystem()
/// (biomech/retina/tessellator.h).
///
/// Threads: each renderer owns one OSMesa context, made current on the calling thread for
/// the duration of each call. Use a renderer from one thread at a time; give each thread its
/// own renderer (OSMesa/llvmpipe contexts are cheap). The System may be shared, one State per
/// thread. The State should be realized to Stage::Position (otherwise a copy is realized).
/// Image size always follows the Camera's width/height; one renderer serves any size.
class OffscreenRenderer {
 public:
  /// Creates the OSMesa context (RGBA8, 24-bit depth, 8-bit stencil).
  /// @throws std::runtime_error if OSMesa cannot create a context.
  OffscreenRenderer();
  /// Same, and reserves buffers for width x height (a hint; images take the Camera's size).
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;

  /// Lit, shaded, antialiased picture (camera.width x camera.height, row 0 at the top):
  /// perspective from `camera`, two directional lights + ambient, background gradient,
  /// optional planar drop shadows on the plane z = style.shadowPlaneZ, transparency sorted.
  /// @throws std::invalid_argument for a non-positive image size.
  RgbImage render(const SimTK::MultibodySystem& system, const SimTK::State& state,
                  const Camera& camera, const RenderStyle& style = {});

  /// Visibility mask (camera.width * camera.height bytes, row 0 at the top): 1 where a surface
  /// of one of `targetBodies` is the nearest surface, 0 elsewhere. Flat colours, no lighting,
  /// no antialiasing. All opaque surfaces occlude (opacity >= 0.5); lines and points neither
  /// count nor occlude; a pixel is covered when its centre is inside a triangle (GL rule).
  std::vector<std::uint8_t> renderMask(const SimTK::MultibodySystem& system,
                                       const SimTK::State& state, const Camera& camera,
                                       const std::vector<SimTK::MobilizedBodyIndex>& targetBodies);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace causact
