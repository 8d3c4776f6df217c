#pragma once

#include <string>

namespace YAML {
class Emitter;
class Node;
}  // namespace YAML

namespace ssosil_learning {

// What a user chooses about a relabel, declared once: RelabelRequest and PipelineOptions
// embed it, and visitRelabelSettings() lists it for every place that names a setting (the
// tools' flags, the learner's ROS parameters, relabel.yaml and the pipeline's signature).
// A new setting is a field here and a line in visitRelabelSettings(), plus its launch
// argument (train.launch passes it through).
struct RelabelSettings {
  int k = 10;                  // neighbours per unlabelled demo; 0 < k < pool size
  std::string index = "flat";  // "flat": exact (FAISS IndexFlatL2); "ivf", "hnsw": approximate
  int ivf_lists = 0;           // ivf: inverted lists; 0 = about 4 * sqrt(N)
  int ivf_probe = 16;          // ivf: lists visited per query
  std::string neighbours = "unlabelled";  // or "training" (unlabelled ∪ labelled)
  // Which nearest neighbours become pairs (pair_selection.h): "knn" (all k), "mutual",
  // "propagation", "kmeans" (these two drop queries whose pseudo-task confidence is below
  // min_confidence, so some unlabelled demos may get no pair) or "self" (each unlabelled demo
  // with itself).
  std::string selection = "knn";
  double min_confidence = 0.0;  // [0, 1]
  // > 0: pseudo-labels first (self-training's hard labels, pseudo_labels.h): the training
  // demos are clustered into this many k-means clusters of the teacher's embedding, each
  // unlabelled demo of a cluster with labelled demos takes their task, and only the demos
  // left unlabelled are queries for pairs. About four times the number of tasks.
  int label_clusters = 0;

  // Throws ConfigError "<name> must be ..." (callers prefix where the setting came from).
  void validate() const;
};

// Calls f(name, field, help) for every setting in declaration order (`S` is RelabelSettings
// or a const one). `name` is the key of YAML files and ROS parameters; a flag is "--" + name
// with '-' for '_'.
template <class S, class F>
void visitRelabelSettings(S& s, F&& f) {
  f("k", s.k, "neighbours per unlabelled demo");
  f("index", s.index, "kNN index: flat (exact), ivf or hnsw (approximate, for large sets)");
  f("ivf_lists", s.ivf_lists, "ivf: inverted lists (0: about 4 * sqrt(demos))");
  f("ivf_probe", s.ivf_probe, "ivf: lists visited per query");
  f("neighbours", s.neighbours, "neighbour pool: unlabelled or training");
  f("selection", s.selection,
    "which neighbours become pairs: knn (all k), mutual, propagation, kmeans or self (each "
    "unlabelled demo with itself)");
  f("min_confidence", s.min_confidence,
    "propagation / kmeans: unlabelled demos whose pseudo-task is less certain get no pair");
  f("label_clusters", s.label_clusters,
    "pseudo-label the unlabelled demos by this many clusters of the teacher's embedding first "
    "(0: off; a pipeline does it from round 2)");
}

// Every setting as a key and its value, into the open map of `y`.
void emitRelabelSettings(YAML::Emitter& y, const RelabelSettings& s);
// The same as a YAML map of its own (what two relabels must share to be the same one).
std::string relabelSettingsYaml(const RelabelSettings& s);
// The settings of a map written so: a key it lacks (a setting added since) is the default.
// Throws YAML::Exception on a value of the wrong type.
RelabelSettings readRelabelSettings(const YAML::Node& map);

}  // namespace ssosil_learning
