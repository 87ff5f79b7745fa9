// causact-model files: exact round trip, resume with identical results, clear errors on
// corrupt or truncated files.
#include "learning/model_file.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fake_worlds.h"

using namespace causact::learning;
using causact::learning::testing::FakeWorld;
using causact::learning::testing::seenLocations;

namespace {

/// All three stages after a few smoke trials on the fake world (stores non-empty).
ModelFile trainedModel() {
  LearnerConfig c = makeSmokeLearnerConfig();
  c.reach.trials = 60;
  // Noise over most of each run, so that the stores fill whatever the networks' first draws.
  c.simple.replay.noise.annealSteps = 60;
  c.causative.replay.noise.annealSteps = 100;
  c.causative.replay.threshold = {0.0, 0.2, 100};
  c.simple.replay.balancedStore = true;  // a store of each kind
  c.simple.replay.storeCapacity = 12;    // full, so that balancing has dropped items
  FakeWorld world;
  ModelFile m;
  m.reach = makeReachTrainerState(c.reach, 1);
  trainReach(c.reach, *m.reach, world, c.reach.trials);
  m.simple = makeSimpleTrainerState(c.simple, 2);
  const auto simple = trainSimple(c.simple, *m.simple, m.reach->network, world, seenLocations(), 80);
  const auto logged = std::count_if(simple.begin(), simple.end(),
                                    [](const TrialRecord& r) { return r.logged; });
  EXPECT_GT(logged, 12);
  m.causative = makeCausativeTrainerState(c.causative, 3);
  trainCausative(c.causative, *m.causative, m.reach->network, world, seenLocations(), 120);
  return m;
}

std::string toText(const ModelFile& m) {
  std::ostringstream os;
  writeModelFile(os, m);
  return os.str();
}

ModelFile fromText(const std::string& s) {
  std::istringstream is(s);
  return readModelFile(is);
}

/// `text` (format version `from`) as version from − 1 wrote it: `end` (which every line
/// starting with `linePrefix` must end with) dropped from those lines.
std::string dropLineEnds(const std::string& text, const std::string& linePrefix,
                         const std::string& end, int from) {
  std::istringstream lines(text);
  std::string older;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(linePrefix, 0) == 0) {
      EXPECT_EQ(line.substr(line.size() - end.size()), end) << line;
      line.erase(line.size() - end.size());
    }
    older += line + '\n';
  }
  const std::string header = "causact-model " + std::to_string(from);
  EXPECT_EQ(older.rfind(header + "\n", 0), 0u);
  return older.replace(0, header.size(), "causact-model " + std::to_string(from - 1));
}

/// A version-6 text as version 5 wrote it: without each probe's pending-goal size (its last
/// token, which must be 0: no confirmation waits).
std::string toVersionFive(const std::string& v6) { return dropLineEnds(v6, "  probe ", " 0", 6); }

/// A version-7 text as version 6 wrote it: the same content without the checksum line. The
/// tests that edit a file's content edit this form, which reaches the same parser without the
/// checksum refusing every edit first.
std::string asVersionSix(const std::string& v7) {
  EXPECT_EQ(v7.rfind("causact-model 7\n", 0), 0u);
  const std::size_t end = v7.rfind("end-model\n");
  EXPECT_NE(end, std::string::npos);
  std::string v6 = v7.substr(0, end + 10);
  return v6.replace(0, 15, "causact-model 6");
}

