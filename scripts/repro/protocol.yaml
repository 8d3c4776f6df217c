# The experiment protocol that scripts/reproduce.py runs (README, "Reproducing the results").
# Read by repro/protocol.py, which checks every name used below against its definition.
# The order of envs, methods, variants and scales is the order of the plan and the summary.

# Training configs (scales name files in it), relative to the repository root.
config_dir: src/ssosil_learning/config

# Each env's tasks are the sim's (`rosrun ssosil_sim env_info --env NAME` lists them in id
# order); held_out and folds give them by id or by name.
envs:
  pointmass:
    # Held out of training entirely: one target object.
    held_out: [9]
    # Held-out tasks in rotation (subsets with `folds: true`): each fold trains on the tasks
    # it does not hold out; over the ten every object is held out once, each fold training
    # on nine as the headline split does. (Folds of two objects, five of them, held out
    # 0-3 % at seed 0: an object never a target in training is avoided as a distractor.)
    folds: [[0], [1], [2], [3], [4], [5], [6], [7], [8], [9]]
  pinpad:
    # Held out of training entirely: 4 of the 30 pairs.
    held_out: [5, 11, 18, 24]
    # Disjoint held-out sets of 4 pairs; the first is held_out.
    folds: [[5, 11, 18, 24], [2, 9, 16, 27], [0, 13, 21, 28]]
  reacher:
    # A scene env: the sim runs this task file, whose tasks (12 objects to reach) are the
    # env's, named here by their names.
    scene: src/ssosil_sim/scenes/reacher.yaml
    held_out: [reach_blue_disc, reach_yellow_bar]

collection:
  # Episode seeds are seed, seed + 1, ... over the tasks in order.
  seed: 0
  # Collection runs in up to this many launches, so a kill loses one chunk.
  chunks: 10
  # Datasets made earlier with the exact arguments the runner would use; each is verified
  # episode by episode before it is used, never modified.
  known_datasets:
    - {env: pointmass, episodes_per_task: 800, seed: 0, dirs: [/tmp/ssosil_collection_bench]}

# The pipeline's default k; used where no relabelling happens (100 %).
default_k: 10

# Variants are config overrides (config file header). relabels: false: the variant is never
# relabelled, so its runs have no k. fully_labelled_only: below 100 % its methods are n/a,
# for this reason. pipeline_args: further pipeline arguments: how it relabels, what its
# students train on top of the variant's overrides.
variants:
  imitation:
    overrides: [loss.contrastive_weight=0]
    relabels: false
  contrastive:
    overrides: []
  # The paper's +Aug: the contrastive teacher plus the view loss at the paper's weight; its
  # students train on the same settings.
  aug_paper:
    overrides: [loss.self_supervised_weight=0.05]
  aug:
    # This project's recipe, "(tuned)" in the method names; tuned at pointmass 15 %: the
    # teacher needs the strong view loss, augmented views of its labelled demos and weight
    # decay to stop memorising them; its students, with a pair for every demo, need
    # imitation more, unaugmented demos, and start from the encoder that relabelled them
    # (README, "Students' settings").
    overrides: [loss.self_supervised_weight=0.5, loss.augment_labelled=true,
                optim.weight_decay=1e-4]
    pipeline_args: [--student-set, loss.self_supervised_weight=0.05,
                    --student-set, loss.augment_labelled=false, --warm-start]
  # The fully labelled agent trained as long as a warm-started student has been in all
  # (its teacher's steps and its own): steps_factor multiplies the scale's steps.
  contrastive_2x:
    overrides: []
    relabels: false
    steps_factor: 2
    fully_labelled_only: the fully labelled agent at the students' steps (see 100 %)
  oracle:
    overrides: [loss.contrastive_weight=0, model.conditioning=task]
    relabels: false
    fully_labelled_only: the oracle is trained fully labelled (see 100 %)
  self:
    overrides: []
    pipeline_args: [--selection, self]

