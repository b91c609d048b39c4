// The replay scene JSON (cograsp_replay): counts, frames, observations as
// ghosts, and the input checks; the HTML shell when the build has the bundle.
#include <gtest/gtest.h>

#include "cograsp/replay/replay.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

struct Scene {
  Object object = LoadObject(test::ConfigPath("objects/box.yaml"));
  Hand hand = LoadHand(test::ConfigPath("hands/parallel_jaw.yaml"));
  HypothesisSet set;

  // Two hypotheses of the gripper: palm 0.2 m and 0.3 m above the object's origin.
  Scene() {
    set.hand = &hand;
    for (double z : {0.2, 0.3}) {
      Hypothesis h;
      h.state = hand.MakeState(Eigen::Isometry3d(Eigen::Translation3d(0, 0, z)));
      h.pose = ToPoseVector(h.state.X_OP);
      h.single.status = JointStatus::kOk;
      h.single.rho = z;
      Contact c;
      c.position = Eigen::Vector3d(0, 0, z - 0.1);
      h.contacts = {c};
      h.contact_links = {"left"};
      set.items.push_back(h);
    }
  }

  ReplayInput Input() const {
    ReplayInput input;
    input.object = &object;
    for (const char* id : {"a1", "a2"}) {
      ReplayAgent agent;
      agent.id = id;
      agent.hand = &hand;
      agent.hypotheses = &set;
      agent.choice = 1;
      input.agents.push_back(agent);
    }
    PoseVector seen = set.items[1].pose;
    seen[0] += 0.004;  // the noisy x of a1's palm, as a2 saw it
    input.agents[1].observations.push_back({0, seen});
    input.go = {0, 1};
    input.record = {{"trial", "t</script>"}, {"status", "ok"}};
    return input;
  }
};

TEST(ReplayJson, HoldsEveryAgentHypothesisAndLinkPose) {
  const Scene s;
  const nlohmann::json j = BuildReplayJson(s.Input());
  EXPECT_EQ(j["format"], "cograsp-replay/1");
  ASSERT_EQ(j["agents"].size(), 2u);
  ASSERT_EQ(j["hands"].size(), 1u);  // one entry per hand name
  const std::size_t links = j["hands"][0]["links"].size();
  EXPECT_GT(links, 0u);
  for (const auto& a : j["agents"]) {
    EXPECT_EQ(a["hand"], 0);
    EXPECT_EQ(a["choice"], 1);
    ASSERT_EQ(a["hypotheses"].size(), 2u);
    EXPECT_EQ(a["hypotheses"][1]["X_OL"].size(), links);
  }
  const auto& h = j["agents"][0]["hypotheses"][1];
  EXPECT_DOUBLE_EQ(h["X_OP"][2].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(h["X_OP"][3].get<double>(), 1.0);  // qw of the identity
  EXPECT_DOUBLE_EQ(h["rho"].get<double>(), 0.3);
  EXPECT_EQ(h["status"], "ok");
  EXPECT_EQ(h["contacts"][0]["link"], "left");
  EXPECT_EQ(j["go"]["tuple"], nlohmann::json({0, 1}));
  EXPECT_TRUE(j["matrix"].is_null());
}

TEST(ReplayJson, ObservationIsTheObservedHandAtTheNoisyPose) {
  const Scene s;
  const nlohmann::json j = BuildReplayJson(s.Input());
  EXPECT_TRUE(j["agents"][0]["observations"].empty());
  const auto& o = j["agents"][1]["observations"];
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0]["of"], 0);
  EXPECT_NEAR(o[0]["X_OP"][0].get<double>(), 0.004, 1e-9);
  // Every link moves with the palm: the ghost is the true grasp shifted by 4 mm in x.
  const auto& truth = j["agents"][0]["hypotheses"][1]["X_OL"];
  ASSERT_EQ(o[0]["X_OL"].size(), truth.size());
  for (std::size_t l = 0; l < truth.size(); ++l) {
    EXPECT_NEAR(o[0]["X_OL"][l][0].get<double>() - truth[l][0].get<double>(), 0.004, 2e-5);
  }
}

TEST(ReplayJson, RejectsBadInput) {
  const Scene s;
  ReplayInput no_object = s.Input();
  no_object.object = nullptr;
  EXPECT_THROW(BuildReplayJson(no_object), std::invalid_argument);
  ReplayInput bad_choice = s.Input();
  bad_choice.agents[0].choice = 2;
  EXPECT_THROW(BuildReplayJson(bad_choice), std::invalid_argument);
  ReplayInput short_go = s.Input();
  short_go.go = {0};
  EXPECT_THROW(BuildReplayJson(short_go), std::invalid_argument);
  // An aborted trial: the second agent never executed.
  ReplayInput aborted = s.Input();
  aborted.agents[1].choice = -1;
  aborted.go.clear();
  const nlohmann::json j = BuildReplayJson(aborted);
  EXPECT_EQ(j["agents"][1]["choice"], -1);
  EXPECT_TRUE(j["go"].is_null());
}

TEST(ReplayHtml, InlinesTheSceneWithoutEndingTheScriptEarly) {
  const Scene s;
  const nlohmann::json scene = BuildReplayJson(s.Input());
  if (!ReplayViewerAvailable()) {
    EXPECT_THROW(ReplayHtml(scene), std::runtime_error);
    GTEST_SKIP() << "built without the viewer bundle";
  }
  const std::string html = ReplayHtml(scene);
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"cograsp-scene\">"), std::string::npos);
  EXPECT_EQ(html.find("t</script>"), std::string::npos);
  EXPECT_NE(html.find("t<\\/script>"), std::string::npos);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // nothing may be fetched
}

}  // namespace
}  // namespace cograsp
