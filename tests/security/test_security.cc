// DDS Security with real processes (issue 12 item 1): a secure trial gives
// cograsp-plan's answer while outsiders (plain Fast DDS, a foreign CA) read
// and inject nothing; the wire carries no trial id or payload in clear; an
// agent cannot speak as another; bad credentials end our programs with exit 2
// and one line naming the file. Each test makes its own keystore; domains
// 200..215 belong to these tests.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cograsp/test_support/process.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

using std::chrono::seconds;
using test::ChildOptions;
using test::ChildProcess;
using test::RunToEnd;

const std::string kSource = COGRASP_SOURCE_DIR;
const std::string kBarrett = kSource + "/config/hands/barrett_bh8_280.yaml";
const std::string kMakeKeystore = kSource + "/launch_scripts/make_keystore.sh";
const std::string kRunTrial = kSource + "/launch_scripts/run_trial.sh";

// A small two-agent trial on the box, with a trial id that is easy to find in
// a packet capture.
std::string TrialText(const std::string& id) {
  return "trial:\n  id: " + id + "\n  object: " + kSource +
         "/config/objects/box.yaml\n"
         "  metric: T3\n  method: DE\n  ps: 0.5\n  seed: 11\n  hypotheses: 10\n"
         "  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 6, rolls: 2}\n"
         "  monte_carlo_samples: 8\n"
         "  observation: {model: pose, sigma_position: 0.005, sigma_rotation_deg: 2.0}\n"
         "  timeouts: {discovery: 40, preplan: 60, turn: 30}\n  agents:\n"
         "    - {id: a1, hand: " +
         kBarrett + "}\n    - {id: a2, hand: " + kBarrett + "}\n";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(ReadFile(path)); }

// Runs `argv` to its end, output in `log`. Scripts find the programs of this
// build (run_trial.sh would otherwise use, or first build, the tree build/).
std::optional<int> RunLogged(const std::vector<std::string>& argv, const std::string& log,
                             seconds timeout = seconds(120)) {
  ChildOptions options;
  options.log_path = log;
  options.own_group = true;
  options.env = {{"COGRASP_BUILD", COGRASP_BUILD_DIR}};
  return RunToEnd(argv, options, timeout, SIGTERM, seconds(5));
}

void MakeKeystore(const std::string& keystore, const std::vector<std::string>& names,
                  const std::string& log) {
  std::vector<std::string> argv{"bash", kMakeKeystore, keystore};
  argv.insert(argv.end(), names.begin(), names.end());
  ASSERT_EQ(RunLogged(argv, log), 0) << ReadFile(log);
}

// cograsp-plan's result.json for `trial`.
nlohmann::json InProcess(const std::string& dir, const std::string& trial) {
  EXPECT_EQ(RunLogged({COGRASP_PLAN, "--trial", trial, "--out", dir + "/plan"}, dir + "/plan.log",
                      seconds(300)),
            0)
      << ReadFile(dir + "/plan.log");
  return ReadJson(dir + "/plan/result.json");
}

void ExpectSameAnswer(const nlohmann::json& dds, const nlohmann::json& local) {
  EXPECT_EQ(dds["status"], "ok") << dds.dump();
  for (const char* key : {"choices", "go", "go_quality", "achieved_quality", "achieved_epsilon",
                          "go_epsilon", "percent_from_go"}) {
    EXPECT_EQ(dds[key], local[key]) << key;
  }
}

// A packet capture of what is sent to one domain's RTPS ports (any interface),
// from start until Stop(). Destination ports only: RTPS sends only to those
// well-known ports, while a source port is any ephemeral one, which can fall in
// this domain's range for another domain's participant (Linux's ephemeral range,
// 32768-60999, holds the ports of domains 102-214).
class Capture {
 public:
  Capture(const std::string& pcap, int domain, const std::string& log) : pcap_(pcap) {
    const int base = 7400 + 250 * domain;
    ChildOptions options;
    options.log_path = log;
    process_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"tcpdump", "-i", "any", "-U", "-n", "-w", pcap, "udp", "dst",
                                 "portrange",
                                 std::to_string(base) + "-" + std::to_string(base + 249)},
        options);
    EXPECT_TRUE(process_->WaitForLog("listening on", seconds(30))) << process_->Log();
  }
  // Ends the capture; the captured bytes.
  std::string Stop() {
    process_->Signal(SIGINT);
    EXPECT_TRUE(process_->Wait(seconds(30)).has_value());
    return ReadFile(pcap_);
  }

 private:
  std::string pcap_;
  std::unique_ptr<ChildProcess> process_;
};