# Method -> the variant trained and the phase evaluated.
methods:
  Imitation: {variant: imitation, phase: teacher}
  +Contrastive: {variant: contrastive, phase: teacher}
  # +Contrastive trained for as many steps as a (tuned) student has had in all.
  +Contrastive (2x steps): {variant: contrastive_2x, phase: teacher}
  +Contrastive+Aug: {variant: aug_paper, phase: teacher}
  +Contrastive+Aug (tuned): {variant: aug, phase: teacher}
  +Contrastive+Relabel: {variant: contrastive, phase: student_1}
  +Contrastive+Aug+Relabel: {variant: aug_paper, phase: student_1}
  +Contrastive+Aug+Relabel (tuned): {variant: aug, phase: student_1}
  # The student on hindsight pairs: every unlabelled demo paired with itself (relabel
  # selection "self") instead of with its nearest neighbours.
  +Contrastive+Self-pairs: {variant: self, phase: student_1}
  # The bound beside the one-shot methods: the same network conditioned on the true task
  # id instead of a demo, trained fully labelled.
  Oracle: {variant: oracle, phase: teacher}

# episodes: demos per task; config: the training config ({env} is the env's name);
# steps: training steps of every phase (null: the config's); k: neighbours per unlabelled
# demo for the +Relabel methods.
scales:
  cpu:
    doc: >-
      CPU-scaled configs (config/<env>.yaml, their steps); pointmass 800 demos per task (the
      paper's 8000), pinpad 100 per task, reacher 400 per task (800 did no better at seed
      0); k 10
    episodes: {pointmass: 800, pinpad: 100, reacher: 400}
    config: "{env}.yaml"
    steps: null
    k: 10
  paper:
    doc: the paper's hyper-parameters (config/<env>_paper.yaml); datasets as cpu
    episodes: {pointmass: 800, pinpad: 100, reacher: 400}
    config: "{env}_paper.yaml"
    steps: null
    k: 10
  tiny:
    doc: "smoke test: 4 demos per task, 20 training steps, k 3"
    episodes: {pointmass: 4, pinpad: 4, reacher: 4}
    config: "{env}.yaml"
    steps: 20
    k: 3

