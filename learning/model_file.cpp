#include "learning/model_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <zlib.h>

namespace causact::learning {
namespace {

// ---------------------------------------------------------------- checksum

/// The checksum line's text for `body` (everything before it): "checksum crc32 xxxxxxxx\n".
std::string checksumLine(const std::string& body) {
  uLong crc = crc32(0L, Z_NULL, 0);
  std::size_t at = 0;
  while (at < body.size()) {  // crc32 takes at most a uInt of bytes at a time
    const std::size_t n = std::min<std::size_t>(body.size() - at, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(body.data() + at), static_cast<uInt>(n));
    at += n;
  }
  char line[32];
  std::snprintf(line, sizeof line, "checksum crc32 %08lx\n", crc & 0xffffffffUL);
  return line;
}

/// The model's text without its checksum line, after checking that line.
std::string verifiedBody(const std::string& text) {
  static const std::string kEnd = "end-model\n";
  const std::size_t end = text.rfind(kEnd);
  if (end == std::string::npos)
    throw std::runtime_error("causact-model: truncated: no 'end-model' line (the write that made "
                             "it was cut short)");
  const std::string body = text.substr(0, end + kEnd.size());
  const std::string stored = text.substr(end + kEnd.size());
  if (stored.rfind("checksum crc32 ", 0) != 0 || stored.size() != 24 || stored.back() != '\n')
    throw std::runtime_error("causact-model: no checksum line after 'end-model' (expected "
                             "'checksum crc32 <8 hex digits>'; the file was cut short or edited)");
  const std::string computed = checksumLine(body);
  if (stored != computed)
    throw std::runtime_error("causact-model: checksum mismatch (stored " + stored.substr(15, 8) +
                             ", computed " + computed.substr(15, 8) +
                             "): the file was changed or damaged after it was written");
  return body;
}

// ---------------------------------------------------------------- writing

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void writeVector(std::ostream& out, const char* key, const Eigen::VectorXd& v) {
  out << "    " << key;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << ' ' << num(v[i]);
  out << '\n';
}

void writeMatrix(std::ostream& out, const char* key, const Eigen::MatrixXd& m) {
  out << "    " << key;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << ' ' << num(m(r, c));
  out << '\n';
}

void writeMlp(std::ostream& out, const Mlp& m) {
  const MlpShape s = m.getShape();
  out << "   mlp " << s.inputs << ' ' << s.hidden << ' ' << s.outputs << ' '
      << (s.output == OutputActivation::Sigmoid ? "sigmoid" : "linear") << '\n';
  writeMatrix(out, "w1", m.getW1());
  writeVector(out, "b1", m.getB1());
  writeMatrix(out, "w2", m.getW2());
  writeVector(out, "b2", m.getB2());
}

void writeRanges(std::ostream& out, const char* key, const std::array<double, 3>& lo,
                 const std::array<double, 3>& hi) {
  out << "  " << key;
  for (int j = 0; j < 3; ++j) out << ' ' << num(lo[j]) << ' ' << num(hi[j]);
  out << '\n';
}

void writeCascade(std::ostream& out, const Cascade& c) {
  out << "  cascade " << c.getContextSize() << ' ' << c.getComponentCount() << '\n';
  for (int k = 0; k < c.getComponentCount(); ++k) {
    const CoarseCodeParams& p = c.getCode(k).getParams();
    out << "   code " << num(p.lo) << ' ' << num(p.hi) << ' ' << p.buckets << ' ' << num(p.peak)
        << ' ' << num(p.flank) << '\n';
    writeMlp(out, c.getNetwork(k));
  }
}

void writeProbes(std::ostream& out, int probeTrials, const std::deque<LocationProbe>& probes) {
  out << " probes " << probeTrials << ' ' << probes.size() << '\n';
  for (const LocationProbe& p : probes) {
    out << "  probe " << p.location << ' ' << p.request << ' ' << p.perturbation.size();
    for (double v : p.perturbation) out << ' ' << num(v);
    out << ' ' << p.chainLeft << ' ' << p.tried.size();
    for (bool t : p.tried) out << ' ' << (t ? 1 : 0);
    out << ' ' << (p.sweep ? 1 : 0) << ' ' << p.recurred << ' ' << p.pendingGoal.size();
    for (double v : p.pendingGoal) out << ' ' << num(v);
    if (!p.pendingGoal.empty()) out << ' ' << num(p.pendingScore);
    out << '\n';
  }
}

void writeStore(std::ostream& out, const ReplayStore& s) {
  out << " replay-store " << s.capacity() << ' ' << s.size() << ' ' << (s.isBalanced() ? 1 : 0)
      << '\n';
  for (const ReplayItem& it : s) {
    out << "  item " << it.input.size();
    for (Eigen::Index i = 0; i < it.input.size(); ++i) out << ' ' << num(it.input[i]);
    out << ' ' << it.target.size();
    for (Eigen::Index i = 0; i < it.target.size(); ++i) out << ' ' << num(it.target[i]);
    out << ' ' << num(it.score) << ' ' << it.group << ' ' << it.coverage << ' ' << num(it.weight)
        << '\n';
  }
}

// only when there are any: a stage trained without miss noise writes what it always wrote
void writeMisses(std::ostream& out, const std::vector<ReachMiss>& misses) {
  if (misses.empty()) return;
  out << " misses " << misses.size() << '\n';
  for (const ReachMiss& m : misses)
    out << "  miss " << m.trial << ' ' << num(m.input[0]) << ' ' << num(m.input[1]) << ' '
        << num(m.input[2]) << '\n';
}

void writeClock(std::ostream& out, int trial, int noiseStep, const std::mt19937_64& rng) {
  out << " trial " << trial << " noise-step " << noiseStep << '\n';
  std::ostringstream os;
  os << rng;
  std::istringstream is(os.str());
  const std::vector<std::string> words{std::istream_iterator<std::string>(is),
                                       std::istream_iterator<std::string>()};
  out << " rng " << words.size();
  for (const auto& w : words) out << ' ' << w;
  out << '\n';
}

void checkName(const std::string& n) {
  if (n.empty()) throw std::invalid_argument("writeModelFile: empty category name");
  for (char ch : n)
    if (std::isspace(static_cast<unsigned char>(ch)) || ch == '#')
      throw std::invalid_argument("writeModelFile: category name '" + n +
                                  "' holds whitespace or '#'");
}

// ---------------------------------------------------------------- reading

/// Whitespace tokens with their line numbers; '#' comments skipped.
class Reader {
 public:
  explicit Reader(std::string text) : text_(std::move(text)) {}

