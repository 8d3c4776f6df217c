# policy_node defaults (private parameters); policy.launch overrides env, checkpoint, demo,
# task, seed, episodes, threads and the topic prefix.
threads: 1            # torch threads: one is fastest for one observation at a time (bench/)
precision: fp32       # fp32, bf16 or auto (bf16 where the CPU has it); see bench/RESULTS.md
image_width: 0        # observation size; 0: any square size (frames are resized to the model's)
image_height: 0
stuck_timeout: 5.0    # s without a new observation after an action: warn, resend once
demo_gap: 2.0         # s without frames on <prefix>/image that ends a played demo without
                      # episode info (any image bag); policy/finish_demo ends it at once
demo_image_topic: ""  # image topic of demo bags from stock rosbag record; "": the only one
demo_timeout: 1.0     # s to wait for missing frames after <prefix>/episode_info
status_period: 1.0    # s between heartbeat messages on policy/status
