#include "ssosil_learning/ros_glue/policy_status.h"

namespace ssosil_learning {

ssosil_msgs::PolicyStatus toPolicyStatusMsg(const PolicySessionStatus& s) {
  ssosil_msgs::PolicyStatus m;
  m.loaded = s.loaded;
  m.checkpoint = s.checkpoint;
  m.env = s.env;
  m.conditioned = s.conditioned;
  m.conditionings = s.conditionings;
  m.demo_source = s.demo_source;
  m.demo_pending = s.demo_pending;
  m.demo_task_id = s.demo_task_id;
  m.demo_frames = s.demo_frames;
  m.embedding = s.embedding;
  m.mode = s.mode;
  m.episode_running = s.episode_running;
  m.episode = s.episode;
  m.step = s.step;
  m.actions = s.actions;
  m.observations_unanswered = s.observations_unanswered;
  m.sim_stuck = s.sim_stuck;
  m.frames = s.frames;
  m.frames_dropped = s.frames_dropped;
  m.frames_lost = s.frames_lost;
  m.zero_commands = s.zero_commands;
  m.latency_ms_p50 = s.latency_ms_p50;
  m.latency_ms_p99 = s.latency_ms_p99;
  m.last_error = s.last_error;
  return m;
}

}  // namespace ssosil_learning
