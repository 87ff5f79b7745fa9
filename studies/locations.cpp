#include "studies/locations.h"

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <vector>
#include <sstream>

#include "studies/cli_errors.h"

namespace causact {

std::vector<NamedLocation> defaultLocations() {
  std::vector<NamedLocation> out;
  auto add = [&](const std::string& name, double r, double azimuth, const std::string& set) {
    out.push_back({{name, r * std::cos(azimuth), r * std::sin(azimuth)}, set});
  };
  int k = 0;
  // seen: two arcs × three directions
  for (double r : {0.34, 0.44})
    for (double a : {-0.45, 0.0, 0.45}) add("seen" + std::to_string(++k), r, a, "seen");
  k = 0;
  // unseen: between the seen directions and on a middle arc
  for (double r : {0.31, 0.39, 0.47})
    for (double a : {-0.22, 0.22}) add("unseen" + std::to_string(++k), r, a, "unseen");
  return out;
}

std::vector<NamedLocation> readLocationsCsv(const std::string& path,
                                            const TableWorkspace& workspace) {
  std::ifstream in(path);
  if (!in) throw BadInput("--locations: cannot read '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw BadInput("--locations: '" + path + "' is empty");
  std::vector<NamedLocation> out;
  std::set<std::string> names;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(lineNo) + ": ";
    std::stringstream ss(line);
    std::string name, xs, ys, set;
    if (!std::getline(ss, name, ',') || !std::getline(ss, xs, ',') || !std::getline(ss, ys, ',') ||
        !std::getline(ss, set))
      throw BadInput("--locations: " + where + "expected name,x,y,set");
    if (!set.empty() && set.back() == '\r') set.pop_back();
    const auto xy = parseNumberList(xs + "," + ys, 2, "--locations: " + where + "x,y");
    if (name.empty() || set.empty())
      throw BadInput("--locations: " + where + "name and set must not be empty");
    if (!names.insert(name).second)
      throw BadInput("--locations: " + where + "duplicate name '" + name + "'");
    if (!workspace.contains(xy[0], xy[1]))
      throw BadInput("--locations: " + where + "'" + name + "' is out of reach; the region is " +
                     workspace.describe());
    out.push_back({{name, xy[0], xy[1]}, set});
  }
  if (out.empty()) throw BadInput("--locations: '" + path + "' has no locations");
  return out;
}

std::vector<learning::Location> locationsInSet(const std::vector<NamedLocation>& all,
                                               const std::string& set) {
  std::vector<learning::Location> out;
  for (const NamedLocation& l : all)
    if (l.set == set) out.push_back(l.at);
  return out;
}

void requireJitteredPlacementsInside(const std::vector<learning::Location>& seen, double jitter,
                                     const std::string& key, const TableWorkspace& workspace) {
  for (const learning::Location& l : seen) {
    // The square's corners bound its azimuth and its largest radius; its point nearest
    // the shoulder (below the W origin) bounds the smallest radius.
    bool inside = true;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        inside = inside && workspace.contains(l.x + sx * jitter, l.y + sy * jitter);
    const double nx = std::clamp(0.0, l.x - jitter, l.x + jitter);
    const double ny = std::clamp(0.0, l.y - jitter, l.y + jitter);
    inside = inside && std::hypot(nx, ny) >= workspace.minRadius;
    if (!inside) {
      std::ostringstream m;
      m << "--locations: seen location '" << l.name << "' (" << l.x << ", " << l.y
        << ") lies within " << key << " = " << jitter
        << " m of the edge of the reachable region (" << workspace.describe()
        << "); move it inward or lower the jitter";
      throw BadInput(m.str());
    }
  }
}

std::string evaluationLocationsFile(const std::string& file, const std::string& modelsDir) {
  if (!file.empty()) return file;
  const std::filesystem::path inModels = std::filesystem::path(modelsDir) / "locations.csv";
  return std::filesystem::exists(inModels) ? inModels.string() : std::string();
}

std::vector<NamedLocation> readEvaluationLocations(const std::string& file,
                                                  const std::string& modelsDir) {
  const std::string path = evaluationLocationsFile(file, modelsDir);
  return path.empty() ? defaultLocations() : readLocationsCsv(path);
}

namespace {

/// Levenshtein distance between a and b (case-sensitive).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> likelySetNameTypos(const std::vector<NamedLocation>& all) {
  std::vector<std::string> warnings;
  std::set<std::string> named;
  for (const NamedLocation& l : all) {
    if (l.set == "seen" || l.set == "unseen" || !named.insert(l.set).second) continue;
    if (editDistance(l.set, "seen") <= 2)
      warnings.push_back("--locations: set '" + l.set + "' (location '" + l.at.name +
                         "') is not 'seen': no stage trains at its locations (did you mean "
                         "'seen'?)");
  }
  return warnings;
}

std::string locationsCsv(const std::vector<NamedLocation>& all) {
  std::ostringstream s;
  // every digit a double needs, so a locations file read back gives the same trials
  s.precision(std::numeric_limits<double>::max_digits10);
  s << "name,x,y,set\n";
  for (const NamedLocation& l : all) s << l.at.name << ',' << l.at.x << ',' << l.at.y << ',' << l.set << '\n';
  return s.str();
}

}  // namespace causact
