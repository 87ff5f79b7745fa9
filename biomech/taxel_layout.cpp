#include "biomech/taxel_layout.h"

namespace causact {

const char* toString(SkinClass c) {
  switch (c) {
    case SkinClass::Pad: return "pad";
    case SkinClass::Phalanx: return "phalanx";
    case SkinClass::Palm: return "palm";
    case SkinClass::Knuckle: return "knuckle";
    case SkinClass::Back: return "back";
  }
  return "?";
}

int TaxelLayout::regionIndex(const std::string& name) const {
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (regions[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::pair<std::string, int>> TaxelLayout::countsByRegion() const {
  std::vector<std::pair<std::string, int>> counts;
  for (const auto& r : regions) counts.emplace_back(r.name, 0);
  for (const auto& t : taxels) ++counts[t.region].second;
  return counts;
}

namespace {

int addRegion(TaxelLayout& layout, std::string name, SkinClass skin, int digit) {
  layout.regions.push_back({std::move(name), skin, digit});
  return static_cast<int>(layout.regions.size()) - 1;
}

void addTaxel(TaxelLayout& layout, int region, HandPart part, int digit,
              std::array<double, 3> centre, double radius, double threshold) {
  layout.taxels.push_back({region, part, digit, centre, radius, threshold});
}

}  // namespace

TaxelLayout makeTaxelLayout(const HandParameters& hand) {
  TaxelLayout layout;
  const double rp = hand.padTaxelRadius;
  const double rb = hand.backTaxelRadius;
  const double rm = hand.palmTaxelRadius;
  // A taxel sphere sits inside the limb so that 40 % of its radius stands
  // proud of the skin surface.
  const double proud = 0.4;

  for (int d = 0; d < static_cast<int>(hand.digits.size()); ++d) {
    const DigitParameters& g = hand.digits[d];
    const double r = g.radius;
    const int pad = addRegion(layout, g.name + "_pad", SkinClass::Pad, d);
    const double yPad = r - (1.0 - proud) * rp;
    for (double fx : {0.35, 0.65})
      for (double fz : {-0.45, 0.45})
        addTaxel(layout, pad, HandPart::Distal, d, {fx * g.distalLength, yPad, fz * r}, rp,
                 hand.padThreshold);
    // fingertip: beyond the end of the distal phalanx, slightly to the pad side
    addTaxel(layout, pad, HandPart::Distal, d, {g.distalLength - 0.5 * rp, 0.3 * r, 0.0}, rp,
             hand.padThreshold);

    const int prox = addRegion(layout, g.name + "_proximal", SkinClass::Phalanx, d);
    for (double fx : {0.35, 0.70})
      addTaxel(layout, prox, HandPart::Proximal, d, {fx * g.proximalLength, yPad, 0.0}, rp,
               hand.padThreshold);
  }

  const double halfT = 0.5 * hand.palmThickness;
  const int palm = addRegion(layout, "palm", SkinClass::Palm, -1);
  for (double fx : {0.26, 0.55, 0.83})
    for (double fz : {-0.31, 0.0, 0.31})
      addTaxel(layout, palm, HandPart::Palm, -1,
               {fx * hand.palmLength, halfT - (1.0 - proud) * rm, fz * hand.palmWidth}, rm,
               hand.palmThreshold);

  const int knuckles = addRegion(layout, "knuckles", SkinClass::Knuckle, -1);
  for (int d = 0; d < static_cast<int>(hand.digits.size()); ++d) {
    const DigitParameters& g = hand.digits[d];
    if (g.flexionSign < 0) continue;  // the thumb has no knuckle in a punch
    // over the base joint: proud of the back of the palm and of its distal end
    addTaxel(layout, knuckles, HandPart::Palm, -1,
             {hand.palmLength - 0.3 * rb, -halfT + (1.0 - proud) * rb, g.baseZ}, rb,
             hand.backThreshold);
    // on the back of the proximal phalanx
    addTaxel(layout, knuckles, HandPart::Proximal, d,
             {0.5 * g.proximalLength, -(g.radius - (1.0 - proud) * rb), 0.0}, rb,
             hand.backThreshold);
    // over the middle joint, which leads when the curled hand strikes forward
    addTaxel(layout, knuckles, HandPart::Distal, d,
             {0.15 * g.distalLength, -(0.9 * g.radius - (1.0 - proud) * rb), 0.0}, rb,
             hand.backThreshold);
  }

  const int back = addRegion(layout, "back", SkinClass::Back, -1);
  for (double fx : {0.30, 0.65})
    for (double fz : {-0.25, 0.25})
      addTaxel(layout, back, HandPart::Palm, -1,
               {fx * hand.palmLength, -halfT + (1.0 - proud) * rb, fz * hand.palmWidth}, rb,
               hand.backThreshold);

  // The backs of the digits. The knuckle taxels cover the fingers' base and middle joints
  // only, and the thumb has none, so without these an object pressing a digit from behind
  // passes through the phalanx until it meets the pad spheres from inside
  // (choice measured: docs/experiments.md, "digit-back taxels"). Spheres offset to
  // the dorsal side, so that the pads still stand 7 mm clear of them, make the digits solid:
  // two on each thumb phalanx, one near the end of each finger's distal phalanx.
  const int digitBacks = addRegion(layout, "digit_backs", SkinClass::Back, -1);
  for (int d = 0; d < static_cast<int>(hand.digits.size()); ++d) {
    const DigitParameters& g = hand.digits[d];
    const double rCore = 0.75 * g.radius, yCore = -0.3 * g.radius;
    if (g.flexionSign < 0) {
      for (double fx : {0.3, 0.75}) {
        addTaxel(layout, digitBacks, HandPart::Proximal, d, {fx * g.proximalLength, yCore, 0.0},
                 rCore, hand.backThreshold);
        addTaxel(layout, digitBacks, HandPart::Distal, d, {fx * g.distalLength, yCore, 0.0},
                 rCore, hand.backThreshold);
      }
    } else {
      addTaxel(layout, digitBacks, HandPart::Distal, d, {0.7 * g.distalLength, yCore, 0.0}, rCore,
               hand.backThreshold);
    }
  }
  return layout;
}

}  // namespace causact
