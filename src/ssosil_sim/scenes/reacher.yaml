# Reacher: reach the object of the task among three, with a two-link arm seen from above.
# roslaunch ssosil sim.launch env:=scene scene:=$(rospack find ssosil_sim)/scenes/reacher.yaml
name: reacher
model: ../models/reacher.xml  # relative to this file
camera: {name: top, width: 64, height: 64}
# Action i in [-1, 1]: the fingertip's velocity along x, y in units of `max` m/s (a
# velocity-controlled arm). In the image plane, the action is a function of where the
# fingertip and the object are in the image; joint torques would ask the policy to invert
# the arm's kinematics from pixels.
action:
  effector_velocity: {axes: [x, y], max: 0.4}
effector: fingertip             # a site
step_limit: 50
frame_skip: 5                   # physics steps per action: 0.05 s
success: {radius: 0.04, hold_steps: 10, axes: [x, y]}
reset:
  joints: {shoulder: [-3.14159, 3.14159], elbow: [0.3, 2.5]}
  effector_gap: 0.1             # the fingertip starts this far from every object
objects:
  bodies: [object_0, object_1, object_2]
  position: {radius: [0.1, 0.18], angle: [-3.14159, 3.14159]}
  gap: 0.14                     # centre to centre
  shapes: {box: _box, disc: _disc, bar: _bar}  # geom <body><suffix>
  colours:
    red: [0.90, 0.10, 0.10, 1]
    green: [0.10, 0.80, 0.15, 1]
    blue: [0.15, 0.25, 0.95, 1]
    yellow: [0.95, 0.90, 0.10, 1]
# No velocity term: a velocity-controlled arm stops when told to, and the action stays a
# function of what the image shows (full speed beyond 0.1 m from the goal).
expert: {kp: 10.0, kd: 0, noise: 0.05}
tasks:
  - {name: reach_red_box, goal: [{object: red box}]}
  - {name: reach_green_box, goal: [{object: green box}]}
  - {name: reach_blue_box, goal: [{object: blue box}]}
  - {name: reach_yellow_box, goal: [{object: yellow box}]}
  - {name: reach_red_disc, goal: [{object: red disc}]}
  - {name: reach_green_disc, goal: [{object: green disc}]}
  - {name: reach_blue_disc, goal: [{object: blue disc}]}
  - {name: reach_yellow_disc, goal: [{object: yellow disc}]}
  - {name: reach_red_bar, goal: [{object: red bar}]}
  - {name: reach_green_bar, goal: [{object: green bar}]}
  - {name: reach_blue_bar, goal: [{object: blue bar}]}
  - {name: reach_yellow_bar, goal: [{object: yellow bar}]}
