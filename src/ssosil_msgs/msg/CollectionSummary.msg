# What one collector did; latched on `collection_summary` when its share of the episodes is
# done (before it waits for the other workers).

uint32 worker
uint32 workers
uint32 recorded           # episodes whose bag the recorder wrote (or, without a recorder, ran)
uint32 already_recorded   # episodes of this share skipped: their bag was in the directory before
uint32 retried            # of those, episodes that needed more than one attempt
uint32 failed             # episodes still not recorded after every attempt (data lost)
uint32 expert_successes
uint64 steps
float64 seconds
string[] retried_episodes # "task T seed S: N attempts (why)"
string[] failed_episodes  # "task T seed S: why"
