# The policy node test's robot read through the compressed transport:
# /compressed_cam/image/compressed in, std_msgs/Float64MultiArray [fx, fy] out.
image_topic: /compressed_cam/image
command:
  type: std_msgs/Float64MultiArray
  topic: /compressed/command
  size: 2
  dimensions:
    - {index: 0, scale: 1.0}
    - {index: 1, scale: 1.0}
