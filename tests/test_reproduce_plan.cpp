// The runs of `snakesim reproduce` (batch/reproduce_plan.h), without running them: which scenarios, plants,
// seeds, shapes and sweep values, where each writes, what quick mode shortens, and how results are sorted
// into the report's data.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "batch/reproduce_plan.h"
#include "io/assets.h"

namespace snakesim {
namespace {

// The file names (without .json) under assets/scenarios/paper/.
std::set<std::string> PlanPaperScenarioNames() {
  std::set<std::string> names;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(AssetsDir()) / "scenarios" / "paper"))
    if (e.path().extension() == ".json") names.insert(e.path().stem().string());
  return names;
}

std::vector<const ReproJob*> PlanGroup(const ReproducePlan& plan, ReproGroup g) {
  std::vector<const ReproJob*> out;
  for (const ReproJob& j : plan.jobs)
    if (j.group == g) out.push_back(&j);
  return out;
}

TEST(ReproducePlan, QuickPlanRunsEveryPaperScenarioOnBothPlantsButServoOnModel) {
  const ReproducePlan plan = MakeReproducePlan("/out/rq", true);
  const std::set<std::string> paper = PlanPaperScenarioNames();
  ASSERT_GE(paper.size(), 10u);
  ASSERT_TRUE(paper.count("section6_physics_engine"));

  // Cases: every paper scenario on Box2D, and on the model plant unless its joints are servos.
  std::set<std::string> on_box2d, on_model;
  for (const ReproJob* j : PlanGroup(plan, ReproGroup::kCase)) {
    const std::string plant = ToString(j->scenario.plant.type);
    (j->scenario.plant.type == PlantType::kBox2d ? on_box2d : on_model).insert(j->scenario.name);
    EXPECT_EQ(j->dir, "runs/" + j->scenario.name + "." + plant);
    EXPECT_EQ(j->options.out_dir, "/out/rq/" + j->dir);
    EXPECT_TRUE(j->options.write_trace) << j->dir;
    EXPECT_TRUE(j->variant_of.empty()) << j->dir;
    if (j->scenario.plant.type == PlantType::kModel) {
      EXPECT_NE(j->scenario.plant.actuation, Actuation::kServo) << j->dir;
    }
  }
  EXPECT_EQ(on_box2d, paper);
  std::set<std::string> not_servo = paper;
  not_servo.erase("section6_physics_engine");
  EXPECT_EQ(on_model, not_servo);
  EXPECT_EQ(PlanGroup(plan, ReproGroup::kCase).size(), 2 * paper.size() - 1);

  // Case 1 with Table I's J = 0.22, with traces.
  const std::vector<const ReproJob*> lj = PlanGroup(plan, ReproGroup::kLiteralJ);
  ASSERT_EQ(lj.size(), 2u);
  EXPECT_EQ(lj[0]->scenario.name, "case1_right_turn_J0.22");
  EXPECT_EQ(lj[0]->variant_of, "case1_right_turn");
  EXPECT_EQ(lj[0]->dir, "runs/J0.22/case1_right_turn");
  EXPECT_EQ(lj[1]->scenario.name, "case1_sine_J0.22");
  EXPECT_EQ(lj[1]->dir, "runs/J0.22/case1_sine");
  for (const ReproJob* j : lj) {
    EXPECT_DOUBLE_EQ(j->scenario.robot.J, 0.22);
    EXPECT_EQ(j->scenario.plant.type, PlantType::kBox2d);
    EXPECT_TRUE(j->options.write_trace);
  }

  // Seeds 2-3 in quick mode, no traces.
  const std::vector<const ReproJob*> seeds = PlanGroup(plan, ReproGroup::kSeed);
  ASSERT_EQ(seeds.size(), 4u);
  const char* seed_dirs[4] = {"runs/seed/case1_right_turn.2", "runs/seed/case1_right_turn.3",
                              "runs/seed/case2_sine.2", "runs/seed/case2_sine.3"};
  for (size_t k = 0; k < seeds.size(); ++k) {
    EXPECT_EQ(seeds[k]->dir, seed_dirs[k]);
    EXPECT_EQ(seeds[k]->scenario.seed, 2u + k % 2);
    EXPECT_EQ(seeds[k]->variant_of, k < 2 ? "case1_right_turn" : "case2_sine");
    EXPECT_EQ(seeds[k]->scenario.name, fmt::format("{}_seed{}", seeds[k]->variant_of, 2 + k % 2));
    EXPECT_FALSE(seeds[k]->options.write_trace);
  }

  // Case 2 from the two other initial shapes.
  const std::vector<const ReproJob*> shapes = PlanGroup(plan, ReproGroup::kShape);
  ASSERT_EQ(shapes.size(), 4u);
  EXPECT_EQ(shapes[0]->dir, "runs/shape/case2_right_turn.serpenoid_plain");
  EXPECT_EQ(shapes[0]->scenario.initial.shape, InitialShape::kSerpenoidPlain);
  EXPECT_EQ(shapes[3]->dir, "runs/shape/case2_sine.straight");
  EXPECT_EQ(shapes[3]->scenario.initial.shape, InitialShape::kStraight);
  EXPECT_EQ(shapes[3]->scenario.name, "case2_sine_shape_straight");
  EXPECT_EQ(shapes[3]->variant_of, "case2_sine");
  EXPECT_EQ(shapes[3]->label, "straight");

  // Three sweep values, written into the scenario.
  const std::vector<const ReproJob*> sweep = PlanGroup(plan, ReproGroup::kSweep);
  ASSERT_EQ(sweep.size(), 3u);
  EXPECT_EQ(plan.sweep_scenario, "case1_sine");
  EXPECT_EQ(plan.sweep_param, "reference.vx");
  const double vx[3] = {0.01, 0.08, 0.15};
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(sweep[k]->sweep_value, vx[k]);
    EXPECT_EQ(sweep[k]->scenario.reference.vx, vx[k]);
    EXPECT_EQ(sweep[k]->scenario.plant.type, PlantType::kBox2d);
  }
  EXPECT_EQ(sweep[0]->dir, "runs/fig11/vx_0.010");
  EXPECT_EQ(sweep[2]->scenario.name, "case1_sine_vx0.15");

  // Run order: the groups one after the other; every run shortened, traces at about 10 ms.
  EXPECT_EQ(plan.jobs.size(), 2 * paper.size() - 1 + 2 + 4 + 4 + 3);
  for (size_t k = 1; k < plan.jobs.size(); ++k) EXPECT_LE(plan.jobs[k - 1].group, plan.jobs[k].group);
  for (const ReproJob& j : plan.jobs) {
    EXPECT_LE(j.scenario.duration, kQuickDuration) << j.dir;
    EXPECT_NEAR(j.options.trace_every * j.scenario.control_dt(), kTracePeriod, 0.5 * kTracePeriod) << j.dir;
  }
}

