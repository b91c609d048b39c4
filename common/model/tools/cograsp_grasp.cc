/// @file cograsp-grasp: places a hand at a palm pose on an object, closes it
/// (optionally after approaching along the palm axis), and prints the grasp and its
/// quality as one JSON object on stdout. Messages go to stderr through spdlog's
/// default logger (common/logging); bad arguments or files: one error line and exit code 2.
///
/// cograsp-grasp --object OBJECT --hand HAND --pose "x y z qw qx qy qz" [--approach]
///               [--preshape NAME] [--task T3] [--tasks FILE] [--export scene.glb]
///               [--log-level debug|info|warn|error|fatal|trace|off]

#include <iostream>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cograsp/logging/cli.h"
#include "cograsp/model/grasp.h"
#include "cograsp/model/pose.h"
#include "cograsp/model/scene_export.h"
#include "cograsp/quality/task.h"
#include "grasp_report.h"

namespace {

int Fail(const std::string& message) {
  spdlog::error("{}", message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Close a hand on an object at a palm pose and print the grasp as JSON.",
               "cograsp-grasp"};
  std::string object_path, hand_path, pose_text, task_name, tasks_path, export_path, preshape;
  std::string log_level;
  bool approach = false;
  cograsp::ConfigureLogging("cograsp-grasp");
  app.add_option("--object", object_path, "object YAML or bare mesh file")->required();
  app.add_option("--hand", hand_path, "hand YAML")->required();
  app.add_option("--pose", pose_text, "palm pose in the object frame: \"x y z qw qx qy qz\"")
      ->required();
  app.add_flag("--approach", approach, "move along the approach axis to contact first");
  app.add_option("--preshape", preshape, "starting preshape of the hand (default: open)");
  app.add_option("--task", task_name, "report only this task (default: every task)");
  app.add_option("--tasks", tasks_path,
                 "task library (default: $COGRASP_TASKS or config/tasks.yaml)");
  app.add_option("--export", export_path, "also write the scene as glTF binary (.glb)");
  cograsp::AddLogLevelOption(app, &log_level);
  try {
    app.parse(argc, argv);
    cograsp::SetLogLevel(log_level);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(e.what());
  } catch (const std::invalid_argument& e) {
    return Fail(e.what());
  }
  Eigen::Isometry3d X_OP;
  try {
    X_OP = cograsp::ParsePoseString(pose_text);
  } catch (const std::invalid_argument& e) {
    return Fail(std::string("--pose: ") + e.what());
  }
  try {
    const cograsp::Object object = cograsp::LoadObject(object_path);
    const cograsp::Hand hand = cograsp::LoadHand(hand_path);
    if (!preshape.empty()) hand.PreshapeDofs(preshape);  // throws for an unknown preshape
    const cograsp::TaskLibrary library = cograsp::LoadTaskLibrary(
        tasks_path.empty() ? cograsp::DefaultTaskLibraryPath() : tasks_path);
    std::vector<cograsp::Task> tasks;
    if (task_name.empty()) {
      tasks = library;
    } else {
      tasks.push_back(cograsp::FindTask(library, task_name));
    }
    cograsp::GraspOptions options;
    options.preshape = preshape;
    const cograsp::GraspResult grasp = approach
                                           ? cograsp::ApproachAndGrasp(hand, object, X_OP, options)
                                           : cograsp::AutoGrasp(hand, object, X_OP, options);
    spdlog::debug("{}: {} contacts", cograsp::ToString(grasp.status), grasp.contacts.size());
    if (!export_path.empty()) {
      cograsp::ExportSceneGlb(export_path, object,
                              {cograsp::SceneHand{&hand, grasp.state, {0.2, 0.4, 0.9, 1.0}, ""}});
    }
    std::cout << cograsp::GraspJson(grasp, hand, object, tasks).dump(2) << "\n";
  } catch (const std::out_of_range& e) {
    return Fail(e.what());
  } catch (const std::exception& e) {
    return Fail(e.what());
  }
  return 0;
}
