#include "ssosil_learning/relabel/relabel_settings.h"

#include <yaml-cpp/yaml.h>

#include <string>
#include <type_traits>

#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/pair_selection.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

void RelabelSettings::validate() const {
  if (k <= 0) throw ConfigError("k must be > 0, got " + std::to_string(k));
  if (!isKnnIndex(index))
    throw ConfigError(std::string("index must be ") + KNN_INDEX_NAMES + ", got '" + index + "'");
  if (ivf_lists < 0) throw ConfigError("ivf_lists must be >= 0, got " + std::to_string(ivf_lists));
  if (ivf_probe <= 0) throw ConfigError("ivf_probe must be > 0, got " + std::to_string(ivf_probe));
  if (neighbours != "unlabelled" && neighbours != "training")
    throw ConfigError("neighbours must be 'unlabelled' or 'training', got '" + neighbours + "'");
  if (!isPairSelection(selection))
    throw ConfigError(std::string("selection must be ") + PAIR_SELECTION_NAMES + ", got '" +
                      selection + "'");
  if (!(min_confidence >= 0 && min_confidence <= 1))
    throw ConfigError("min_confidence must be in [0, 1], got " + formatDouble(min_confidence));
  if (label_clusters < 0)
    throw ConfigError("label_clusters must be >= 0, got " + std::to_string(label_clusters));
}

namespace {
void emitValue(YAML::Emitter& y, double v) { y << formatDouble(v); }
template <class T>
void emitValue(YAML::Emitter& y, const T& v) {
  y << v;
}
}  // namespace

void emitRelabelSettings(YAML::Emitter& y, const RelabelSettings& s) {
  visitRelabelSettings(s, [&](const char* name, const auto& value, const char*) {
    y << YAML::Key << name << YAML::Value;
    emitValue(y, value);
  });
}

std::string relabelSettingsYaml(const RelabelSettings& s) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  emitRelabelSettings(y, s);
  y << YAML::EndMap;
  return y.c_str();
}

RelabelSettings readRelabelSettings(const YAML::Node& map) {
  RelabelSettings s;
  visitRelabelSettings(s, [&](const char* name, auto& field, const char*) {
    if (map[name]) field = map[name].template as<std::decay_t<decltype(field)>>();
  });
  return s;
}

}  // namespace ssosil_learning
