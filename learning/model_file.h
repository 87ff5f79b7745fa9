// Saving and restoring trained networks and trainer state: the `causact-model` text format.
#pragma once

#include <istream>
#include <optional>
#include <ostream>
#include <string>

#include "learning/causative_trainer.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"

namespace causact::learning {

/// The format version this build writes: version 6 followed by a checksum line. Version 6
/// files (the same content without the checksum, written before it existed) are still read;
/// older versions are refused (their models came from earlier worlds, which model
/// directories refuse anyway).
inline constexpr int kModelFileVersion = 7;
/// The oldest format version this build reads.
inline constexpr int kOldestModelFileVersion = 6;

/// The stages trained so far, each as its full trainer state (networks, replay store,
/// schedule clocks, RNG), so training resumes with identical results.
struct ModelFile {
  std::optional<ReachTrainerState> reach;
  std::optional<SimpleTrainerState> simple;
  std::optional<CausativeTrainerState> causative;

  bool operator==(const ModelFile& o) const {
    return reach == o.reach && simple == o.simple && causative == o.causative;
  }
};

/// Writes `model` in the causact-model format, version 7 (plain text, whitespace-separated
/// tokens; '#' starts a comment to the end of the line; doubles as %.17g, so a round trip is
/// exact):
///
///     causact-model 7
///     reach-trainer                       (each section optional, at most once, any order)
///       trial <int> noise-step <int>
///       rng <n> <n unsigned integers>     (std::mt19937_64 stream state)
///       reach-network
///         percept-ranges <lo hi> ×3       (centroid x, y [1]; depth [m])
///         joint-ranges <lo hi> ×3         [rad]
///         <mlp>
///       <replay-store>
///       misses <n>                         (only if any: ReachConfig::missNoise)
///         then per miss, oldest first: miss <trial> <network input ×3>  (ReachMiss)
///     end-reach-trainer
///     simple-trainer
///       trial … rng …
///       probes <probe trials run> <count>  (ProbeParams)
///         then per waiting probe, first to run first: probe <seen-location index>
///         <class 0 grasp, 1 slap, 2 punch> 3 <Δ [rad] ×3> <chain left> <n> <tried 0|1 ×n>
///         <sweep 0|1> <locations where the class recurred>  (LocationProbe)
///         <n 0|3> <the goal [rad] ×n and score of the explored trial awaiting confirmation,
///         if n is 3>  (LocationProbe::pendingGoal, pendingScore)
///       simple-network  goal-ranges <lo hi> ×3  <cascade>
///       <replay-store>
///     end-simple-trainer
///     causative-trainer
///       trial … rng …
///       probes … as above, each probe: probe <seen-location index> <object index, the
///         plan network's category order> 6 <Δ1, Δ2 [rad] ×6> <chain left> <n> <tried…>
///         <sweep 0|1> <recurred> <0: no pending goal>
///       causative-network  goal-ranges <lo hi> ×3  <cascade>
///       plan-network <n> <category names>  <mlp>
///       <replay-store>
///     end-causative-trainer
///     end-model
///     checksum crc32 <8 lower-case hex digits>   (CRC-32 of every byte before this line;
///                                                 version 7 only)
///
///   <mlp>          = mlp <inputs> <hidden> <outputs> sigmoid|linear
///                    w1 <hidden·inputs, row-major> b1 <hidden> w2 <outputs·hidden> b2 <outputs>
///   <cascade>      = cascade <context size> <components>
///                    then per component: code <lo> <hi> <buckets> <peak> <flank> <mlp>
///   <replay-store> = replay-store <capacity> <count> <balanced 0|1>
///                    then per item (oldest first): item <n> <input…> <m> <target…> <score>
///                    <group>  (ReplayItem::group)
///                    <coverage> <weight>  (ReplayItem)
///
/// @throws std::invalid_argument if a category name is empty or holds whitespace or '#'.
void writeModelFile(std::ostream& out, const ModelFile& model);

/// Reads a causact-model file (version 6 or 7).
/// @throws std::runtime_error naming the line and what is wrong (bad header or version,
///   a missing or mismatched checksum, unexpected token, bad or non-finite number,
///   inconsistent sizes, truncation).
ModelFile readModelFile(std::istream& in);

/// writeModelFile to `path`. @throws std::runtime_error if it cannot be written.
void saveModelFile(const std::string& path, const ModelFile& model);
/// readModelFile from `path`. @throws std::runtime_error (also if it cannot be opened).
ModelFile loadModelFile(const std::string& path);

}  // namespace causact::learning
