# State of the policy node, latched on `policy/status`; published on every change
# (checkpoint, conditioning, episode start/end, stuck sim) and once a second while acting.

std_msgs/Header header
bool loaded               # a checkpoint is loaded
string checkpoint         # its directory
string env                # the checkpoint's environment
bool conditioned          # a demo is set: the node answers the sim's observations
uint32 conditionings      # demos accepted since start (tests wait for it to grow)
string demo_source        # bag path, or "topic <prefix>" for a demo played with rosbag play
string demo_pending       # a demo played during an episode, applied when it ends: its source
                          # ("" none)
int32 demo_task_id        # task in the demo's episode info (informational; -1 unknown)
uint32 demo_frames
float32[] embedding       # z of the demo (unit length), as the policy is conditioned on it
string mode               # "lockstep" (answers the sim) or "camera" (free-running on a camera)
bool episode_running      # lockstep: the node acted in the sim's current episode, which is not
                          # done; camera: between policy/start and policy/stop
uint64 episode            # the sim's episode counter (EpisodeStatus.episode)
uint32 step               # the sim's step of the last observation answered
uint32 actions            # actions published since start
uint32 observations_unanswered  # lockstep: observations that came while no demo was set
bool sim_stuck            # no new observation within ~stuck_timeout after an action
uint32 frames             # camera: frames received
uint32 frames_dropped     # camera: frames replaced before the policy acted on them
bool frames_lost          # camera: driving, and no frame within ~frame_timeout
uint32 zero_commands      # camera: zero commands sent (stop, lost frames, an action without
                          # a command, shutdown)
float32 latency_ms_p50    # camera: from a frame's arrival to its command, over the last 1000
float32 latency_ms_p99
string command_topic      # camera: where the commands go, and their type in command_type
string command_type
string last_error         # the last refused demo, checkpoint or failed act (empty if none)
