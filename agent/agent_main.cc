// cograsp-agent: one robot as its own process (see agent/README.md).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/dds/security.h"
#include "cograsp/logging/cli.h"
#include "cograsp/logging/logging.h"
#include "cograsp/protocol/agent_node.h"

int main(int argc, char** argv) {
  using namespace cograsp;
  ConfigureLogging("cograsp-agent");
  CLI::App app{"cograsp-agent: one robot of a decentralized grasping team, over DDS"};
  AgentOptions options;
  std::string transport = "default";
  double lease_s = 2.0;
  std::string keystore;
  app.add_option("--id", options.id, "agent id (unique on the domain)")->required();
  app.add_option("--hand", options.hand_path, "hand YAML (config/hands/NAME.yaml)")->required();
  app.add_option("--domain", options.domain, "DDS domain id (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--transport", transport, "default | udp (no shared memory)");
  app.add_option("--trials", options.max_trials, "serve this many trials, then exit (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--lease", lease_s, "liveliness lease in seconds (the referee's must match)")
      ->check(CLI::PositiveNumber);
  app.add_option("--idle-timeout", options.idle_timeout_s,
                 "exit with code 4 after this many seconds without a trial (0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--cache", options.cache_dir,
                 "keep closed grasps in this directory, for later processes of the run");
  app.add_option("--security", keystore,
                 "DDS Security keystore (enclave = --id; default: $COGRASP_SECURITY_KEYSTORE)");
  std::string log_level;
  AddLogLevelOption(app, &log_level);
  if (const auto code = ParseCommandLine(app, argc, argv, log_level)) return *code;
  try {
    options.transport = cograsp::dds::ParseTransport(transport);
  } catch (const std::exception& e) {
    spdlog::error("--transport: {}", e.what());
    return kAgentBadInput;
  }
  if (options.id.empty()) {
    spdlog::error("--id: empty");
    return kAgentBadInput;
  }
  // From here on every line names the agent, as ROS 2 names a node's logger.
  ConfigureLogging("cograsp-agent[" + options.id + "]");
  SetLogLevel(log_level);
  if (auto problem = cograsp::dds::EnableSecurity(keystore, options.id)) {
    spdlog::error("{}", *problem);
    return kAgentBadInput;
  }
  options.lease = std::chrono::milliseconds(static_cast<long>(lease_s * 1000.0));
  int code = kAgentOk;
  try {
    cograsp::dds::ShutdownSignal shutdown;
    std::unique_ptr<AgentNode> node;
    try {
      node = std::make_unique<AgentNode>(options, &shutdown);
    } catch (const std::exception& e) {
      spdlog::error("--hand: {}", e.what());
      return kAgentBadInput;
    }
    code = node->Run();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  // The node and its DDS entities are gone: exit without Fast DDS's 100 ms at exit.
  cograsp::dds::ExitProcess(code);
}
