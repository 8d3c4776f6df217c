# One action, answering one observation of the simulator.
# Published on the sim's `action` topic by the expert node or the policy node.

uint8 TYPE_CONTINUOUS = 0   # pointmass
uint8 TYPE_DISCRETE = 1     # pinpad

std_msgs/Header header      # stamp: stamp of the observation this action answers
uint32 observation_seq      # step index of the observation answered; in lockstep mode the
                            # sim applies the action only if it equals its current step
uint8 type                  # TYPE_CONTINUOUS or TYPE_DISCRETE; must match the environment
float32[] continuous        # pointmass: [fx, fy], normalised force, each in [-1, 1]
                            # (values outside are clamped and counted; NaN/inf rejected)
int32 discrete              # pinpad: 0 no-op, 1 up (row-1), 2 down (row+1), 3 left (col-1),
                            # 4 right (col+1); anything else is rejected