  [[noreturn]] void fail(const std::string& msg) const {
    throw std::runtime_error("causact-model: line " + std::to_string(line_) + ": " + msg);
  }

  bool atEnd() {
    skip();
    return pos_ >= text_.size();
  }

  std::string token(const std::string& what) {
    skip();
    if (pos_ >= text_.size())
      throw std::runtime_error("causact-model: truncated file: end reached at line " +
                               std::to_string(line_) + " while expecting " + what);
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           text_[pos_] != '#')
      ++pos_;
    return text_.substr(b, pos_ - b);
  }

  void expect(const std::string& kw, const std::string& where) {
    const std::string t = token("'" + kw + "' in " + where);
    if (t != kw) fail("expected '" + kw + "' in " + where + ", got '" + t + "'");
  }

  long long integer(const std::string& what, long long lo, long long hi) {
    const std::string t = token(what);
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || errno == ERANGE)
      fail("expected an integer for " + what + ", got '" + t + "'");
    if (v < lo || v > hi)
      fail(what + " = " + t + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "]");
    return v;
  }

  double real(const std::string& what) {
    const std::string t = token(what);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0') fail("expected a number for " + what + ", got '" + t + "'");
    if (!std::isfinite(v)) fail("non-finite value '" + t + "' for " + what);
    return v;
  }

  std::string unsignedWord(const std::string& what) {
    const std::string t = token(what);
    if (t.empty() || t.size() > 20) fail("expected an unsigned integer for " + what + ", got '" + t + "'");
    for (char ch : t)
      if (!std::isdigit(static_cast<unsigned char>(ch)))
        fail("expected an unsigned integer for " + what + ", got '" + t + "'");
    return t;
  }