# Per env: the labelled fractions, the methods run at each, and optionally the iterative
# relabelling study (one fraction and variant, every k, that many rounds; every student is
# evaluated in closed loop).
subsets:
  cpu:
    doc: >-
      pointmass {100, 15} % and pinpad {100, 5} % x {+Contrastive, +Contrastive+Relabel,
      +Contrastive+Self-pairs} and the oracle, seed 0, 100 trials
    envs:
      pointmass:
        fractions: [1.0, 0.15]
        methods: [+Contrastive, +Contrastive+Relabel, +Contrastive+Self-pairs, Oracle]
      pinpad:
        fractions: [1.0, 0.05]
        methods: [+Contrastive, +Contrastive+Relabel, +Contrastive+Self-pairs, Oracle]
    seeds: [0]
    trials: 100
  pointmass-cpu:
    doc: the pointmass half of cpu, with the oracle beside it
    envs:
      pointmass:
        fractions: [1.0, 0.15]
        methods: [+Contrastive, +Contrastive+Relabel, +Contrastive+Self-pairs, Oracle]
    seeds: [0]
    trials: 100
  pinpad-cpu:
    doc: the pinpad half of cpu, with the oracle beside it
    envs:
      pinpad:
        fractions: [1.0, 0.05]
        methods: [+Contrastive, +Contrastive+Relabel, +Contrastive+Self-pairs, Oracle]
    seeds: [0]
    trials: 100
  imitation-cpu:
    doc: >-
      the Imitation baseline (no contrastive loss) beside the cpu subset's +Contrastive:
      pointmass {100, 15} % and pinpad {100, 5} %, seeds 0-2, 100 trials
    envs:
      pointmass:
        fractions: [1.0, 0.15]
        methods: [Imitation]
      pinpad:
        fractions: [1.0, 0.05]
        methods: [Imitation]
    seeds: [0, 1, 2]
    trials: 100
  paper-aug-cpu:
    doc: >-
      the paper's +Aug recipe beside the tuned one: pointmass 15 % +Contrastive+Aug and its
      kNN student, seeds 0-2, 100 trials
    envs:
      pointmass:
        fractions: [0.15]
        methods: [+Contrastive+Aug, +Contrastive+Aug+Relabel]
    seeds: [0, 1, 2]
    trials: 100
  same-steps-cpu:
    doc: >-
      the fully labelled agent at the tuned students' steps: pointmass 100 % +Contrastive
      (2x steps), seeds 0-2, 100 trials
    envs:
      pointmass:
        fractions: [1.0]
        methods: [+Contrastive (2x steps)]
    seeds: [0, 1, 2]
    trials: 100
  full:
    doc: >-
      the whole protocol: pointmass {100, 30, 15, 5} % x 8 methods (the paper's and the
      tuned +Aug recipe; at 100 % also the oracle and +Contrastive at twice the steps),
      pinpad {100, 30, 10, 5} % x {+Contrastive, +Contrastive+Relabel,
      +Contrastive+Self-pairs} and the oracle, iterative relabelling (pointmass 15 %, +Aug
      (tuned), k {10, 50, 100, 200} x rounds {1, 2, 3}), seeds 0-2, 100 trials
    envs:
      pointmass:
        fractions: [1.0, 0.3, 0.15, 0.05]
        methods: [Imitation, +Contrastive, +Contrastive (2x steps), +Contrastive+Aug,
                  +Contrastive+Aug (tuned), +Contrastive+Relabel, +Contrastive+Aug+Relabel,
                  +Contrastive+Aug+Relabel (tuned), +Contrastive+Self-pairs, Oracle]
        iterative: {fraction: 0.15, variant: aug, ks: [10, 50, 100, 200], rounds: 3}
      pinpad:
        fractions: [1.0, 0.3, 0.1, 0.05]
        methods: [+Contrastive, +Contrastive+Relabel, +Contrastive+Self-pairs, Oracle]
    seeds: [0, 1, 2]
    trials: 100
  reacher-cpu:
    doc: >-
      the reacher scene: 100 % +Contrastive and the oracle, 15 % +Contrastive and the
      few-label recipe (+Contrastive+Aug+Relabel (tuned)), 400 demos per task, seeds 0-2,
      100 trials
    envs:
      reacher:
        fractions: [1.0, 0.15]
        methods: [+Contrastive, +Contrastive+Aug+Relabel (tuned), Oracle]
    seeds: [0, 1, 2]
    trials: 100
  folds:
    doc: >-
      held-out tasks in rotation, fully labelled: 100 % +Contrastive, pointmass 10 folds,
      pinpad 3 folds, seeds 0-2, 100 trials
    envs:
      pointmass:
        fractions: [1.0]
        methods: [+Contrastive]
        folds: true
      pinpad:
        fractions: [1.0]
        methods: [+Contrastive]
        folds: true
    seeds: [0, 1, 2]
    trials: 100
  folds-few:
    doc: >-
      held-out tasks in rotation, few labels: the few-label recipes (pointmass 15 %
      +Contrastive+Aug (tuned) and its kNN student, pinpad 5 % +Contrastive+Self-pairs),
      pointmass 10 folds, pinpad 3 folds, seeds 0-2, 100 trials
    envs:
      pointmass:
        fractions: [0.15]
        methods: [+Contrastive+Aug (tuned), +Contrastive+Aug+Relabel (tuned)]
        folds: true
      pinpad:
        fractions: [0.05]
        methods: [+Contrastive+Self-pairs]
        folds: true
    seeds: [0, 1, 2]
    trials: 100
  iterative:
    doc: >-
      iterative relabelling only (pointmass 15 %, +Aug (tuned), k {10, 50, 100, 200} x
      rounds {1, 2, 3}; every student evaluated), seed 0
    envs:
      pointmass:
        fractions: []
        methods: []
        iterative: {fraction: 0.15, variant: aug, ks: [10, 50, 100, 200], rounds: 3}
    seeds: [0]
    trials: 100
  tiny:
    doc: >-
      smoke test of every code path: pointmass {100, 50} % x {Imitation, +Contrastive,
      +Contrastive+Relabel} + iterative (50 %, k {3, 5}), pinpad 50 % x {+Contrastive,
      +Contrastive+Relabel}, seed 0, 4 trials
    envs:
      pointmass:
        fractions: [1.0, 0.5]
        methods: [Imitation, +Contrastive, +Contrastive+Relabel]
        iterative: {fraction: 0.5, variant: contrastive, ks: [3, 5], rounds: 2}
      pinpad:
        fractions: [0.5]
        methods: [+Contrastive, +Contrastive+Relabel]
    seeds: [0]
    trials: 4