// A peer outside the team (security_peer spy); Stop() returns its "read N matched M".
class Spy {
 public:
  Spy(std::vector<std::string> argv, const std::string& log) {
    ChildOptions options;
    options.log_path = log;
    process_ = std::make_unique<ChildProcess>(std::move(argv), options);
    EXPECT_TRUE(process_->WaitForLog("ready", seconds(30))) << process_->Log();
  }
  std::string Stop() {
    process_->Signal(SIGTERM);
    EXPECT_EQ(process_->Wait(seconds(30)), 0) << process_->Log();
    const std::string log = process_->Log();
    const std::size_t at = log.find("read ");
    return at == std::string::npos ? log : log.substr(at, log.find('\n', at) - at);
  }

 private:
  std::unique_ptr<ChildProcess> process_;
};

// run_trial.sh on @p trial over @p transport (UDP by default: a capture sees
// every byte), with @p keystore when given and @p env added to its environment;
// results in DIR/out, log DIR/run_trial.log; its exit code (empty on time-out).
std::optional<int> RunTrialScript(const std::string& dir, int domain, const std::string& keystore,
                                  const std::string& trial,
                                  const std::vector<std::pair<std::string, std::string>>& env = {},
                                  const std::string& transport = "udp") {
  std::vector<std::string> argv{"bash",        kRunTrial,  "--out",
                                dir + "/out",  "--domain", std::to_string(domain),
                                "--transport", transport};
  if (!keystore.empty()) argv.insert(argv.end(), {"--security", keystore});
  argv.push_back(trial);
  ChildOptions options;
  options.log_path = dir + "/run_trial.log";
  options.own_group = true;
  options.env = {{"COGRASP_BUILD", COGRASP_BUILD_DIR}};
  options.env.insert(options.env.end(), env.begin(), env.end());
  return RunToEnd(argv, options, seconds(240), SIGTERM, seconds(5));
}

// What a failed run leaves to read: run_trial.sh's log (the referee's lines
// among it) and each process's log under DIR/out/logs.
std::string TrialLogs(const std::string& dir) {
  std::string text = ReadFile(dir + "/run_trial.log");
  std::vector<std::filesystem::path> logs;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/out/logs", error)) {
    if (entry.path().extension() == ".log") logs.push_back(entry.path());
  }
  std::sort(logs.begin(), logs.end());
  for (const auto& log : logs) text += "--- " + log.string() + "\n" + ReadFile(log.string());
  return text;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Runs the trial with run_trial.sh over UDP (every byte on the wire) while a
// plain and a foreign-CA spy run and tcpdump captures; returns the result.json.
struct CapturedRun {
  std::optional<int> code;
  nlohmann::json result;
  std::string pcap;
  std::string plain_spy, foreign_spy;
};

CapturedRun RunCaptured(const std::string& dir, const std::string& trial, int domain,
                        const std::string& keystore, const std::string& foreign_keystore) {
  CapturedRun run;
  Capture capture(dir + "/trial.pcap", domain, dir + "/tcpdump.log");
  Spy plain({SECURITY_PEER, "spy", std::to_string(domain)}, dir + "/spy-plain.log");
  // Enrolled as "referee" of its own CA: it would read the executed grasps
  // and announce trials, were it in the team.
  Spy foreign({SECURITY_PEER, "spy", std::to_string(domain), foreign_keystore, "referee"},
              dir + "/spy-foreign.log");
  run.code = RunTrialScript(dir, domain, keystore, trial);
  run.plain_spy = plain.Stop();
  run.foreign_spy = foreign.Stop();
  run.pcap = capture.Stop();
  const std::string jsonl = dir + "/out/results.jsonl";
  if (std::filesystem::exists(jsonl)) {
    const std::string first_line = ReadFile(jsonl).substr(0, ReadFile(jsonl).find('\n'));
    const std::string id = nlohmann::json::parse(first_line)["trial"].get<std::string>();
    run.result = ReadJson(dir + "/out/" + id + "/result.json");
  }
  return run;
}

