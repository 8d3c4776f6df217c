# Robot file of the pointmass stand-in driven like an effector controller:
# std_msgs/Float64MultiArray [vx, vy, 0] on /effector/command, scaled by 0.2.
image_topic: /camera/image_raw
command:
  type: std_msgs/Float64MultiArray
  topic: /effector/command
  size: 3
  dimensions:
    - {index: 0, scale: 0.2}
    - {index: 1, scale: 0.2}