std::string errorOf(const std::string& text) {
  try {
    fromText(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelFile, SmokeConfigRunsEveryStage) {
  const ModelFile m = trainedModel();
  EXPECT_EQ(m.reach->trial, 60);
  EXPECT_EQ(m.simple->trial, 80);
  EXPECT_EQ(m.causative->trial, 120);
  EXPECT_GT(m.reach->store.size(), 0u);
}

TEST(ModelFile, RoundTripIsExact) {
  const ModelFile m = trainedModel();
  ASSERT_GT(m.simple->store.size(), 0u);
  ASSERT_GT(m.causative->store.size(), 0u);
  const std::string text = toText(m);
  EXPECT_EQ(text.rfind("causact-model 7\n", 0), 0u);
  ASSERT_TRUE(m.simple->store.isBalanced());
  ASSERT_EQ(m.simple->store.size(), 12u);
  ASSERT_FALSE(m.causative->store.isBalanced());
  bool grouped = false;  // the trainers set the groups: (seen location, class or event)
  for (const auto* store : {&m.simple->store, &m.causative->store})
    for (const ReplayItem& it : *store) grouped = grouped || it.group != 0;
  ASSERT_TRUE(grouped);
  const ModelFile back = fromText(text);
  EXPECT_TRUE(back == m);
  EXPECT_EQ(toText(back), text);
  ModelFile partial;
  partial.reach = m.reach;
  EXPECT_TRUE(fromText(toText(partial)) == partial);
}

TEST(ModelFile, ReachMissesRoundTripAndAreCheckedOnRead) {
  ModelFile m = trainedModel();
  const std::string without = toText(m);
  EXPECT_EQ(without.find("misses"), std::string::npos);  // none: the file is as before
  m.reach->misses = {{3, {0.25, -0.5, 1.0 / 3}}, {59, {-1.0, 0.0, 0.75}}};
  const std::string text = toText(m);
  ASSERT_NE(text.find(" misses 2\n  miss 3 0.25 -0.5 0.33333333333333331\n  miss 59 -1 0 0.75\n"),
            std::string::npos);
  const ModelFile back = fromText(text);
  EXPECT_TRUE(back == m);
  EXPECT_EQ(toText(back), text);
  // out of order, or at or after the trial count: refused, naming the miss
  std::string v6 = asVersionSix(text);
  std::string bad = v6;
  bad.replace(bad.find("miss 59"), 7, "miss 2 ");
  EXPECT_NE(errorOf(bad).find("trial of miss 1 of reach-trainer"), std::string::npos) << errorOf(bad);
  bad = v6;
  bad.replace(bad.find("miss 59"), 7, "miss 60");
  EXPECT_NE(errorOf(bad).find("miss 1"), std::string::npos) << errorOf(bad);
  bad = v6;
  bad.replace(bad.find(" misses 2"), 9, " misses 3");
  EXPECT_NE(errorOf(bad).find("'miss' in reach-trainer"), std::string::npos) << errorOf(bad);
}

TEST(ModelFile, ItemsASweepWeighedKeepTheirCoverageAndWeight) {
  ModelFile m = trainedModel();
  int n = 0;
  m.simple->store.updateItems([&](ReplayItem& it) {
    if (n++ % 2 == 0) return;
    it.coverage = n % 5 + 1;
    it.weight = 0.25 + 0.75 * it.coverage / 5.0;
  });
  const std::string text = toText(m);
  const ModelFile back = fromText(text);
  EXPECT_TRUE(back == m);
  EXPECT_FALSE(back == trainedModel());
  // a weight out of (0, 1], or other than 1 on an unswept item, is refused
  auto withFirstItemEnd = [&](const std::string& end) {
    std::string t = asVersionSix(text);
    const std::size_t line = t.find("  item ", t.find("simple-trainer"));
    const std::size_t eol = t.find('\n', line);
    const std::size_t cut = t.rfind(' ', t.rfind(' ', eol - 1) - 1);
    return t.replace(cut, eol - cut, end);
  };
  EXPECT_EQ(errorOf(withFirstItemEnd(" 0 1")), "");
  EXPECT_EQ(errorOf(withFirstItemEnd(" 2 0.5")), "");
  for (const char* end : {" 0 0.5", " 3 0", " 3 1.5", " -1 1"}) {
    const std::string e = errorOf(withFirstItemEnd(end));
    EXPECT_NE(e.find("item 0 of simple-trainer"), std::string::npos) << end << ": " << e;
  }
}

TEST(ModelFile, ResumeGivesIdenticalResults) {
  const ReachConfig c = makeSmokeLearnerConfig().reach;
  FakeWorld w1, w2;
  ReachTrainerState straight = makeReachTrainerState(c, 5);
  const auto all = trainReach(c, straight, w1, 40);
  ReachTrainerState part = makeReachTrainerState(c, 5);
  auto head = trainReach(c, part, w2, 25);
  ModelFile m;
  m.reach = part;
  ReachTrainerState resumed = *fromText(toText(m)).reach;
  const auto tail = trainReach(c, resumed, w2, 15);
  head.insert(head.end(), tail.begin(), tail.end());
  EXPECT_EQ(head, all);
  EXPECT_EQ(resumed, straight);
}

TEST(ModelFile, SimpleProbesRoundTripAndResumeWithIdenticalResults) {
  LearnerConfig lc = makeSmokeLearnerConfig();
  SimpleConfig c = lc.simple;
  c.probes.chain = 2;
  c.replay.noise.annealSteps = 200;
  FakeWorld world, w1, w2;
  ModelFile m;
  m.reach = makeReachTrainerState(lc.reach, 1);
  trainReach(lc.reach, *m.reach, world, 40);
  SimpleTrainerState s = makeSimpleTrainerState(c, 2);
  // run until a probe waits (an explored item was just logged)
  for (int i = 0; i < 400 && s.probes.empty(); ++i)
    runSimpleTrial(c, s, m.reach->network, world, seenLocations());
  ASSERT_FALSE(s.probes.empty());
  for (int i = 0; i < 40; ++i) runSimpleTrial(c, s, m.reach->network, world, seenLocations());
  ASSERT_GT(s.probeTrials, 0);
  while (s.probes.empty()) runSimpleTrial(c, s, m.reach->network, world, seenLocations());
  m.simple = s;
  const std::string text = toText(m);
  EXPECT_NE(text.find(" probes " + std::to_string(s.probeTrials) + " 1\n  probe "),
            std::string::npos);
  const ModelFile back = fromText(text);
  EXPECT_TRUE(back == m);
  SimpleTrainerState resumed = *back.simple;
  EXPECT_EQ(trainSimple(c, s, m.reach->network, w1, seenLocations(), 30),
            trainSimple(c, resumed, m.reach->network, w2, seenLocations(), 30));
  EXPECT_EQ(resumed, s);
  // a waiting sweep probe (ProbeParams::sweep) keeps its flag and count
  ModelFile swept = m;
  LocationProbe& first = swept.simple->probes.front();
  first.sweep = true;
  first.chainLeft = 0;
  first.recurred = 2;
  const std::string sweptText = asVersionSix(toText(swept));
  EXPECT_NE(sweptText.find(" 1 2 0\n"), std::string::npos);
  EXPECT_TRUE(fromText(sweptText) == swept);
  EXPECT_FALSE(fromText(sweptText) == m);
  // … and a sweep flag or count that cannot be is refused
  auto withFirstProbeEnd = [](std::string t, const std::string& end) {
    const std::size_t line = t.find("  probe ");
    const std::size_t eol = t.find('\n', line);
    return t.replace(eol - 6, 6, end);
  };
  for (const char* end : {" 1 0 0", " 0 1 0"}) {
    const std::string e = errorOf(withFirstProbeEnd(sweptText, end));
    EXPECT_NE(e.find("probe 0 of simple-trainer"), std::string::npos) << end << ": " << e;
  }
  EXPECT_EQ(errorOf(withFirstProbeEnd(sweptText, " 1 2 0")), "");
  // a waiting confirmation (ProbeParams::confirm) keeps the goal and score it holds
  ModelFile confirming = m;
  LocationProbe& waiting = confirming.simple->probes.front();
  waiting.pendingGoal = {0.125, 1.25, -0.5};
  waiting.pendingScore = 0.625;
  const std::string confirmingText = asVersionSix(toText(confirming));
  EXPECT_NE(confirmingText.find(" 0 0 3 0.125 1.25 -0.5 0.625\n"), std::string::npos);
  EXPECT_TRUE(fromText(confirmingText) == confirming);
  EXPECT_FALSE(fromText(confirmingText) == m);
  // … but not on a sweep, nor with a goal of another size
  for (const std::string& t :
       {withFirstProbeEnd(sweptText, " 1 2 3 0.125 1.25 -0.5 0.625"),
        withFirstProbeEnd(sweptText, " 0 0 2 0.125 1.25 0.625")}) {
    const std::string e = errorOf(t);
    EXPECT_NE(e.find("pending-goal size of probe 0 of simple-trainer"), std::string::npos) << e;
  }
  // a probe whose location is not among its tried flags is refused
  std::string bad = asVersionSix(text);
  const std::size_t p = bad.find("  probe ") + 8;
  bad.replace(p, bad.find(' ', p) - p, "9");
  EXPECT_NE(errorOf(bad).find("is not among its tried flags"), std::string::npos) << errorOf(bad);
}

// Every model of this world is in format 6 or 7 (its world revision came after 6); a file in
// an older format, as that version wrote it, is refused naming the version and what to do.
TEST(ModelFile, OlderFormatVersionsAreRefusedClearly) {
  const ModelFile m = trainedModel();
  ASSERT_EQ(kModelFileVersion, 7);
  const std::string v6 = asVersionSix(toText(m));
  const std::string v5 = toVersionFive(v6);
  ASSERT_EQ(v5.rfind("causact-model 5\n", 0), 0u);
  ASSERT_NE(v5, v6);
  std::vector<std::string> older{v5};
  for (int v = 1; v <= 4; ++v)
    older.push_back(std::string(v5).replace(0, 15, "causact-model " + std::to_string(v)));
  for (const std::string& text : older) {
    const std::string version = text.substr(14, 1);
    const std::string e = errorOf(text);
    EXPECT_NE(e.find("format version '" + version + "' is not one this build reads (6 or 7"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("retrain"), std::string::npos) << e;
  }
  EXPECT_EQ(errorOf(v6), "");
  EXPECT_TRUE(fromText(v6) == m);  // version 6, without a checksum, is still read
}

// Version 7 ends in the CRC-32 of everything before its last line (zlib's crc32, the
// polynomial of PNG and gzip; check value crc32("123456789") = cbf43926): a file changed
// after it was written, by one digit of a weight or one byte anywhere, is refused naming the
// checksum, and so is one whose checksum line is missing or damaged.
TEST(ModelFile, AChecksumGuardsEveryByte) {
  const std::string text = toText(trainedModel());
  const std::size_t end = text.rfind("end-model\n") + 10;
  EXPECT_EQ(text.substr(end, 15), "checksum crc32 ");
  EXPECT_EQ(text.size(), end + 24);
  {  // the stored value is the CRC-32 of the body, computed here bit by bit (reflected 0xEDB88320)
    auto crc32 = [](const std::string& bytes) {
      std::uint32_t c = 0xffffffffu;
      for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
      }
      return c ^ 0xffffffffu;
    };
    ASSERT_EQ(crc32("123456789"), 0xcbf43926u);
    char hex[16];
    std::snprintf(hex, sizeof hex, "%08x", crc32(text.substr(0, end)));
    EXPECT_EQ(text.substr(end + 15, 8), hex);
  }
  // a weight changed by one digit (the edit that a parser alone accepts)
  std::string weight = text;
  const std::size_t w1 = weight.find(" w1 ") + 4;
  weight[w1 + (weight[w1] == '-' ? 1 : 0)] =
      weight[w1 + (weight[w1] == '-' ? 1 : 0)] == '7' ? '3' : '7';
  EXPECT_EQ(errorOf(asVersionSix(weight)), "");  // still a well-formed model…
  EXPECT_NE(errorOf(weight).find("checksum mismatch"), std::string::npos) << errorOf(weight);
  for (std::size_t i = 0; i < end; i += end / 50 + 1) {  // any byte of the body
    std::string c = text;
    c[i] = c[i] == '1' ? '2' : '1';
    const std::string e = errorOf(c);
    EXPECT_FALSE(e.empty()) << "byte " << i << " changed and accepted";
  }
  std::string digit = text;  // a digit of the checksum itself
  digit[end + 15] = digit[end + 15] == '0' ? '1' : '0';
  EXPECT_NE(errorOf(digit).find("checksum mismatch"), std::string::npos) << errorOf(digit);
  EXPECT_NE(errorOf(text.substr(0, end)).find("no checksum line"), std::string::npos);
  EXPECT_NE(errorOf(text + "more\n").find("no checksum line"), std::string::npos);
  EXPECT_NE(errorOf(text.substr(0, end - 3)).find("truncated"), std::string::npos);
}

TEST(ModelFile, TruncatedFileThrowsWithAClearMessage) {
  const std::string text = toText(trainedModel());
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{16}, text.size() / 7,
                          text.size() / 3, text.size() / 2, text.size() - 12, text.size() - 4}) {
    const std::string e = errorOf(text.substr(0, cut));
    EXPECT_NE(e.find("causact-model"), std::string::npos) << "cut " << cut << ": " << e;
  }
  const std::string mid = errorOf(text.substr(0, text.size() / 2));
  EXPECT_NE(mid.find("truncated"), std::string::npos) << mid;
  for (std::size_t cut = 17; cut < text.size(); cut += text.size() / 40)
    EXPECT_THROW(fromText(text.substr(0, cut)), std::runtime_error) << cut;
}

