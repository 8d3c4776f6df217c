#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/encoder_view.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// Every file under `dir` (relative name -> bytes): what "untouched" is checked against.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::readBinary(e.path());
  return out;
}

// Names in `dir` containing `part` (staging leftovers).
std::vector<std::string> entriesWith(const fs::path& dir, const std::string& part) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos)
      out.push_back(e.path().filename().string());
  return out;
}

// A synthetic dataset (4 tasks x 6 demos, half labelled) and a teacher trained on it once for
// the whole suite: <pipeline>/teacher.
class RelabelerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    testing_data::SyntheticSpec spec;
    spec.labelled_fraction = 0.5;  // 3 labelled + 3 unlabelled demos per task
    data_ = new testing_data::Synthetic(testing_data::makeSynthetic(spec));
    teacher_root_ = new test::TempDir();
    ExperimentConfig cfg = testing_data::tinyConfig();
    cfg.steps = 200;
    cfg.run_dir = teacher_root_->file("teacher");
    Trainer trainer(cfg, data_->dataset, data_->labels);
    trainer.run({});
  }
  static void TearDownTestSuite() {
    delete teacher_root_;
    delete data_;
  }

  void SetUp() override {
    // A fresh pipeline dir per test, holding a copy of the suite's teacher.
    fs::copy(teacher_root_->file("teacher"), dir_.file("teacher"),
             fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  }

  // Round r's files in this pipeline dir, relabelled with the encoder trained before it.
  RelabelRequest request(int k, int round = 1) const {
    RelabelRequest r;
    r.k = k;
    r.round = round;
    r.out_dir = dir_.file("relabel_round_" + std::to_string(round));
    r.teacher_checkpoint =
        dir_.file(round == 1 ? std::string("teacher") : "student_" + std::to_string(round - 1));
    return r;
  }

  RelabelHooks hooks() const {
    RelabelHooks h;
    const std::vector<int> tasks = data_->tasks;
    h.true_tasks = [tasks](const DemoDataset&) { return tasks; };  // in memory: no bags
    h.git_commit = "feedbeef";
    return h;
  }

  static testing_data::Synthetic* data_;
  static test::TempDir* teacher_root_;
  test::TempDir dir_;
};

testing_data::Synthetic* RelabelerTest::data_ = nullptr;
test::TempDir* RelabelerTest::teacher_root_ = nullptr;

}  // namespace