TEST(ReproducePlan, FullPlanHasFourSeedsTheWholeSweepAndTheFilesDurations) {
  const ReproducePlan quick = MakeReproducePlan("o", true);
  const ReproducePlan plan = MakeReproducePlan("o", false);
  const size_t paper = PlanPaperScenarioNames().size();
  EXPECT_EQ(PlanGroup(plan, ReproGroup::kSeed).size(), 8u);
  const std::vector<const ReproJob*> sweep = PlanGroup(plan, ReproGroup::kSweep);
  ASSERT_EQ(sweep.size(), 29u);  // 0.01, 0.015, …, 0.15
  EXPECT_EQ(sweep.front()->sweep_value, 0.01);
  EXPECT_EQ(sweep.back()->sweep_value, 0.15);
  EXPECT_EQ(sweep.back()->dir, "runs/fig11/vx_0.150");
  EXPECT_EQ(plan.jobs.size(), 2 * paper - 1 + 2 + 8 + 4 + 29);
  // Only quick mode shortens: the full runs keep their files' lengths, longer than the quick ones.
  bool longer = false;
  for (size_t k = 0; k < PlanGroup(plan, ReproGroup::kCase).size(); ++k) {
    EXPECT_EQ(plan.jobs[k].dir, quick.jobs[k].dir);
    EXPECT_GE(plan.jobs[k].scenario.duration, quick.jobs[k].scenario.duration);
    longer = longer || plan.jobs[k].scenario.duration > kQuickDuration;
  }
  EXPECT_TRUE(longer);
}

TEST(ReproducePlan, ResultsAreSortedIntoTheReportsGroupsInOrder) {
  const ReproducePlan plan = MakeReproducePlan("o", true);
  std::vector<RunResult> results(plan.jobs.size());
  for (size_t k = 0; k < results.size(); ++k) {
    results[k].metrics.set("max_err_x", static_cast<double>(k));
    results[k].wall_seconds = 0.5 * static_cast<double>(k);
  }
  const ReproduceData d = AssembleReproduceData(plan, results);
  EXPECT_TRUE(d.quick);
  EXPECT_EQ(d.sweep_scenario, "case1_sine");
  ASSERT_EQ(d.cases.size() + d.literal_j.size() + d.seed_runs.size() + d.shape_runs.size() + d.sweep.size(),
            plan.jobs.size());
  // Each run keeps its own scenario, directory and result.
  size_t k = 0;
  for (const std::vector<ReproRun>* group : {&d.cases, &d.literal_j, &d.seed_runs, &d.shape_runs})
    for (const ReproRun& r : *group) {
      EXPECT_EQ(r.scenario.name, plan.jobs[k].scenario.name);
      EXPECT_EQ(r.dir, plan.jobs[k].dir);
      EXPECT_EQ(r.variant_of, plan.jobs[k].variant_of);
      EXPECT_EQ(r.label, plan.jobs[k].label);
      EXPECT_EQ(r.metrics.get("max_err_x"), static_cast<double>(k));
      EXPECT_EQ(r.wall_seconds, 0.5 * static_cast<double>(k));
      ++k;
    }
  for (const SweepRow& row : d.sweep) {
    EXPECT_EQ(row.value, plan.jobs[k].sweep_value);
    EXPECT_EQ(row.metrics.get("max_err_x"), static_cast<double>(k));
    ++k;
  }
  EXPECT_EQ(d.shape_runs.back().label, "straight");
  EXPECT_EQ(d.literal_j.front().variant_of, "case1_right_turn");
  results.pop_back();
  EXPECT_THROW(AssembleReproduceData(plan, results), std::invalid_argument);
}

}  // namespace
}  // namespace snakesim
