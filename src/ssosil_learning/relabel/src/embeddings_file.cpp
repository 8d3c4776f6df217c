#include "ssosil_learning/relabel/embeddings_file.h"

#include <map>
#include <utility>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

void writeEmbeddingsCsv(const std::string& path, const DemoDataset& dataset,
                        const std::vector<std::size_t>& episodes, const std::vector<float>& z,
                        int dim, const LabelSet* labels, const std::vector<int>& true_tasks) {
  if (dim <= 0 || z.size() != episodes.size() * static_cast<std::size_t>(dim))
    throw LearningError("writeEmbeddingsCsv: embeddings are not episodes x dim");
  std::map<std::string, std::pair<std::string, int>> split;  // file -> (split, label)
  if (labels) {
    for (const auto& l : labels->labelled) split[l.file] = {"labelled", l.task_id};
    for (const auto& f : labels->unlabelled) split[f] = {"unlabelled", -1};
    for (const auto& l : labels->validation) split[l.file] = {"validation", -1};
    for (const auto& l : labels->held_out) split[l.file] = {"held_out", -1};
  }
  BlockWriter out(path);
  std::string& buf = out.buffer();
  buf = "row,episode,file,split,label,true_task";
  for (int c = 0; c < dim; ++c) buf += ",z_" + std::to_string(c);
  buf += '\n';
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const std::size_t e = episodes[i];
    const std::string& file = dataset.episode(e).file;
    const auto it = split.find(file);
    appendInt(buf, static_cast<long long>(i));
    buf += ',';
    appendInt(buf, static_cast<long long>(e));
    buf += ',';
    buf += csvField(file);
    buf += ',';
    buf += it != split.end() ? it->second.first : (labels ? "unused" : "");
    buf += ',';
    appendInt(buf, it != split.end() ? it->second.second : -1);
    buf += ',';
    appendInt(buf, e < true_tasks.size() ? true_tasks[e] : -1);
    for (int c = 0; c < dim; ++c) {
      buf += ',';
      appendFloat(buf, z[i * dim + c]);
    }
    buf += '\n';
    out.flushIfFull();
  }
  out.close();
}

}  // namespace ssosil_learning
