<launch>
  <!-- The sim standing in for a robot, so the robot walk-through runs without one: the
       pointmass sim, free-running, publishes its camera on /camera/image_raw and takes the
       robot's commands (geometry_msgs/Twist on /cmd_vel by default) through the robot file
       (command_adapter_node, to_action). teleop:=expert adds the scripted expert as the
       teleoperator: its actions become the same commands (to_command), so
         rosbag record /camera/image_raw /cmd_vel
       records what a teleoperated robot would give. Episodes start with
         rosservice call /sim/reset "{task_id: 3, seed: 7}"
       (`rosrun ssosil robot_standin.py` records demos and runs trials this way). -->
  <arg name="robot" default="$(find ssosil_learning)/config/robot_pointmass_twist.yaml" doc="robot file: the commands the stand-in takes"/>
  <arg name="rate" default="" doc="camera frames (sim steps) per second (empty: sim.yaml's, 10)"/>
  <arg name="teleop" default="none" doc="none, or expert: the scripted expert sends the commands"/>
  <arg name="end_on_success" default="" doc="end an episode when it succeeds (empty: sim.yaml's, true)"/>
  <arg name="base_dir" default="$(optenv PWD)" doc="a relative robot file is relative to this directory"/>

  <include file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="pointmass"/>
    <arg name="mode" value="free_running"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="use_sim_time" value="false"/>
    <arg name="image_topic" value="/camera/image_raw"/>
    <arg name="end_on_success" value="$(arg end_on_success)"/>
  </include>
  <node pkg="ssosil_learning" type="command_adapter_node" name="robot_commands" output="screen"
        required="true">
    <param name="robot" value="$(arg robot)"/>
    <param name="base_dir" value="$(arg base_dir)"/>
    <param name="direction" value="to_action"/>
    <param name="action_topic" value="/sim/action"/>
  </node>
  <group if="$(eval teleop == 'expert')">
    <!-- Not required: `rosnode kill /sim/expert_node` ends the teleoperation, and the
         stand-in goes on for a policy to drive. -->
    <node ns="sim" pkg="ssosil_sim" type="expert_node" name="expert_node" output="screen">
      <remap from="action" to="/teleop/action"/>
    </node>
    <node pkg="ssosil_learning" type="command_adapter_node" name="teleop_commands"
          output="screen">
      <param name="robot" value="$(arg robot)"/>
      <param name="base_dir" value="$(arg base_dir)"/>
      <param name="direction" value="to_command"/>
      <param name="action_topic" value="/teleop/action"/>
    </node>
  </group>
</launch>
