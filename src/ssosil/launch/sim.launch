<launch>
  <!-- One benchmark environment. Interactive use: mode:=free_running; evaluation and
       collection use lockstep (the sim steps when the action for its observation arrives). -->
  <arg name="env" default="pointmass" doc="environment: pointmass, pinpad or scene (a scene file of your own: scene:=FILE alone is enough)"/>
  <arg name="scene" default="" doc="env scene: the task file (YAML naming an MJCF model, camera, actions, objects and tasks); it sets the image size, step limit and success rule"/>
  <arg name="mode" default="" doc="lockstep or free_running (empty: sim.yaml's, lockstep)"/>
  <arg name="rate" default="" doc="steps per second in free_running mode (empty: sim.yaml's, 10)"/>
  <arg name="initial_task" default="" doc="task to start in; -1 waits for a reset call (empty: sim.yaml's, -1)"/>
  <arg name="initial_seed" default="" doc="seed of the initial episode (empty: sim.yaml's, 0)"/>
  <arg name="use_sim_time" default="true" doc="publish /clock and stamp with sim time"/>
  <arg name="success_hold_steps" default="" doc="pointmass success: consecutive steps (0.1 s each) the agent's centre stays within the target's radius (empty: sim.yaml's, 10)"/>
  <arg name="end_on_success" default="" doc="end an episode when it succeeds; false runs every episode to the step limit (evaluation) (empty: sim.yaml's, true)"/>
  <arg name="ns" default="sim" doc="namespace of the sim's topics and services"/>
  <arg name="launch_prefix" default="" doc="debug prefix for the node, e.g. 'gdb -ex run --args'"/>
  <arg name="image_topic" default="image" doc="the camera's topic (relative: in ns); a robot stand-in publishes /camera/image_raw"/>
  <arg name="rviz" default="false" doc="watch the sim in rviz: starts state_markers_node (the scene on ns/markers) and rviz with ssosil.rviz"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <node pkg="ssosil_sim" type="sim_node" name="sim_node" output="screen" required="true"
          launch-prefix="$(arg launch_prefix)">
      <!-- Single-threaded llvmpipe renders 64x64 faster than its thread pool here. -->
      <env name="LP_NUM_THREADS" value="0"/>
      <remap from="image" to="$(arg image_topic)"/>
      <!-- The sim's defaults live in sim.yaml alone; an argument given overrides its key. -->
      <rosparam file="$(find ssosil_sim)/config/sim.yaml" command="load"/>
      <param name="env" value="$(eval 'scene' if arg('scene') else arg('env'))"/>
      <param name="scene" value="$(arg scene)"/>
      <param name="mode" value="$(arg mode)" if="$(eval arg('mode') != '')"/>
      <param name="rate" value="$(arg rate)" if="$(eval arg('rate') != '')"/>
      <param name="initial_task" value="$(arg initial_task)" if="$(eval arg('initial_task') != '')"/>
      <param name="initial_seed" value="$(arg initial_seed)" if="$(eval arg('initial_seed') != '')"/>
      <param name="success_hold_steps" value="$(arg success_hold_steps)" if="$(eval arg('success_hold_steps') != '')"/>
      <param name="end_on_success" value="$(arg end_on_success)" if="$(eval arg('end_on_success') != '')"/>
    </node>
  </group>

  <group if="$(arg rviz)">
    <node pkg="ssosil_sim" type="state_markers_node" name="state_markers_node" output="screen">
      <param name="sim_ns" value="$(arg ns)"/>
    </node>
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find ssosil)/rviz/ssosil.rviz"/>
  </group>
</launch>