TEST(Security, SecureTrialGivesThePlanAnswerAndOutsidersSeeNothing) {
  const test::ScratchDir scratch("cograsp_security_trial");
  const std::string dir = scratch.path();
  const std::string keystore = dir + "/keystore";
  const std::string foreign = dir + "/foreign";
  MakeKeystore(foreign, {"referee"}, dir + "/foreign.log");
  const std::string trial_id = "sectrial-7f3a9c";
  const std::string trial = scratch.Write("trial.yaml", TrialText(trial_id));
  // run_trial.sh makes the keystore (referee, a1, a2) since it is missing.
  const CapturedRun run = RunCaptured(dir, trial, 201, keystore, foreign);
  ASSERT_EQ(run.code, 0) << TrialLogs(dir);
  ASSERT_TRUE(std::filesystem::exists(keystore + "/enclaves/a2/permissions.p7s"));
  ExpectSameAnswer(run.result, InProcess(dir, trial));
  // Outsiders neither matched nor read anything; what they injected changed
  // nothing (same answer as cograsp-plan above).
  EXPECT_EQ(run.plain_spy, "read 0 matched 0");
  EXPECT_EQ(run.foreign_spy, "read 0 matched 0");
  // The capture holds RTPS traffic, but no trial id, hand id or object file in clear.
  EXPECT_TRUE(Contains(run.pcap, "RTPS"));
  EXPECT_GT(run.pcap.size(), 10000u);
  EXPECT_FALSE(Contains(run.pcap, trial_id));
  EXPECT_FALSE(Contains(run.pcap, "barrett_bh8_280"));
  EXPECT_FALSE(Contains(run.pcap, "box.yaml"));
  // (Topic names are not checked here: the plain spy announces the same names in clear.)
}

// The control for the test above: without security the same capture finds
// the trial id and the hand id, and the plain spy reads the trial. It needs
// the trial announced: the spy's injected status ("a1 failed", hand "") once
// aborted the trial in its discovery phase, before any TrialSpec was on the
// wire, whenever it reached the referee first. The wire checks now drop that
// status (empty hand_id), so the announcement is checked first, and only it:
// what the plain spy injects may still end the trial (on 2026-12-16 both
// agents ended with an uncaught eprosima::fastcdr BadParamException,
// "Unexpected byte value in Cdr::deserialize(bool)", after the announcement).
TEST(Security, PlainTrialShowsWhatTheCaptureWouldFind) {
  const test::ScratchDir scratch("cograsp_security_plain");
  const std::string dir = scratch.path();
  MakeKeystore(dir + "/foreign", {"referee"}, dir + "/foreign.log");
  const std::string trial_id = "plaintrial-51be07";
  const std::string trial = scratch.Write("trial.yaml", TrialText(trial_id));
  const CapturedRun run = RunCaptured(dir, trial, 202, "", dir + "/foreign");
  const std::string log = ReadFile(dir + "/run_trial.log");
  ASSERT_TRUE(Contains(log, "trial " + trial_id + ": announced to 2 agents")) << log;
  EXPECT_TRUE(Contains(run.pcap, "RTPS"));
  EXPECT_TRUE(Contains(run.pcap, trial_id)) << run.pcap.size() << " bytes captured";
  EXPECT_TRUE(Contains(run.pcap, "barrett_bh8_280"));
  EXPECT_NE(run.plain_spy.rfind("read 0 ", 0), 0u) << run.plain_spy;
  EXPECT_EQ(run.foreign_spy, "read 0 matched 0");  // secure alone: plain peers do not match it
}

#ifdef CYCLONE_PEER
// A trial through run_trial.sh (plain when `keystore` is empty) while the
// Cyclone DDS spy (tests/integration/cyclone, not linked to cograsp) listens
// and forges a TrialSpec and an Observation for `forged_trial`; the spy's
// "read N matched M" and the trial's result.json.
struct CycloneRun {
  std::optional<int> code;
  nlohmann::json result;
  std::string spy;
};

