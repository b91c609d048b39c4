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

nlohmann::json ToJson(const TrialRecord& r) {
  nlohmann::json j;
  j["trial"] = r.trial;
  j["status"] = r.status;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["method"] = r.method;
  j["metric"] = r.metric;
  j["object"] = r.object;
  j["ps"] = r.ps;
  j["seed"] = r.seed;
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
  }
  j["seconds"] = r.seconds;
  for (const auto& [key, value] : r.extra.items()) j[key] = value;
  return j;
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
