// No heap traffic in the per-step path (issue 12): after a warm-up, a control step of the closed loop
// allocates nothing, so a program that links sim/ alone gets the speed without tuning the allocator.
// This binary replaces malloc, calloc and realloc with counting wrappers around glibc's own (__libc_*),
// which also counts operator new (libstdc++ calls malloc) and Eigen (std::malloc); the count is read
// before and after 100 steps of the bench's loops (bench/loop_bench.cpp: n = 10, Box2D, sine reference,
// cost-descent controller; with the true state, and with the EKF and the paper's noise).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "sim/scenario.h"
#include "sim/simulation.h"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
}

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
}

namespace snakesim {
namespace {

// The bench's scenario (bench/loop_bench.cpp, ScenarioOfSize).
Scenario BenchScenario(int n, PlantType plant, bool ekf) {
  Scenario s;
  s.name = "alloc_n" + std::to_string(n);
  s.robot.n = n;
  s.plant.type = plant;
  s.controller = ControllerKind::kCostDescent;
  s.reference.kind = ReferenceKind::kSine;
  s.initial.theta_1 = M_PI + M_PI / 6.;
  s.initial.shape = InitialShape::kSerpenoid;
  if (ekf) {
    s.estimator = EstimatorKind::kEkf;
    s.noise.torque_sigma = 1e-3;
    s.noise.measurement_sigma = 1e-2;
  }
  return s;
}

// Allocations during `steps` control steps after `warm` steps of warm-up. The warm-up itself must
// allocate (the first step sizes the workspaces): the counter sees the simulation's allocations.
long AllocationsPerRun(const Scenario& s, int warm, int steps) {
  Simulation sim(s);
  const long start = g_allocations.load();
  for (int k = 0; k < warm; ++k) EXPECT_TRUE(sim.step());
  const long before = g_allocations.load();
  EXPECT_GT(before - start, 0) << s.name << ": the warm-up sizes the workspaces";
  bool ok = true;
  for (int k = 0; k < steps; ++k) ok = sim.step() && ok;
  const long after = g_allocations.load();
  EXPECT_TRUE(ok) << s.name << " diverged";
  return after - before;
}

TEST(NoHeapPerStep, TheCounterSeesAllocations) {
  // The wrappers are in use: a vector of Eigen's and one of the standard library's are counted.
  const long before = g_allocations.load();
  {
    Eigen::VectorXd v(1000);
    v.setZero();
    std::vector<int> w(10);
    EXPECT_EQ(v.sum(), 0.);
    EXPECT_EQ(w.size(), 10u);
  }
  EXPECT_GE(g_allocations.load() - before, 2);
}

TEST(NoHeapPerStep, TruthLoopBox2d) {
  EXPECT_EQ(AllocationsPerRun(BenchScenario(10, PlantType::kBox2d, false), 10, 100), 0);
}

TEST(NoHeapPerStep, TruthLoopModelPlant) {
  EXPECT_EQ(AllocationsPerRun(BenchScenario(10, PlantType::kModel, false), 10, 100), 0);
}

TEST(NoHeapPerStep, EkfLoopBox2d) {
  // The EKF's first correction and its first positive-definiteness check (every 50 updates) size their
  // workspaces: the warm-up covers both.
  EXPECT_EQ(AllocationsPerRun(BenchScenario(10, PlantType::kBox2d, true), 60, 100), 0);
}

}  // namespace
}  // namespace snakesim