// Hand-made 1-D embedding: 0 (L, task 0), 0.1 (task 0), 0.25 (task 0), 5.0 (L, task 1),
// 5.2 (task 1), 0.45 (task 1, an outlier near task 0). L = labelled.
TEST(PseudoPairs, HandMadeEmbeddingGivesHandComputedPairsAndTr) {
  const std::vector<float> z = {0.0f, 0.1f, 0.25f, 5.0f, 5.2f, 0.45f};
  const std::vector<std::size_t> episodes = {10, 11, 12, 13, 14, 15};
  const std::vector<bool> unlabelled = {false, true, true, false, true, true};
  std::vector<int> tasks(16, -1);
  tasks[10] = tasks[11] = tasks[12] = 0;
  tasks[13] = tasks[14] = tasks[15] = 1;

  RelabelRequest req;
  req.out_dir = req.teacher_checkpoint = "unused";
  req.report_ks = {1, 2, 50};
  // Pool = unlabelled {0.1, 0.25, 5.2, 0.45}. k = 1: 11->12, 12->11, 14->15, 15->12.
  req.k = 1;
  PseudoPairs pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(pp.pairs, (Pairs{{11, 12}, {12, 11}, {14, 15}, {15, 12}}));
  EXPECT_EQ(pp.ranks, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_NEAR(pp.distances[0], 0.15f * 0.15f, 1e-6);
  EXPECT_NEAR(pp.distances[2], 4.75f * 4.75f, 1e-3);
  EXPECT_EQ(pp.pool_size, 4u);
  EXPECT_EQ(pp.search_k, 3);  // the report's k = 50, capped at pool - 1
  // Same task: (11,12) (12,11) (14,15) yes, (15,12) no.
  EXPECT_DOUBLE_EQ(pseudoPairPrecision(pp.pairs, tasks), 0.75);

  // k = 2: 11->{12, 15} 1/2; 12->{11, 15} 1/2; 14->{15, 12} 1/2; 15->{12, 11} 0.
  req.k = 2;
  pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(
      pp.pairs,
      (Pairs{{11, 12}, {11, 15}, {12, 11}, {12, 15}, {14, 15}, {14, 12}, {15, 12}, {15, 11}}));
  EXPECT_DOUBLE_EQ(pseudoPairPrecision(pp.pairs, tasks), 3.0 / 8.0);
  // TR@k of the queries: k=1 3/4; k=2 3/8; k=3 (capped from 50): every query 1/3.
  const auto tr = queryRetrievalScores(pp, tasks, req.report_ks);
  ASSERT_EQ(tr.size(), 3u);
  EXPECT_EQ(tr[0].first, 1);
  EXPECT_DOUBLE_EQ(tr[0].second, 0.75);
  EXPECT_EQ(tr[1].first, 2);
  EXPECT_DOUBLE_EQ(tr[1].second, 0.375);
  EXPECT_EQ(tr[2].first, 3);
  EXPECT_DOUBLE_EQ(tr[2].second, 1.0 / 3.0);

  // Pool = unlabelled + labelled, queries still the unlabelled: 11->10, 12->11, 14->13, 15->12.
  req.k = 1;
  req.neighbours = "training";
  pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(pp.pairs, (Pairs{{11, 10}, {12, 11}, {14, 13}, {15, 12}}));
  EXPECT_EQ(pp.pool_size, 6u);
  EXPECT_DOUBLE_EQ(pseudoPairPrecision(pp.pairs, tasks), 0.75);

  // The approximate index finds the same pairs on this easy set.
  req.neighbours = "unlabelled";
  req.index = "ivf";
  req.ivf_lists = 1;
  pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(pp.pairs, (Pairs{{11, 12}, {12, 11}, {14, 15}, {15, 12}}));

  // k must leave a neighbour besides the demo itself.
  req.index = "flat";
  req.k = 4;
  EXPECT_THROW(makePseudoPairs(z, 1, episodes, unlabelled, req), ConfigError);
}

// Pseudo-labels first: the demos a cluster labels leave the queries and enter the labels
// file the student trains on. One cluster: every unlabelled demo takes the labelled demos'
// majority task (3 of each of 4 tasks: the tie goes to task 0).
TEST_F(RelabelerTest, LabelClustersPseudoLabelAndPairTheRest) {
  RelabelRequest req = request(2);
  req.label_clusters = 1;
  const RelabelResult one = relabel(req, *data_->dataset, data_->labels, hooks());
  EXPECT_EQ(one.num_pseudo_labelled, 12u);
  EXPECT_TRUE(one.pairs.empty());
  EXPECT_DOUBLE_EQ(one.pseudo_label_accuracy, 3.0 / 12);  // the 3 unlabelled demos of task 0
  const LabelSet all = LabelSet::load(one.labels_file);
  EXPECT_TRUE(all.unlabelled.empty());
  ASSERT_EQ(all.labelled.size(), 24u);
  std::set<std::string> was_labelled;
  for (const auto& l : data_->labels.labelled) was_labelled.insert(l.file);
  for (const auto& l : all.labelled)
    if (!was_labelled.count(l.file)) {
      EXPECT_EQ(l.task_id, 0) << l.file;
    }
  EXPECT_NO_THROW(all.validate(*data_->dataset, 4));

  // Four clusters: whatever they label, the rest are the queries, each paired k times (from
  // every training demo, so a few left still have k neighbours).
  req.label_clusters = 4;
  req.neighbours = "training";
  const RelabelResult four = relabel(req, *data_->dataset, data_->labels, hooks());
  const LabelSet some = LabelSet::load(four.labels_file);
  EXPECT_EQ(some.unlabelled.size() + four.num_pseudo_labelled, 12u);
  EXPECT_EQ(some.labelled.size(), 12u + four.num_pseudo_labelled);
  const std::set<std::string> left(some.unlabelled.begin(), some.unlabelled.end());
  for (const auto& [a, b] : four.pairs) EXPECT_TRUE(left.count(data_->dataset->episode(a).file));
  EXPECT_EQ(four.pairs.size(), 2 * some.unlabelled.size());
  const RelabelResult back = loadRelabelResult(four.dir, *data_->dataset);
  EXPECT_EQ(back.labels_file, four.labels_file);
  EXPECT_EQ(back.num_pseudo_labelled, four.num_pseudo_labelled);
  EXPECT_NE(test::readBinary(fs::path(four.dir) / "relabel.yaml").find("label_clusters: 4"),
            std::string::npos);
  // The file it names must be there.
  fs::remove(four.labels_file);
  EXPECT_THROW(loadRelabelResult(four.dir, *data_->dataset), DataError);
}

TEST_F(RelabelerTest, WritesInspectableFilesAndScores) {
  const RelabelResult r = relabel(request(2), *data_->dataset, data_->labels, hooks());
  EXPECT_EQ(r.round, 1);
  EXPECT_EQ(r.num_demos, 24u);
  EXPECT_EQ(r.num_labelled, 12u);
  EXPECT_EQ(r.num_unlabelled, 12u);
  EXPECT_EQ(r.num_pairs, 24u);
  ASSERT_EQ(r.pairs.size(), 24u);
  EXPECT_EQ(r.teacher_step, 200);
  EXPECT_EQ(r.dataset_fingerprint, data_->dataset->fingerprint());
  // TR@k is the share of same-task pairs (evaluation only; the tiny teacher is no good at
  // unseen demos, so only the arithmetic is checked here: quality is the trainer's business).
  EXPECT_DOUBLE_EQ(r.tr_score, pseudoPairPrecision(r.pairs, data_->tasks));
  ASSERT_FALSE(r.tr_scores.empty());
  EXPECT_EQ(r.tr_scores.back().first, 11);  // 200 capped at 12 unlabelled - 1
  // Queries are unlabelled demos; neighbours too (the default pool).
  std::set<std::string> unlabelled(data_->labels.unlabelled.begin(),
                                   data_->labels.unlabelled.end());
  for (const auto& [a, b] : r.pairs) {
    EXPECT_NE(a, b);
    EXPECT_TRUE(unlabelled.count(data_->dataset->episode(a).file));
    EXPECT_TRUE(unlabelled.count(data_->dataset->episode(b).file));
  }

  const fs::path dir = dir_.file("relabel_round_1");
  EXPECT_EQ(fs::path(r.dir), dir);
  for (const char* f : {"embeddings.csv", "pseudo_pairs.csv", "relabel.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string yaml = test::readBinary(dir / "relabel.yaml");
  for (const char* key :
       {"k: 2", "round: 1", "num_pairs: 24", "git_commit: feedbeef",
        "dataset_fingerprint: ", "teacher_checkpoint: ", "tr_score: ", "seconds: ", "seed: "})
    EXPECT_NE(yaml.find(key), std::string::npos) << key << " in\n" << yaml;
  std::ifstream pairs_csv(dir / "pseudo_pairs.csv");
  std::string line;
  std::getline(pairs_csv, line);
  EXPECT_EQ(line,
            "query_file,neighbour_file,query_episode,neighbour_episode,rank,distance,same_task");
  std::size_t same = 0, n = 0;
  while (std::getline(pairs_csv, line)) {
    if (n == 0) {
      EXPECT_EQ(line.rfind(data_->dataset->episode(r.pairs[0].first).file + ",", 0), 0u);
    }
    same += line.back() == '1' ? 1 : 0;
    ++n;
  }
  EXPECT_EQ(n, 24u);
  EXPECT_DOUBLE_EQ(static_cast<double>(same) / n, r.tr_score);  // the same_task column
  // TR@2 of the queries equals the pair precision at k = 2.
  for (const auto& [k, score] : r.tr_scores) {
    if (k == 2) {
      EXPECT_DOUBLE_EQ(score, r.tr_score);
    }
  }
  std::ifstream emb_csv(dir / "embeddings.csv");
  std::getline(emb_csv, line);
  EXPECT_EQ(line.rfind("row,episode,file,split,label,true_task,z_0,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(emb_csv, line)) ++rows;
  EXPECT_EQ(rows, 24);

  // Read back by file name, as a resumed pipeline does.
  const RelabelResult back = loadRelabelResult(r.dir, *data_->dataset);
  EXPECT_EQ(back.pairs, r.pairs);
  EXPECT_EQ(back.k, 2);
  EXPECT_EQ(back.teacher_checkpoint, r.teacher_checkpoint);
  EXPECT_DOUBLE_EQ(back.tr_score, r.tr_score);

  // Neighbours from unlabelled + labelled: still one query per unlabelled demo.
  RelabelRequest req = request(3);
  req.neighbours = "training";
  const RelabelResult t = relabel(req, *data_->dataset, data_->labels, hooks());
  EXPECT_EQ(t.num_pairs, 36u);
  for (const auto& [a, b] : t.pairs) EXPECT_TRUE(unlabelled.count(data_->dataset->episode(a).file));
}

TEST_F(RelabelerTest, BadRequestsGiveClearErrorsAndTouchNothing) {
  relabel(request(2), *data_->dataset, data_->labels, hooks());
  const auto before = snapshot(dir_.path());
  ASSERT_EQ(before.count("relabel_round_1/pseudo_pairs.csv"), 1u);

  const auto expectError = [&](const auto& call, const std::string& kind,
                               const std::string& needle) {
    try {
      call();
      ADD_FAILURE() << "no error; expected " << kind << " with '" << needle << "'";
    } catch (const ConfigError& e) {
      EXPECT_EQ(kind, "ConfigError") << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    } catch (const DataError& e) {
      EXPECT_EQ(kind, "DataError") << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_EQ(snapshot(dir_.path()), before) << "files changed after: " << needle;
    EXPECT_TRUE(entriesWith(dir_.path(), ".tmp.").empty());
  };

  expectError([&] { relabel(request(0), *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "k must be > 0");
  expectError([&] { relabel(request(-3), *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "k must be > 0");
  // 12 unlabelled demos: k = 12 leaves no neighbour for the last.
  expectError([&] { relabel(request(12), *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "must be below the 12 demos");
  RelabelRequest no_out = request(2);
  no_out.out_dir.clear();
  expectError([&] { relabel(no_out, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "out_dir is unset");
  RelabelRequest no_teacher = request(2);
  no_teacher.teacher_checkpoint.clear();
  expectError([&] { relabel(no_teacher, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "teacher_checkpoint is unset");
  RelabelRequest training_pool = request(24);
  training_pool.neighbours = "training";
  expectError([&] { relabel(training_pool, *data_->dataset, data_->labels, hooks()); },
              "ConfigError", "must be below the 24 demos");
  // Round 3 relabels with student_2, which was never trained.
  const RelabelRequest round3 = request(2, 3);
  expectError([&] { relabel(round3, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "relabel round 3: no teacher");
  EXPECT_FALSE(fs::exists(dir_.file("relabel_round_3")));
  // A run dir without a complete checkpoint.
  fs::create_directories(dir_.file("student_1"));
  const RelabelRequest round2 = request(2, 2);
  expectError([&] { relabel(round2, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "no usable teacher checkpoint");
  fs::remove(dir_.file("student_1"));
  // No unlabelled demos.
  LabelSet all_labelled = data_->labels;
  all_labelled.unlabelled.clear();
  expectError([&] { relabel(request(2), *data_->dataset, all_labelled, hooks()); }, "DataError",
              "no unlabelled demos");
  // A demo the dataset does not have.
  LabelSet stray = data_->labels;
  stray.unlabelled.push_back("missing.bag");
  expectError([&] { relabel(request(2), *data_->dataset, stray, hooks()); }, "DataError",
              "missing.bag is not in the dataset");
  // The dataset changed since the teacher was trained (other actions: another fingerprint).
  testing_data::SyntheticSpec other_spec;
  other_spec.labelled_fraction = 0.5;
  other_spec.seed = 99;
  const auto other = testing_data::makeSynthetic(other_spec);
  ASSERT_NE(other.dataset->fingerprint(), data_->dataset->fingerprint());
  expectError([&] { relabel(request(2), *other.dataset, other.labels, hooks()); }, "DataError",
              "the dataset changed since the teacher was trained");
  // A confidence cut that no unlabelled demo passes (k-means confidence is below 1 for every
  // demo off its centroid): the round is refused, nothing written.
  RelabelRequest strict = request(2);
  strict.selection = "kmeans";
  strict.min_confidence = 1.0;
  expectError([&] { relabel(strict, *data_->dataset, data_->labels, hooks()); }, "DataError",
              "leaves no pseudo-pair");
  // An unknown selection, with the known names in the message.
  RelabelRequest unknown = request(2);
  unknown.selection = "nearest";
  expectError([&] { relabel(unknown, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "'knn', 'mutual', 'propagation', 'kmeans' or 'self'");
  // Unknown kNN index and pool.
  RelabelRequest bad_index = request(2);
  bad_index.index = "lsh";
  expectError([&] { relabel(bad_index, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "index must be");
  RelabelRequest bad_pool = request(2);
  bad_pool.neighbours = "everything";
  expectError([&] { relabel(bad_pool, *data_->dataset, data_->labels, hooks()); }, "ConfigError",
              "neighbours must be");
}

TEST_F(RelabelerTest, KilledRelabelLeavesPreviousPairsIntact) {
  const RelabelResult first = relabel(request(2), *data_->dataset, data_->labels, hooks());
  const auto before = snapshot(dir_.path());

  // A write that fails after every file is staged (a full disk, a kill): nothing replaced.
  RelabelHooks failing = hooks();
  failing.before_commit = [](const std::string& staging) {
    EXPECT_TRUE(fs::exists(fs::path(staging) / "pseudo_pairs.csv"));
    throw std::runtime_error("simulated kill");
  };
  EXPECT_THROW(relabel(request(3), *data_->dataset, data_->labels, failing), std::runtime_error);
  EXPECT_EQ(snapshot(dir_.path()), before);
  EXPECT_TRUE(entriesWith(dir_.path(), ".tmp.").empty());

  // A real kill leaves its staging dir behind, half written: it is ignored, then cleared.
  const fs::path stale = dir_.file("relabel_round_1.tmp.99999");
  fs::create_directories(stale);
  std::ofstream(stale / "pseudo_pairs.csv") << "query_file,neighbour_file\ndemo_000.bag,demo_0";
  EXPECT_EQ(loadRelabelResult(dir_.file("relabel_round_1"), *data_->dataset).pairs, first.pairs);
  const RelabelResult second = relabel(request(3), *data_->dataset, data_->labels, hooks());
  EXPECT_EQ(second.num_pairs, 36u);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(loadRelabelResult(second.dir, *data_->dataset).pairs, second.pairs);

  // A kill between the two renames of the non-atomic fallback: the previous result was
  // parked aside and is put back when next looked at.
  fs::rename(dir_.file("relabel_round_1"), dir_.file("relabel_round_1.old.4242"));
  EXPECT_TRUE(relabelComplete(dir_.file("relabel_round_1")));
  EXPECT_EQ(loadRelabelResult(dir_.file("relabel_round_1"), *data_->dataset).pairs, second.pairs);
}

// The relabeler embeds final-frame encoders through a dataset of just the frames they read;
// that must give the very z of the full dataset.
TEST_F(RelabelerTest, TrimmedEmbeddingEqualsFullEmbedding) {
  const Embedder embedder(dir_.file("teacher"), 2);
  ASSERT_EQ(embedder.config().model.demo_encoder, "final_frame");
  const std::vector<std::size_t> some = {3, 0, 17, 5, 23};
  EXPECT_EQ(detail::embedEpisodesOf(embedder, *data_->dataset, some),
            embedder.embed(*data_->dataset, some));
  EXPECT_EQ(detail::embedEpisodesOf(embedder, *data_->dataset, {}),
            embedder.embed(*data_->dataset));
}

TEST_F(RelabelerTest, RetrievalReportTablesEveryEncoder) {
  std::vector<int> tasks = data_->tasks;
  RetrievalReportOptions options;
  options.out_dir = dir_.file("report");
  options.ks = {1, 10, 50};
  options.tsne_script = "none";  // the picture is scripts/plot_tsne.py's business
  options.git_commit = "feedbeef";
  const std::string teacher = dir_.file("teacher");
  // Two "seeds" of one method give mean ± std; a third row with its own name.
  const RetrievalReport report = writeRetrievalReport(
      {{teacher, "+Contrastive", "50%"}, {teacher, "+Contrastive", "50%"}, {teacher, "", ""}},
      *data_->dataset, tasks, options);
  ASSERT_EQ(report.rows.size(), 3u);
  EXPECT_EQ(report.rows[2].entry.method, "+Contrastive");  // from its config
  const auto& scores = report.rows[0].scores.tr_scores;
  ASSERT_EQ(scores.size(), 3u);
  EXPECT_EQ(scores[2].first, 23);  // 50 capped at 24 demos - 1
  // The same encoder scored by the brute-force reference gives the same TR.
  const Embedder embedder(teacher, 2);
  const auto z = embedder.embed(*data_->dataset);
  EXPECT_NEAR(scores[0].second, retrievalScore(z, embedder.dim(), tasks, 1), 1e-12);
  EXPECT_NEAR(scores[1].second, retrievalScore(z, embedder.dim(), tasks, 10), 1e-12);

  const std::string md = test::readBinary(report.markdown_file);
  EXPECT_NE(md.find("| Labelled | Method | n | TR@1 | TR@10 | TR@23 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 50% | +Contrastive | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find(" ± 0.000"), std::string::npos) << md;
  EXPECT_NE(md.find("feedbeef"), std::string::npos);
  EXPECT_NE(md.find(data_->dataset->fingerprint()), std::string::npos);
  // TR@1 by true task: a row per task, its demos counted, one column per encoder; the
  // tasks' TR@1 weighted by their demos is the TR@1 above.
  EXPECT_NE(md.find("| Task | Demos | #1 | #2 | #3 |"), std::string::npos) << md;
  const auto& by_task = report.rows[0].scores.by_task;
  ASSERT_FALSE(by_task.empty());
  double weighted = 0;
  std::size_t demos = 0;
  for (const TaskRetrieval& t : by_task) {
    weighted += t.tr1 * t.items;
    demos += t.items;
    EXPECT_NE(md.find("| " + std::to_string(t.task) + " | " + std::to_string(t.items) + " |"),
              std::string::npos)
        << md;
  }
  EXPECT_EQ(demos, report.rows[0].scores.episodes.size());
  EXPECT_NEAR(weighted / demos, scores[0].second, 1e-12);
  EXPECT_NE(md.find("Not drawn: none asked for"), std::string::npos) << md;
  const std::string csv = test::readBinary(report.csv_file);
  EXPECT_EQ(csv.rfind("labelled,method,seed,step,checkpoint,subset,num_demos,tr_at_1,tr_at_10,"
                      "tr_at_23,dataset_fingerprint",
                      0),
            0u)
      << csv;
  EXPECT_TRUE(fs::exists(report.rows[0].embeddings_file));

  ExperimentConfig c;
  c.loss.contrastive_weight = 0;
  EXPECT_EQ(describeMethod(c), "Imitation");
  c.loss.contrastive_weight = 1;
  c.loss.self_supervised_weight = 0.05;
  c.phase = "student_2";
  EXPECT_EQ(describeMethod(c), "+Contrastive+Aug+Relabel x2");
}
