# Status of the current episode, published after every observation.

std_msgs/Header header
string env
uint64 episode            # episodes started since the node came up (1 after the first reset)
int32 task_id
string task_name
uint32 seed
uint32 step               # steps taken; the observation with this index was just published
uint32 max_steps          # step limit
uint32 success_hold_steps # pointmass: consecutive steps on the target that make a success
                          # (0: pinpad, where the rule does not apply)
float32 success_radius    # pointmass: the target's radius for that rule, m (0: pinpad)
bool done                 # the episode ended; actions are ignored until the next reset
bool success              # task solved (meaningful when done)
uint32 rejected_actions   # wrong type or dimension, NaN/inf, stale sequence, after done
uint32 clamped_actions    # out of [-1, 1], applied after clamping
