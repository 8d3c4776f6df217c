<launch>
  <!-- One-shot policy: starts the sim and the policy node, conditions the policy on a demo bag
       and runs fresh episodes of the demonstrated task (the bag's task id, a new seed),
       printing success; the launch ends after the last episode.
         roslaunch ssosil policy.launch checkpoint:=runs/pointmass_teacher demo:=bags/pointmass/pointmass_task03_seed900003.bag
       Several demos of one task: demo:=a.bag,b.bag,c.bag (the mean of their embeddings).
       With demo:="" the policy waits for a demo: `rosservice call /policy/set_demo "bag_path: ..."`
       (several: "bag_paths: [a.bag, b.bag]")
       or `rosbag play -p /demo BAG` (then give task:=N, or episodes:=0 and reset the sim
       yourself: `rosservice call /sim/reset "{task_id: 3, seed: 7}"`).
       On a robot (no sim): robot:=FILE (a robot file: its camera topic, its command type and
       topic, the mapping) runs the policy on the camera, free-running, and publishes the
       robot's commands between `rosservice call /policy/start` and `/policy/stop`:
         roslaunch ssosil policy.launch robot:=robot.yaml checkpoint:=runs/robot demo:=demo.bag -->
  <arg name="env" default="pointmass" doc="environment: pointmass, pinpad or a scene's name (must match the checkpoint and the demo)"/>
  <arg name="scene" default="" doc="a scene env: its task file (the sim runs env scene with it)"/>
  <arg name="checkpoint" doc="checkpoint directory or run directory (its latest checkpoint)"/>
  <arg name="demo" default="" doc="demo bag to condition on, or several bags of one task comma separated (the policy takes the normalised mean of their embeddings); empty: wait for policy/set_demo or a bag played on demo_topic_prefix"/>
  <arg name="task" default="-1" doc="task of the episodes the policy runs; -1: the demo's task"/>
  <arg name="seed" default="-1" doc="reset seed of the first episode (then seed+1, ...); -1: a fresh seed from the clock (printed)"/>
  <arg name="episodes" default="1" doc="episodes to run; 0: only answer the sim (reset it yourself)"/>
  <arg name="exit_when_done" default="true" doc="end the launch after the last episode (needs episodes > 0)"/>
  <arg name="mode" default="" doc="sim mode: lockstep (the sim waits for each action) or free_running (empty: sim.yaml's, lockstep)"/>
  <arg name="rate" default="" doc="sim steps per second in free_running mode (empty: sim.yaml's, 10)"/>
  <arg name="demo_image_topic" default="" doc="image topic of a demo bag not recorded by our recorder (stock rosbag record, a camera bag); empty: the bag's only image topic"/>
  <arg name="demo_topic_prefix" default="/demo" doc="topics a demo is played on: rosbag play -p /demo BAG (our bags), or rosbag play BAG /camera/image:=/demo/image (any image bag; it takes effect when its frames stop, or on rosservice call /policy/finish_demo)"/>
  <arg name="threads" default="1" doc="torch threads of the policy (the sim uses the other core)"/>
  <arg name="precision" default="fp32" doc="arithmetic of the policy: fp32, bf16 or auto (bf16 where the CPU has avx512_bf16 or amx_bf16); any checkpoint runs in either"/>
  <arg name="stuck_timeout" default="5.0" doc="warn when the sim gives no new observation this many seconds after an action"/>
  <arg name="use_sim_time" default="true" doc="sim publishes /clock and stamps with sim time"/>
  <arg name="ns" default="sim" doc="namespace of the sim's topics and services"/>
  <arg name="base_dir" default="$(optenv PWD)" doc="relative checkpoint and demo paths (also in set_demo / load_checkpoint calls) are relative to this directory; default: where roslaunch was started"/>
  <arg name="launch_prefix" default="" doc="debug prefix for the policy node, e.g. 'gdb -ex run --args'"/>
  <arg name="robot" default="" doc="robot file: drive a robot (its camera, its commands) instead of the sim; then episodes, mode, rate and ns do not apply"/>
  <arg name="camera_topic" default="" doc="with robot: the camera topic; empty: the robot file's image_topic"/>
  <arg name="image_transport" default="raw" doc="with robot: raw or compressed"/>
  <arg name="act_rate" default="0" doc="with robot: act at most this often (Hz); 0: on every frame"/>
  <arg name="frame_timeout" default="0.5" doc="with robot: seconds without a frame while driving that send a zero command"/>
  <arg name="rviz" default="false" doc="watch the sim and the policy's status in rviz (see sim.launch)"/>

  <include unless="$(eval robot != '')" file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="$(eval 'scene' if arg('scene') else arg('env'))"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <node pkg="ssosil_learning" type="policy_node" name="policy_node" output="screen"
        required="$(eval arg('exit_when_done') and not arg('robot'))" launch-prefix="$(arg launch_prefix)">
    <rosparam file="$(find ssosil_learning)/config/policy.yaml" command="load"/>
    <param name="env" value="$(arg env)"/>
    <param name="base_dir" value="$(arg base_dir)"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="demo" value="$(arg demo)"/>
    <param name="demo_image_topic" value="$(arg demo_image_topic)"/>
    <param name="task" value="$(arg task)"/>
    <param name="seed" value="$(arg seed)" type="str"/>
    <param name="episodes" value="$(eval 0 if arg('robot') else arg('episodes'))"/>
    <param name="exit_when_done" value="$(eval arg('exit_when_done') and not arg('robot'))"/>
    <param name="demo_topic_prefix" value="$(arg demo_topic_prefix)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="precision" value="$(arg precision)"/>
    <param name="stuck_timeout" value="$(arg stuck_timeout)"/>
    <param name="sim_ns" value="$(arg ns)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="camera_topic" value="$(arg camera_topic)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <param name="rate" value="$(arg act_rate)"/>
    <param name="frame_timeout" value="$(arg frame_timeout)"/>
  </node>
</launch>