CycloneRun RunWithCycloneSpy(const std::string& dir, const std::string& trial, int domain,
                             const std::string& keystore, const std::string& forged_trial,
                             const std::string& trial_id) {
  CycloneRun run;
  ChildOptions spy_options;
  spy_options.log_path = dir + "/cyclone.log";
  ChildProcess spy({CYCLONE_PEER, "spy", std::to_string(domain), forged_trial}, spy_options);
  EXPECT_TRUE(spy.WaitForLog("ready", seconds(30))) << spy.Log();
  run.code = RunTrialScript(dir, domain, keystore, trial);
  spy.Signal(SIGTERM);
  EXPECT_EQ(spy.Wait(seconds(30)), 0) << spy.Log();
  const std::string log = spy.Log();
  const std::size_t at = log.find("read ");
  run.spy = at == std::string::npos ? log : log.substr(at, log.find('\n', at) - at);
  const std::string result = dir + "/out/" + trial_id + "/result.json";
  if (std::filesystem::exists(result)) run.result = ReadJson(result);
  return run;
}

// Another vendor's unauthenticated participant: a Cyclone DDS spy on the
// domain of a secure trial matches nothing, reads no sample of any topic, and
// what it publishes (a TrialSpec and an observation of the trial's own id)
// changes nothing: the answer is cograsp-plan's. The control first: on a
// plain trial the same spy matches and reads the trial's topics.
TEST(Security, ACycloneOutsiderReadsAndInjectsNothing) {
  const test::ScratchDir scratch("cograsp_security_cyclone");
  const std::string dir = scratch.path();
  {
    const std::string plain_dir = dir + "/plain";
    std::filesystem::create_directories(plain_dir);
    const std::string trial = scratch.Write("plain.yaml", TrialText("cyclone-plain"));
    const CycloneRun plain =
        RunWithCycloneSpy(plain_dir, trial, 206, "", "intruder-trial", "cyclone-plain");
    EXPECT_NE(plain.spy.rfind("read 0 ", 0), 0u) << plain.spy;
    EXPECT_EQ(plain.spy.find(" matched 0"), std::string::npos) << plain.spy;
  }
  const std::string keystore = dir + "/keystore";
  MakeKeystore(keystore, {"referee", "a1", "a2"}, dir + "/keystore.log");
  const std::string trial_id = "cyclone-secure";
  const std::string trial = scratch.Write("secure.yaml", TrialText(trial_id));
  const CycloneRun secure = RunWithCycloneSpy(dir, trial, 207, keystore, trial_id, trial_id);
  ASSERT_EQ(secure.code, 0) << TrialLogs(dir);
  EXPECT_EQ(secure.spy, "read 0 matched 0");
  ExpectSameAnswer(secure.result, InProcess(dir, trial));
}
#endif

TEST(Security, AnAgentCannotSpeakAsAnother) {
  const test::ScratchDir scratch("cograsp_security_forge");
  const std::string dir = scratch.path();
  const std::string keystore = dir + "/keystore";
  MakeKeystore(keystore, {"a1", "a3"}, dir + "/keystore.log");
  const std::string domain = "203";
  ChildOptions listen_options;
  listen_options.log_path = dir + "/listen.log";
  ChildProcess listener({SECURITY_PEER, "listen", domain, keystore}, listen_options);
  ASSERT_TRUE(listener.WaitForLog("ready", seconds(30))) << listener.Log();
  ChildOptions forge_options;
  forge_options.log_path = dir + "/forge.log";
  ChildProcess forger({SECURITY_PEER, "forge", domain, keystore}, forge_options);
  // a1 wrote "from a2" first, then "from a1"; the reader keeps the writer's
  // order, so once "from a1" is in, the forged sample had its chance.
  ASSERT_TRUE(listener.WaitForLog("observed a1", seconds(60))) << listener.Log() << forger.Log();
  EXPECT_TRUE(forger.WaitForLog("sent", seconds(30))) << forger.Log();
  const std::string log = listener.Log();
  EXPECT_FALSE(Contains(log, "observed a2")) << log;
  EXPECT_TRUE(Contains(log, "dropped a sample claiming sender 'a2'")) << log;
}

// cograsp-agent with `keystore`: its exit code and its output.
std::pair<std::optional<int>, std::string> RunAgent(const std::string& dir,
                                                    const std::string& keystore,
                                                    const std::string& tag) {
  const std::string log = dir + "/agent-" + tag + ".log";
  const auto code = RunLogged({COGRASP_AGENT, "--id", "a1", "--hand", kBarrett, "--domain", "204",
                               "--security", keystore, "--idle-timeout", "1"},
                              log, seconds(60));
  return {code, ReadFile(log)};
}

