# policy_node defaults (private parameters); policy.launch overrides env, checkpoint, demo,
# task, seed, episodes, threads and the topic prefix.
threads: 1            # torch threads: one is fastest for one observation at a time (bench/)
image_width: 0        # observation size; 0: the first demo's (the sim's, for its own demos)
image_height: 0
stuck_timeout: 5.0    # s without a new observation after an action: warn, resend once
demo_gap: 2.0         # s without frames on <prefix>/image that starts a new played demo
demo_timeout: 1.0     # s to wait for missing frames after <prefix>/episode_info
status_period: 1.0    # s between heartbeat messages on policy/status
