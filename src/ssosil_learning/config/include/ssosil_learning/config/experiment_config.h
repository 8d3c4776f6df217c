#pragma once

#include <string>
#include <vector>

namespace ssosil_learning {

// Architecture of the one-shot model. Everything here is baked into a checkpoint: a resume
// or an Embedder refuses a checkpoint whose model section differs.
struct ModelConfig {
  int frame_stack = 2;  // policy input: the last frame_stack frames, frame 0 repeated at start
  int image_size = 0;   // square side the network sees; 0 = the dataset's own size
  // Frame encoder: 5 conv layers (3x3, padding 1, ReLU). A stride-2 first conv: stride 1 is
  // very slow in Debian's libtorch 1.13 on this CPU.
  std::vector<int> conv_channels = {32, 64, 64, 128, 128};
  std::vector<int> conv_strides = {2, 2, 2, 1, 1};
  int feature_dim = 128;   // frame feature after the CNN's flatten + linear
  int embedding_dim = 64;  // z
  int hidden = 128;        // policy MLP width
  int film_blocks = 3;     // FiLM blocks of the policy MLP
  bool conv_film = false;  // z also modulates the last 3 conv layers (policy pass only)
  // One CNN for the policy's states and the demo encoder's frames (the paper's); false
  // gives the demo encoder a CNN of its own, so the contrastive loss does not shape the
  // features the policy acts on.
  bool shared_frame_encoder = true;
  // Centred pixels (x - 0.5) are multiplied by this before the first conv. Pointmass frames
  // are a mid-grey floor with a few small objects, so at 1 the first activations are tiny
  // and imitation sat at the predict-the-mean loss for thousands of steps.
  double input_scale = 1.0;
  // Start every FiLM layer (conv and MLP) at the identity (gamma = beta = 0): random FiLM
  // weights perturb every feature by a random z-dependent amount before z means anything.
  bool film_zero_init = false;
  // What z comes from: "demo" (the one-shot policy: the demo encoder) or "task" (the oracle
  // baseline: a learned embedding of the true task id, trained on labelled demos only; it
  // bounds what the one-shot policy can reach with the same data, network and budget).
  std::string conditioning = "demo";
  // "final_frame" (pointmass), "transformer" or "compositional" (pinpad).
  std::string demo_encoder = "final_frame";
  int transformer_layers = 2;
  int transformer_heads = 2;
  int d_model = 64;
  // Transformer tokens per demo segment, evenly spaced with both ends kept; 1 = its last frame
  // only; 0 = all.
  int max_demo_frames = 0;
  int status_rows = 2;  // pinpad status bar height (compositional encoder only)

  void validate() const;  // throws ConfigError naming the key ("model.<key>")
  bool operator==(const ModelConfig& o) const;
  bool operator!=(const ModelConfig& o) const { return !(*this == o); }
};

// Random resized crop, flips and pixel noise for the self-supervised views.
struct AugmentConfig {
  double crop_scale_min = 0.6;  // crop area, share of the image
  double crop_scale_max = 1.0;
  double crop_ratio_min = 0.75;  // crop aspect ratio w/h
  double crop_ratio_max = 4.0 / 3.0;
  double hflip_prob = 0.5;
  double vflip_prob = 0.5;
  double noise_std = 0.0;  // additive Gaussian pixel noise, in 0-255 pixel units

  void validate() const;
};

struct LossConfig {
  double contrastive_weight = 10.0;  // InfoNCE on z; 0 = "Imitation" variant
  double temperature = 0.1;
  double self_supervised_weight = 0.0;  // InfoNCE on two augmented views; 0 = off
  double pseudo_pair_weight = 0.5;      // student: imitation on kNN pseudo-pairs
  // Each labelled pair's conditioning demo as an augmented view (the augment draws), so a
  // few labelled demos are harder to memorise.
  bool augment_labelled = false;
  // Share of a step's labelled tasks (and pseudo pairs) recoloured: one random hue rotation
  // for a task's conditioning demos and the states they are imitated on alike, so the pair
  // stays one task while its object takes a colour the dataset may not have.
  double hue_rotation = 0.0;
  AugmentConfig augment;

  void validate() const;
};

struct OptimConfig {
  int batch_size = 64;  // labelled pairs per step
  // Pairs are drawn in same-task groups of this size with distinct conditioning demos, so
  // InfoNCE finds positives among the batch's z(a) alone (one embedding per pair).
  int pairs_per_task = 2;
  int samples_per_pair = 1;    // timesteps of demo B imitated per pair
  int ssl_batch_size = 32;     // demos per self-supervised batch (two views each)
  int pseudo_batch_size = 32;  // pseudo-pairs per step (student)
  double lr = 1e-3;
  int warmup_steps = 4000;    // linear warm-up from 0
  bool cosine_decay = false;  // cosine from lr to min_lr_ratio*lr at `steps`
  double min_lr_ratio = 0.0;
  double grad_clip_norm = 0.0;  // 0 = no clipping
  double weight_decay = 0.0;    // Adam's L2 term

  void validate() const;
};

struct ExperimentConfig {
  std::string env = "pointmass";  // must match the dataset's env
  std::string phase = "teacher";  // shown in progress ("teacher", "student_1", ...)
  unsigned seed = 0;
  int threads = 2;             // torch::set_num_threads at start
  std::string device = "cpu";  // "cpu" or "cuda[:N]"
  // Arithmetic of the convolutions and linear layers: "fp32", "bf16" (weights stay fp32;
  // needs a CPU with avx512_bf16 or amx_bf16) or "auto" (bf16 where the CPU has it).
  std::string precision = "fp32";
  std::string dataset_dir;
  std::string labels_file;
  // The robot file of a dataset recorded from a robot's own topics (its camera, its
  // geometry_msgs/Twist or std_msgs/Float64MultiArray commands); empty: ssosil_msgs/Action.
  std::string robot_file;
  std::string run_dir;
  int steps = 200000;
  int checkpoint_every = 500;  // 0 = only at the end
  int keep_checkpoints = 0;    // newest N checkpoints kept; 0 = all
  double log_every_seconds = 5.0;
  int metrics_every = 10;  // metrics.csv row every N steps
  bool resume = true;      // continue from run_dir/latest when it exists
  // Weights to start from (a checkpoint or run dir; not its optimizer state or step) when
  // there is nothing to resume; empty: a random initialisation.
  std::string init_checkpoint;
  std::string plot_script;  // empty = find scripts/plot_losses.py; "none" = no plot
  ModelConfig model;
  LossConfig loss;
  OptimConfig optim;

  void validate() const;  // throws ConfigError naming the key
};

// YAML I/O. Unknown keys and out-of-range values throw ConfigError naming the key.
ExperimentConfig loadExperimentConfig(const std::string& path);
ExperimentConfig experimentConfigFromYaml(const std::string& yaml_text);
std::string experimentConfigToYaml(const ExperimentConfig& config);
void saveExperimentConfig(const ExperimentConfig& config, const std::string& path);  // atomic
// "optim.lr=3e-4", "loss.contrastive_weight=0", "model.conv_channels=[16,32,32,64,64]".
void applyOverride(ExperimentConfig& config, const std::string& key_equals_value);

}  // namespace ssosil_learning
