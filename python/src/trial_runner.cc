#include "trial_runner.h"

#include <memory>
#include <stdexcept>

#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/trial.h"

namespace cograsp {

TrialRecord RunTrialFile(const std::string& path, int threads) {
  std::unique_ptr<TrialSession> trial;
  try {
    trial = std::make_unique<TrialSession>(LoadTrial(path), threads);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());  // cograsp-plan's exit code 2: bad input
  }
  return trial->Run();
}

}  // namespace cograsp