TEST(ModelFile, CorruptFileThrowsNamingTheProblem) {
  const std::string text = asVersionSix(toText(trainedModel()));
  EXPECT_NE(errorOf("hello\n").find("not a causact model file"), std::string::npos);
  {  // a store's balance flag other than 0 or 1
    std::string flag = text;
    const std::size_t at = flag.find(" replay-store ");
    const std::size_t end = flag.find('\n', at);
    flag.replace(end - 1, 1, "2");
    const std::string e = errorOf(flag);
    EXPECT_NE(e.find("balance flag"), std::string::npos) << e;
  }
  EXPECT_NE(errorOf("causact-model 8\nend-model\n").find("format version '8' is not one this build reads"),
            std::string::npos);
  // a number replaced by garbage
  std::string bad = text;
  const std::size_t w2 = bad.find(" w2 ");
  bad.replace(w2 + 4, 1, "x");
  const std::string e = errorOf(bad);
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  EXPECT_NE(e.find("line"), std::string::npos) << e;
  // an impossible size
  std::string big = text;
  big.replace(big.find("mlp 3 3 3"), 9, "mlp 3 3 -3");
  EXPECT_NE(errorOf(big).find("output count"), std::string::npos) << errorOf(big);
  // a keyword misspelt
  std::string kw = text;
  kw.replace(kw.find("replay-store"), 12, "replay-stoer");
  EXPECT_NE(errorOf(kw).find("expected 'replay-store'"), std::string::npos) << errorOf(kw);
  // non-finite value
  std::string nan = text;
  nan.replace(nan.find(" b1 ") + 4, 0, "nan ");
  EXPECT_NE(errorOf(nan).find("non-finite value 'nan'"), std::string::npos) << errorOf(nan);
  // trailing content and duplicate sections
  EXPECT_NE(errorOf(text + "more\n").find("after 'end-model'"), std::string::npos);
  std::string twice = text;
  const std::size_t reach = twice.find("reach-trainer"), reachEnd = twice.find("end-reach-trainer");
  twice.insert(reach, twice.substr(reach, reachEnd + 18 - reach));
  EXPECT_NE(errorOf(twice).find("appears twice"), std::string::npos) << errorOf(twice);
  // every single-byte corruption is either read or rejected with runtime_error, never a crash
  for (std::size_t i = 17; i < text.size(); i += text.size() / 40) {
    std::string c = text;
    c[i] = c[i] == '7' ? 'Q' : '7';
    try {
      fromText(c);
    } catch (const std::runtime_error&) {
    }
  }
}

TEST(ModelFile, SaveAndLoadFiles) {
  const ModelFile m = trainedModel();
  const std::string path =
      ::testing::TempDir() + "/causact_model_test_" + std::to_string(getpid()) + ".txt";
  saveModelFile(path, m);
  EXPECT_TRUE(loadModelFile(path) == m);
  EXPECT_THROW(loadModelFile(path + ".missing"), std::runtime_error);
  std::remove(path.c_str());
}
