<launch>
  <!-- Drive the sim from the keyboard (the terminal roslaunch runs in), in lockstep:
         roslaunch ssosil teleop.launch env:=pinpad task:=7 seed:=100 record:=true out:=$PWD/data/teleop
       Pointmass: arrows or WASD push (the sim waits for the first key), space lets go;
       pinpad: one cell per key press, space waits a step. r starts a new episode (the next
       seed), q quits. With record:=true every finished episode becomes a demo bag in `out`. -->
  <arg name="env" default="pointmass" doc="environment: pointmass, pinpad or scene (scene:=FILE alone is enough)"/>
  <arg name="scene" default="" doc="env scene: the task file (its teleop entry maps the keys)"/>
  <arg name="task" default="0" doc="task of every episode"/>
  <arg name="seed" default="0" doc="seed of the first episode; r starts the next with seed+1, ..."/>
  <arg name="record" default="false" doc="record one demo bag per finished episode into `out`"/>
  <arg name="out" default="" doc="directory of the recorded bags and index.csv (absolute; created if missing); needed with record:=true"/>
  <arg name="compression" default="lz4" doc="bag compression: lz4, bz2 or none"/>
  <arg name="rviz" default="false" doc="watch the sim in rviz (see sim.launch)"/>
  <arg name="key_source" default="tty" doc="tty (the terminal), stdin, or topic (std_msgs/String on /teleop/keys, e.g. 'd d w')"/>
  <arg name="rate" default="10" doc="pointmass: actions (steps) per second"/>
  <arg name="hold_seconds" default="0.25" doc="pointmass: a key counts as held this long after its last press (terminals send repeats, not releases)"/>
  <arg name="force" default="1.0" doc="pointmass: force per axis of a held key, in (0, 1]"/>
  <arg name="success_hold_steps" default="" doc="pointmass success: consecutive steps on the target that end an episode (empty: sim.yaml's, 10)"/>
  <arg name="ns" default="sim" doc="namespace of the sim's topics and services"/>

  <include file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="$(arg env)"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="mode" value="lockstep"/>
    <arg name="use_sim_time" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="success_hold_steps" value="$(arg success_hold_steps)"/>
  </include>
  <node pkg="ssosil_sim" type="teleop_node" name="teleop_node" output="screen" required="true">
    <param name="env" value="$(eval 'scene' if arg('scene') else arg('env'))"/>
    <param name="scene" value="$(arg scene)"/>
    <param name="sim_ns" value="$(arg ns)"/>
    <param name="key_source" value="$(arg key_source)"/>
    <param name="task" value="$(arg task)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="hold_seconds" value="$(arg hold_seconds)"/>
    <param name="force" value="$(arg force)"/>
    <!-- The first episode starts only once the recorder listens, so it is recorded whole. -->
    <param name="wait_for_recorder" value="$(arg record)"/>
  </node>
  <group if="$(arg record)" ns="$(arg ns)">
    <node pkg="ssosil_sim" type="recorder_node" name="recorder_node" output="screen" required="true">
      <param name="out_dir" value="$(arg out)"/>
      <param name="compression" value="$(arg compression)"/>
      <param name="source" value="teleop"/>
    </node>
  </group>
</launch>
