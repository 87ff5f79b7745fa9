// Where the taxels sit on the hand: a pure function of HandParameters.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "biomech/hand_parameters.h"
#include "biomech/tactile_frame.h"

namespace causact {

/// The hand's rigid parts that can carry taxels.
enum class HandPart { Palm, Proximal, Distal };

/// One taxel: a small sphere that is both contact geometry and a pressure sensor.
struct TaxelSpec {
  int region = -1;                  ///< index into TaxelLayout::regions
  HandPart part = HandPart::Palm;   ///< which body carries it
  int digit = -1;                   ///< digit index for Proximal/Distal parts
  std::array<double, 3> centre{};   ///< sphere centre in the part's frame [m]
  double radius = 0.0;              ///< [m]
  double threshold = 0.0;           ///< force at which it starts to register [N]
};

/// All taxels and the regions they are grouped in.
///
/// Part frames: the palm part uses the hand frame H; a phalanx frame D has its
/// origin at the phalanx's proximal joint, x along the phalanx, y toward the
/// side it flexes to (the pad side), z the flexion axis.
struct TaxelLayout {
  std::vector<SkinRegion> regions;
  std::vector<TaxelSpec> taxels;

  int regionIndex(const std::string& name) const;  ///< −1 if absent
  /// Taxel count per region name, in region order.
  std::vector<std::pair<std::string, int>> countsByRegion() const;
};

/// Builds the layout: per digit a distal pad of 4 taxels (2×2) plus a tip
/// taxel, 2 taxels on the proximal phalanx pad; a 3×3 palm array; knuckle
/// taxels over each finger's base joint, on the back of each proximal
/// phalanx and over each middle joint; a 2×2 back-of-hand array; spheres on
/// the back of the thumb's phalanges and of the fingers' distal phalanges (region
/// "digit_backs"), so that every digit is solid from behind.
TaxelLayout makeTaxelLayout(const HandParameters& hand);

}  // namespace causact
