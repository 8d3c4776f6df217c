<launch>
  <!-- Workers `worker` ... `workers`-1 of a data-parallel train.launch: learner nodes that
       share the parameters of the learner `learner` (its ~options_from) and train each phase
       it trains with it; then, by including itself, the workers after this one. -->
  <arg name="worker" doc="index of this worker, 1 ... workers - 1"/>
  <arg name="workers" doc="number of workers, the learner (worker 0) included"/>
  <arg name="learner" default="/learner" doc="the learner node (worker 0) whose parameters are shared"/>
  <arg name="launch_prefix" default=""/>
  <!-- Not required: a worker ends as soon as the learner's last phase does, while the
       learner still writes its report; a worker that fails stops the learner's training. -->
  <node pkg="ssosil_learning" type="learner_node" name="learner_worker_$(arg worker)"
        output="screen" launch-prefix="$(arg launch_prefix)">
    <param name="options_from" value="$(arg learner)"/>
    <param name="rank" value="$(arg worker)"/>
  </node>
  <include unless="$(eval int(arg('worker')) + 1 >= int(arg('workers')))"
           file="$(find ssosil)/launch/train_workers.launch">
    <arg name="worker" value="$(eval int(arg('worker')) + 1)"/>
    <arg name="workers" value="$(arg workers)"/>
    <arg name="learner" value="$(arg learner)"/>
    <arg name="launch_prefix" value="$(arg launch_prefix)"/>
  </include>
</launch>
