<launch>
  <!-- Collects a demo dataset: the scripted expert drives the sim in lockstep, the recorder
       writes one bag per episode to `out`, and the launch ends when all episodes are done.
       roslaunch ssosil collect.launch env:=pointmass episodes_per_task:=10 out:=data/pm
       With workers:=N, N sim/expert/recorder groups (namespaces ns/worker_0 ... ns/worker_N-1)
       share the episodes and write into the one `out` and its index.csv; the bags are
       byte-identical to those of one worker (a bag depends only on its task and seed). -->
  <arg name="env" default="pointmass" doc="environment: pointmass, pinpad or scene (scene:=FILE alone is enough)"/>
  <arg name="scene" default="" doc="env scene: the task file; the generic expert drives its effector to each task's goal"/>
  <arg name="episodes_per_task" default="2" doc="demos recorded per task (>= 1)"/>
  <arg name="tasks" default="all" doc="'all' or a comma list of task ids"/>
  <arg name="seed" default="0" doc="seed of the first episode; later episodes use seed+1, ..."/>
  <arg name="out" doc="output directory for the bags and index.csv (created if missing)"/>
  <arg name="compression" default="lz4" doc="bag compression: lz4, bz2 or none"/>
  <arg name="ns" default="sim" doc="namespace of the sim's topics and services (with workers > 1, of their groups)"/>
  <arg name="workers" default="1" doc="parallel collection groups (>= 1); worker i records the episodes whose index is i modulo workers"/>
  <arg name="launch_prefix" default="" doc="debug prefix for the sim node"/>
  <arg name="dart_noise" default="0" doc="DART: noise on the executed action (pointmass: stddev in action units; pinpad: probability of a random move), in [0, 1]; the bags record the expert's clean action"/>
  <arg name="demonstrator" default="expert" doc="who acts: expert, or another demonstrator (pointmass: other_gains, slow, hesitant, detour, teleop, edge, varied_end; pinpad: slow, hesitant, detour; env_info lists them); recorded as each bag's source"/>
  <arg name="success_hold_steps" default="" doc="pointmass success: consecutive steps on the target that end an episode (empty: sim.yaml's, 10)"/>
  <arg name="exit_when_done" default="true" doc="end the whole launch when collection finishes"/>

  <include file="$(find ssosil)/launch/collect_worker.launch">
    <arg name="worker" value="0"/>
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
