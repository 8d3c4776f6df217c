<launch>
  <!-- Closed-loop evaluation: the sim in lockstep driven by evaluator_node, which owns the
       policy. Per seed, `trials` episodes on training tasks and `trials` on held-out tasks,
       each conditioned on a demo never used in training (the labels file's validation and
       held_out sections) and reset with a fresh seed. Writes results.md, summary.csv,
       trials.csv and results.json to `out` (videos:=N: rollout videos in out/videos/); the
       launch ends when the evaluation does.
         roslaunch ssosil eval.launch checkpoint:=runs/pointmass_teacher dataset:=data/pointmass
       Random baseline: policy:=random (no checkpoint needed). -->
  <arg name="env" default="pointmass" doc="environment: pointmass, pinpad or a scene's name (then give scene)"/>
  <arg name="scene" default="" doc="a scene env: its task file (the sim runs env scene with it)"/>
  <arg name="policy" default="checkpoint" doc="checkpoint (the one-shot policy) or random (uniform random actions, the baseline)"/>
  <arg name="checkpoint" default="" doc="checkpoint or run dir; a comma list gives one per seed"/>
  <arg name="dataset" doc="directory of demo bags the labels file describes"/>
  <arg name="labels" default="$(arg dataset)/labels.yaml" doc="labels file: its validation + held_out demos condition the policy"/>
  <arg name="demos" default="" doc="a directory of demos to condition on instead of the labels file's (another demonstrator's, your own): each successful demo of a held-out task conditions held-out trials, of any other task training-task trials"/>
  <arg name="trials" default="100" doc="episodes per seed on training tasks, and as many on held-out tasks"/>
  <arg name="seeds" default="0,1,2" doc="evaluation seeds, comma separated (task order, demo choice, reset seeds)"/>
  <arg name="out" default="$(arg dataset)/../eval/$(arg env)_$(arg policy)" doc="output directory of the result files"/>
  <arg name="threads" default="1" doc="torch threads of the policy (the sim uses the other core)"/>
  <arg name="precision" default="fp32" doc="arithmetic of the policy: fp32, bf16 or auto (bf16 where the CPU has avx512_bf16 or amx_bf16); any checkpoint runs in either"/>
  <arg name="episode_timeout" default="30.0" doc="wall seconds one episode may take before it counts as failed"/>
  <arg name="success_hold_steps" default="" doc="pointmass success: consecutive steps the agent stays on the target (empty: sim.yaml's, 10)"/>
  <arg name="videos" default="0" doc="rollout videos (the demo beside the rollout, WebM) of the first N successful and N failed trials per group of the first seed, in out/videos/"/>
  <arg name="demos_per_trial" default="1" doc="demos of the trial's task that condition each trial together (the normalised mean of their embeddings); the first is the one a single-demo evaluation draws"/>
  <arg name="ns" default="sim" doc="namespace of the sim's topics and services"/>
  <arg name="base_dir" default="$(optenv PWD)" doc="relative checkpoint, dataset, labels and out paths are relative to this directory; default: where roslaunch was started"/>
  <arg name="launch_prefix" default="" doc="debug prefix for the evaluator node"/>

  <include file="$(find ssosil)/launch/sim.launch">
    <arg name="env" value="$(eval 'scene' if arg('scene') else arg('env'))"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="mode" value="lockstep"/>
    <arg name="use_sim_time" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="success_hold_steps" value="$(arg success_hold_steps)"/>
    <!-- Every trial runs to the step limit: success (the rule met at some step) is the same
         as when the episode ends there, and "ends on the target" is read off the same trial. -->
    <arg name="end_on_success" value="false"/>
  </include>
  <node pkg="ssosil_learning" type="evaluator_node" name="evaluator_node" output="screen"
        required="true" launch-prefix="$(arg launch_prefix)">
    <param name="env" value="$(arg env)"/>
    <param name="base_dir" value="$(arg base_dir)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="checkpoint" value="$(arg checkpoint)" type="str"/>
    <param name="dataset" value="$(arg dataset)"/>
    <param name="labels" value="$(arg labels)"/>
    <param name="demos" value="$(arg demos)"/>
    <param name="trials" value="$(arg trials)"/>
    <param name="seeds" value="$(arg seeds)" type="str"/>
    <param name="out" value="$(arg out)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="precision" value="$(arg precision)"/>
    <param name="episode_timeout" value="$(arg episode_timeout)"/>
    <param name="sim_ns" value="$(arg ns)"/>
    <param name="videos" value="$(arg videos)"/>
    <param name="demos_per_trial" value="$(arg demos_per_trial)"/>
  </node>
</launch>
