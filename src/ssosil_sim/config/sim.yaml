# sim_node defaults (private parameters). Launch arguments override env and mode.
image_size: 64          # pointmass image side, pixels
max_steps: 50           # pointmass fixed episode length
frame_skip: 10          # pointmass physics steps per action
shadows: false          # shadows/reflections cost ~30x in rendering speed
render_backend: auto    # auto (EGL surfaceless, then OSMesa), egl, osmesa
pinpad_max_steps: 60    # pinpad step limit
world_frame: world
agent_frame: agent
camera_frame: camera