// One line, naming `file`, with `reason`.
void ExpectOneLine(const std::string& log, const std::string& file, const std::string& reason) {
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_TRUE(Contains(log, file)) << log;
  EXPECT_TRUE(Contains(log, reason)) << log;
}

TEST(Security, BadCredentialsEndTheAgentWithExit2AndOneLine) {
  const test::ScratchDir scratch("cograsp_security_bad");
  const std::string dir = scratch.path();
  const std::string good = dir + "/good";
  const std::string foreign = dir + "/foreign";
  MakeKeystore(good, {"a1", "referee"}, dir + "/good.log");
  MakeKeystore(foreign, {"a1"}, dir + "/foreign.log");
  namespace fs = std::filesystem;
  auto copy_of = [&](const std::string& tag) {
    const std::string copy = dir + "/" + tag;
    fs::copy(good, copy, fs::copy_options::recursive);
    return copy;
  };

  // Replaces `from` by `to` in `path`, which must hold it.
  auto replace_in = [](const std::string& path, const std::string& from, const std::string& to) {
    std::string text = ReadFile(path);
    const std::size_t at = text.find(from);
    if (at == std::string::npos) return false;
    text.replace(at, from.size(), to);
    WriteText(path, text);
    return true;
  };
  auto copy_file = [](const std::string& from, const std::string& to) {
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  };
  // Each case breaks one thing in a copy of the good keystore (`make` gets the
  // copy, or "" to make its own, and returns the keystore the agent is given);
  // the agent must exit 2 with one line naming `file` and `reason`.
  struct BadCase {
    std::string tag;
    std::function<std::string(const std::string& ks)> make;
    std::string file, reason;
  };
  const std::vector<BadCase> cases = {
      {"tampered",  // a1 grants itself every partition
       [&](const std::string& ks) {
         EXPECT_TRUE(replace_in(ks + "/enclaves/a1/permissions.p7s", "<partition>a1</partition>",
                                "<partition>*</partition>"));
         return ks;
       },
       "enclaves/a1/permissions.p7s", "signature does not verify"},
      {"governance",  // unauthenticated participants allowed
       [&](const std::string& ks) {
         EXPECT_TRUE(replace_in(ks + "/enclaves/a1/governance.p7s",
                                "<allow_unauthenticated_participants>false",
                                "<allow_unauthenticated_participants>true "));
         return ks;
       },
       "enclaves/a1/governance.p7s", "signature does not verify"},
      {"missing",
       [&](const std::string& ks) {
         fs::remove(ks + "/enclaves/a1/key.pem");
         return ks;
       },
       "enclaves/a1/key.pem", "missing"},
      {"nowhere",  // a keystore that does not exist (the copy is not used)
       [&](const std::string&) { return dir + "/absent-keystore"; }, "absent-keystore",
       "keystore directory missing"},
      {"foreign-ca",  // identity from a foreign CA
       [&](const std::string& ks) {
         for (const char* file : {"cert.pem", "key.pem"}) {
           copy_file(foreign + "/enclaves/a1/" + file, ks + "/enclaves/a1/" + file);
         }
         return ks;
       },
       "enclaves/a1/cert.pem", "not accepted by"},
      {"foreign-permissions",  // permissions signed by a foreign permissions CA
       [&](const std::string& ks) {
         copy_file(foreign + "/enclaves/a1/permissions.p7s", ks + "/enclaves/a1/permissions.p7s");
         return ks;
       },
       "enclaves/a1/permissions.p7s", "signature does not verify"},
      {"wrong-subject",  // another enclave's permissions (validly signed, for the referee)
       [&](const std::string& ks) {
         copy_file(good + "/enclaves/referee/permissions.p7s", ks + "/enclaves/a1/permissions.p7s");
         return ks;
       },
       "enclaves/a1/permissions.p7s", "not the certificate's subject"},
      {"expired",  // identity certificate signed by our own CA with past dates (openssl ca)
       [&](const std::string& ks) {
         const std::string ca_dir = dir + "/expired-ca";
         fs::create_directories(ca_dir);
         WriteText(ca_dir + "/index.txt", "");
         WriteText(ca_dir + "/serial", "1000\n");
         WriteText(ca_dir + "/ca.cnf", "[ca]\ndefault_ca = own\n[own]\ndatabase = " + ca_dir +
                                           "/index.txt\nnew_certs_dir = " + ca_dir +
                                           "\nserial = " + ca_dir +
                                           "/serial\ndefault_md = sha256\n"
                                           "policy = any\n[any]\ncommonName = supplied\n");
         const std::string enclave = ks + "/enclaves/a1";
         EXPECT_EQ(RunLogged({"openssl", "req", "-new", "-key", enclave + "/key.pem", "-subj",
                              "/CN=a1", "-out", ca_dir + "/a1.csr"},
                             ca_dir + "/req.log"),
                   0);
         EXPECT_EQ(RunLogged({"openssl", "ca", "-batch", "-config", ca_dir + "/ca.cnf", "-cert",
                              ks + "/public/identity_ca.cert.pem", "-keyfile",
                              ks + "/private/identity_ca.key.pem", "-in", ca_dir + "/a1.csr",
                              "-out", enclave + "/cert.pem", "-startdate", "20200101000000Z",
                              "-enddate", "20200201000000Z", "-notext"},
                             ca_dir + "/ca.log"),
                   0)
             << ReadFile(ca_dir + "/ca.log");
         return ks;
       },
       "enclaves/a1/cert.pem", "expired"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.tag);
    const auto [code, log] = RunAgent(dir, c.make(copy_of(c.tag)), c.tag);
    EXPECT_EQ(code, 2);
    ExpectOneLine(log, c.file, c.reason);
  }
  {  // The good keystore passes the check (the agent then idles out: exit 4).
    const auto [code, log] = RunAgent(dir, good, "good");
    EXPECT_EQ(code, 4) << log;
  }
}

