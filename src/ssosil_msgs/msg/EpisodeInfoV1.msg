# Read-only: the episode info of demo bags recorded before the success rule was recorded
# (same type name in the bag, these fields). Readers fall back to it so older datasets
# still load; nothing writes it.

string env
int32 task_id
string task_name
uint32 seed
bool success
uint32 steps
uint32 image_width
uint32 image_height
string source
