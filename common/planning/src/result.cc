#include "cograsp/planning/result.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "cograsp/model/pose.h"

namespace cograsp {
namespace {

[[noreturn]] void FailIo(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

// JSON has no infinity: a collision's signed quality is written as null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json ToJson(const JointQuality& q) {
  return {{"rho", q.rho}, {"signed", Number(q.signed_quality)}, {"status", ToString(q.status)}};
}

void WriteAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      FailIo(path, "write");
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

double ForceClosureFraction(const AgentRecord& a) {
  return a.hypotheses > 0 ? static_cast<double>(a.force_closure) / a.hypotheses : 0.0;
}

nlohmann::json ToJson(const TrialRecord& r) {
  nlohmann::json j;
  j["schema_version"] = r.schema_version;
  j["trial"] = r.trial;
  j["attempt"] = r.attempt;
  j["status"] = r.status;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["method"] = r.method;
  j["metric"] = r.metric;
  j["object"] = r.object;
  j["ps"] = r.ps;
  j["seed"] = r.seed;
  j["placement"] = {{"yaw_deg", r.placement.yaw * 180.0 / M_PI}, {"offset_m", r.placement.offset}};
  nlohmann::json choices = nlohmann::json::object(), go = nlohmann::json::object();
  nlohmann::json agents = nlohmann::json::array();
  for (std::size_t k = 0; k < r.agents.size(); ++k) {
    const AgentRecord& a = r.agents[k];
    choices[a.id] = a.choice;
    if (r.status == "ok") go[a.id] = r.verdict.go.tuple.at(k);
    agents.push_back({{"id", a.id},
                      {"hand", a.hand},
                      {"choice", a.choice},
                      {"score", a.decision.score},
                      {"evaluations", a.decision.evaluations},
                      {"exact", a.decision.exact},
                      {"monte_carlo_samples", a.decision.samples},
                      {"hypotheses", a.hypotheses},
                      {"force_closure", a.force_closure},
                      {"force_closure_fraction", ForceClosureFraction(a)},
                      {"candidates", a.candidates},
                      {"preplan_seconds", a.preplan_seconds},
                      {"decide_seconds", a.decide_seconds}});
  }
  j["choices"] = choices;
  j["agents"] = agents;
  if (r.status == "ok") {
    const RefereeVerdict& v = r.verdict;
    j["go"] = go;
    j["go_quality"] = v.go.quality.rho;
    j["go_epsilon"] = v.go_epsilon;
    j["achieved_quality"] = v.achieved.rho;
    j["achieved_status"] = ToString(v.achieved.status);
    j["achieved_epsilon"] = v.achieved_epsilon;
    j["percent_from_go"] = v.percent_from_go;
    j["pairs_evaluated"] = v.pairs_evaluated;
    j["pairs_total"] = v.pairs_total;
    j["go_detail"] = ToJson(v.go.quality);
    j["achieved_detail"] = ToJson(v.achieved);
    if (!r.task_qualities.empty()) {
      nlohmann::json tq = nlohmann::json::object();
      for (const auto& [task, q] : r.task_qualities) tq[task] = {{"go", q.go}, {"achieved", q.achieved}};
      j["task_qualities"] = tq;
    }
    j["memoized"] = {{"go", r.reused.go}, {"first_decision", r.reused.first_decision}};
  }
  j["seconds"] = r.seconds;
  for (const auto& [key, value] : r.extra.items()) j[key] = value;
  return j;
}

namespace {

const std::set<std::string> kRecordKeys = {
    "schema_version", "trial", "attempt", "status", "reason", "method", "metric", "object",
    "ps", "seed", "placement", "choices", "agents", "go", "go_quality", "go_epsilon", "achieved_quality",
    "achieved_status", "achieved_epsilon", "percent_from_go", "pairs_evaluated", "pairs_total",
    "go_detail", "achieved_detail", "task_qualities", "memoized", "seconds"};

JointStatus ParseJointStatus(const std::string& text) {
  for (JointStatus s : {JointStatus::kOk, JointStatus::kNotClosure, JointStatus::kCollision}) {
    if (text == ToString(s)) return s;
  }
  throw std::runtime_error("unknown joint status '" + text + "'");
}

JointQuality JointQualityFromJson(const nlohmann::json& j) {
  JointQuality q;
  q.rho = j.at("rho").get<double>();
  q.signed_quality = j.at("signed").is_null() ? -INFINITY : j.at("signed").get<double>();
  q.status = ParseJointStatus(j.at("status").get<std::string>());
  return q;
}

AgentRecord AgentRecordFromJson(const nlohmann::json& j) {
  AgentRecord a;
  a.id = j.at("id").get<std::string>();
  a.hand = j.value("hand", "");
  a.choice = j.value("choice", -1);
  a.decision.index = a.choice;
  a.decision.score = j.value("score", 0.0);
  a.decision.evaluations = j.value("evaluations", 0L);
  a.decision.exact = j.value("exact", true);
  a.decision.samples = j.value("monte_carlo_samples", 0);
  a.hypotheses = j.value("hypotheses", 0);
  a.force_closure = j.value("force_closure", 0);
  a.candidates = j.value("candidates", 0);
  a.preplan_seconds = j.value("preplan_seconds", 0.0);
  a.decide_seconds = j.value("decide_seconds", 0.0);
  return a;
}

void VerdictFromJson(const nlohmann::json& j, TrialRecord* r) {
  RefereeVerdict& v = r->verdict;
  if (j.contains("go")) {
    for (const AgentRecord& a : r->agents) v.go.tuple.push_back(j["go"].at(a.id).get<int>());
  }
  if (j.contains("go_detail")) v.go.quality = JointQualityFromJson(j["go_detail"]);
  v.go.evaluations = j.value("pairs_evaluated", 0L);
  v.go.candidates = j.value("pairs_total", 0L);
  v.go_epsilon = j.value("go_epsilon", 0.0);
  if (j.contains("achieved_detail")) v.achieved = JointQualityFromJson(j["achieved_detail"]);
  v.achieved_epsilon = j.value("achieved_epsilon", 0.0);
  v.percent_from_go = j.value("percent_from_go", 0.0);
  v.pairs_evaluated = j.value("pairs_evaluated", 0L);
  v.pairs_total = j.value("pairs_total", 0L);
  if (j.contains("task_qualities")) {
    for (const auto& [task, q] : j["task_qualities"].items()) {
      r->task_qualities[task] = {q.at("go").get<double>(), q.at("achieved").get<double>()};
    }
  }
  if (j.contains("memoized")) {
    r->reused.go = j["memoized"].value("go", false);
    r->reused.first_decision = j["memoized"].value("first_decision", false);
  }
}

}  // namespace

TrialRecord TrialRecordFromJson(const nlohmann::json& j) {
  TrialRecord r;
  std::string key;
  try {
    key = "trial";
    r.trial = j.at("trial").get<std::string>();
    key = "schema_version";
    r.schema_version = j.value("schema_version", 1);
    r.attempt = j.value("attempt", 1);
    key = "status";
    r.status = j.value("status", "");
    r.reason = j.value("reason", "");
    r.method = j.value("method", "");
    r.metric = j.value("metric", "");
    r.object = j.value("object", "");
    r.ps = j.value("ps", 0.5);
    r.seed = j.value("seed", std::uint64_t{0});
    key = "placement";
    if (j.contains("placement")) {
      r.placement.yaw = j["placement"].at("yaw_deg").get<double>() * M_PI / 180.0;
      r.placement.offset = j["placement"].at("offset_m").get<std::array<double, 3>>();
    }
    key = "agents";
    if (j.contains("agents")) {
      for (const auto& a : j["agents"]) r.agents.push_back(AgentRecordFromJson(a));
    }
    key = "go";
    if (r.ok()) VerdictFromJson(j, &r);
    r.seconds = j.value("seconds", 0.0);
  } catch (const std::exception& e) {
    throw std::runtime_error("record " + r.trial + ": " + key + ": " + e.what());
  }
  for (const auto& [k, value] : j.items()) {
    if (!kRecordKeys.count(k)) r.extra[k] = value;
  }
  return r;
}

namespace {

// The records of the journal @p path (missing file: none), in file order. A line
// that is not a record is dropped, counted in @p bad_lines and reported through
// @p warn; @p terminated says whether the file ends with a newline. Reads only.
std::vector<TrialRecord> ReadJournal(const std::string& path, const JournalLog& warn,
                                     int* bad_lines, bool* terminated) {
  std::vector<TrialRecord> records;
  *terminated = true;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    *terminated = !in.eof();
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    try {
      if (j.is_discarded() || !j.is_object()) throw std::runtime_error("not a JSON object");
      records.push_back(TrialRecordFromJson(j));
    } catch (const std::exception& e) {
      ++*bad_lines;
      if (warn) {
        warn(path + ": line " + std::to_string(number) +
             " is not a complete record (torn write?): ignored");
      }
    }
  }
  return records;
}

}  // namespace

ResultsJournal::ResultsJournal(std::string path, const std::vector<std::string>& earlier,
                               const JournalLog& warn)
    : ResultsJournal(std::move(path), warn) {
  // Earlier journals are another writer's files (the experiment's own journal,
  // read by each shard): read, never written, not even to end a torn line.
  for (const std::string& file : earlier) {
    int bad = 0;
    bool terminated = true;
    for (const TrialRecord& r : ReadJournal(file, warn, &bad, &terminated)) {
      ++attempts_[r.trial];
      if (r.ok()) done_.insert(r.trial);
    }
  }
}

ResultsJournal::ResultsJournal(std::string path, const JournalLog& warn) : path_(std::move(path)) {
  bool terminated = true;
  records_ = ReadJournal(path_, warn, &bad_lines_, &terminated);
  for (const TrialRecord& r : records_) {
    ++attempts_[r.trial];
    if (r.ok()) done_.insert(r.trial);
  }
  if (!terminated) {
    std::ofstream out(path_, std::ios::app | std::ios::binary);
    out << '\n';
  }
}

int ResultsJournal::NextAttempt(const std::string& trial) const {
  const auto it = attempts_.find(trial);
  return 1 + (it == attempts_.end() ? 0 : it->second);
}

void ResultsJournal::Append(TrialRecord* record) {
  record->attempt = NextAttempt(record->trial);
  AppendJsonLine(path_, ToJson(*record));
  ++attempts_[record->trial];
  if (record->ok()) done_.insert(record->trial);
  records_.push_back(*record);
}

std::map<std::string, const TrialRecord*> ResultsJournal::LastOk() const {
  std::map<std::string, const TrialRecord*> last;
  for (const TrialRecord& r : records_) {
    if (r.ok()) last[r.trial] = &r;
  }
  return last;
}

void WriteJsonFile(const std::string& path, const nlohmann::json& value) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) FailIo(tmp, "open");
  WriteAll(fd, value.dump(2) + "\n", tmp);
  if (::fsync(fd) != 0 || ::close(fd) != 0) FailIo(tmp, "fsync/close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) FailIo(path, "rename");
}

void AppendJsonLine(const std::string& path, const nlohmann::json& value) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) FailIo(path, "open");
  const std::string line = value.dump() + "\n";
  const ssize_t n = ::write(fd, line.data(), line.size());  // one write: never torn.
  if (n != static_cast<ssize_t>(line.size())) {
    ::close(fd);
    FailIo(path, "append");
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) FailIo(path, "fsync/close");
}

void WriteHypothesesCsv(const std::string& path, const HypothesisSet& set) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "index,x,y,z,qw,qx,qy,qz,rho,signed,epsilon,contacts\n" << std::setprecision(17);
  for (std::size_t k = 0; k < set.items.size(); ++k) {
    const Hypothesis& h = set.items[k];
    const Eigen::Vector3d t = h.state.X_OP.translation();
    const Eigen::Vector4d q = QuaternionWxyz(h.state.X_OP);
    out << k << ',' << t.x() << ',' << t.y() << ',' << t.z() << ',' << q[0] << ',' << q[1] << ','
        << q[2] << ',' << q[3] << ',' << h.single.rho << ',' << h.single.signed_quality << ','
        << h.epsilon << ',' << h.contacts.size() << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace cograsp