 private:
  void skip() {
    while (pos_ < text_.size()) {
      const char ch = text_[pos_];
      if (ch == '\n') {
        ++line_;
        ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(ch))) {
        ++pos_;
      } else if (ch == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

constexpr long long kMaxUnits = 100000;

Eigen::VectorXd readValues(Reader& r, long long n, const std::string& what) {
  Eigen::VectorXd v(n);
  for (long long i = 0; i < n; ++i) v[i] = r.real(what);
  return v;
}

Mlp readMlp(Reader& r, const std::string& where) {
  r.expect("mlp", where);
  const long long in = r.integer("input count of " + where, 1, kMaxUnits);
  const long long hid = r.integer("hidden count of " + where, 1, kMaxUnits);
  const long long outN = r.integer("output count of " + where, 1, kMaxUnits);
  if (in * hid > 1000000 || hid * outN > 1000000) r.fail(where + " is too large");
  const std::string act = r.token("output activation of " + where);
  if (act != "sigmoid" && act != "linear")
    r.fail("output activation of " + where + " must be 'sigmoid' or 'linear', got '" + act + "'");
  r.expect("w1", where);
  Eigen::MatrixXd w1(hid, in);
  const std::string w1What = "w1 of " + where, w2What = "w2 of " + where;
  for (long long i = 0; i < hid; ++i)
    for (long long j = 0; j < in; ++j) w1(i, j) = r.real(w1What);
  r.expect("b1", where);
  Eigen::VectorXd b1 = readValues(r, hid, "b1 of " + where);
  r.expect("w2", where);
  Eigen::MatrixXd w2(outN, hid);
  for (long long i = 0; i < outN; ++i)
    for (long long j = 0; j < hid; ++j) w2(i, j) = r.real(w2What);
  r.expect("b2", where);
  Eigen::VectorXd b2 = readValues(r, outN, "b2 of " + where);
  return Mlp(act == "sigmoid" ? OutputActivation::Sigmoid : OutputActivation::Linear,
             std::move(w1), std::move(b1), std::move(w2), std::move(b2));
}

void readRanges(Reader& r, const std::string& key, const std::string& where,
                std::array<double, 3>& lo, std::array<double, 3>& hi) {
  r.expect(key, where);
  for (int j = 0; j < 3; ++j) {
    lo[j] = r.real(key + " lo[" + std::to_string(j) + "] of " + where);
    hi[j] = r.real(key + " hi[" + std::to_string(j) + "] of " + where);
    if (!(hi[j] > lo[j])) r.fail(key + " of " + where + ": empty range " + std::to_string(j));
  }
}

Cascade readCascade(Reader& r, const std::string& where) {
  r.expect("cascade", where);
  const int context = static_cast<int>(r.integer("context size of " + where, 1, kMaxUnits));
  const int n = static_cast<int>(r.integer("component count of " + where, 1, 1000));
  std::vector<CoarseCode> codes;
  std::vector<Mlp> nets;
  for (int k = 0; k < n; ++k) {
    const std::string w = where + " network " + std::to_string(k + 1);
    r.expect("code", w);
    CoarseCodeParams p;
    p.lo = r.real("code lo of " + w);
    p.hi = r.real("code hi of " + w);
    p.buckets = static_cast<int>(r.integer("code buckets of " + w, 3, kMaxUnits));
    p.peak = r.real("code peak of " + w);
    p.flank = r.real("code flank of " + w);
    try {
      codes.emplace_back(p);
    } catch (const std::invalid_argument& e) {
      r.fail(w + ": " + e.what());
    }
    nets.push_back(readMlp(r, w));
  }
  try {
    return Cascade(context, std::move(codes), std::move(nets));
  } catch (const std::invalid_argument& e) {
    r.fail(where + ": " + e.what());
  }
}

ReplayStore readStore(Reader& r, const std::string& where, long long inputs, long long targets) {
  r.expect("replay-store", where);
  const auto cap = static_cast<std::size_t>(r.integer("replay-store capacity of " + where, 1, 1000000));
  const auto n = static_cast<std::size_t>(
      r.integer("replay-store item count of " + where, 0, static_cast<long long>(cap)));
  const bool balanced = r.integer("replay-store balance flag of " + where, 0, 1) == 1;
  ReplayStore s(cap, balanced);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string w = "item " + std::to_string(i) + " of " + where + " replay-store";
    r.expect("item", w);
    ReplayItem it;
    it.input = readValues(r, r.integer("input size of " + w, inputs, inputs), "input of " + w);
    it.target = readValues(r, r.integer("target size of " + w, targets, targets), "target of " + w);
    it.score = r.real("score of " + w);
    it.group = static_cast<int>(r.integer("group of " + w, std::numeric_limits<int>::min(),
                                          std::numeric_limits<int>::max()));
    it.coverage = static_cast<int>(r.integer("coverage of " + w, 0, 1000000));
    it.weight = r.real("weight of " + w);
    if (!(it.weight > 0 && it.weight <= 1)) r.fail("weight of " + w + ": must lie in (0, 1]");
    if (it.coverage == 0 && it.weight != 1)
      r.fail("weight of " + w + ": an item no sweep weighed (coverage 0) has weight 1");
    s.add(std::move(it));
  }
  return s;
}

void readProbes(Reader& r, const std::string& where, int requests, int perturbationSize,
                bool sweeps, int& probeTrials, std::deque<LocationProbe>& probes) {
  r.expect("probes", where);
  probeTrials = static_cast<int>(r.integer("probe trials of " + where, 0, 2000000000));
  const long long n = r.integer("probe count of " + where, 0, 1000000);
  for (long long i = 0; i < n; ++i) {
    const std::string w = "probe " + std::to_string(i) + " of " + where;
    r.expect("probe", w);
    LocationProbe p;
    p.location = static_cast<std::size_t>(r.integer("location of " + w, 0, 1000000));
    p.request = static_cast<int>(r.integer("request of " + w, 0, requests - 1));
    const long long m = r.integer("perturbation size of " + w, perturbationSize, perturbationSize);
    for (long long k = 0; k < m; ++k) p.perturbation.push_back(r.real("perturbation of " + w));
    p.chainLeft = static_cast<int>(r.integer("chain-left of " + w, 0, 1000000));
    const long long t = r.integer("tried count of " + w, 1, 1000000);
    for (long long k = 0; k < t; ++k) p.tried.push_back(r.integer("tried flag of " + w, 0, 1) == 1);
    p.sweep = r.integer("sweep flag of " + w, 0, 1) == 1;
    const long long set = std::count(p.tried.begin(), p.tried.end(), true);
    p.recurred = static_cast<int>(r.integer("recurred count of " + w, 0, set));
    if (p.sweep && (!sweeps || p.chainLeft != 0 || p.recurred < 1))
      r.fail(w + " is a sweep where none can be (only the simple stage sweeps, with no chain "
                 "left and at least the location it was logged at)");
    if (!p.sweep && p.recurred != 0) r.fail("recurred count of " + w + " is set, but it is no sweep");
    const long long g = r.integer("pending-goal size of " + w, 0, 3);
    if (g != 0 && (g != 3 || !sweeps || p.sweep))
      r.fail("pending-goal size of " + w + ": must be 0, or 3 for a confirmation (simple "
             "stage only, no sweep)");
    for (long long k = 0; k < g; ++k) p.pendingGoal.push_back(r.real("pending goal of " + w));
    if (g) p.pendingScore = r.real("pending score of " + w);
    if (p.location >= p.tried.size() || !p.tried[p.location])
      r.fail("location of " + w + " is not among its tried flags, or not flagged as tried");
    probes.push_back(std::move(p));
  }
}

void readClock(Reader& r, const std::string& where, int& trial, int& noiseStep,
               std::mt19937_64& rng) {
  r.expect("trial", where);
  trial = static_cast<int>(r.integer("trial of " + where, 0, 2000000000));
  r.expect("noise-step", where);
  noiseStep = static_cast<int>(r.integer("noise-step of " + where, 0, 2000000000));
  r.expect("rng", where);
  const long long n = r.integer("rng word count of " + where, 1, 10000);
  std::string words;
  const std::string what = "rng state of " + where;
  for (long long i = 0; i < n; ++i) words += r.unsignedWord(what) + ' ';
  std::istringstream is(words);
  is >> rng;
  if (is.fail()) r.fail("rng state of " + where + " is not a valid std::mt19937_64 state");
}

ReachTrainerState readReach(Reader& r) {
  const std::string where = "reach-trainer";
  ReachTrainerState s;
  readClock(r, where, s.trial, s.noiseStep, s.rng);
  r.expect("reach-network", where);
  PerceptRanges pr;
  JointRanges jr;
  readRanges(r, "percept-ranges", "reach-network", pr.lo, pr.hi);
  readRanges(r, "joint-ranges", "reach-network", jr.lo, jr.hi);
  Mlp net = readMlp(r, "reach-network");
  try {
    s.network = ReachNetwork(std::move(net), pr, jr);
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  s.store = readStore(r, where, 3, 3);
  std::string t = r.token("'misses' or 'end-reach-trainer' in " + where);
  if (t == "misses") {
    const long long n = r.integer("miss count of " + where, 1, 2000000000);
    for (long long i = 0; i < n; ++i) {
      const std::string w = "miss " + std::to_string(i) + " of " + where;
      r.expect("miss", where);
      ReachMiss m;
      const int after = s.misses.empty() ? 0 : s.misses.back().trial + 1;
      m.trial = static_cast<int>(r.integer("trial of " + w + " (after the previous miss, before "
                                           "the trial count)", after, s.trial - 1));
      for (int j = 0; j < 3; ++j) m.input[j] = r.real("input of " + w);
      s.misses.push_back(m);
    }
    t = r.token("'end-reach-trainer' in " + where);
  }
  if (t != "end-reach-trainer")
    r.fail("expected 'end-reach-trainer' in " + where + ", got '" + t + "'");
  return s;
}

SimpleTrainerState readSimple(Reader& r) {
  const std::string where = "simple-trainer";
  SimpleTrainerState s;
  readClock(r, where, s.trial, s.noiseStep, s.rng);
  readProbes(r, where, 3, 3, true, s.probeTrials, s.probes);
  r.expect("simple-network", where);
  JointRanges g;
  readRanges(r, "goal-ranges", "simple-network", g.lo, g.hi);
  Cascade c = readCascade(r, "simple-network");
  try {
    s.network = SimpleActionNetwork(std::move(c), g);
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  s.store = readStore(r, where, s.network.getCascade().getContextSize(),
                      s.network.getCascade().getComponentCount());
  r.expect("end-simple-trainer", where);
  return s;
}

CausativeTrainerState readCausative(Reader& r) {
  const std::string where = "causative-trainer";
  CausativeTrainerState s;
  readClock(r, where, s.trial, s.noiseStep, s.rng);
  readProbes(r, where, 1000, 6, false, s.probeTrials, s.probes);
  r.expect("causative-network", where);
  JointRanges g;
  readRanges(r, "goal-ranges", "causative-network", g.lo, g.hi);
  Cascade c = readCascade(r, "causative-network");
  try {
    s.network = CausativeActionNetwork(std::move(c), g);
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  r.expect("plan-network", where);
  const long long n = r.integer("category count of plan-network", 1, 1000);
  std::vector<std::string> cats;
  for (long long i = 0; i < n; ++i) cats.push_back(r.token("category name of plan-network"));
  Mlp net = readMlp(r, "plan-network");
  try {
    s.plan = PlanActivationNetwork(std::move(cats), std::move(net));
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  for (const LocationProbe& p : s.probes)
    if (p.request >= static_cast<int>(s.plan.getCategories().size()))
      r.fail("a probe of " + where + " asks for object " + std::to_string(p.request) +
             " of " + std::to_string(s.plan.getCategories().size()));
  s.store = readStore(r, where, s.network.getCascade().getContextSize(),
                      s.network.getCascade().getComponentCount());
  r.expect("end-causative-trainer", where);
  return s;
}

}  // namespace

void writeModelFile(std::ostream& stream, const ModelFile& m) {
  if (m.causative)
    for (const auto& c : m.causative->plan.getCategories()) checkName(c);
  std::ostringstream out;
  out << "causact-model " << kModelFileVersion << '\n';
  out << "# causact trained networks and trainer state; format documented in learning/model_file.h\n";
  if (m.reach) {
    const ReachTrainerState& s = *m.reach;
    out << "reach-trainer\n";
    writeClock(out, s.trial, s.noiseStep, s.rng);
    out << " reach-network\n";
    writeRanges(out, "percept-ranges", s.network.getPerceptRanges().lo,
                s.network.getPerceptRanges().hi);
    writeRanges(out, "joint-ranges", s.network.getJointRanges().lo, s.network.getJointRanges().hi);
    writeMlp(out, s.network.getNetwork());
    writeStore(out, s.store);
    writeMisses(out, s.misses);
    out << "end-reach-trainer\n";
  }
  if (m.simple) {
    const SimpleTrainerState& s = *m.simple;
    out << "simple-trainer\n";
    writeClock(out, s.trial, s.noiseStep, s.rng);
    writeProbes(out, s.probeTrials, s.probes);
    out << " simple-network\n";
    writeRanges(out, "goal-ranges", s.network.getGoalRanges().lo, s.network.getGoalRanges().hi);
    writeCascade(out, s.network.getCascade());
    writeStore(out, s.store);
    out << "end-simple-trainer\n";
  }
  if (m.causative) {
    const CausativeTrainerState& s = *m.causative;
    out << "causative-trainer\n";
    writeClock(out, s.trial, s.noiseStep, s.rng);
    writeProbes(out, s.probeTrials, s.probes);
    out << " causative-network\n";
    writeRanges(out, "goal-ranges", s.network.getGoalRanges().lo, s.network.getGoalRanges().hi);
    writeCascade(out, s.network.getCascade());
    out << " plan-network " << s.plan.getCategories().size();
    for (const auto& c : s.plan.getCategories()) out << ' ' << c;
    out << '\n';
    writeMlp(out, s.plan.getNetwork());
    writeStore(out, s.store);
    out << "end-causative-trainer\n";
  }
  out << "end-model\n";
  const std::string body = out.str();
  stream << body << checksumLine(body);
}

ModelFile readModelFile(std::istream& in) {
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (text.empty()) throw std::runtime_error("causact-model: empty file");
  const std::string first = text.substr(0, text.find('\n'));
  int version = 0;
  {
    std::istringstream h(first);
    std::string magic, versionText, extra;
    h >> magic >> versionText;
    if (magic != "causact-model")
      throw std::runtime_error("causact-model: not a causact model file (first line is '" +
                               first.substr(0, 60) + "', expected 'causact-model " +
                               std::to_string(kModelFileVersion) + "')");
    const bool known = versionText == std::to_string(kModelFileVersion) ||
                       versionText == std::to_string(kOldestModelFileVersion);
    if (!known)
      throw std::runtime_error(
          "causact-model: format version '" + versionText + "' is not one this build reads (" +
          std::to_string(kOldestModelFileVersion) + " or " + std::to_string(kModelFileVersion) +
          "; a model written in an older format was trained in an earlier world; retrain it)");
    if (h >> extra) throw std::runtime_error("causact-model: line 1: unexpected '" + extra + "'");
    version = std::stoi(versionText);
  }
  Reader r(version >= 7 ? verifiedBody(text) : text);
  r.token("header");
  r.token("version");
  ModelFile m;
  for (;;) {
    const std::string t = r.token("a section or 'end-model'");
    if (t == "end-model") break;
    if (t == "reach-trainer" && !m.reach) m.reach = readReach(r);
    else if (t == "simple-trainer" && !m.simple) m.simple = readSimple(r);
    else if (t == "causative-trainer" && !m.causative) m.causative = readCausative(r);
    else if (t == "reach-trainer" || t == "simple-trainer" || t == "causative-trainer")
      r.fail("section '" + t + "' appears twice");
    else
      r.fail("expected a section (reach-trainer, simple-trainer, causative-trainer) or "
             "'end-model', got '" + t + "'");
  }
  if (!r.atEnd()) r.fail("unexpected content after 'end-model'");
  return m;
}

void saveModelFile(const std::string& path, const ModelFile& model) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("causact-model: cannot open '" + path + "' for writing");
  writeModelFile(f, model);
  f.flush();
  if (!f) throw std::runtime_error("causact-model: failed writing '" + path + "'");
}

ModelFile loadModelFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("causact-model: cannot open '" + path + "'");
  try {
    return readModelFile(f);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace causact::learning
