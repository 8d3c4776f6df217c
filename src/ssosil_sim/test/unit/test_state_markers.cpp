// SimState -> rviz markers (ROS glue, no master): what each env's scene holds, where, and
// the info text of the episode and the policy.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/SimState.h>
#include <visualization_msgs/Marker.h>

#include "ros_glue/state_markers.h"
#include "ssosil_sim/pin_pad_env.h"
#include "ssosil_sim/pin_pad_layout.h"
#include "ssosil_sim/point_mass_env.h"

namespace ssosil_sim {
namespace {

using visualization_msgs::Marker;
using visualization_msgs::MarkerArray;

geometry_msgs::Point point(double x, double y) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  return p;
}

ssosil_msgs::SimState pointMassState() {
  ssosil_msgs::SimState s;
  s.header.frame_id = "world";
  s.header.stamp = ros::Time(12.5);
  s.env = "pointmass";
  s.episode = 3;
  s.step = 7;
  s.agent_position = point(0.25, -0.5);
  s.object_positions = {point(0.6, 0.4), point(-0.7, 0.1)};
  // Target: green cube (shape 0, colour 1); distractor: magenta cylinder (shape 1, colour 4).
  s.object_ids = {point_mass::objectId(0, 1), point_mass::objectId(1, 4)};
  return s;
}

ssosil_msgs::SimState pinPadState() {
  ssosil_msgs::SimState s;
  s.header.frame_id = "world";
  s.header.stamp = ros::Time(3.0);
  s.env = "pinpad";
  s.agent_position = point(5, 4);  // column 5, row 4
  const auto& pads = pin_pad::pads();
  for (const auto& p : pads)
    s.object_positions.push_back(point(0.5 * (p.col0 + p.col1), 0.5 * (p.row0 + p.row1)));
  s.object_ids = {3, 0, 5, 1, 2, 4};  // colour of each pad
  s.pads_pressed = {4};
  return s;
}

// The one marker of (ns, id); fails the test if there is none or more than one.
const Marker& find(const MarkerArray& a, const std::string& ns, int id) {
  const Marker* found = nullptr;
  int count = 0;
  for (const Marker& m : a.markers) {
    if (m.ns == ns && m.id == id) {
      found = &m;
      ++count;
    }
  }
  EXPECT_EQ(count, 1) << ns << "/" << id;
  static const Marker none;
  return found ? *found : none;
}

void expectColour(const Marker& m, float r, float g, float b) {
  EXPECT_FLOAT_EQ(m.color.r, r) << m.ns << "/" << m.id;
  EXPECT_FLOAT_EQ(m.color.g, g) << m.ns << "/" << m.id;
  EXPECT_FLOAT_EQ(m.color.b, b) << m.ns << "/" << m.id;
}

TEST(StateMarkers, PointMassScene) {
  const ssosil_msgs::SimState s = pointMassState();
  const MarkerArray a = toStateMarkers(s, 0.1);
  ASSERT_EQ(a.markers.size(), 5u);  // arena, target, distractor, success disc, agent
  for (const Marker& m : a.markers) {
    EXPECT_EQ(m.header.frame_id, "world");
    EXPECT_EQ(m.header.stamp, s.header.stamp);
    EXPECT_EQ(m.action, Marker::ADD);
    EXPECT_GT(m.color.a, 0.f) << m.ns;
  }

  const Marker& agent = find(a, MARKERS_NS_AGENT, 0);
  EXPECT_EQ(agent.type, Marker::SPHERE);
  EXPECT_DOUBLE_EQ(agent.pose.position.x, 0.25);
  EXPECT_DOUBLE_EQ(agent.pose.position.y, -0.5);
  EXPECT_NEAR(agent.scale.x, 0.12, 1e-9);

  const Marker& target = find(a, MARKERS_NS_OBJECTS, 0);
  EXPECT_EQ(target.type, Marker::CUBE);
  EXPECT_DOUBLE_EQ(target.pose.position.x, 0.6);
  EXPECT_DOUBLE_EQ(target.pose.position.y, 0.4);
  EXPECT_NEAR(target.scale.x, 2 * point_mass::OBJECT_RADIUS, 1e-9);
  const auto green = point_mass::colourRgba(1);
  expectColour(target, green[0], green[1], green[2]);

  const Marker& distractor = find(a, MARKERS_NS_OBJECTS, 1);
  EXPECT_EQ(distractor.type, Marker::CYLINDER);
  EXPECT_DOUBLE_EQ(distractor.pose.position.x, -0.7);
  EXPECT_DOUBLE_EQ(distractor.pose.position.y, 0.1);
  const auto magenta = point_mass::colourRgba(4);
  expectColour(distractor, magenta[0], magenta[1], magenta[2]);

  // The success radius: a flat disc of that radius on the target.
  const Marker& disc = find(a, MARKERS_NS_SUCCESS_RADIUS, 0);
  EXPECT_EQ(disc.type, Marker::CYLINDER);
  EXPECT_DOUBLE_EQ(disc.pose.position.x, 0.6);
  EXPECT_DOUBLE_EQ(disc.pose.position.y, 0.4);
  EXPECT_NEAR(disc.scale.x, 0.2, 1e-9);
  EXPECT_NEAR(disc.scale.y, 0.2, 1e-9);
  EXPECT_LT(disc.scale.z, 0.01);
  EXPECT_LT(disc.color.a, 1.f);

  const Marker& arena = find(a, MARKERS_NS_ARENA, 0);
  EXPECT_EQ(arena.type, Marker::LINE_STRIP);
  ASSERT_EQ(arena.points.size(), 5u);
  EXPECT_DOUBLE_EQ(arena.points[0].x, -point_mass::ARENA_HALF_SIZE);
  EXPECT_DOUBLE_EQ(arena.points[2].y, point_mass::ARENA_HALF_SIZE);

  // Another radius gives another disc; none without one.
  EXPECT_NEAR(find(toStateMarkers(s, 0.3), MARKERS_NS_SUCCESS_RADIUS, 0).scale.x, 0.6, 1e-9);
  EXPECT_EQ(toStateMarkers(s, 0.0).markers.size(), 4u);
}

TEST(StateMarkers, PinPadScene) {
  const ssosil_msgs::SimState s = pinPadState();
  const MarkerArray a = toStateMarkers(s, 0.0);
  ASSERT_EQ(a.markers.size(), 9u);  // floor, walls, six pads, agent
  for (const Marker& m : a.markers) {
    EXPECT_EQ(m.header.frame_id, "world");
    EXPECT_EQ(m.header.stamp, s.header.stamp);
  }

  // Every cell of the 14 x 16 grid once: the border as walls, the rest as floor.
  const Marker& floor = find(a, MARKERS_NS_CELLS, 0);
  const Marker& walls = find(a, MARKERS_NS_CELLS, 1);
  EXPECT_EQ(floor.type, Marker::CUBE_LIST);
  EXPECT_EQ(walls.type, Marker::CUBE_LIST);
  EXPECT_EQ(floor.points.size() + walls.points.size(), std::size_t{pin_pad::ROWS} * pin_pad::COLS);
  EXPECT_EQ(walls.points.size(), std::size_t{2 * pin_pad::COLS + 2 * (pin_pad::ROWS - 2)});
  for (const auto& p : walls.points)
    EXPECT_TRUE(pin_pad::isWall(static_cast<int>(p.y), static_cast<int>(p.x))) << p.x << "," << p.y;
  for (const auto& p : floor.points)
    EXPECT_FALSE(pin_pad::isWall(static_cast<int>(p.y), static_cast<int>(p.x)));

  const auto& layout = pin_pad::pads();
  const auto& palette = PinPadEnv::palette();
  for (int p = 0; p < pin_pad::NUM_PADS; ++p) {
    const Marker& pad = find(a, MARKERS_NS_PADS, p);
    EXPECT_EQ(pad.type, Marker::CUBE);
    EXPECT_DOUBLE_EQ(pad.pose.position.x, s.object_positions[p].x);
    EXPECT_DOUBLE_EQ(pad.pose.position.y, s.object_positions[p].y);
    EXPECT_DOUBLE_EQ(pad.scale.x, layout[p].col1 - layout[p].col0 + 1);  // columns along x
    EXPECT_DOUBLE_EQ(pad.scale.y, layout[p].row1 - layout[p].row0 + 1);  // rows along y
    const auto& rgb = palette[s.object_ids[p]];
    expectColour(pad, rgb[0] / 255.f, rgb[1] / 255.f, rgb[2] / 255.f);
  }
  // The pad entered (4) stands out: opaque and taller than the others.
  const Marker& pressed = find(a, MARKERS_NS_PADS, 4);
  for (int p : {0, 1, 2, 3, 5}) {
    const Marker& other = find(a, MARKERS_NS_PADS, p);
    EXPECT_GT(pressed.color.a, other.color.a) << p;
    EXPECT_GT(pressed.scale.z, other.scale.z) << p;
  }

  const Marker& agent = find(a, MARKERS_NS_AGENT, 0);
  EXPECT_EQ(agent.type, Marker::CUBE);
  EXPECT_DOUBLE_EQ(agent.pose.position.x, 5.0);
  EXPECT_DOUBLE_EQ(agent.pose.position.y, 4.0);
  // Taller than a pressed pad, so it shows when it stands on one.
  EXPECT_GT(agent.scale.z, pressed.scale.z);
}

TEST(StateMarkers, ASceneShowsItsObjectsGoalAndEffector) {
  ssosil_msgs::SimState s = pointMassState();
  s.env = "reacher";
  s.goal_position.x = s.object_positions[1].x;
  s.goal_position.y = s.object_positions[1].y;
  const visualization_msgs::MarkerArray m = toStateMarkers(s, 0.04);
  ASSERT_EQ(m.markers.size(), s.object_positions.size() + 2);
  const auto& goal = m.markers[s.object_positions.size()];
  EXPECT_EQ(goal.ns, MARKERS_NS_SUCCESS_RADIUS);
  EXPECT_DOUBLE_EQ(goal.pose.position.x, s.object_positions[1].x);
  EXPECT_DOUBLE_EQ(goal.scale.x, 0.08);
  EXPECT_EQ(m.markers.back().ns, MARKERS_NS_AGENT);
  EXPECT_DOUBLE_EQ(m.markers.back().pose.position.x, s.agent_position.x);
  s.env = "";
  EXPECT_TRUE(toStateMarkers(s, 0.1).markers.empty());
}

TEST(StateMarkers, InfoTextOfTheEpisode) {
  EXPECT_EQ(infoText(nullptr, nullptr), "no episode yet");
  ssosil_msgs::EpisodeStatus st;
  st.env = "pinpad";
  st.episode = 4;
  st.step = 12;
  st.max_steps = 60;
  st.task_id = 7;
  st.task_name = "top-right then middle-left";
  st.seed = 900001;
  std::string text = infoText(&st, nullptr);
  EXPECT_NE(text.find("pinpad episode 4, step 12/60"), std::string::npos) << text;
  EXPECT_NE(text.find("task 7 'top-right then middle-left', seed 900001"), std::string::npos)
      << text;
  EXPECT_NE(text.find("running"), std::string::npos) << text;
  EXPECT_EQ(text.find("policy"), std::string::npos) << text;
  st.done = true;
  st.success = true;
  EXPECT_NE(infoText(&st, nullptr).find("done: SUCCESS"), std::string::npos);
  st.success = false;
  EXPECT_NE(infoText(&st, nullptr).find("done: failure"), std::string::npos);
}

TEST(StateMarkers, InfoTextOfThePolicy) {
  ssosil_msgs::PolicyStatus p;
  EXPECT_NE(infoText(nullptr, &p).find("policy: no checkpoint loaded"), std::string::npos);
  p.loaded = true;
  EXPECT_NE(infoText(nullptr, &p).find("policy: waiting for a demo"), std::string::npos);
  p.conditioned = true;
  p.demo_source = "/data/bags/pinpad/pinpad_task07_seed900001.bag";
  p.demo_task_id = 7;
  p.actions = 42;
  std::string text = infoText(nullptr, &p);
  EXPECT_NE(text.find("conditioned on pinpad_task07_seed900001.bag (task 7), 42 actions"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("last error"), std::string::npos) << text;
  p.last_error = "demo of another env";
  p.sim_stuck = true;
  text = infoText(nullptr, &p);
  EXPECT_NE(text.find("sim stuck"), std::string::npos) << text;
  EXPECT_NE(text.find("last error: demo of another env"), std::string::npos) << text;
}

TEST(StateMarkers, InfoMarkerFacesTheViewAboveTheScene) {
  const Marker pm = toInfoMarker("pointmass", "hello", "world", ros::Time(5.0));
  EXPECT_EQ(pm.type, Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(pm.ns, MARKERS_NS_INFO);
  EXPECT_EQ(pm.text, "hello");
  EXPECT_EQ(pm.header.frame_id, "world");
  EXPECT_EQ(pm.header.stamp, ros::Time(5.0));
  EXPECT_GT(pm.pose.position.y, point_mass::ARENA_HALF_SIZE);  // above the arena
  EXPECT_GT(pm.scale.z, 0.0);
  const Marker pp = toInfoMarker("pinpad", "hello", "world", ros::Time(5.0));
  EXPECT_LT(pp.pose.position.y, 0.0);  // beyond row 0
  EXPECT_GT(pp.scale.z, pm.scale.z);   // cells are 1 unit, the arena 2 m
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
