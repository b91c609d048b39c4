// Every message converts to the planning library's types and back with every
// field intact, and a trial rebuilt from TrialSpec's typed fields alone (no
// trial file on the receiving side) runs to the very result of the trial file.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cograsp/planning/trial_session.h"
#include "cograsp/protocol/convert.h"
#include "cograsp/protocol/wire_check.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

using test::ConfigPath;

// A small two-agent trial (a few seconds in Release).
std::string TrialText(const std::string& metric, const std::string& observation) {
  return "trial:\n  id: convert\n  object: " + ConfigPath("objects/box.yaml") +
         "\n  metric: " + metric +
         "\n  method: DE\n  ps: 0.4\n  seed: 18446744073709551557\n  hypotheses: 10\n"
         "  preplanner: {kind: trajectory, rings: 2, samples_per_ring: 6, rolls: 2, jitter: true,"
         " density: 0.75, standoffs: [0, 0.03]}\n"
         "  placement: {yaw_deg: 7.5, offset_m: 0.004}\n"
         "  monte_carlo_samples: 8\n  prune: false\n"
         "  observation: " + observation + "\n"
         "  timeouts: {discovery: 15, preplan: 60, turn: 30}\n  agents:\n"
         "    - {id: a1, hand: " + ConfigPath("hands/barrett_bh8_280.yaml") + "}\n"
         "    - {id: a2, hand: " + ConfigPath("hands/barrett_bh8_280.yaml") + "}\n";
}

const char* kPose = "{model: pose, sigma_position: 0.004, sigma_rotation_deg: 3.0}";
const char* kContacts =
    "{model: contacts, sigma_position: 0.005, sigma_rotation_deg: 2.0, sigma_contact: 0.002}";

struct Announced {
  TrialSpec spec;
  std::vector<Hand> hands;
  msg::TrialSpec message;
};

Announced Announce(const std::string& text) {
  Announced a;
  a.spec = ParseTrial(text, "convert.yaml");
  for (int k = 0; k < static_cast<int>(a.spec.agents.size()); ++k) {
    a.hands.push_back(LoadTrialHand(a.spec, k));
  }
  a.message = ToTrialSpecMessage(a.spec, 7, LoadTrialObject(a.spec), a.hands);
  return a;
}

std::map<std::string, std::string> HandPaths(const TrialSpec& spec) {
  std::map<std::string, std::string> paths;
  for (const AgentSpec& a : spec.agents) paths[a.id] = a.hand_path;
  return paths;
}

void ExpectSameSpec(const TrialSpec& a, const TrialSpec& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.object_path, b.object_path);
  EXPECT_EQ(a.metric, b.metric);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.ps, b.ps);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.hypotheses, b.hypotheses);
  EXPECT_EQ(a.preplanner.kind, b.preplanner.kind);
  EXPECT_EQ(a.preplanner.rings, b.preplanner.rings);
  EXPECT_EQ(a.preplanner.samples_per_ring, b.preplanner.samples_per_ring);
  EXPECT_EQ(a.preplanner.rolls, b.preplanner.rolls);
  EXPECT_EQ(a.preplanner.density, b.preplanner.density);
  EXPECT_EQ(a.preplanner.standoffs, b.preplanner.standoffs);
  EXPECT_EQ(a.preplanner.jitter, b.preplanner.jitter);
  EXPECT_EQ(a.placement.yaw_deg, b.placement.yaw_deg);
  EXPECT_EQ(a.placement.offset_m, b.placement.offset_m);
  // The same draw on both sides: the same scene.
  EXPECT_EQ(PlacementOf(a).yaw, PlacementOf(b).yaw);
  EXPECT_EQ(PlacementOf(a).offset, PlacementOf(b).offset);
  EXPECT_EQ(a.observation.model, b.observation.model);
  EXPECT_EQ(a.observation.sigma_position, b.observation.sigma_position);
  EXPECT_EQ(a.observation.sigma_rotation_deg, b.observation.sigma_rotation_deg);
  EXPECT_EQ(a.observation.sigma_contact, b.observation.sigma_contact);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    EXPECT_EQ(a.agents[k].id, b.agents[k].id);
    EXPECT_EQ(a.agents[k].hand_path, b.agents[k].hand_path);
  }
  EXPECT_EQ(a.monte_carlo_samples, b.monte_carlo_samples);
  EXPECT_EQ(a.prune, b.prune);
  EXPECT_EQ(a.tasks_path, b.tasks_path);
  EXPECT_EQ(a.timeouts.discovery, b.timeouts.discovery);
  EXPECT_EQ(a.timeouts.preplan, b.timeouts.preplan);
  EXPECT_EQ(a.timeouts.turn, b.timeouts.turn);
}

