# Status of the current episode, published after every observation.

std_msgs/Header header
string env
uint64 episode            # episodes started since the node came up (1 after the first reset)
int32 task_id
string task_name
uint32 seed
uint32 step               # steps taken; the observation with this index was just published
uint32 max_steps          # fixed episode length (pointmass) or step limit (pinpad)
bool done                 # the episode ended; actions are ignored until the next reset
bool success              # task solved (meaningful when done)
uint32 rejected_actions   # wrong type or dimension, NaN/inf, stale sequence, after done
uint32 clamped_actions    # out of [-1, 1], applied after clamping
