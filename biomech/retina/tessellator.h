// Triangle, line and point lists of Simbody decorative geometry, posed in Ground (frame W).
#pragma once

#include <Simbody.h>

#include <vector>

namespace causact {

/// One vertex of a tessellated decoration: position [m] and unit normal, W.
struct TessVertex {
  float p[3];  ///< position, W [m]
  float n[3];  ///< unit normal, W (outward for closed surfaces); (0, 0, 1) for lines and points
};

/// The primitive a decoration is drawn with.
enum class Primitive { Triangles, Lines, Points };

/// One decoration tessellated in W, with its appearance.
///
/// Triangles are wound counter-clockwise seen from the side their vertex normals point to
/// (outward faces front); a closed surface therefore has positive signed volume.
struct TessItem {
  Primitive prim = Primitive::Triangles;
  std::vector<TessVertex> v;  ///< 3 per triangle, 2 per line, 1 per point
  float rgba[4] = {1, 1, 1, 1};  ///< colour and opacity, each in [0, 1]
  int bodyId = 0;             ///< index of the mobilized body it is attached to (0 = Ground)
  float size = 1;             ///< line width or point size [output px]
};

/// What is tessellated, how finely, and the colour of geometry that sets none (RGB in [0, 1]).
struct TessellationOptions {
  SimTK::Vec3 defaultColor{0.80, 0.80, 0.82};  ///< colour of geometry that sets none
  bool drawLines = true;      ///< tessellate DecorativeLine/Point (springs, markers)
  bool drawFrames = false;    ///< tessellate DecorativeFrame as three coloured axis lines
  double tessellation = 1.0;  ///< multiplier on curved-surface subdivision
};

/// Appends the tessellation of decoration `g` to `out`: its local shape, scaled by its scale
/// factors, posed by X_GD = X_GB * g.getTransform(). Supported: brick, cylinder (axis = local
/// y), sphere, ellipsoid, mesh, mesh file, torus, cone, arrow, circle, line, point, frame
/// (optional). Text, empty items and unreadable mesh files append nothing.
///
/// Curved surfaces use max(6, round(base * resolution * options.tessellation)) segments
/// around (base 48; torus 48 x 20), spheres and ellipsoids half as many stacks (at least 4).
void appendTessellation(const SimTK::DecorativeGeometry& g, const SimTK::Transform& X_GB,
                        int bodyId, const TessellationOptions& options,
                        std::vector<TessItem>& out);

/// Tessellates every decoration of `system` (Stage::Topology, then Stage::Position), each
/// posed by its body's transform in `state`, in the order Simbody lists them.
/// `state` should be realized to Stage::Position (otherwise a copy is realized).
std::vector<TessItem> tessellateSystem(const SimTK::MultibodySystem& system,
                                       const SimTK::State& state,
                                       const TessellationOptions& options);

}  // namespace causact
