# State of the policy node, latched on `policy/status`; published on every change
# (checkpoint, conditioning, episode start/end, stuck sim) and once a second while acting.

std_msgs/Header header
bool loaded               # a checkpoint is loaded
string checkpoint         # its directory
string env                # the checkpoint's environment
bool conditioned          # a demo is set: the node answers the sim's observations
uint32 conditionings      # demos accepted since start (tests wait for it to grow)
string demo_source        # bag path, or "topic <prefix>" for a demo played with rosbag play
int32 demo_task_id        # task in the demo's episode info (informational; -1 unknown)
uint32 demo_frames
float32[] embedding       # z of the demo (unit length), as the policy is conditioned on it
bool episode_running      # the node acted in the sim's current episode, which is not done
uint64 episode            # the sim's episode counter (EpisodeStatus.episode)
uint32 step               # the sim's step of the last observation answered
uint32 actions            # actions published since start
bool sim_stuck            # no new observation within ~stuck_timeout after an action
string last_error         # the last refused demo, checkpoint or failed act (empty if none)
