#!/usr/bin/env python3
"""Writes the bag reader's seed bags (inputs/bag_reader/) from one sample demo bag: the
recorder's layout uncompressed (a fuzzer mutates plain records, not lz4 chunks), and the
layouts of other writers: a stock `rosbag record` of the sim's topics, its frames as PNG
sensor_msgs/CompressedImage, and a robot's camera with geometry_msgs/Twist commands.

    /usr/bin/python3 test/fuzz/make_seed_bags.py ../../bags/pinpad/pinpad_task07_seed900001.bag \\
        test/fuzz/inputs/bag_reader
"""
import io
import os
import sys

import matplotlib.image
import numpy
import rosbag
import rospy
from geometry_msgs.msg import Twist
from sensor_msgs.msg import CompressedImage

# Pinpad moves as the Twist the fuzz target's robot file reads (linear.x, linear.y).
MOVES = {0: (0.0, 0.0), 1: (0.0, 0.25), 2: (0.0, -0.25), 3: (-0.25, 0.0), 4: (0.25, 0.0)}


def png(image):
    pixels = numpy.frombuffer(bytes(image.data), dtype=numpy.uint8)
    out = io.BytesIO()
    matplotlib.image.imsave(out, pixels.reshape(image.height, image.width, 3), format="png")
    msg = CompressedImage(header=image.header, format="rgb8; png compressed")
    msg.data = out.getvalue()
    return msg


def main(sample, out_dir):
    messages = list(rosbag.Bag(sample).read_messages())
    os.makedirs(out_dir, exist_ok=True)
    with rosbag.Bag(os.path.join(out_dir, "recorder_uncompressed.bag"), "w") as bag:
        for topic, msg, stamp in messages:
            bag.write(topic, msg, stamp)
    renames = {"/image": "/camera/image_raw", "/action": "/sim/action_applied", "/status": "/sim/status"}
    with rosbag.Bag(os.path.join(out_dir, "stock_record.bag"), "w") as bag:
        for topic, msg, stamp in messages:
            if topic in renames:
                bag.write(renames[topic], msg, stamp)
    with rosbag.Bag(os.path.join(out_dir, "stock_record_png.bag"), "w") as bag:
        for topic, msg, stamp in messages:
            if topic == "/image":
                bag.write("/camera/image_raw/compressed", png(msg), stamp)
            elif topic == "/action":
                bag.write("/sim/action_applied", msg, stamp)
    with rosbag.Bag(os.path.join(out_dir, "robot_twist.bag"), "w") as bag:
        for topic, msg, stamp in messages:
            if topic == "/image":
                bag.write("/camera/image_raw", msg, stamp)
            elif topic == "/action":
                twist = Twist()
                twist.linear.x, twist.linear.y = MOVES.get(msg.discrete, (0.0, 0.0))
                # Received a little after the frame it answers, as on a robot.
                bag.write("/cmd_vel", twist, stamp + rospy.Duration(0.01))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
