#include "ssosil_sim/scene_env.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "detail/camera_renderer.h"
#include "detail/damped_least_squares.h"
#include "detail/scene_model.h"
#include "detail/seeded_random.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/success_hold.h"

namespace ssosil_sim {

namespace {

constexpr int HIDDEN_GROUP = 5;  // a shape not shown goes here; the renderer skips the group
constexpr int MAX_SAMPLING_TRIES = 10000;
// m^2: keeps a velocity-controlled effector's joint speeds bounded near singular poses.
constexpr double VELOCITY_DAMPING = 1e-4;

}  // namespace

struct SceneEnv::Impl {
  SceneSpec spec;
  EnvConfig config;
  detail::SceneModel scene;
  detail::DataPtr data;
  std::unique_ptr<detail::CameraRenderer> renderer;
  Image frame;
  bool frame_dirty = false;
  std::vector<mjtNum> jacobian;  // 3 x nv, the effector's translational Jacobian

  // Episode. Before the first reset() there is none: done, and step() rejects everything.
  int task_id = -1;
  std::uint32_t seed = 0;
  int step_count = 0;
  bool done = true;
  bool success = false;
  SuccessHold hold;
  int goals_reached = 0;
  std::vector<int> object_kinds;  // per object body
  std::vector<Vec2> object_xy;    // per object body
  std::vector<int> goal_object;   // per goal of the task: its object body index, or -1
  Vec2 effector_velocity;

  Impl(const SceneSpec& s, const EnvConfig& c)
      : spec(s), config(c), scene(s), hold(s.success_hold_steps) {
    data.reset(mj_makeData(scene.model.get()));
    if (!data) throw RenderError(spec.path + ": mj_makeData failed");
    jacobian.assign(3 * scene.model->nv, 0.0);
    checkDistractorsExist();
    detail::CameraOptions options;
    options.camera = scene.camera;
    options.width = spec.image_width;
    options.height = spec.image_height;
    options.backend = config.render_backend;
    options.shadows = config.shadows;
    options.hidden_group = HIDDEN_GROUP;
    renderer.reset(new detail::CameraRenderer(scene.model.get(), options));
    frame = renderer->blank();
  }

  // Kinds an object other than the goals' may show, given the first goal kind.
  std::vector<int> distractorKinds(int first_goal_kind, const std::vector<int>& used) const {
    std::vector<int> out;
    for (int k = 0; k < spec.numKinds(); ++k) {
      if (std::find(used.begin(), used.end(), k) != used.end()) continue;
      if (first_goal_kind >= 0) {
        if (spec.objects.distractors_differ_in_colour &&
            spec.kindColour(k) == spec.kindColour(first_goal_kind))
          continue;
        if (spec.objects.distractors_differ_in_shape &&
            spec.kindShape(k) == spec.kindShape(first_goal_kind))
          continue;
      }
      out.push_back(k);
    }
    return out;
  }

  void checkDistractorsExist() const {
    for (std::size_t t = 0; t < spec.tasks.size(); ++t) {
      std::vector<int> used;
      for (const SceneGoal& g : spec.tasks[t].goals)
        if (g.type == SceneGoal::Type::Object) used.push_back(g.kind);
      const int first = used.empty() ? -1 : used.front();
      const std::size_t free_slots = spec.objects.bodies.size() - used.size();
      if (distractorKinds(first, used).size() < free_slots)
        throw ConfigError(spec.path + ": tasks[" + std::to_string(t) + "] (" + spec.tasks[t].name +
                          "): too few object kinds left for the other " +
                          std::to_string(free_slots) + " objects");
    }
  }

  // Over the success axes; hypot, as the built-in pointmass measures its 2-D distance.
  double distance(const Vec3& a, const Vec3& b) const {
    const auto& axes = spec.success_axes;
    return std::hypot(std::hypot(axes[0] ? a.x - b.x : 0.0, axes[1] ? a.y - b.y : 0.0),
                      axes[2] ? a.z - b.z : 0.0);
  }

  Vec3 objectPosition(int body) const {
    const mjtNum* p = data->xpos + 3 * scene.object_bodies[body];
    return Vec3{p[0], p[1], p[2]};
  }

  Vec3 goalPosition(int goal) const {
    if (goal_object[goal] >= 0) return objectPosition(goal_object[goal]);
    const int id = scene.goal_ids[task_id][goal];
    const mjtNum* p = spec.tasks[task_id].goals[goal].type == SceneGoal::Type::Site
                          ? data->site_xpos + 3 * id
                          : data->xpos + 3 * id;
    return Vec3{p[0], p[1], p[2]};
  }

