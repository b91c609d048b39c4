// cograsp-agent: one robot as its own process (see agent/README.md).
#include <iostream>

#include <CLI/CLI.hpp>

#include "cograsp/dds/security.h"
#include "cograsp/protocol/agent_node.h"

int main(int argc, char** argv) {
  using namespace cograsp;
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
  app.add_option("--security", keystore,
                 "DDS Security keystore (enclave = --id; default: $COGRASP_SECURITY_KEYSTORE)");
  try {
    app.parse(argc, argv);
    options.transport = cograsp::dds::ParseTransport(transport);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "cograsp-agent: " << e.what() << std::endl;
    return kAgentBadInput;
  } catch (const std::exception& e) {
    std::cerr << "cograsp-agent: --transport: " << e.what() << std::endl;
    return kAgentBadInput;
  }
  if (options.id.empty()) {
    std::cerr << "cograsp-agent: --id: empty" << std::endl;
    return kAgentBadInput;
  }
  if (auto problem = cograsp::dds::EnableSecurity(keystore, options.id)) {
    std::cerr << "cograsp-agent: " << *problem << std::endl;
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
      std::cerr << "cograsp-agent: --hand: " << e.what() << std::endl;
      return kAgentBadInput;
    }
    code = node->Run();
  } catch (const std::exception& e) {
    std::cerr << "cograsp-agent: " << e.what() << std::endl;
    return 1;
  }
  // The node and its DDS entities are gone: exit without Fast DDS's 100 ms at exit.
  cograsp::dds::ExitProcess(code);
}
