// `causact describe`: the model (arm, hand, taxels, tactile classes, objects, eye), as text
// or JSON (describeModel).
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `describe` on `app`.
void addDescribeCommand(CLI::App& app);

}  // namespace causact