  int currentGoal() const {
    return std::min<int>(goals_reached, static_cast<int>(spec.tasks[task_id].goals.size()) - 1);
  }

  // Kinds first, then positions and joints with rejection, all from the seed alone.
  void resetEpisode(int task, std::uint32_t episode_seed) {
    std::mt19937 rng(episode_seed);
    mjModel* m = scene.model.get();
    mjData* d = data.get();
    const SceneObjects& o = spec.objects;
    const std::size_t num_objects = o.bodies.size();

    std::vector<int> kinds;
    goal_object.clear();
    for (const SceneGoal& g : spec.tasks[task].goals) {
      if (g.type == SceneGoal::Type::Object) {
        goal_object.push_back(static_cast<int>(kinds.size()));
        kinds.push_back(g.kind);
      } else {
        goal_object.push_back(-1);
      }
    }
    const int first_goal_kind = kinds.empty() ? -1 : kinds.front();
    while (kinds.size() < num_objects) {
      const std::vector<int> free = distractorKinds(first_goal_kind, kinds);
      kinds.push_back(free[detail::uniformInt(rng, static_cast<int>(free.size()))]);
    }

    mj_resetData(m, d);
    std::vector<Vec2> xy(num_objects);
    for (int tries = 0; tries < MAX_SAMPLING_TRIES; ++tries) {
      for (Vec2& p : xy) {
        if (o.polar) {
          // Uniform over the annulus' area, not its radius.
          const double r2 =
              detail::uniform(rng, o.radius.lo * o.radius.lo, o.radius.hi * o.radius.hi);
          const double a = detail::uniform(rng, o.angle.lo, o.angle.hi);
          p.x = std::sqrt(r2) * std::cos(a);
          p.y = std::sqrt(r2) * std::sin(a);
        } else {
          p.x = detail::uniform(rng, o.x.lo, o.x.hi);
          p.y = detail::uniform(rng, o.y.lo, o.y.hi);
        }
      }
      for (std::size_t j = 0; j < scene.reset_qpos.size(); ++j)
        d->qpos[scene.reset_qpos[j]] =
            detail::uniform(rng, spec.reset_ranges[j].lo, spec.reset_ranges[j].hi);
      placeObjects(xy, kinds);
      mj_kinematics(m, d);
      if (layoutOk(xy)) break;  // else resample; the last sample is kept after the tries
    }
    mj_forward(m, d);

    task_id = task;
    seed = episode_seed;
    object_kinds = kinds;
    object_xy = xy;
    step_count = 0;
    goals_reached = 0;
    done = false;
    success = false;
    hold.reset();
    effector_velocity = Vec2{};
    frame_dirty = true;
  }

  void placeObjects(const std::vector<Vec2>& xy, const std::vector<int>& kinds) {
    mjModel* m = scene.model.get();
    const SceneObjects& o = spec.objects;
    for (std::size_t b = 0; b < xy.size(); ++b) {
      const int body = scene.object_bodies[b];
      m->body_pos[3 * body + 0] = xy[b].x;
      m->body_pos[3 * body + 1] = xy[b].y;
      const int shape = spec.kindShape(kinds[b]);
      const int colour = spec.kindColour(kinds[b]);
      std::size_t flat = 0;
      for (std::size_t s = 0; s < scene.object_geoms[b].size(); ++s) {
        for (int geom : scene.object_geoms[b][s]) {
          const bool shown = shape < 0 || static_cast<int>(s) == shape;
          m->geom_group[geom] = shown ? scene.shape_group[b][flat] : HIDDEN_GROUP;
          if (colour >= 0)
            std::memcpy(m->geom_rgba + 4 * geom, o.colours[colour].data(), 4 * sizeof(float));
          ++flat;
        }
      }
    }
  }

  bool layoutOk(const std::vector<Vec2>& xy) const {
    for (std::size_t i = 0; i < xy.size(); ++i)
      for (std::size_t j = i + 1; j < xy.size(); ++j)
        if (std::hypot(xy[i].x - xy[j].x, xy[i].y - xy[j].y) < spec.objects.gap) return false;
    const Vec3 effector = scene.effectorPosition(data.get());
    for (std::size_t i = 0; i < xy.size(); ++i)
      if (distance(effector, objectPosition(static_cast<int>(i))) < spec.effector_gap) return false;
    return true;
  }

