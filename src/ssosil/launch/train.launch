<launch>
  <!-- The whole pipeline on a demo dataset (made by collect.launch): teacher on the labelled
       split -> relabel (kNN pseudo-pairs) -> student, for `rounds` rounds; then the retrieval
       report. Re-launching resumes. rounds:=0 exit_when_done:=false trains the teacher and
       keeps the node up for `rosservice call /relabel "{k: 10, round: 1}"`.
       roslaunch ssosil train.launch env:=pointmass dataset:=$PWD/data/pm labelled_fraction:=0.15 -->
  <arg name="env" default="pointmass" doc="environment of the dataset: pointmass, pinpad or a scene file's name (e.g. reacher)"/>
  <arg name="dataset" doc="directory of demo bags"/>
  <arg name="labels" default="" doc="labels file; empty: make a split with labelled_fraction into run_dir"/>
  <arg name="labelled_fraction" default="1.0" doc="share of each training task's demos that keep their label"/>
  <arg name="split_seed" default="0" doc="seed of the split"/>
  <arg name="held_out_tasks" default="[]" doc="YAML list of task ids excluded from training, e.g. [9]"/>
  <!-- The built-ins have their own recipes; any scene env trains with config/scene.yaml. -->
  <arg name="recipe" value="$(eval arg('env') if arg('env') in ['pointmass', 'pinpad'] else 'scene')"/>
  <arg name="config" default="$(find ssosil_learning)/config/$(arg recipe).yaml" doc="trainer YAML (the built-ins' own; config/scene.yaml for any scene env)"/>
  <arg name="run_dir" default="$(arg dataset)/../runs/$(arg env)" doc="pipeline dir: teacher/, relabel_round_1/, student_1/, report/"/>
  <!-- The pipeline's settings (`rosrun ssosil_learning pipeline -h` lists each with its
       default); each given one becomes the learner's parameter of that name, an empty one
       leaves the pipeline's default. -->
  <arg name="rounds" default="" doc="students trained in turn after the teacher; 0 = the teacher only"/>
  <arg name="k" default="" doc="neighbours per unlabelled demo in each relabel"/>
  <arg name="selection" default="" doc="which neighbours become pseudo-pairs: knn (all k), mutual, propagation, kmeans or self (each unlabelled demo with itself)"/>
  <arg name="min_confidence" default="" doc="propagation / kmeans: unlabelled demos whose pseudo-task is less certain get no pair"/>
  <arg name="label_clusters" default="" doc="from round 2 (rounds:=2 or more): pseudo-label the unlabelled demos by this many clusters of the previous student's embedding, the student trains on those labels; 0 = off"/>
  <arg name="stop_on_validation_tr" default="" doc="true: end the rounds (at most `rounds`) once a student's TR@1 on the labels' validation demos is no better than its teacher's"/>
  <arg name="warm_start" default="" doc="true: each student starts from the weights of the encoder that relabelled its round instead of from scratch"/>
  <arg name="index" default="" doc="kNN index: flat (exact), ivf or hnsw (approximate, for large sets)"/>
  <arg name="ivf_lists" default="" doc="ivf: inverted lists; 0 = about 4 * sqrt(demos)"/>
  <arg name="ivf_probe" default="" doc="ivf: lists visited per query"/>
  <arg name="neighbours" default="" doc="relabel neighbour pool: unlabelled or training (unlabelled and labelled)"/>
  <arg name="teacher_steps" default="" doc="steps of the teacher, over steps:="/>
  <arg name="student_steps" default="" doc="steps of each student, over steps:="/>
  <arg name="overrides" default="[]" doc="YAML list of trainer config overrides for every phase, e.g. ['loss.self_supervised_weight=0.5']"/>
  <arg name="student_overrides" default="[]" doc="YAML list of config overrides for the students only, after overrides, e.g. ['loss.self_supervised_weight=0.05']"/>
  <arg name="steps" default="0" doc="steps of every training phase; 0 = the config's"/>
  <arg name="seed" default="-1" doc="training seed; -1 = the config's"/>
  <arg name="threads" default="0" doc="torch threads of training; 0 = the config's (2). 1 is slower on an idle machine but does not stall when another process takes a core"/>
  <arg name="workers" default="1" doc="data-parallel training processes (learner_worker_1 ... beside the learner); each phase's steps are shared, with the parameters one process would reach. Give each threads:=1 on a 2-core machine"/>
  <arg name="store" default="127.0.0.1:29500" doc="rendezvous of the workers: HOST:PORT of the learner (worker 0), or file:PATH"/>
  <arg name="exit_when_done" default="true" doc="end the launch when training finishes"/>
  <arg name="launch_prefix" default="" doc="debug prefix for the node"/>

  <!-- clear_params: a setting left out of this launch is not one an earlier launch set. -->
  <node pkg="ssosil_learning" type="learner_node" name="learner" output="screen" clear_params="true"
        required="$(arg exit_when_done)" launch-prefix="$(arg launch_prefix)">
    <param name="config" value="$(arg config)"/>
    <param name="env" value="$(arg env)"/>
    <param name="dataset" value="$(arg dataset)"/>
    <param name="labels" value="$(arg labels)"/>
    <param name="labelled_fraction" value="$(arg labelled_fraction)"/>
    <param name="split_seed" value="$(arg split_seed)"/>
    <rosparam param="held_out_tasks" subst_value="true">$(arg held_out_tasks)</rosparam>
    <param name="run_dir" value="$(arg run_dir)"/>
    <param if="$(eval arg('rounds') != '')" name="rounds" value="$(arg rounds)"/>
    <param if="$(eval arg('k') != '')" name="k" value="$(arg k)"/>
    <param if="$(eval arg('selection') != '')" name="selection" value="$(arg selection)"/>
    <param if="$(eval arg('min_confidence') != '')" name="min_confidence" value="$(arg min_confidence)"/>
    <param if="$(eval arg('label_clusters') != '')" name="label_clusters" value="$(arg label_clusters)"/>
    <param if="$(eval arg('stop_on_validation_tr') != '')" name="stop_on_validation_tr" value="$(arg stop_on_validation_tr)"/>
    <param if="$(eval arg('warm_start') != '')" name="warm_start" value="$(arg warm_start)"/>
    <param if="$(eval arg('index') != '')" name="index" value="$(arg index)"/>
    <param if="$(eval arg('ivf_lists') != '')" name="ivf_lists" value="$(arg ivf_lists)"/>
    <param if="$(eval arg('ivf_probe') != '')" name="ivf_probe" value="$(arg ivf_probe)"/>
    <param if="$(eval arg('neighbours') != '')" name="neighbours" value="$(arg neighbours)"/>
    <param if="$(eval arg('teacher_steps') != '')" name="teacher_steps" value="$(arg teacher_steps)"/>
    <param if="$(eval arg('student_steps') != '')" name="student_steps" value="$(arg student_steps)"/>
    <rosparam param="overrides" subst_value="true">$(arg overrides)</rosparam>
    <rosparam param="student_overrides" subst_value="true">$(arg student_overrides)</rosparam>
    <param name="steps" value="$(arg steps)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param name="workers" value="$(arg workers)"/>
    <param name="store" value="$(arg store)"/>
  </node>
  <include if="$(eval int(arg('workers')) > 1)" file="$(find ssosil)/launch/train_workers.launch">
    <arg name="worker" value="1"/>
    <arg name="workers" value="$(arg workers)"/>
    <arg name="learner" value="/learner"/>
    <arg name="launch_prefix" value="$(arg launch_prefix)"/>
  </include>
</launch>
