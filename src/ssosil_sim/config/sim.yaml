# sim_node defaults (private parameters). sim.launch sets env, scene, mode, rate, initial_task,
# initial_seed, success_hold_steps and end_on_success from its arguments, over these.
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
