<launch>
  <!-- The sim node in lockstep driven through ROS by the expert node, no recorder. -->
  <arg name="env" default="pointmass" doc="pointmass, pinpad or scene"/>
  <arg name="scene" default="" doc="env scene: the task file"/>
  <arg name="episodes_per_task" default="20" doc="episodes per task"/>
  <include file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="$(arg env)"/>
    <arg name="scene" value="$(arg scene)"/>
  </include>
  <group ns="sim">
    <node pkg="ssosil_sim" type="expert_node" name="expert_node" output="screen" required="true">
      <param name="scene" value="$(arg scene)"/>
    </node>
    <node pkg="ssosil_sim" type="collector_node" name="collector_node" output="screen" required="true">
      <param name="episodes_per_task" value="$(arg episodes_per_task)"/>
      <param name="wait_for_recorder" value="false"/>
    </node>
  </group>
</launch>
