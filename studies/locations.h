// Target locations for training and evaluation: the paper's seen and unseen
// positions (Fig. 9A/B), as a CSV file `name,x,y,set`.
#pragma once

#include <string>
#include <vector>

#include "biomech/workspace.h"
#include "learning/stage_world.h"

namespace causact {

/// A location and the set it belongs to ("seen", "unseen", or any other name).
struct NamedLocation {
  learning::Location at;
  std::string set;
};

/// The built-in locations: six seen ones on two arcs of the workspace and six
/// unseen ones between and beside them, inside the same region.
std::vector<NamedLocation> defaultLocations();

/// Reads `name,x,y,set` rows (a header line first). Every location must lie in
/// `workspace` and names must be unique.
/// @throws BadInput naming the file, line and field.
std::vector<NamedLocation> readLocationsCsv(const std::string& path,
                                            const TableWorkspace& workspace = {});

/// The locations file an evaluation of the models in `modelsDir` uses: `file` if given, else
/// the directory's locations.csv if it has one, else "" (the built-in locations).
std::string evaluationLocationsFile(const std::string& file, const std::string& modelsDir);
/// readLocationsCsv of that file, or defaultLocations() for "".
std::vector<NamedLocation> readEvaluationLocations(const std::string& file,
                                                  const std::string& modelsDir);

/// For training commands: a warning line (without "warning: ") for each set name one or two
/// edits away from "seen" (e.g. "sene", "Seen"), whose locations a stage would then not train
/// at; empty if none. Any set name stays valid (evaluation reports one key per set).
std::vector<std::string> likelySetNameTypos(const std::vector<NamedLocation>& all);

/// The locations of one set, in file order.
std::vector<learning::Location> locationsInSet(const std::vector<NamedLocation>& all,
                                               const std::string& set);

/// Throws unless every placement a trainer may draw, `at` moved by up to `jitter` in x and y
/// (SimpleConfig::placementJitter), lies in `workspace`; `key` names the jitter's config key.
/// @throws BadInput naming the location.
void requireJitteredPlacementsInside(const std::vector<learning::Location>& seen, double jitter,
                                     const std::string& key, const TableWorkspace& workspace = {});

/// Writes the rows as a CSV file with a header.
std::string locationsCsv(const std::vector<NamedLocation>& all);

}  // namespace causact