TEST(Security, TheRefereeChecksItsEnclaveToo) {
  const test::ScratchDir scratch("cograsp_security_referee");
  const std::string dir = scratch.path();
  const std::string keystore = dir + "/keystore";
  MakeKeystore(keystore, {"a1"}, dir + "/keystore.log");  // no referee enclave
  const std::string trial = scratch.Write("trial.yaml", TrialText("t"));
  const std::string log = dir + "/referee.log";
  ChildOptions options;
  options.log_path = log;
  options.env = {{"COGRASP_SECURITY_KEYSTORE", keystore}};  // the environment variable form
  EXPECT_EQ(RunToEnd({COGRASP_REFEREE, "--trial", trial, "--results", dir + "/results", "--domain",
                      "205"},
                     options, seconds(60), SIGTERM, seconds(5)),
            2);
  ExpectOneLine(ReadFile(log), keystore + "/enclaves/referee", "enclave missing");
}

TEST(Security, MakeKeystoreIsIdempotentAndExtends) {
  const test::ScratchDir scratch("cograsp_security_keystore");
  const std::string ks = scratch.path() + "/ks";
  MakeKeystore(ks, {"referee", "a1"}, scratch.path() + "/1.log");
  const std::string ca = ReadFile(ks + "/public/identity_ca.cert.pem");
  const std::string a1 = ReadFile(ks + "/enclaves/a1/cert.pem");
  MakeKeystore(ks, {"referee", "a1", "a2"}, scratch.path() + "/2.log");
  EXPECT_EQ(ReadFile(ks + "/public/identity_ca.cert.pem"), ca);
  EXPECT_EQ(ReadFile(ks + "/enclaves/a1/cert.pem"), a1);
  for (const char* file : {"cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem",
                           "governance.p7s", "permissions.p7s"}) {
    EXPECT_TRUE(std::filesystem::exists(ks + "/enclaves/a2/" + file)) << file;
  }
  EXPECT_TRUE(std::filesystem::exists(ks + "/private/identity_ca.key.pem"));
  // The agent's grant: it publishes only in its own partition, and never reads ExecutedGrasp.
  const std::string a2 = ReadFile(ks + "/enclaves/a2/permissions.xml");
  EXPECT_TRUE(Contains(a2, "<partition>a2</partition>"));
  EXPECT_FALSE(Contains(a2.substr(a2.find("<subscribe>")), "executed_grasp"));
  const std::string referee = ReadFile(ks + "/enclaves/referee/permissions.xml");
  EXPECT_TRUE(Contains(referee.substr(referee.find("<subscribe>")), "executed_grasp"));
  EXPECT_FALSE(Contains(referee.substr(referee.find("<subscribe>")), "observation"));
  // A bad name is refused.
  EXPECT_EQ(RunLogged({"bash", kMakeKeystore, ks, "../escape"}, scratch.path() + "/3.log"), 2);
}

