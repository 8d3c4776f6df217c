#include "ssosil_sim/point_mass_env.h"

#include <dlfcn.h>
#include <unistd.h>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "detail/camera_renderer.h"
#include "detail/mj_model.h"
#include "detail/seeded_random.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/success_hold.h"

#ifndef SSOSIL_SIM_MODEL_DIR
#error "SSOSIL_SIM_MODEL_DIR must be defined by the build (the models/ directory)"
#endif

namespace ssosil_sim {
namespace point_mass {

namespace {

// Saturated colours, far apart in RGB and from the grey floor/walls and the white agent, so
// they stay distinguishable at 64x64. Order matches point_mass::colourName().
constexpr float COLOUR_RGBA[NUM_COLOURS][4] = {
    {0.90f, 0.10f, 0.10f, 1.0f},  // red
    {0.10f, 0.80f, 0.15f, 1.0f},  // green
    {0.15f, 0.25f, 0.95f, 1.0f},  // blue
    {0.95f, 0.90f, 0.10f, 1.0f},  // yellow
    {0.90f, 0.10f, 0.90f, 1.0f},  // magenta
};

}  // namespace

std::array<float, 4> colourRgba(int colour) {
  if (colour < 0 || colour >= NUM_COLOURS) return {0.5f, 0.5f, 0.5f, 1.0f};
  const float* c = COLOUR_RGBA[colour];
  return {c[0], c[1], c[2], c[3]};
}

std::string shapeName(int shape) {
  static const char* const NAMES[NUM_SHAPES] = {"cube", "cylinder"};
  return (shape >= 0 && shape < NUM_SHAPES) ? NAMES[shape] : "unknown";
}

std::string colourName(int colour) {
  static const char* const NAMES[NUM_COLOURS] = {"red", "green", "blue", "yellow", "magenta"};
  return (colour >= 0 && colour < NUM_COLOURS) ? NAMES[colour] : "unknown";
}

std::string objectName(int object_id) {
  if (object_id < 0 || object_id >= NUM_OBJECTS) {
    throw UnknownTaskError("pointmass: unknown object " + std::to_string(object_id) +
                           ": expected 0.." + std::to_string(NUM_OBJECTS - 1));
  }
  return colourName(objectColour(object_id)) + " " + shapeName(objectShape(object_id));
}

}  // namespace point_mass

namespace {

using point_mass::NUM_COLOURS;
using point_mass::NUM_SHAPES;
using point_mass::NUM_TASKS;

constexpr int VISIBLE_GROUP = 0;
constexpr int HIDDEN_GROUP = 5;  // turned off in mjvOption::geomgroup

// Sampling ranges (m). Objects stay well inside the floor so the agent (radius 0.06) can
// centre on them; objects and the agent start apart so episodes are never trivially done.
constexpr double OBJECT_RANGE = 0.8;
constexpr double AGENT_RANGE = 0.85;
constexpr double MIN_OBJECT_GAP = 0.45;  // centre to centre
constexpr double MIN_AGENT_GAP = 0.35;   // agent start to either object centre
constexpr int MAX_SAMPLING_TRIES = 10000;

constexpr const char* GOAL_BODIES[2] = {"target", "distractor"};
constexpr const char* SHAPE_SUFFIX[NUM_SHAPES] = {"_cube", "_cylinder"};

double dist(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

int requireId(const mjModel* m, int type, const std::string& name, const std::string& path) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw RenderError("pointmass model '" + path + "' lacks '" + name + "'");
  }
  return id;
}

}  // namespace

struct PointMassEnv::Impl {
  EnvConfig config;
  std::string model_path;
  detail::ModelPtr model;
  detail::DataPtr data;

  // Model indices.
  int goal_body[2] = {-1, -1};  // target, distractor
  int goal_geom[2][NUM_SHAPES] = {{-1, -1}, {-1, -1}};
  int qpos_x = -1, qpos_y = -1, qvel_x = -1, qvel_y = -1;
  int camera = -1;

  std::unique_ptr<detail::CameraRenderer> renderer;
  Image frame;
  bool frame_dirty = false;  // black until the first reset()

  // Episode. Before the first reset() there is none: done, and step() rejects everything.
  int task_id = -1;
  std::uint32_t seed = 0;
  int step_count = 0;
  bool done = true;
  bool success = false;
  SuccessHold hold{1};
  int object_ids[2] = {0, 0};
  Vec2 object_pos[2];

