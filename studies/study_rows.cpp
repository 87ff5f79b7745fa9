#include "studies/study_rows.h"

#include <filesystem>

#include "studies/cli_errors.h"
#include "studies/locations.h"
#include "studies/model_evaluation.h"
#include "studies/output_files.h"
#include "studies/train_command.h"

namespace causact {

namespace fs = std::filesystem;

StudyRows prepareStudyRows(StudySource s, const std::string& out) {
  if (s.models.empty() && !s.from.empty() && fs::exists(fs::path(s.from) / "models"))
    s.models = (fs::path(s.from) / "models").string();
  if (s.models.empty()) throw BadInput("--models: a model directory is required");
  if (s.threads < 1 || s.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  requireSameWorld(s.models);
  StudyRows r;
  r.models = s.models;
  r.config = loadModelConfig(s.models);
  if (!s.from.empty()) {
    r.rows = readEvaluationCsv((fs::path(s.from) / "evaluation.csv").string());
    if (r.rows.empty()) throw BadInput("--from: '" + s.from + "' holds no evaluation trials");
  }
  if (out.empty()) throw BadInput("--out: a directory is required");
  requireFreshDirectory(out);
  if (!s.from.empty()) {
    fs::create_directories(out);
    return r;
  }
  // evaluate first, as `causact evaluate` would
  const learning::ModelFile model = loadModelDirectory(s.models);
  const std::vector<NamedLocation> locations = readEvaluationLocations(s.locations, s.models);
  EvaluationOptions options;
  options.trials = s.trials;
  options.seed = s.seed;
  options.threads = s.threads;
  options.stages = s.stages;
  options.setFromConfig(r.config);
  const Evaluation fresh = evaluateModel(model, locations, options);
  fs::create_directories(out);
  const fs::path csv = fs::path(out) / "evaluation.csv";
  writeFileAtomically(csv.string(), fresh.csv);
  r.rows = readEvaluationCsv(csv.string());
  return r;
}

}  // namespace causact