// The referee's repair of a stalled handshake (docs/security.md): with
// COGRASP_TEST_REJOIN its first check finds a stall, so it leaves the domain
// and joins it as a new participant during the discovery phase; the agents
// authenticate it afresh and the trial gives cograsp-plan's answer.
TEST(Security, TheRefereeRejoinsWhenAHandshakeStalls) {
  const test::ScratchDir scratch("cograsp_security_rejoin");
  const std::string dir = scratch.path();
  const std::string keystore = dir + "/keystore";
  MakeKeystore(keystore, {"referee", "a1", "a2"}, dir + "/keystore.log");
  const std::string trial = scratch.Write("trial.yaml", TrialText("rejoined-trial"));
  ASSERT_EQ(RunTrialScript(dir, 209, keystore, trial, {{"COGRASP_TEST_REJOIN", "1"}}, "default"), 0)
      << TrialLogs(dir);
  const std::string log = ReadFile(dir + "/out/logs/referee.log");
  EXPECT_TRUE(Contains(log, "rejoining the domain as a new participant (1 of 2)")) << log;
  EXPECT_FALSE(Contains(log, "(2 of 2)")) << log;
  ExpectSameAnswer(ReadJson(dir + "/out/rejoined-trial/result.json"), InProcess(dir, trial));
}

// An agent's repair of a stalled handshake with another agent (docs/security.md):
// with COGRASP_TEST_STALL=a2, a2 drops every sample of a1's participant, as if
// their handshake had stalled, and takes it for a stalled handshake 8 s after
// a1's first status. The referee announces the trial only once each agent hears
// the other, so a2 rejoins as a new participant before the announcement and
// the trial gives cograsp-plan's answer. Without that wait the referee would
// announce at once, and a2 would serve the trial deaf to a1 and miss its turn.
TEST(Security, AnAgentRejoinsWhenItsHandshakeWithAnotherStalls) {
  const test::ScratchDir scratch("cograsp_security_agent_rejoin");
  const std::string dir = scratch.path();
  const std::string keystore = dir + "/keystore";
  MakeKeystore(keystore, {"referee", "a1", "a2"}, dir + "/keystore.log");
  const std::string trial = scratch.Write("trial.yaml", TrialText("agent-rejoined-trial"));
  ASSERT_EQ(RunTrialScript(dir, 210, keystore, trial, {{"COGRASP_TEST_STALL", "a2"}}, "default"), 0)
      << TrialLogs(dir);
  const std::string a2 = ReadFile(dir + "/out/logs/agent-a2.log");
  EXPECT_TRUE(Contains(a2,
                       "DDS Security handshake with cograsp-agent-a1 (COGRASP_TEST_STALL) pending "
                       "for 8 s; rejoining the domain as a new participant (1 of 2)"))
      << a2;
  // The hook fires once, in a2 only (a real stall besides may add a rejoin of its own).
  EXPECT_EQ(a2.find("(COGRASP_TEST_STALL)"), a2.rfind("(COGRASP_TEST_STALL)")) << a2;
  EXPECT_FALSE(Contains(ReadFile(dir + "/out/logs/agent-a1.log"), "COGRASP_TEST_STALL"))
      << TrialLogs(dir);
  ExpectSameAnswer(ReadJson(dir + "/out/agent-rejoined-trial/result.json"), InProcess(dir, trial));
}

