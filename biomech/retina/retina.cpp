#include "biomech/retina/retina.h"

#include <memory>

#include "biomech/retina/offscreen_renderer.h"

namespace causact {

RetinalPercept Retina::see(const SimTK::MultibodySystem& system, const SimTK::State& state,
                           const std::vector<SimTK::MobilizedBodyIndex>& targetBodies,
                           const SimTK::Vec3& targetPoint_W) const {
  // one GL context per thread, created on first use
  thread_local std::unique_ptr<OffscreenRenderer> renderer;
  if (!renderer) renderer = std::make_unique<OffscreenRenderer>();
  const std::vector<std::uint8_t> mask = renderer->renderMask(system, state, eye_, targetBodies);

  // centroid = mean of covered pixel centres (col + 0.5, row + 0.5), row 0 at the top
  const int w = eye_.width;
  const int h = eye_.height;
  double sumU = 0;
  double sumV = 0;
  long count = 0;
  for (int row = 0; row < h; ++row) {
    const std::uint8_t* line = mask.data() + static_cast<std::size_t>(row) * w;
    long rowCount = 0;
    double rowSumU = 0;
    for (int col = 0; col < w; ++col) {
      if (line[col]) {
        ++rowCount;
        rowSumU += col + 0.5;
      }
    }
    count += rowCount;
    sumU += rowSumU;
    sumV += rowCount * (row + 0.5);
  }

  RetinalPercept p;
  p.depth = (targetPoint_W - eye_.eye).norm();
  p.pixelCount = static_cast<int>(count);
  p.visible = count > 0;
  if (p.visible) {
    const double u = sumU / count;
    const double v = sumV / count;
    p.centroidX = (u - 0.5 * w) / (0.5 * w);
    p.centroidY = (0.5 * h - v) / (0.5 * h);
  }
  return p;
}

}  // namespace causact
