#include "ros_glue/state_markers.h"

#include <array>
#include <cstdio>

#include "ssosil_sim/pin_pad_env.h"
#include "ssosil_sim/pin_pad_layout.h"
#include "ssosil_sim/point_mass_env.h"

namespace ssosil_sim {
namespace {

// Sizes the renderer uses (models/point_mass.xml): agent sphere radius, object thickness.
constexpr double AGENT_RADIUS = 0.06;
constexpr double OBJECT_THICKNESS = 0.02;

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

std_msgs::ColorRGBA fromRgb8(const PinPadEnv::Rgb& rgb, float a) {
  return rgba(rgb[0] / 255.f, rgb[1] / 255.f, rgb[2] / 255.f, a);
}

visualization_msgs::Marker makeMarker(const ssosil_msgs::SimState& state, const char* ns, int id,
                                      int type) {
  visualization_msgs::Marker m;
  m.header = state.header;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

void setScale(visualization_msgs::Marker& m, double x, double y, double z) {
  m.scale.x = x;
  m.scale.y = y;
  m.scale.z = z;
}

void setPosition(visualization_msgs::Marker& m, double x, double y, double z) {
  m.pose.position.x = x;
  m.pose.position.y = y;
  m.pose.position.z = z;
}

geometry_msgs::Point point(double x, double y, double z = 0.0) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

void addPointMass(const ssosil_msgs::SimState& state, double success_radius,
                  visualization_msgs::MarkerArray& out) {
  using visualization_msgs::Marker;
  const double h = point_mass::ARENA_HALF_SIZE;
  Marker arena = makeMarker(state, MARKERS_NS_ARENA, 0, Marker::LINE_STRIP);
  arena.scale.x = 0.02;  // line width
  arena.color = rgba(0.6f, 0.6f, 0.6f);
  arena.points = {point(-h, -h), point(h, -h), point(h, h), point(-h, h), point(-h, -h)};
  out.markers.push_back(arena);

  for (std::size_t i = 0; i < state.object_positions.size() && i < 2; ++i) {
    const int id = i < state.object_ids.size() ? state.object_ids[i] : -1;
    const bool cube = id < 0 || point_mass::objectShape(id) == 0;
    Marker object = makeMarker(state, MARKERS_NS_OBJECTS, static_cast<int>(i),
                               cube ? Marker::CUBE : Marker::CYLINDER);
    const double size = 2.0 * point_mass::OBJECT_RADIUS;
    setScale(object, size, size, OBJECT_THICKNESS);
    const auto& p = state.object_positions[i];
    setPosition(object, p.x, p.y, 0.5 * OBJECT_THICKNESS);
    const auto c = id < 0 ? std::array<float, 4>{0.5f, 0.5f, 0.5f, 1.f}
                          : point_mass::colourRgba(point_mass::objectColour(id));
    object.color = rgba(c[0], c[1], c[2], c[3]);
    out.markers.push_back(object);
  }

  if (!state.object_positions.empty() && success_radius > 0.0) {
    // Just above the target, translucent: the target stays visible through it.
    Marker disc = makeMarker(state, MARKERS_NS_SUCCESS_RADIUS, 0, Marker::CYLINDER);
    setScale(disc, 2.0 * success_radius, 2.0 * success_radius, 0.002);
    const auto& p = state.object_positions[0];
    setPosition(disc, p.x, p.y, OBJECT_THICKNESS + 0.002);
    disc.color = rgba(1.f, 1.f, 1.f, 0.35f);
    out.markers.push_back(disc);
  }

  Marker agent = makeMarker(state, MARKERS_NS_AGENT, 0, Marker::SPHERE);
  setScale(agent, 2 * AGENT_RADIUS, 2 * AGENT_RADIUS, 2 * AGENT_RADIUS);
  setPosition(agent, state.agent_position.x, state.agent_position.y, AGENT_RADIUS);
  agent.color = rgba(0.95f, 0.95f, 0.95f);
  out.markers.push_back(agent);
}

void addPinPad(const ssosil_msgs::SimState& state, visualization_msgs::MarkerArray& out) {
  using visualization_msgs::Marker;
  // Cells a little smaller than the grid pitch, so the grid shows between them.
  Marker floor = makeMarker(state, MARKERS_NS_CELLS, 0, Marker::CUBE_LIST);
  setScale(floor, 0.94, 0.94, 0.02);
  floor.color = rgba(0.12f, 0.12f, 0.12f);
  Marker walls = makeMarker(state, MARKERS_NS_CELLS, 1, Marker::CUBE_LIST);
  setScale(walls, 0.94, 0.94, 1.0);
  walls.color = fromRgb8(PinPadEnv::WALL_RGB, 1.f);
  for (int row = 0; row < pin_pad::ROWS; ++row)
    for (int col = 0; col < pin_pad::COLS; ++col)
      (pin_pad::isWall(row, col) ? walls : floor).points.push_back(point(col, row));
  out.markers.push_back(floor);
  out.markers.push_back(walls);

  const auto& layout = pin_pad::pads();
  const auto& palette = PinPadEnv::palette();
  for (std::size_t p = 0; p < state.object_positions.size() && p < layout.size(); ++p) {
    bool pressed = false;
    for (int q : state.pads_pressed) pressed = pressed || q == static_cast<int>(p);
    Marker pad = makeMarker(state, MARKERS_NS_PADS, static_cast<int>(p), Marker::CUBE);
    const pin_pad::Pad& cells = layout[p];
    setScale(pad, cells.col1 - cells.col0 + 1, cells.row1 - cells.row0 + 1, pressed ? 0.5 : 0.1);
    const auto& c = state.object_positions[p];
    setPosition(pad, c.x, c.y, 0.0);
    const int colour = p < state.object_ids.size() ? state.object_ids[p] : -1;
    pad.color = colour >= 0 && colour < static_cast<int>(palette.size())
                    ? fromRgb8(palette[colour], pressed ? 1.f : 0.45f)
                    : rgba(0.5f, 0.5f, 0.5f, pressed ? 1.f : 0.45f);
    out.markers.push_back(pad);
  }

  Marker agent = makeMarker(state, MARKERS_NS_AGENT, 0, Marker::CUBE);
  setScale(agent, 0.8, 0.8, 0.8);  // taller than any pad, so it shows on one
  setPosition(agent, state.agent_position.x, state.agent_position.y, 0.0);
  agent.color = fromRgb8(PinPadEnv::AGENT_RGB, 1.f);
  out.markers.push_back(agent);
}

// A scene env, whatever its model: each object (grey: the palette is the scene file's), the
// goal with the success radius, and the effector.
void addScene(const ssosil_msgs::SimState& state, double success_radius,
              visualization_msgs::MarkerArray& out) {
  using visualization_msgs::Marker;
  const double radius = success_radius > 0.0 ? success_radius : 0.02;
  for (std::size_t i = 0; i < state.object_positions.size(); ++i) {
    Marker object = makeMarker(state, MARKERS_NS_OBJECTS, static_cast<int>(i), Marker::CYLINDER);
    setScale(object, 2.0 * radius, 2.0 * radius, 0.004);
    const auto& p = state.object_positions[i];
    setPosition(object, p.x, p.y, 0.002);
    object.color = rgba(0.5f, 0.5f, 0.5f);
    out.markers.push_back(object);
  }
  Marker goal = makeMarker(state, MARKERS_NS_SUCCESS_RADIUS, 0, Marker::CYLINDER);
  setScale(goal, 2.0 * radius, 2.0 * radius, 0.002);
  setPosition(goal, state.goal_position.x, state.goal_position.y, state.goal_position.z + 0.006);
  goal.color = rgba(1.f, 1.f, 1.f, 0.35f);
  out.markers.push_back(goal);
  Marker effector = makeMarker(state, MARKERS_NS_AGENT, 0, Marker::SPHERE);
  setScale(effector, radius, radius, radius);
  setPosition(effector, state.agent_position.x, state.agent_position.y, 0.5 * radius);
  effector.color = rgba(0.95f, 0.95f, 0.95f);
  out.markers.push_back(effector);
}

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

visualization_msgs::MarkerArray toStateMarkers(const ssosil_msgs::SimState& state,
                                               double success_radius) {
  visualization_msgs::MarkerArray out;
  if (state.env == "pointmass")
    addPointMass(state, success_radius, out);
  else if (state.env == "pinpad")
    addPinPad(state, out);
  else if (!state.env.empty())
    addScene(state, success_radius, out);
  return out;
}

std::string infoText(const ssosil_msgs::EpisodeStatus* status,
                     const ssosil_msgs::PolicyStatus* policy) {
  std::string text;
  if (!status || status->episode == 0) {
    text = "no episode yet";
  } else {
    char line[512];
    std::snprintf(line, sizeof(line), "%s episode %lu, step %u/%u\ntask %d '%s', seed %u\n%s",
                  status->env.c_str(), static_cast<unsigned long>(status->episode), status->step,
                  status->max_steps, status->task_id, status->task_name.c_str(), status->seed,
                  !status->done     ? "running"
                  : status->success ? "done: SUCCESS"
                                    : "done: failure");
    text = line;
  }
  if (!policy) return text;
  text += "\npolicy: ";
  if (!policy->loaded) {
    text += "no checkpoint loaded";
  } else if (!policy->conditioned) {
    text += "waiting for a demo";
  } else {
    text += "conditioned on " + baseName(policy->demo_source);
    if (policy->demo_task_id >= 0) text += " (task " + std::to_string(policy->demo_task_id) + ")";
  }
  text += ", " + std::to_string(policy->actions) + " actions";
  if (policy->sim_stuck) text += ", sim stuck";
  if (!policy->last_error.empty()) text += "\nlast error: " + policy->last_error;
  return text;
}

visualization_msgs::Marker toInfoMarker(const std::string& env, const std::string& text,
                                        const std::string& frame_id, const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.ns = MARKERS_NS_INFO;
  m.id = 0;
  m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.text = text;
  m.color = rgba(1.f, 1.f, 1.f);
  if (env == "pinpad") {
    // Above row 0 in rviz's pinpad view (from below, row 0 at the top, as in the image).
    setPosition(m, 0.5 * (pin_pad::COLS - 1), -2.5, 0.0);
    m.scale.z = 0.7;  // text height
  } else {
    setPosition(m, 0.0, point_mass::ARENA_HALF_SIZE + 0.3, 0.3);
    m.scale.z = 0.08;
  }
  return m;
}

}  // namespace ssosil_sim