  // One physics step of a velocity-controlled effector: joint velocities J^T (J J^T +
  // damping I)^-1 v for the commanded site velocity v, integrated. Kinematic: no forces act
  // on the joints. A hinge or slide joint the step would carry past its range moves to its
  // bound and the others are solved again for what is left of v: clamping the solution
  // instead would keep the other joints' share of a motion that no longer happens (at full
  // reach, "right" then moved the fingertip left).
  void moveEffector(const std::vector<double>& command) {
    const mjModel* m = scene.model.get();
    mjData* d = data.get();
    const int nv = m->nv;
    const double dt = m->opt.timestep;
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSite(m, d, jacobian.data(), nullptr, scene.effector);
    std::vector<mjtNum> free_columns = jacobian;
    std::vector<double> locked_qvel(nv, 0.0);
    std::vector<char> locked(nv, 0);
    std::vector<double> qvel(nv, 0.0);
    for (int pass = 0; pass <= nv; ++pass) {
      mjtNum v[3];
      for (std::size_t r = 0; r < command.size(); ++r) {
        const int row = spec.effector_velocity_axes[r];
        v[r] = command[r] * spec.effector_velocity_max;
        for (int c = 0; c < nv; ++c) v[r] -= jacobian[row * nv + c] * locked_qvel[c];
      }
      qvel = detail::dampedLeastSquares(free_columns, nv, spec.effector_velocity_axes,
                                        VELOCITY_DAMPING, v);
      bool locked_one = false;
      for (int j = 0; j < m->njnt; ++j) {
        if (!m->jnt_limited[j] || (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE))
          continue;
        const int dof = m->jnt_dofadr[j];
        if (locked[dof]) continue;
        const double q = d->qpos[m->jnt_qposadr[j]];
        const double next = q + qvel[dof] * dt;
        const double bound = std::clamp(next, m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
        if (bound == next) continue;
        locked_qvel[dof] = (bound - q) / dt;
        locked[dof] = 1;
        for (int r = 0; r < 3; ++r) free_columns[r * nv + dof] = 0.0;
        locked_one = true;
      }
      if (!locked_one) break;
    }
    for (int c = 0; c < nv; ++c) d->qvel[c] = qvel[c] + locked_qvel[c];
    mj_integratePos(m, d->qpos, d->qvel, dt);
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_limited[j] && (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)) {
        const int a = m->jnt_qposadr[j];
        d->qpos[a] = std::clamp(d->qpos[a], m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      }
    d->time += dt;
  }

  // After the physics steps: current kinematics (the image is rendered from them), the
  // effector's velocity and the goals.
  void updateAfterStep() {
    const mjModel* m = scene.model.get();
    mjData* d = data.get();
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSite(m, d, jacobian.data(), nullptr, scene.effector);
    double v[2] = {0.0, 0.0};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < m->nv; ++c) v[r] += jacobian[r * m->nv + c] * d->qvel[c];
    effector_velocity = Vec2{v[0], v[1]};

    const Vec3 effector = scene.effectorPosition(d);
    const int last = static_cast<int>(spec.tasks[task_id].goals.size()) - 1;
    // Earlier goals of a sequence count on arrival; the last one needs the hold.
    while (goals_reached < last &&
           distance(effector, goalPosition(goals_reached)) <= spec.success_radius)
      ++goals_reached;
    if (goals_reached == last) {
      success = hold.update(distance(effector, goalPosition(last)) <= spec.success_radius);
      if (success) goals_reached = last + 1;
    }
  }
};

SceneEnv::SceneEnv(const SceneSpec& spec, const EnvConfig& config)
    : impl_(new Impl(spec, config)) {}

SceneEnv::~SceneEnv() = default;

std::string SceneEnv::name() const { return impl_->spec.name; }
int SceneEnv::numTasks() const { return static_cast<int>(impl_->spec.tasks.size()); }

std::string SceneEnv::taskName(int task_id) const {
  if (task_id < 0 || task_id >= numTasks())
    throw UnknownTaskError(impl_->spec.name + ": unknown task " + std::to_string(task_id) +
                           ": expected 0.." + std::to_string(numTasks() - 1));
  return impl_->spec.tasks[task_id].name;
}

int SceneEnv::taskId(const std::string& task_name) const {
  std::string names;
  for (int t = 0; t < numTasks(); ++t) {
    if (impl_->spec.tasks[t].name == task_name) return t;
    names += (t ? ", " : "") + impl_->spec.tasks[t].name;
  }
  throw UnknownTaskError(impl_->spec.name + ": unknown task '" + task_name + "' (tasks: " + names +
                         ")");
}

ActionType SceneEnv::actionType() const {
  return impl_->spec.discrete() ? ActionType::Discrete : ActionType::Continuous;
}
int SceneEnv::actionDim() const {
  const SceneSpec& s = impl_->spec;
  return s.discrete() ? static_cast<int>(s.moves.size()) : s.commandDim();
}
int SceneEnv::maxSteps() const { return impl_->spec.step_limit; }
int SceneEnv::successHoldSteps() const { return impl_->spec.success_hold_steps; }
double SceneEnv::successRadius() const { return impl_->spec.success_radius; }
int SceneEnv::imageWidth() const { return impl_->spec.image_width; }
int SceneEnv::imageHeight() const { return impl_->spec.image_height; }
double SceneEnv::stepSeconds() const {
  return impl_->scene.model->opt.timestep * impl_->spec.frame_skip;
}
double SceneEnv::cameraFovyDeg() const { return impl_->scene.model->cam_fovy[impl_->scene.camera]; }
const SceneSpec& SceneEnv::spec() const { return impl_->spec; }

void SceneEnv::reset(int task_id, std::uint32_t seed) {
  taskName(task_id);  // throws for an unknown id before anything changes
  impl_->resetEpisode(task_id, seed);
}

ActionCheck SceneEnv::step(const Action& action) {
  Impl& s = *impl_;
  if (s.done || action.type != actionType()) return ActionCheck::Rejected;
  const std::size_t dims = static_cast<std::size_t>(s.spec.commandDim());
  std::vector<double> command(dims);
  bool clamped = false;
  if (s.spec.discrete()) {
    if (action.discrete < 0 || action.discrete >= static_cast<int>(s.spec.moves.size()))
      return ActionCheck::Rejected;
    command = s.spec.moves[action.discrete];
  } else {
    if (action.continuous.size() != dims) return ActionCheck::Rejected;
    for (float a : action.continuous)
      if (!std::isfinite(a)) return ActionCheck::Rejected;
    for (std::size_t i = 0; i < dims; ++i) {
      const double a = static_cast<double>(action.continuous[i]);
      command[i] = std::min(1.0, std::max(-1.0, a));
      clamped = clamped || command[i] != a;
    }
  }
  const mjModel* m = s.scene.model.get();
  mjData* d = s.data.get();
  if (s.spec.effectorVelocity()) {
    for (int i = 0; i < s.spec.frame_skip; ++i) s.moveEffector(command);
  } else {
    for (std::size_t i = 0; i < dims; ++i)
      d->ctrl[s.scene.actuators[i]] = s.scene.ctrl(static_cast<int>(i), command[i]);
    for (int i = 0; i < s.spec.frame_skip; ++i) mj_step(m, d);
  }
  ++s.step_count;
  s.frame_dirty = true;
  s.updateAfterStep();
  if ((s.success && s.config.end_on_success) || s.step_count >= s.spec.step_limit) s.done = true;
  return clamped ? ActionCheck::Clamped : ActionCheck::Applied;
}

const Image& SceneEnv::image() {
  Impl& s = *impl_;
  if (s.frame_dirty) {
    s.frame_dirty = false;
    s.renderer->render(s.scene.model.get(), s.data.get(), s.frame);
  }
  return s.frame;
}

EnvState SceneEnv::state() const {
  const Impl& s = *impl_;
  EnvState st;
  st.task_id = s.task_id;
  st.seed = s.seed;
  st.step = s.step_count;
  st.done = s.done;
  st.success = s.success;
  if (s.task_id < 0) return st;
  const Vec3 effector = s.scene.effectorPosition(s.data.get());
  st.agent_position = Vec2{effector.x, effector.y};
  st.agent_velocity = s.effector_velocity;
  st.object_positions = s.object_xy;
  st.object_ids = s.object_kinds;
  st.goal_position = s.goalPosition(s.currentGoal());
  st.goals_reached = s.goals_reached;
  const mjModel* m = s.scene.model.get();
  st.joint_positions.assign(s.data->qpos, s.data->qpos + m->nq);
  st.joint_velocities.assign(s.data->qvel, s.data->qvel + m->nv);
  return st;
}

}  // namespace ssosil_sim
