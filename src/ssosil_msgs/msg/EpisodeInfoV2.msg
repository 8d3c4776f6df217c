# Read-only: the episode info of demo bags recorded before the content digest was recorded
# (same type name in the bag, these fields). Readers fall back to it so those datasets still
# load, unverified; nothing writes it.

string env                # "pointmass" or "pinpad"
int32 task_id
string task_name
uint32 seed
bool success
uint32 steps              # actions in the bag; the bag holds steps + 1 images
uint32 image_width
uint32 image_height
string source             # who acted, e.g. "expert"
uint32 max_steps          # the success rule the episode ran under: step limit and, for
uint32 success_hold_steps # pointmass, consecutive steps on the target (0 for pinpad)
