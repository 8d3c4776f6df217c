// The relabel settings are declared once: the visitor lists every field, the YAML record
// round-trips, and a record made before a setting existed reads it at its default.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <type_traits>

#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/relabel/relabel_settings.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

// Each field set through the visitor to a value unlike its default.
RelabelSettings changedThroughTheVisitor() {
  RelabelSettings s;
  visitRelabelSettings(s, [](const char*, auto& field, const char*) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, std::string>)
      field += "_x";
    else
      field = field + T(3);
  });
  return s;
}

std::string yamlOf(const RelabelSettings& s) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  emitRelabelSettings(y, s);
  y << YAML::EndMap;
  return y.c_str();
}

TEST(RelabelSettings, TheVisitorReachesEveryField) {
  const RelabelSettings d, c = changedThroughTheVisitor();
  // A field the visitor missed would still hold its default.
  EXPECT_NE(c.k, d.k);
  EXPECT_NE(c.index, d.index);
  EXPECT_NE(c.ivf_lists, d.ivf_lists);
  EXPECT_NE(c.ivf_probe, d.ivf_probe);
  EXPECT_NE(c.neighbours, d.neighbours);
  EXPECT_NE(c.selection, d.selection);
  EXPECT_NE(c.min_confidence, d.min_confidence);
  EXPECT_NE(c.label_clusters, d.label_clusters);
  std::set<std::string> names;
  visitRelabelSettings(d, [&](const char* name, const auto&, const char* help) {
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
    EXPECT_GT(std::string(help).size(), 5u) << name;
  });
  EXPECT_EQ(names.size(), 8u);
}

TEST(RelabelSettings, TheRecordRoundTripsAndAMissingKeyIsTheDefault) {
  RelabelSettings s;
  s.k = 7;
  s.index = "ivf";
  s.ivf_lists = 12;
  s.selection = "self";
  s.min_confidence = 0.3;
  s.label_clusters = 52;
  EXPECT_EQ(yamlOf(readRelabelSettings(YAML::Load(yamlOf(s)))), yamlOf(s));
  YAML::Node old = YAML::Load(yamlOf(s));
  old.remove("label_clusters");
  old.remove("ivf_lists");
  const RelabelSettings r = readRelabelSettings(old);
  EXPECT_EQ(r.label_clusters, 0);
  EXPECT_EQ(r.ivf_lists, 0);
  EXPECT_EQ(r.k, 7);
  EXPECT_EQ(r.selection, "self");
  EXPECT_EQ(r.min_confidence, 0.3);
  old["k"] = "many";
  EXPECT_THROW(readRelabelSettings(old), YAML::Exception);
}

TEST(RelabelSettings, ValidateNamesTheSettingAndCallersTheirPrefix) {
  RelabelSettings s;
  s.ivf_lists = -1;
  try {
    s.validate();
    ADD_FAILURE() << "ivf_lists -1 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ivf_lists must be >= 0", 0), 0u) << e.what();
  }
  PipelineOptions p;
  p.dir = "/tmp/unused";
  p.selection = "nearest";
  try {
    p.validate();
    ADD_FAILURE() << "selection 'nearest' was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("pipeline: selection must be", 0), 0u) << e.what();
  }
}

// The pipeline's settings are its own and every relabel setting, each once.
TEST(RelabelSettings, ThePipelineListsItsOwnThenTheRelabelSettings) {
  std::set<std::string> names;
  const PipelineOptions p;
  visitPipelineSettings(p, [&](const char* name, const auto&, const char*) {
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
  });
  for (const char* n : {"rounds", "teacher_steps", "student_steps", "stop_on_validation_tr",
                        "warm_start", "k", "ivf_lists", "label_clusters"})
    EXPECT_EQ(names.count(n), 1u) << n;
  EXPECT_EQ(names.size(), 13u);
}

}  // namespace
}  // namespace ssosil_learning
