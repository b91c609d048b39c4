// cograsp-referee: announces trials, computes GO with complete information and
// scores every trial (see observer/README.md).
#include <iostream>

#include <CLI/CLI.hpp>

#include "cograsp/protocol/referee_node.h"

int main(int argc, char** argv) {
  using namespace cograsp;
  CLI::App app{"cograsp-referee: run and score multi-agent grasp trials over DDS"};
  RefereeOptions options;
  std::string transport = "default";
  double lease_s = 2.0;
  app.add_option("--trial", options.trial_paths, "trial YAML (one or more, run in order)")
      ->required();
  app.add_option("--results", options.results_dir, "results directory")->required();
  app.add_option("--domain", options.domain, "DDS domain id (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--transport", transport, "default | udp (no shared memory)");
  app.add_option("--lease", lease_s, "agents' liveliness lease in seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", options.threads, "worker threads for GO (0: all cores)");
  bool print_agents = false;
  app.add_flag("--print-agents", print_agents,
               "print 'id hand' for every agent of the trials and exit (for launch scripts)");
  app.get_option("--results")->required(false);
  try {
    app.parse(argc, argv);
    options.transport = cograsp::dds::ParseTransport(transport);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "cograsp-referee: " << e.what() << std::endl;
    return kRefereeBadInput;
  } catch (const std::exception& e) {
    std::cerr << "cograsp-referee: --transport: " << e.what() << std::endl;
    return kRefereeBadInput;
  }
  options.lease = std::chrono::milliseconds(static_cast<long>(lease_s * 1000.0));
  std::vector<LoadedTrial> trials;
  try {
    trials = LoadTrials(options.trial_paths);
  } catch (const std::exception& e) {
    std::cerr << "cograsp-referee: " << e.what() << std::endl;
    return kRefereeBadInput;
  }
  if (print_agents) {
    for (const LoadedTrial& t : trials) {
      for (const AgentSpec& a : t.spec.agents) std::cout << a.id << ' ' << a.hand_path << '\n';
    }
    return kRefereeOk;
  }
  if (options.results_dir.empty()) {
    std::cerr << "cograsp-referee: --results: required" << std::endl;
    return kRefereeBadInput;
  }
  try {
    cograsp::dds::ShutdownSignal shutdown;
    RefereeNode node(options, &shutdown);
    return node.Run(trials);
  } catch (const std::exception& e) {
    std::cerr << "cograsp-referee: " << e.what() << std::endl;
    return 1;
  }
}
