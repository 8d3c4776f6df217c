# Robot file of the pointmass stand-in driven like a mobile base: geometry_msgs/Twist on
# /cmd_vel, the action's force [fx, fy] in [-1, 1] as linear.x / linear.y velocities of up
# to 0.5 m/s. The same mapping reads the commands of recorded demos (training) and writes
# the policy's commands (acting).
image_topic: /camera/image_raw
command:
  type: geometry_msgs/Twist
  topic: /cmd_vel
  dimensions:
    - {field: linear.x, scale: 0.5}
    - {field: linear.y, scale: 0.5}
