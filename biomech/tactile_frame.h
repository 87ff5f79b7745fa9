// What the skin reports at one sample: Simbody-free, for classifiers and files.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace causact {

/// Kind of skin a taxel belongs to; ranks touch quality (paper §2.1: pads are
/// the most sensitive, the palm and the back of the hand less so).
enum class SkinClass { Pad, Phalanx, Palm, Knuckle, Back };

/// "pad", "phalanx", "palm", "knuckle", "back".
const char* toString(SkinClass c);

/// A named patch of skin made of several taxels, e.g. "index_pad".
struct SkinRegion {
  std::string name;
  SkinClass skin = SkinClass::Pad;
  int digit = -1;  ///< index into HandParameters::digits, −1 for palm/back
};

/// Skin readings at one instant.
struct TactileFrame {
  double t = 0.0;                                ///< time [s]
  std::vector<double> taxelForce;                ///< normal force per taxel [N] (nTaxels)
  std::vector<double> regionForce;               ///< summed normal force per region [N] (nRegions)
  std::vector<std::array<double, 3>> regionPush; ///< total contact force on each region, W [N] (nRegions)
};

}  // namespace causact
