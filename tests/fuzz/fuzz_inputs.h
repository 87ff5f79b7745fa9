// What each fuzz target reads (tests/fuzz/README.md): one input, as a user could hand it to
// causact. A reader may refuse it only the way its contract says (BadInput, or the model
// reader's std::runtime_error); anything else escapes and is a finding.
#pragma once

#include <string>

namespace causact::fuzz {

/// A configuration file's text: JSON parsed, then resolveLearnerConfigJson.
void readConfigInput(const std::string& text);
/// A locations file's text: readLocationsCsv.
void readLocationsInput(const std::string& text);
/// A model file's text: readModelFile.
void readModelFileInput(const std::string& text);
/// A trial directory: trial.json, a line "=====", then timeseries.csv; readLearnedTrial and
/// readTrialFrame.
void readTrialDirectoryInput(const std::string& text);

}  // namespace causact::fuzz