TEST(ProtocolConvert, TrialSpecTypedFieldsRoundTrip) {
  for (const char* observation : {kPose, kContacts}) {
    for (const std::string metric : {"T3", "NTS"}) {
      const Announced a = Announce(TrialText(metric, observation));
      const TrialSpec rebuilt = FromTrialSpecMessage(a.message, HandPaths(a.spec));
      ExpectSameSpec(rebuilt, a.spec);
      EXPECT_EQ(rebuilt.source, "trial spec 'convert'");
      EXPECT_TRUE(rebuilt.preplanner.jitter);
      EXPECT_EQ(rebuilt.placement.yaw_deg, 7.5);
      EXPECT_NE(PlacementOf(rebuilt).yaw, 0.0);
      const msg::TrialSpec again =
          ToTrialSpecMessage(rebuilt, 7, LoadTrialObject(rebuilt), a.hands);
      EXPECT_EQ(again, a.message);
    }
  }
}

TEST(ProtocolConvert, TrialSpecMessageCarriesEveryOption) {
  const Announced a = Announce(TrialText("T3", kContacts));
  const msg::TrialSpec& m = a.message;
  EXPECT_EQ(m.trial_id(), "convert");
  EXPECT_EQ(m.attempt(), 7u);
  EXPECT_EQ(m.metric(), "T3");
  EXPECT_EQ(m.method(), "DE");
  EXPECT_EQ(m.p_success(), 0.4);
  EXPECT_EQ(m.seed(), 18446744073709551557ull);
  EXPECT_EQ(m.num_hypotheses(), 10u);
  EXPECT_EQ(m.preplanner().kind(), "trajectory");
  EXPECT_EQ(m.preplanner().rings(), 2u);
  EXPECT_EQ(m.preplanner().samples_per_ring(), 6u);
  EXPECT_EQ(m.preplanner().rolls(), 2u);
  EXPECT_EQ(m.monte_carlo_samples(), 8u);
  EXPECT_FALSE(m.prune());
  EXPECT_EQ(m.observation().kind(), "contacts");
  EXPECT_EQ(m.observation().sigma_rotation_deg(), 2.0);
  EXPECT_EQ(m.observation().sigma_contact_m(), 0.002);
  EXPECT_EQ(m.tasks_checksum(), FileChecksum(a.spec.tasks_path));
  EXPECT_EQ(m.object_checksum(), LoadTrialObject(a.spec).checksum());
  ASSERT_EQ(m.agents().size(), 2u);
  EXPECT_EQ(m.agents()[1].agent_id(), "a2");
  EXPECT_EQ(m.agents()[1].hand_checksum(), a.hands[1].checksum());
  EXPECT_EQ(m.timeouts().discovery_s(), 15.0);
  EXPECT_EQ(m.timeouts().preplan_s(), 60.0);
  EXPECT_EQ(m.timeouts().turn_s(), 30.0);
}

TEST(ProtocolConvert, AgentsWithoutALocalHandPathKeepAnEmptyOne) {
  const Announced a = Announce(TrialText("T3", kPose));
  const TrialSpec rebuilt = FromTrialSpecMessage(a.message, {{"a2", "local/jaw.yaml"}});
  EXPECT_EQ(rebuilt.agents[0].hand_path, "");
  EXPECT_EQ(rebuilt.agents[1].hand_path, "local/jaw.yaml");
}

