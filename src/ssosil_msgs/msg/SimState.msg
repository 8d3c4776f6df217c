# Privileged simulator state, for scripted experts, tf and debugging (never a policy input).
# Frame: `world`. Pointmass: metres, origin at the floor centre, x right, y up in the image.
# Pinpad: x = column, y = row of the agent's grid cell (row 0 is the top of the image).

std_msgs/Header header
string env                            # "pointmass", "pinpad" or a scene file's name
uint64 episode                        # episode counter (see EpisodeStatus)
int32 task_id
uint32 seed                           # seed of this episode (experts seed their noise with it)
uint32 step                           # steps taken in this episode
bool done
geometry_msgs/Point agent_position    # pointmass: m; pinpad: cell (x = col, y = row)
geometry_msgs/Vector3 agent_velocity  # pointmass: m/s; pinpad: zero
geometry_msgs/Point[] object_positions  # pointmass: [target, distractor] in m;
                                        # pinpad: the six pad cells, in pad-index order
int32[] object_ids                    # pointmass: object id (shape * 5 + colour) of target
                                      # and distractor; pinpad: colour index of each pad
int32[] pads_pressed                  # pinpad: pad indices entered so far, in order
# Scene envs (empty / zero for the built-ins): the goal the task is at now (m, world frame),
# how many of the task's goals were reached, and the model's joint state (MuJoCo qpos, qvel),
# from which the generic expert reads the arm.
geometry_msgs/Point goal_position
int32 goals_reached
float64[] joint_positions
float64[] joint_velocities