  void load() {
    model = detail::loadModel(model_path, "pointmass");
    mjModel* m = model.get();
    if (m->nu != 2) {
      throw RenderError("pointmass model '" + model_path + "' must have 2 actuators");
    }
    for (int g = 0; g < 2; ++g) {
      goal_body[g] = requireId(m, mjOBJ_BODY, GOAL_BODIES[g], model_path);
      for (int s = 0; s < NUM_SHAPES; ++s) {
        goal_geom[g][s] =
            requireId(m, mjOBJ_GEOM, std::string(GOAL_BODIES[g]) + SHAPE_SUFFIX[s], model_path);
      }
    }
    const int joint_x = requireId(m, mjOBJ_JOINT, "agent_x", model_path);
    const int joint_y = requireId(m, mjOBJ_JOINT, "agent_y", model_path);
    qpos_x = m->jnt_qposadr[joint_x];
    qpos_y = m->jnt_qposadr[joint_y];
    qvel_x = m->jnt_dofadr[joint_x];
    qvel_y = m->jnt_dofadr[joint_y];
    camera = requireId(m, mjOBJ_CAMERA, "top", model_path);

    data.reset(mj_makeData(m));
    if (!data) throw RenderError("pointmass: mj_makeData failed");
  }

  void initRenderer() {
    detail::CameraOptions options;
    options.camera = camera;
    options.width = config.image_size;
    options.height = config.image_size;
    options.backend = config.render_backend;
    options.shadows = config.shadows;
    options.hidden_group = HIDDEN_GROUP;
    renderer.reset(new detail::CameraRenderer(model.get(), options));
    frame = renderer->blank();
  }

  // Samples the episode layout from the seed alone, then writes it into the model and data.
  void resetEpisode(int task, std::uint32_t episode_seed) {
    std::mt19937 rng(episode_seed);
    const int target_shape = point_mass::objectShape(task);
    const int target_colour = point_mass::objectColour(task);
    // Distractor: the other shape and one of the four other colours.
    int distractor_colour = detail::uniformInt(rng, NUM_COLOURS - 1);
    if (distractor_colour >= target_colour) ++distractor_colour;
    const int distractor_shape = 1 - target_shape;

    Vec2 pos[2];
    Vec2 agent;
    for (int tries = 0; tries < MAX_SAMPLING_TRIES; ++tries) {
      for (Vec2& p : pos) {
        p.x = detail::uniform(rng, -OBJECT_RANGE, OBJECT_RANGE);
        p.y = detail::uniform(rng, -OBJECT_RANGE, OBJECT_RANGE);
      }
      agent.x = detail::uniform(rng, -AGENT_RANGE, AGENT_RANGE);
      agent.y = detail::uniform(rng, -AGENT_RANGE, AGENT_RANGE);
      if (dist(pos[0], pos[1]) >= MIN_OBJECT_GAP && dist(agent, pos[0]) >= MIN_AGENT_GAP &&
          dist(agent, pos[1]) >= MIN_AGENT_GAP) {
        break;  // almost always within a few tries; the last sample is kept otherwise
      }
    }

    task_id = task;
    seed = episode_seed;
    object_ids[0] = task;
    object_ids[1] = point_mass::objectId(distractor_shape, distractor_colour);
    object_pos[0] = pos[0];
    object_pos[1] = pos[1];

    mjModel* m = model.get();
    const int shapes[2] = {target_shape, distractor_shape};
    const int colours[2] = {target_colour, distractor_colour};
    for (int g = 0; g < 2; ++g) {
      m->body_pos[3 * goal_body[g] + 0] = pos[g].x;
      m->body_pos[3 * goal_body[g] + 1] = pos[g].y;
      for (int s = 0; s < NUM_SHAPES; ++s) {
        const int geom = goal_geom[g][s];
        m->geom_group[geom] = s == shapes[g] ? VISIBLE_GROUP : HIDDEN_GROUP;
        std::memcpy(m->geom_rgba + 4 * geom, point_mass::COLOUR_RGBA[colours[g]],
                    4 * sizeof(float));
      }
    }

    mjData* d = data.get();
    mj_resetData(m, d);
    d->qpos[qpos_x] = agent.x;
    d->qpos[qpos_y] = agent.y;
    mj_forward(m, d);

    step_count = 0;
    done = false;
    success = false;
    hold.reset();
    frame_dirty = true;
  }

  Vec2 agentPosition() const { return Vec2{data->qpos[qpos_x], data->qpos[qpos_y]}; }

  void render() {
    frame_dirty = false;
    // mj_step leaves poses of the pre-step configuration; recompute them for the picture.
    mj_kinematics(model.get(), data.get());
    renderer->render(model.get(), data.get(), frame);
  }
};