// Each malformed field is refused with a TrialError naming it.
TEST(ProtocolConvert, MalformedTrialSpecsAreRefusedNamingTheField) {
  const msg::TrialSpec good = Announce(TrialText("T3", kPose)).message;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(msg::TrialSpec*)>>> cases = {
      {"trial_id", [](msg::TrialSpec* m) { m->trial_id("../x"); }},
      {"method", [](msg::TrialSpec* m) { m->method("GO"); }},
      {"p_success", [&](msg::TrialSpec* m) { m->p_success(nan); }},
      {"p_success", [](msg::TrialSpec* m) { m->p_success(1.5); }},
      {"num_hypotheses", [](msg::TrialSpec* m) { m->num_hypotheses(0); }},
      {"num_hypotheses", [](msg::TrialSpec* m) { m->num_hypotheses(4000000000u); }},
      {"preplanner.kind", [](msg::TrialSpec* m) { m->preplanner().kind("magic"); }},
      {"preplanner.rings", [](msg::TrialSpec* m) { m->preplanner().rings(0); }},
      {"observation.kind", [](msg::TrialSpec* m) { m->observation().kind("x-ray"); }},
      {"observation.sigma_position_m",
       [](msg::TrialSpec* m) { m->observation().sigma_position_m(-1.0); }},
      {"observation.sigma_rotation_deg",
       [&](msg::TrialSpec* m) { m->observation().sigma_rotation_deg(nan); }},
      {"agents[1].agent_id", [](msg::TrialSpec* m) { m->agents()[1].agent_id("a1"); }},
      {"agents[0].agent_id", [](msg::TrialSpec* m) { m->agents()[0].agent_id(""); }},
      {"agents", [](msg::TrialSpec* m) { m->agents().resize(1); }},
      {"monte_carlo_samples", [](msg::TrialSpec* m) { m->monte_carlo_samples(0); }},
      {"metric", [](msg::TrialSpec* m) { m->metric(""); }},
      {"tasks_checksum", [](msg::TrialSpec* m) { m->tasks_checksum("0000000000000000"); }},
      {"tasks_path", [](msg::TrialSpec* m) { m->tasks_path("/nonexistent/tasks.yaml"); }},
      {"timeouts.turn_s", [](msg::TrialSpec* m) { m->timeouts().turn_s(0.0); }},
      {"placement_yaw_deg", [](msg::TrialSpec* m) { m->placement_yaw_deg(181.0); }},
      {"placement_offset_m", [&](msg::TrialSpec* m) { m->placement_offset_m(nan); }},
      {"timeouts.discovery_s", [&](msg::TrialSpec* m) { m->timeouts().discovery_s(nan); }},
  };
  for (const auto& [field, spoil] : cases) {
    msg::TrialSpec bad = good;
    spoil(&bad);
    try {
      FromTrialSpecMessage(bad);
      ADD_FAILURE() << field << ": accepted";
    } catch (const TrialError& e) {
      EXPECT_NE(std::string(e.what()).find(": " + field + ": "), std::string::npos) << e.what();
    }
  }
}

TEST(ProtocolConvert, LocalConfigPathFindsShippedFilesByTheirConfigSuffix) {
  const std::string tasks = ConfigPath("tasks.yaml");
  EXPECT_EQ(LocalConfigPath(tasks), tasks);
  EXPECT_EQ(FileChecksum(LocalConfigPath("/elsewhere/project/config/tasks.yaml")),
            FileChecksum(tasks));
  EXPECT_EQ(LocalConfigPath("/elsewhere/nothing.yaml"), "/elsewhere/nothing.yaml");
}

TEST(ProtocolConvert, DecisionReportCarriesTheDecision) {
  PostPlanningDecision d;
  d.index = 4;
  d.score = 0.3125;
  d.evaluations = 9876543210L;
  d.exact = false;
  d.samples = 8;
  const msg::DecisionReport r = ToDecisionReport(d, 10, 48, 1.5, 0.25, {0.3, 0.1, 0.2});
  EXPECT_EQ(r.choice(), 4);
  EXPECT_EQ(r.score(), 0.3125);
  EXPECT_EQ(r.evaluations(), 9876543210LL);
  EXPECT_FALSE(r.exact());
  EXPECT_EQ(r.monte_carlo_samples(), 8u);
  EXPECT_EQ(r.hypotheses(), 10u);
  EXPECT_EQ(r.candidates(), 48u);
  EXPECT_EQ(r.preplan_s(), 1.5);
  EXPECT_EQ(r.decide_s(), 0.25);
  EXPECT_TRUE(r.has_observation_latency());
  EXPECT_EQ(r.observation_latency_s(), 0.2);
  const msg::DecisionReport first = ToDecisionReport(d, 10, 48, 1.5, 0.25, {});
  EXPECT_FALSE(first.has_observation_latency());
}

// The result-relevant keys of a record (timings and file paths aside).
nlohmann::json Answer(const TrialRecord& record) {
  const nlohmann::json j = ToJson(record);
  nlohmann::json a;
  for (const char* key : {"status", "method", "metric", "choices", "go", "go_quality",
                          "achieved_quality", "achieved_epsilon", "go_epsilon",
                          "percent_from_go"}) {
    a[key] = j.contains(key) ? j[key] : nlohmann::json(nullptr);
  }
  for (const nlohmann::json& agent : j["agents"]) {
    a["decisions"].push_back(agent.contains("decision") ? agent["decision"] : agent);
  }
  return a;
}

