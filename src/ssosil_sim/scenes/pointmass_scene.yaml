# The built-in pointmass written as a scene file: the same model, the same layout rule (a
# target and a distractor of the other shape and another colour, the same boxes and gaps),
# the same success rule, and the generic expert with the built-in expert's gains. Episodes
# of a task and seed give the same images and expert actions as env pointmass (a test holds
# this); the task names are the built-in's.
name: pointmass_scene
model: ../models/point_mass.xml
camera: {name: top, width: 64, height: 64}
action:
  actuators: [force_x, force_y]
effector: agent
step_limit: 50
frame_skip: 10
success: {radius: 0.1, hold_steps: 10, axes: [x, y]}
reset:
  joints: {agent_x: [-0.85, 0.85], agent_y: [-0.85, 0.85]}
  effector_gap: 0.35
objects:
  bodies: [target, distractor]
  position: {x: [-0.8, 0.8], y: [-0.8, 0.8]}
  gap: 0.45
  shapes: {cube: _cube, cylinder: _cylinder}
  colours:
    red: [0.90, 0.10, 0.10, 1]
    green: [0.10, 0.80, 0.15, 1]
    blue: [0.15, 0.25, 0.95, 1]
    yellow: [0.95, 0.90, 0.10, 1]
    magenta: [0.90, 0.10, 0.90, 1]
  distractors_differ_in: [shape, colour]
# A point mass's Jacobian is the identity: no damping needed, and the PD law is the built-in's.
expert: {kp: 6.0, kd: 2.5, noise: 0.1, damping: 0}
tasks:
  - {name: go to the red cube, goal: [{object: red cube}]}
  - {name: go to the green cube, goal: [{object: green cube}]}
  - {name: go to the blue cube, goal: [{object: blue cube}]}
  - {name: go to the yellow cube, goal: [{object: yellow cube}]}
  - {name: go to the magenta cube, goal: [{object: magenta cube}]}
  - {name: go to the red cylinder, goal: [{object: red cylinder}]}
  - {name: go to the green cylinder, goal: [{object: green cylinder}]}
  - {name: go to the blue cylinder, goal: [{object: blue cylinder}]}
  - {name: go to the yellow cylinder, goal: [{object: yellow cylinder}]}
  - {name: go to the magenta cylinder, goal: [{object: magenta cylinder}]}