// The live view under DDS Security: its own read-only enclave "watch" sees the
// agents, their hypotheses and the result of a secure trial, and publishes nothing.
// The agents start first and the referee only once the watch has seen both:
// the watch is live, so an agent it matched only after the trial's end (its
// handshakes with three participants can take seconds on a loaded machine)
// would be missing from what it saw.
TEST(Security, TheWatchSeesASecureTrialWithItsReadOnlyEnclave) {
  const test::ScratchDir scratch("cograsp_security_watch");
  const std::string dir = scratch.path();
  const std::string keystore = dir + "/keystore";
  MakeKeystore(keystore, {"referee", "a1", "a2", "watch"}, dir + "/keystore.log");
  const std::string permissions = ReadFile(keystore + "/enclaves/watch/permissions.xml");
  EXPECT_FALSE(Contains(permissions, "<publish>"));
  EXPECT_FALSE(Contains(permissions, "executed_grasp"));
  const std::string trial = scratch.Write("trial.yaml", TrialText("watched-trial"));
  const std::string domain = "213";
  ChildOptions watch_options;
  watch_options.log_path = dir + "/watch.log";
  ChildProcess watch({COGRASP_WATCH, "--security", keystore, "--domain", domain, "--port", "0"},
                     watch_options);
  ASSERT_TRUE(watch.WaitForLog("http://127.0.0.1:", seconds(30))) << watch.Log();
  const std::string log = watch.Log();
  const std::size_t at = log.find("http://127.0.0.1:");
  const std::string url = log.substr(at, log.find('\n', at) - at);
  const auto state_now = [&] {
    std::string state;
    if (RunLogged({"curl", "-s", "-o", dir + "/state.json", url + "state"}, dir + "/curl.log",
                  seconds(10)) == 0) {
      state = ReadFile(dir + "/state.json");
    }
    return state;
  };
  const auto statuses_of = [](const std::string& state) {
    std::set<std::string> agents;
    if (state.empty()) return agents;
    for (const auto& e : nlohmann::json::parse(state)) {
      if (e["type"] == "status") agents.insert(e["agent_id"].get<std::string>());
    }
    return agents;
  };
  std::vector<std::unique_ptr<ChildProcess>> agents;
  for (const std::string id : {"a1", "a2"}) {
    ChildOptions options;
    options.log_path = dir + "/agent-" + id + ".log";
    agents.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{COGRASP_AGENT, "--id", id, "--hand", kBarrett, "--domain", domain,
                                 "--security", keystore},
        options));
  }
  const std::set<std::string> both{"a1", "a2"};
  std::string state;
  for (int attempt = 0; attempt < 300 && statuses_of(state) != both; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    state = state_now();
  }
  ASSERT_EQ(statuses_of(state), both) << state << "\n--- watch\n" << watch.Log();
  // The referee runs the watched trial, then waits in the discovery phase of a
  // second trial for an agent that never comes, so that it stays on the domain
  // (its result writer with it: results are transient-local) until the watch
  // has the first trial's result, however late its handshake with the referee
  // ends; then the test stops it. A referee that left right after a sub-second
  // trial could leave before the watch matched it.
  std::string held = TrialText("watch-hold");
  held.replace(held.find("{id: a2"), 7, "{id: a3");
  const std::string hold = scratch.Write("hold.yaml", held);
  const std::string results_dir = dir + "/out";
  ChildOptions referee_options;
  referee_options.log_path = dir + "/referee.log";
  ChildProcess referee({COGRASP_REFEREE, "--trial", trial, hold, "--results", results_dir,
                        "--domain", domain, "--security", keystore},
                       referee_options);
  const auto logs = [&] {
    return ReadFile(dir + "/referee.log") + "--- a1\n" + agents[0]->Log() + "--- a2\n" +
           agents[1]->Log() + "--- watch\n" + watch.Log();
  };
  ASSERT_TRUE(referee.WaitForLog("trial watched-trial: ok", seconds(120))) << logs();
  for (int attempt = 0; attempt < 150 && !Contains(state, "\"result\""); ++attempt) {
    state = state_now();
    if (!Contains(state, "\"result\"")) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  referee.Signal(SIGTERM);
  EXPECT_TRUE(referee.Wait(seconds(30)).has_value()) << logs();
  EXPECT_EQ(ReadJson(results_dir + "/watched-trial/result.json")["status"], "ok") << logs();
  for (auto& agent : agents) {
    agent->Signal(SIGTERM);
    EXPECT_EQ(agent->Wait(seconds(30)), 0) << agent->Log();
  }
  watch.Signal(SIGTERM);
  EXPECT_TRUE(watch.Wait(seconds(30)).has_value());
  const nlohmann::json events = nlohmann::json::parse(state);
  std::set<std::string> hypotheses;
  int results = 0;
  for (const auto& e : events) {
    if (e["type"] == "hypotheses") hypotheses.insert(e["agent_id"].get<std::string>());
    if (e["type"] == "result" && e["trial_id"] == "watched-trial") ++results;
    EXPECT_NE(e["type"], "executed");  // not readable with the watch's permissions
  }
  EXPECT_EQ(statuses_of(state), both);
  EXPECT_EQ(hypotheses, both);
  EXPECT_EQ(results, 1) << state;
}

}  // namespace
}  // namespace cograsp