// A trial rebuilt from the typed fields alone runs to the trial file's result,
// and its messages convert back to equal messages.
TEST(ProtocolConvert, TypedFieldsAloneRunToTheTrialFilesResult) {
  for (const char* observation : {kPose, kContacts}) {
    const Announced a = Announce(TrialText("T3", observation));
    const TrialSpec rebuilt = FromTrialSpecMessage(a.message, HandPaths(a.spec));
    TrialSession from_file(a.spec, 2);
    TrialSession from_message(rebuilt, 2);
    const TrialRecord expected = from_file.Run();
    const TrialRecord got = from_message.Run();
    ASSERT_EQ(expected.status, "ok");
    nlohmann::json e = Answer(expected);
    nlohmann::json g = Answer(got);
    for (auto* j : {&e, &g}) {
      for (auto& d : (*j)["decisions"]) {
        for (const char* timing : {"preplan_seconds", "decide_seconds", "seconds"}) d.erase(timing);
      }
    }
    EXPECT_EQ(g, e) << observation;
    EXPECT_EQ(from_message.object().checksum(), a.message.object_checksum());
    // Every message of a real trial passes the wire checks (wire_check.h).
    EXPECT_EQ(wire::CheckSample(a.message), std::nullopt);

    // Hypotheses: typed -> HypothesisSet (true hand) -> typed.
    const std::vector<const HypothesisSet*> sets = from_message.hypothesis_sets();
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const msg::Hypotheses m =
          ToHypothesesMessage("convert", 7, rebuilt.agents[k].id, *sets[k], 1.25);
      const HypothesisSet back = FromHypothesesMessage(m, *from_message.hands()[k],
                                                       from_message.object(),
                                                       from_message.metric());
      EXPECT_EQ(ToHypothesesMessage("convert", 7, rebuilt.agents[k].id, back, 1.25), m);
      EXPECT_EQ(m.hypotheses().size(), sets[k]->items.size());
      EXPECT_EQ(wire::CheckSample(m), std::nullopt);
    }

    // Observation: ObservedGrasp -> typed -> ObservedGrasp -> typed.
    const Hypothesis& executed =
        sets[0]->items.at(static_cast<std::size_t>(from_message.choices()[0]));
    const ObservedGrasp seen = ObserveExecutedGrasp(rebuilt, from_message.object(), executed, 0, 1);
    const msg::Observation om = ToObservationMessage("convert", 7, rebuilt, seen);
    const ObservedGrasp seen_back = FromObservationMessage(om, rebuilt);
    EXPECT_EQ(seen_back.observed_agent, 0);
    EXPECT_EQ(seen_back.recipient_agent, 1);
    EXPECT_EQ(ToObservationMessage("convert", 7, rebuilt, seen_back), om);
    EXPECT_EQ(om.has_contacts(), std::string(observation) == kContacts);
    EXPECT_EQ(wire::CheckSample(om), std::nullopt);

    // ExecutedGrasp: the fields of the executed hypothesis.
    const msg::ExecutedGrasp em =
        ToExecutedGraspMessage("convert", 7, "a1", from_message.choices()[0], executed, 0.5);
    EXPECT_EQ(em.hypothesis_index(), static_cast<std::uint32_t>(from_message.choices()[0]));
    EXPECT_EQ(em.joints().size(), static_cast<std::size_t>(executed.state.joints.size()));
    EXPECT_EQ(em.contacts().size(), executed.contacts.size());
    EXPECT_EQ(wire::CheckSample(em), std::nullopt);

    // TrialResult: the record's typed fields.
    const msg::TrialResult rm = ToTrialResultMessage(got, 7, {{"a2", 0.001}});
    EXPECT_EQ(rm.status(), "ok");
    EXPECT_EQ(wire::CheckSample(rm), std::nullopt);
    EXPECT_EQ(rm.quality_ts(), got.verdict.achieved.rho);
    EXPECT_EQ(rm.go_quality_ts(), got.verdict.go.quality.rho);
    EXPECT_EQ(rm.quality_nts(), got.verdict.achieved_epsilon);
    EXPECT_EQ(rm.go_quality_nts(), got.verdict.go_epsilon);
    EXPECT_EQ(rm.percent_from_go(), got.verdict.percent_from_go);
    EXPECT_FALSE(rm.go_is_bound());
    ASSERT_EQ(rm.choices().size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(rm.choices()[k], static_cast<std::uint32_t>(from_message.choices()[k]));
      EXPECT_EQ(rm.go_choices()[k], static_cast<std::uint32_t>(got.verdict.go.tuple[k]));
    }
    EXPECT_EQ(rm.timings()[1].observation_latency_s(), 0.001);
    EXPECT_EQ(rm.timings()[0].observation_latency_s(), 0.0);
  }
}

}  // namespace
}  // namespace cograsp
