#include "learning/trial_record.h"

#include <cstdio>

namespace causact::learning {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

void writeLearningCurveCsv(std::ostream& out, const std::vector<TrialRecord>& records) {
  out << "trial,location,x,y,request,outcome,success,score,noise,threshold,logged,store_size,"
         "failed,enabled,"
      << kGoalAndPerturbationColumns << ",perturbations_ended,probe,failure,fallback_reason\n";
  for (const auto& r : records) {
    out << r.trial << ',' << csvField(r.location) << ',' << number(r.x) << ',' << number(r.y) << ','
        << csvField(r.request) << ','
        << csvField(r.outcome) << ',' << (r.success ? 1 : 0) << ',' << number(r.score) << ','
        << number(r.noise) << ',' << number(r.threshold) << ',' << (r.logged ? 1 : 0) << ','
        << r.storeSize << ',' << (r.failed ? 1 : 0) << ',' << csvField(r.enabled);
    writeGoalAndPerturbation(out, r);
    out << ',' << r.perturbationsEnded << ',' << (r.probe ? 1 : 0) << ',' << csvField(r.simulation.failure)
        << ',' << csvField(r.simulation.fallbackReason) << '\n';
  }
}

void writeGoalAndPerturbation(std::ostream& out, const TrialRecord& r) {
  for (double g : r.goal) out << ',' << number(g);
  // six perturbation columns: Δ (simple) fills the first three, Δ1 and Δ2 (causative) all six
  for (std::size_t k = 0; k < 6; ++k)
    out << ',' << (k < r.perturbation.size() ? number(r.perturbation[k]) : std::string());
}

double calcSuccessRate(const std::vector<TrialRecord>& records, std::size_t begin,
                       std::size_t end) {
  if (end > records.size()) end = records.size();
  if (begin >= end) return 0.0;
  std::size_t n = 0;
  for (std::size_t i = begin; i < end; ++i) n += records[i].success ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(end - begin);
}

}  // namespace causact::learning
