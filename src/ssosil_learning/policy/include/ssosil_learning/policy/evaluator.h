#pragma once
// The closed-loop evaluation without ROS: for each seed, the trials of its plan, each
// conditioning the policy on its demo(s) (or the random baseline), starting a fresh episode
// and acting on every observation until the episode ends; then the report files.
// evaluator_node drives the sim for it through an EvalPort.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/policy/policy_runner.h"

namespace ssosil_learning {

// One observation of a trial's episode, as the sim reported it.
struct TrialObservation {
  std::string env;
  std::uint32_t step = 0;
  bool done = false;
  bool success = false;
  SuccessRule rule;  // the rule the sim's status reports
  // The rgb8 frame of this observation (width * height * 3 bytes); null once the episode is
  // done and no frame came with its status.
  const std::uint8_t* rgb = nullptr;
  int width = 0;
  int height = 0;
  // From the sim's privileged state, for the distance columns only (never a policy input).
  std::optional<PointmassPositions> positions;
};

// The sim, as the evaluation drives it.
class EvalPort {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~EvalPort() = default;
  struct ActionSpace {
    bool discrete = false;
    int dim = 2;  // continuous: values per action; discrete: moves
  };
  // Waits for the sim; throws if it does not come. Its action space (the random baseline's).
  virtual ActionSpace connect() = 0;
  // Starts the trial's episode; false with *error when the sim refused or did not answer.
  virtual bool reset(const EvalTrial& trial, std::string* error) = 0;
  // The episode's observation of `step`, or its last once it is done, waiting until
  // `deadline`; false on timeout or shutdown. The frame stays valid until the next call.
  virtual bool observe(std::uint32_t step, Clock::time_point deadline, TrialObservation* out) = 0;
  // Answers the last observation.
  virtual void act(const PolicyAction& action) = 0;
  virtual bool interrupted() const = 0;
  virtual void info(const std::string& text) = 0;
  virtual void warn(const std::string& text) = 0;
};

// Runs the evaluation `config` describes and writes its report files; returns the report
// (trials that did not run to their end have an error). Throws on set-up errors (labels,
// dataset, checkpoint, sim) and LearningError("interrupted") at shutdown.
EvalReport runEvaluation(const EvalConfig& config, EvalPort& port);

}  // namespace ssosil_learning
