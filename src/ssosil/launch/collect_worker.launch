<launch>
  <!-- One collection group (sim, expert, recorder, collector) for worker `worker` of
       `workers`, then, by including itself, the groups of the workers after it. Used by
       collect.launch; a multi-host launch includes it once per machine (README, "Parallel collection"). -->
  <arg name="worker" doc="index of this group, 0 ... workers - 1"/>
  <arg name="workers" doc="number of groups"/>
  <arg name="last" default="$(eval int(arg('worker')) + 1 >= int(arg('workers')))"
       doc="true: do not start the groups after this one"/>
  <arg name="env"/>
  <arg name="scene" default=""/>
  <arg name="episodes_per_task"/>
  <arg name="tasks"/>
  <arg name="seed"/>
  <arg name="out"/>
  <arg name="compression"/>
  <arg name="ns"/>
  <arg name="launch_prefix" default=""/>
  <arg name="dart_noise" default="0"/>
  <arg name="demonstrator" default="expert"/>
  <arg name="success_hold_steps" default=""/>
  <arg name="exit_when_done" default="true"/>
  <!-- One worker keeps the plain namespace and /clock; several have no shared clock (the
       sim stamps with its own simulated time in lockstep either way). -->
  <arg name="single" value="$(eval int(arg('workers')) == 1)"/>
  <arg name="group_ns" value="$(eval arg('ns') if arg('single') else arg('ns') + '/worker_' + str(arg('worker')))"/>

  <include file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="$(arg env)"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="mode" value="lockstep"/>
    <arg name="use_sim_time" value="$(arg single)"/>
    <arg name="ns" value="$(arg group_ns)"/>
    <arg name="launch_prefix" value="$(arg launch_prefix)"/>
    <arg name="success_hold_steps" value="$(arg success_hold_steps)"/>
  </include>
  <group ns="$(arg group_ns)">
    <node pkg="ssosil_sim" type="expert_node" name="expert_node" output="screen" required="true">
      <param name="dart_noise" value="$(arg dart_noise)"/>
      <param name="scene" value="$(arg scene)"/>
      <param name="demonstrator" value="$(arg demonstrator)"/>
      <param name="env" value="$(arg env)"/>
    </node>
    <!-- The demo's actions are the expert's clean actions, also when DART perturbs the
         executed ones. -->
    <node pkg="ssosil_sim" type="recorder_node" name="recorder_node" output="screen" required="true">
      <remap from="action_applied" to="expert_action"/>
      <param name="out_dir" value="$(arg out)"/>
      <param name="compression" value="$(arg compression)"/>
      <param name="source" value="$(arg demonstrator)"/>
    </node>
    <node pkg="ssosil_sim" type="collector_node" name="collector_node" output="screen"
          required="$(arg exit_when_done)">
      <param name="episodes_per_task" value="$(arg episodes_per_task)"/>
      <param name="tasks" value="$(arg tasks)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="worker" value="$(arg worker)"/>
      <param name="workers" value="$(arg workers)"/>
      <param name="barrier" value="/$(arg ns)/collection_done"/>
      <param name="stay_up" value="$(eval not arg('exit_when_done'))"/>
    </node>
  </group>

  <include unless="$(arg last)" file="$(find ssosil)/launch/collect_worker.launch">
    <arg name="worker" value="$(eval int(arg('worker')) + 1)"/>
    <arg name="workers" value="$(arg workers)"/>
    <arg name="env" value="$(arg env)"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="episodes_per_task" value="$(arg episodes_per_task)"/>
    <arg name="tasks" value="$(arg tasks)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="compression" value="$(arg compression)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="launch_prefix" value="$(arg launch_prefix)"/>
    <arg name="dart_noise" value="$(arg dart_noise)"/>
    <arg name="demonstrator" value="$(arg demonstrator)"/>
    <arg name="success_hold_steps" value="$(arg success_hold_steps)"/>
    <arg name="exit_when_done" value="$(arg exit_when_done)"/>
  </include>
</launch>