namespace {

// <prefix>/share/ssosil_sim/models/point_mass.xml beside the installed library
// (<prefix>/lib/libssosil_sim.so) when there is one, else the source tree's models/ (devel
// space and tests).
std::string defaultModelPath() {
  Dl_info info;
  if (::dladdr(reinterpret_cast<void*>(&defaultModelPath), &info) != 0 && info.dli_fname) {
    std::string lib_dir = info.dli_fname;
    lib_dir = lib_dir.substr(0, lib_dir.find_last_of('/') + 1);
    const std::string installed = lib_dir + "../share/ssosil_sim/models/point_mass.xml";
    if (::access(installed.c_str(), R_OK) == 0) return installed;
  }
  return std::string(SSOSIL_SIM_MODEL_DIR) + "/point_mass.xml";
}

}  // namespace

PointMassEnv::PointMassEnv(const EnvConfig& config) : impl_(new Impl) {
  config.validate();
  impl_->config = config;
  impl_->hold = SuccessHold(config.success_hold_steps);
  impl_->model_path = config.model_path.empty() ? defaultModelPath() : config.model_path;
  impl_->load();
  impl_->initRenderer();
}

PointMassEnv::~PointMassEnv() = default;

std::string PointMassEnv::name() const { return "pointmass"; }
int PointMassEnv::numTasks() const { return NUM_TASKS; }

std::string PointMassEnv::taskName(int task_id) const {
  if (task_id < 0 || task_id >= NUM_TASKS) {
    throw UnknownTaskError("pointmass: unknown task " + std::to_string(task_id) + ": expected 0.." +
                           std::to_string(NUM_TASKS - 1));
  }
  return "go to the " + point_mass::objectName(task_id);
}

ActionType PointMassEnv::actionType() const { return ActionType::Continuous; }
int PointMassEnv::actionDim() const { return 2; }
int PointMassEnv::maxSteps() const { return impl_->config.max_steps; }
int PointMassEnv::successHoldSteps() const { return impl_->config.success_hold_steps; }
int PointMassEnv::imageWidth() const { return impl_->config.image_size; }
int PointMassEnv::imageHeight() const { return impl_->config.image_size; }

void PointMassEnv::reset(int task_id, std::uint32_t seed) {
  if (task_id < 0 || task_id >= NUM_TASKS) {
    throw UnknownTaskError("pointmass: unknown task " + std::to_string(task_id) + ": expected 0.." +
                           std::to_string(NUM_TASKS - 1));
  }
  impl_->resetEpisode(task_id, seed);
  impl_->render();
}

ActionCheck PointMassEnv::step(const Action& action) {
  Impl& s = *impl_;
  if (s.done || action.type != ActionType::Continuous || action.continuous.size() != 2) {
    return ActionCheck::Rejected;
  }
  double ctrl[2];
  bool clamped = false;
  for (int i = 0; i < 2; ++i) {
    const float a = action.continuous[i];
    if (!std::isfinite(a)) return ActionCheck::Rejected;
    ctrl[i] = std::min(1.0, std::max(-1.0, static_cast<double>(a)));
    clamped = clamped || ctrl[i] != static_cast<double>(a);
  }
  mjModel* m = s.model.get();
  mjData* d = s.data.get();
  d->ctrl[0] = ctrl[0];
  d->ctrl[1] = ctrl[1];
  for (int i = 0; i < s.config.frame_skip; ++i) mj_step(m, d);
  ++s.step_count;
  s.frame_dirty = true;
  s.success = s.hold.update(dist(s.agentPosition(), s.object_pos[0]) <= point_mass::OBJECT_RADIUS);
  if ((s.success && s.config.end_on_success) || s.step_count >= s.config.max_steps) s.done = true;
  return clamped ? ActionCheck::Clamped : ActionCheck::Applied;
}

const Image& PointMassEnv::image() {
  if (impl_->frame_dirty) impl_->render();
  return impl_->frame;
}

EnvState PointMassEnv::state() const {
  const Impl& s = *impl_;
  EnvState st;
  st.task_id = s.task_id;
  st.seed = s.seed;
  st.step = s.step_count;
  st.agent_position = s.agentPosition();
  st.agent_velocity = Vec2{s.data->qvel[s.qvel_x], s.data->qvel[s.qvel_y]};
  st.object_positions = {s.object_pos[0], s.object_pos[1]};
  st.object_ids = {s.object_ids[0], s.object_ids[1]};
  st.done = s.done;
  st.success = s.success;
  return st;
}

const std::string& PointMassEnv::renderBackend() const { return impl_->renderer->backend(); }

}  // namespace ssosil_sim
