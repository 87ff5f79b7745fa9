// Exit codes and the bad-input error of the causact command line (docs/cli.md, "Exit codes, and outputs never overwritten").
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace causact {

constexpr int kExitOk = 0;        ///< success
constexpr int kExitInternal = 1;  ///< internal failure
constexpr int kExitBadInput = 2;  ///< bad input: the message names the argument or field
constexpr int kExitStopped = 3;   ///< stopped by SIGINT or SIGTERM after writing a checkpoint

/// Thrown for input the user must fix; the message names what is wrong.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A trial specification's complaint "field name: what is wrong" (validateTrialSpec) as the
/// BadInput "--field-name: what is wrong" of the flag that sets the field.
BadInput asFlagError(const std::invalid_argument& specError);

/// Parses "a,b,c" into exactly `count` finite numbers.
/// @throws BadInput naming `what` if the text is malformed.
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what);

}  // namespace causact
