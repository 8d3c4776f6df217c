#pragma once

namespace ssosil_learning {

// What the model needs to know about the data; recorded in every checkpoint's meta.yaml.
struct ModelIo {
  int image_size = 64;  // side of the square frames the network sees
  int action_dim = 2;   // continuous action size (pointmass 2)
  bool discrete = false;
  int num_classes = 0;  // discrete action classes (pinpad 5)
  int num_tasks = 0;    // task ids the oracle (model.conditioning: task) embeds; else 0
  int outDim() const { return discrete ? num_classes : action_dim; }
};

}  // namespace ssosil_learning
