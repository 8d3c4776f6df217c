<launch>
  <!-- Collects a demo dataset: the scripted expert drives the sim in lockstep, the recorder
       writes one bag per episode to `out`, and the launch ends when all episodes are done.
       roslaunch ssosil collect.launch env:=pointmass episodes_per_task:=10 out:=data/pm -->
  <arg name="env" default="pointmass" doc="environment: pointmass or pinpad"/>
  <arg name="episodes_per_task" default="2" doc="demos recorded per task (>= 1)"/>
  <arg name="tasks" default="all" doc="'all' or a comma list of task ids"/>
  <arg name="seed" default="0" doc="seed of the first episode; later episodes use seed+1, ..."/>
  <arg name="out" doc="output directory for the bags and index.csv (created if missing)"/>
  <arg name="compression" default="lz4" doc="bag compression: lz4, bz2 or none"/>
  <arg name="ns" default="sim" doc="namespace of the sim's topics and services"/>
  <arg name="launch_prefix" default="" doc="debug prefix for the sim node"/>
  <arg name="dart_noise" default="0" doc="DART: noise on the executed action (pointmass: stddev in action units; pinpad: probability of a random move), in [0, 1]; the bags record the expert's clean action"/>
  <arg name="success_hold_steps" default="10" doc="pointmass success: consecutive steps on the target that end an episode"/>
  <arg name="exit_when_done" default="true" doc="end the whole launch when collection finishes"/>

  <include file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="$(arg env)"/>
    <arg name="mode" value="lockstep"/>
    <arg name="use_sim_time" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="launch_prefix" value="$(arg launch_prefix)"/>
    <arg name="success_hold_steps" value="$(arg success_hold_steps)"/>
  </include>
  <group ns="$(arg ns)">
    <node pkg="ssosil_sim" type="expert_node" name="expert_node" output="screen" required="true">
      <param name="dart_noise" value="$(arg dart_noise)"/>
    </node>
    <!-- The demo's actions are the expert's clean actions, also when DART perturbs the
         executed ones. -->
    <node pkg="ssosil_sim" type="recorder_node" name="recorder_node" output="screen" required="true">
      <remap from="action_applied" to="expert_action"/>
      <param name="out_dir" value="$(arg out)"/>
      <param name="compression" value="$(arg compression)"/>
    </node>
    <node pkg="ssosil_sim" type="collector_node" name="collector_node" output="screen"
          required="$(arg exit_when_done)">
      <param name="episodes_per_task" value="$(arg episodes_per_task)"/>
      <param name="tasks" value="$(arg tasks)"/>
      <param name="seed" value="$(arg seed)"/>
    </node>
  </group>
</launch>
