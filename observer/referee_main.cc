// cograsp-referee: announces trials, computes GO with complete information and
// scores every trial (see observer/README.md).
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/dds/security.h"
#include "cograsp/logging/cli.h"
#include "cograsp/logging/logging.h"
#include "cograsp/protocol/referee_node.h"

namespace {

// Prints "id hand" for every agent of the trial files (only the files are
// read: quick, for launch scripts). False, with the reason on stderr, for a
// bad trial file.
bool PrintAgents(const std::vector<std::string>& paths) {
  try {
    for (const std::string& path : paths) {
      for (const cograsp::AgentSpec& a : cograsp::LoadTrial(path).agents) {
        std::cout << a.id << ' ' << a.hand_path << '\n';
      }
    }
    return true;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return false;
  }
}

// Joins the domain, loads the trials (discovery runs meanwhile; a bad trial
// still ends the run before anything is announced) and runs them.
int RunTrials(const cograsp::RefereeOptions& options) {
  using namespace cograsp;
  int code = kRefereeOk;
  try {
    cograsp::dds::ShutdownSignal shutdown;
    RefereeNode node(options, &shutdown);
    std::vector<LoadedTrial> trials;
    try {
      trials = LoadTrials(options.trial_paths);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return kRefereeBadInput;
    }
    code = node.Run(trials);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  // The node and its DDS entities are gone: exit without Fast DDS's 100 ms at exit.
  cograsp::dds::ExitProcess(code);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cograsp;
  ConfigureLogging("cograsp-referee");
  CLI::App app{"cograsp-referee: run and score multi-agent grasp trials over DDS"};
  RefereeOptions options;
  std::string transport = "default";
  double lease_s = 2.0;
  std::string keystore;
  app.add_option("--trial", options.trial_paths, "trial YAML (one or more, run in order)")
      ->required();
  app.add_option("--results", options.results_dir, "results directory")->required();
  app.add_option("--domain", options.domain, "DDS domain id (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--transport", transport, "default | udp (no shared memory)");
  app.add_option("--lease", lease_s, "agents' liveliness lease in seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", options.threads, "worker threads for GO (0: all cores)");
  app.add_option("--security", keystore,
                 "DDS Security keystore (enclave \"referee\"; default: $COGRASP_SECURITY_KEYSTORE)");
  bool print_agents = false;
  app.add_flag("--print-agents", print_agents,
               "print 'id hand' for every agent of the trials and exit (for launch scripts)");
  bool agents_first = false;
  app.add_flag("--agents-first", agents_first,
               "print 'id hand' for every agent of the trials and an empty line on stdout, "
               "then run (launch scripts start the agents meanwhile)");
  app.get_option("--results")->required(false);
  std::string log_level;
  AddLogLevelOption(app, &log_level);
  if (const auto code = ParseCommandLine(app, argc, argv, log_level)) return *code;
  try {
    options.transport = cograsp::dds::ParseTransport(transport);
  } catch (const std::exception& e) {
    spdlog::error("--transport: {}", e.what());
    return kRefereeBadInput;
  }
  options.lease = std::chrono::milliseconds(static_cast<long>(lease_s * 1000.0));
  if (print_agents) return PrintAgents(options.trial_paths) ? kRefereeOk : kRefereeBadInput;
  if (options.results_dir.empty()) {
    spdlog::error("--results: required");
    return kRefereeBadInput;
  }
  if (auto problem = cograsp::dds::EnableSecurity(keystore, "referee")) {
    spdlog::error("{}", *problem);
    return kRefereeBadInput;
  }
  if (agents_first) {
    if (!PrintAgents(options.trial_paths)) return kRefereeBadInput;
    std::cout << std::endl;  // the empty line ends the list; flushed for the reader.
  }
  return RunTrials(options);
}
