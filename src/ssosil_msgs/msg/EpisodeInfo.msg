# Summary of one recorded episode; latched on the `episode_info` topic of every demo bag.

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
string content_digest     # "xxh3-128:<32 hex>" of the episode's images and actions, in order
                          # (ssosil_demo_bag/episode_digest.h); readers refuse a bag whose
                          # contents no longer match it
