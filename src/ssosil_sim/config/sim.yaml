# sim_node defaults (private parameters), the only place the launch files take them from: a
# sim.launch argument left empty keeps the value here (env and scene are always set). They
# equal the nodes' built-in defaults (test_sim_yaml checks), so a node started without this
# file behaves the same.
mode: lockstep          # lockstep: step when the action for the observation arrives
rate: 10.0              # steps per second in free_running mode
initial_task: -1        # reset into this task at start-up; -1 waits for a reset call
initial_seed: 0         # seed of that initial episode
image_size: 64          # pointmass image side, pixels
max_steps: 50           # pointmass step limit
success_hold_steps: 10  # pointmass success: this many consecutive steps on the target (1 s)
end_on_success: true    # end the episode at success (false: run every episode to max_steps)
frame_skip: 10          # pointmass physics steps per action
shadows: false          # shadows/reflections cost ~30x in rendering speed
render_backend: auto    # auto (EGL surfaceless, then OSMesa), egl, osmesa
pinpad_max_steps: 60    # pinpad step limit
world_frame: world
agent_frame: agent
camera_frame: camera
