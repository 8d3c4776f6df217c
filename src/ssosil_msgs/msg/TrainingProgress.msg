# Progress of the learner, published every few seconds on `progress`.

std_msgs/Header header
string phase              # "loading", "teacher", "relabel_round_1", "student_1", ..., "done", "failed"
uint32 step
uint32 total_steps
float32 loss              # total weighted loss of the last step
string[] loss_names       # e.g. imitation, contrastive, self_supervised, pseudo_imitation
float32[] loss_values
float32 iterations_per_second
float32 eta_seconds       # remaining time of this phase
string message            # phase "failed": why (also in the run dir's pipeline.yaml, when
                          # it was made); otherwise the phase's last log line, if any
