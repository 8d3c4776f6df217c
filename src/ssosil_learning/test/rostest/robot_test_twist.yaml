# The policy node test's robot: fx -> linear.x (clipped at 0.3), fy -> angular.z.
image_topic: /twist_cam/image
command:
  type: geometry_msgs/Twist
  topic: /base/cmd_vel
  dimensions:
    - {field: linear.x, scale: 0.5, limit: 0.3}
    - {field: angular.z, scale: 2.0}
