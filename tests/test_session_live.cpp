// Issue 25's engine side (session/): the record on disk in the cache folder under its cap, resume in the
// background without touching the live run (and Cancel), exports and saved scenarios that carry the
// session's world and settings as run, and a live control period whatever the controller.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/scenario_file.h"
#include "io/scenario_json.h"
#include "io/trace_h5.h"
#include "io/trace_csv.h"
#include "session/front_end.h"
#include "session/loop.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/resume.h"
#include "session/scenario_snapshot.h"
#include "session/scene.h"
#include "session/session.h"
#include "session/timeline.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

namespace fs = std::filesystem;

// XDG_CACHE_HOME pointed at a fresh folder for one test.
struct LiveCacheHome {
  explicit LiveCacheHome(const std::string& name) : dir(test::TempDir(name)) {
    const char* old = std::getenv("XDG_CACHE_HOME");
    had = old != nullptr;
    if (had) before = old;
    setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  }
  ~LiveCacheHome() {
    if (had)
      setenv("XDG_CACHE_HOME", before.c_str(), 1);
    else
      unsetenv("XDG_CACHE_HOME");
  }
  std::string dir, before;
  bool had = false;
};

double LiveDiskBytes(const std::string& dir) {
  double b = 0.;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) b += static_cast<double>(e.file_size());
  return b;
}

std::vector<std::string> LiveApply(Session& s, Request r) {
  RequestQueue q;
  q.post(std::move(r));
  return ApplyRequests(s, q);
}

TEST(SessionLive, TheRecordIsInTheCacheFolderAndKeepsToItsCap) {
  // Issue 25 #2: the trace spool was an unlinked /tmp file (invisible to ls and du) that grew without bound.
  LiveCacheHome home("live_record_cache");
  SessionOptions o;
  o.record_period = 0.;  // every control step, to fill segments quickly
  const double row_bytes = 8. * (1 + TraceWidth(10));
  const double segment = Record::kSegmentRows * row_bytes;
  o.record_cap_mb = 1.5 * segment * 1e-6;
  std::string dir;
  {
    Session s(test::Default(), {}, o);
    ASSERT_TRUE(s.record() && s.record()->ok()) << s.record()->error();
    dir = s.record()->dir();
    EXPECT_EQ(fs::path(dir).parent_path(), fs::path(home.dir) / "snakesim") << dir;
    while (s.rows() < 3 * Record::kSegmentRows + 100) ASSERT_TRUE(s.step());
    EXPECT_EQ(s.first_row(), 2 * Record::kSegmentRows) << "the two oldest segments were dropped";
    EXPECT_LE(s.record()->bytes(), o.record_cap_mb * 1e6);
    // What du sees is what the panel says (but the rows still in the write buffer).
    EXPECT_NEAR(LiveDiskBytes(dir), s.record()->bytes(), 8192.);
    // The timeline starts where the record does now.
    std::vector<double> v(TraceWidth(10));
    EXPECT_FALSE(s.read_record(s.first_row() - 1, v.data()));
    ASSERT_TRUE(s.read_record(s.first_row(), v.data()));
    EXPECT_EQ(RecordRowAtTime(s, 0.), s.first_row());
    EXPECT_NEAR(v[0], 2 * Record::kSegmentRows * 1e-3, 1e-9);
  }
  EXPECT_FALSE(fs::exists(dir)) << "the record's folder goes with the session";
}

TEST(SessionLive, AnHourOfTheDefaultRecordIsUnder300MB) {
  // The default record keeps a row every 10 ms: at n = 10 and 1 kHz, 360 000 rows an hour.
  LiveCacheHome home("live_record_rate");
  Session s(test::Default());
  while (s.sim().time() < 5. - 1e-9) ASSERT_TRUE(s.step());
  const double mb_per_hour = 1e-6 * s.record()->bytes() * 3600. / s.sim().time();
  EXPECT_LE(mb_per_hour, 300.);
  EXPECT_GT(mb_per_hour, 200.) << "a row every 10 ms: " << mb_per_hour << " MB per simulated hour";
  EXPECT_EQ(s.rows(), 500);
}

TEST(SessionLive, AResumeInTheBackgroundLeavesTheLiveRunAloneAndCancels) {
  // Issue 25 #1: G froze the window for the whole resimulation. Without keyframes (from t = 0) it is slow
  // enough to watch: the frame returns at once, the live run is untouched, Cancel leaves it as it was.
  LiveCacheHome home("live_resume_bg");
  SessionOptions o;
  o.keyframe_period = 0.;
  Session s(test::Default(), RegisteredReferences(), o);
  while (s.sim().time() < 4. - 1e-9) ASSERT_TRUE(s.step());
  const State before = s.sim().true_state();
  const long rows = s.rows();
  FrontEnd fe;
  fe.run.playing = true;  // a playing run: it must not advance while the resume runs
  RequestQueue q;
  q.post(ResumeFrom{RecordRowAtTime(s, 3.9), true});
  AdvanceFrame(fe, s, q, 0.016);
  ASSERT_TRUE(s.resuming()) << "the resume runs after the frame";
  EXPECT_FALSE(s.resume_progress().from_keyframe);
  EXPECT_EQ(s.resume_progress().total, 3900);
  // Frames go on while it runs; requests wait.
  q.post(ToggleJoint{2});
  AdvanceFrame(fe, s, q, 0.016);
  EXPECT_EQ(q.items.size(), 1u) << "a request waits for the resume";
  EXPECT_EQ(s.sim().steps(), 4000) << "the live run is not touched";
  fe.run.playing = false;  // from here on the frames only poll
  q.items.clear();
  q.post(CancelResume{});
  for (int k = 0; k < 2000 && s.resuming(); ++k) {
    AdvanceFrame(fe, s, q, 0.016);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_FALSE(s.resuming());
  bool cancelled = false;
  for (const auto& m : fe.messages) cancelled |= m.text.find("resume cancelled") != std::string::npos;
  EXPECT_TRUE(cancelled);
  EXPECT_EQ(s.sim().steps(), 4000);
  EXPECT_EQ(s.rows(), rows);
  EXPECT_EQ(std::memcmp(before.q.data(), s.sim().true_state().q.data(), sizeof(double) * before.q.size()), 0);
  // Again, to the end: the same state as a resume in the foreground.
  Session f(test::Default(), RegisteredReferences(), o);
  while (f.sim().time() < 4. - 1e-9) ASSERT_TRUE(f.step());
  ResumeSession(f, RecordRowAtTime(f, 3.9));
  q.items.clear();
  q.post(ResumeFrom{RecordRowAtTime(s, 3.9), true});
  AdvanceFrame(fe, s, q, 0.016);
  for (int k = 0; k < 20000 && s.resuming(); ++k) {
    AdvanceFrame(fe, s, q, 0.016);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_FALSE(s.resuming());
  EXPECT_EQ(s.sim().steps(), 3900);
  EXPECT_EQ(std::memcmp(f.sim().true_state().q.data(), s.sim().true_state().q.data(), sizeof(double) * 12), 0);
}

TEST(SessionLive, KeyframesMakeAResumeShort) {
  LiveCacheHome home("live_resume_kf");
  Session s(test::Default(), RegisteredReferences());
  while (s.sim().time() < 12.5 - 1e-9) ASSERT_TRUE(s.step());
  EXPECT_TRUE(s.keyframes_supported());
  EXPECT_EQ(s.keyframe_count(), 13u) << "t = 0, 1, …, 12 s";
  const std::vector<std::string> m = LiveApply(s, ResumeFrom{RecordRowAtTime(s, 11.5)});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find("500 control steps resimulated from a keyframe at t = 11.000"), std::string::npos) << m[0];
  EXPECT_EQ(s.sim().steps(), 11500);
  EXPECT_EQ(s.keyframe_count(), 12u) << "the keyframe after the instant is dropped";
}

TEST(SessionLive, TheExportCarriesTheWorldAndSettingsAsRun) {
  // Issue 25 #4: after a peg deleted, two circles added, new gains and a control period of 4 ms, the export
  // had the scenario file's obstacles and gains, period 0 and control_dt 0.001.
  LiveCacheHome home("live_export");
  const Scenario sc = LoadScenario(ResolveScenarioPath("peg_field"));
  Session s(sc, RegisteredReferences());
  while (s.sim().time() < 1. - 1e-9) ASSERT_TRUE(s.step());
  ControllerGains g = s.gains();
  g.K_w2(0) = 321.;
  LiveApply(s, SetGains{g});
  LiveApply(s, SetControlPeriod{0.004});
  LiveApply(s, RemoveObstacle{2});
  while (s.sim().time() < 2. - 1e-9) ASSERT_TRUE(s.step());
  Obstacle c;
  c.x = 1.5, c.y = 0.3, c.r = 0.05;
  LiveApply(s, AddObstacle{c});
  while (s.sim().time() < 3. - 1e-9) ASSERT_TRUE(s.step());
  c.y = -0.3;
  LiveApply(s, AddObstacle{c});
  while (s.sim().time() < 4. - 1e-9) ASSERT_TRUE(s.step());
  const std::string dir = test::TempDir("live_export_out");
  TraceExportOptions eo;
  eo.format = TraceFormat::kH5;
  ASSERT_EQ(s.export_to(dir, eo), "");
  const Scenario run = LoadScenario(dir + "/scenario.json");
  EXPECT_EQ(run.gains.K_w2(0), 321.);
  EXPECT_EQ(run.control_period, 0.004);
  ASSERT_EQ(run.plant.world.obstacles.size(), 10u) << "eight pegs (one deleted at 1 s) and two circles";
  EXPECT_EQ(run.plant.world.obstacles[2].until, 1.);
  EXPECT_EQ(run.plant.world.obstacles[8].from, 2.);
  EXPECT_EQ(run.plant.world.obstacles[9].from, 3.);
  const nlohmann::json h5 = nlohmann::json::parse(ReadTraceH5Info(dir + "/trace.h5").scenario_json);
  EXPECT_EQ(h5["controller"]["period"].get<double>(), 0.004);
  EXPECT_EQ(h5["controller"]["gains"]["K_w2"][0].get<double>(), 321.);
  const TraceData d = LoadTrace(dir + "/trace.h5");
  const std::vector<double>& t = *d.column("t");
  ASSERT_GT(t.size(), 2u);
  EXPECT_NEAR(t[t.size() - 1] - t[t.size() - 2], 0.012, 1e-12) << "a row every 3 control steps of 4 ms";
  // A replay of it (the scenario.json world, the trace's rows): at each instant the world as it was.
  Session r(run);
  LoadRecord(r, LoadTrace(dir + "/trace.h5"));
  TimelineCursor cur;
  cur.replay = true;
  auto present_at = [&](double t) {
    cur.row = RecordRowAtTime(r, t);
    SyncTimeline(cur, r);
    SceneOptions so;
    so.at = &*cur.shown;
    const Scene scene = DescribeScene(r, so);
    int n = 0;
    for (char p : scene.obstacle_present) n += p;
    return n;
  };
  EXPECT_EQ(present_at(0.5), 8);
  EXPECT_EQ(present_at(1.5), 7);
  EXPECT_EQ(present_at(2.5), 8);
  EXPECT_EQ(present_at(3.5), 9);
}

TEST(SessionLive, ASavedSessionHoldsTheObstaclesTimesAndSaysWhatItIs) {
  // Issue 25 #10: the saved file kept the name and description of the file it started from and held the
  // obstacles added at 4.7 s as present from t = 0, so `run` did not reproduce the session.
  LiveCacheHome home("live_save");
  const Scenario sc = LoadScenario(ResolveScenarioPath("peg_field"));
  Session s(sc, RegisteredReferences());
  while (s.sim().time() < 4.7 - 1e-9) ASSERT_TRUE(s.step());
  Obstacle c;
  c.x = 0.55, c.y = -0.06, c.r = 0.05;  // where the body is about to sweep
  LiveApply(s, AddObstacle{c});
  while (s.sim().time() < 9. - 1e-9) ASSERT_TRUE(s.step());
  EXPECT_GT(s.metrics().get("contact_time"), 0.);
  std::vector<std::string> notes;
  const Scenario saved = SessionScenario(s, &notes);
  EXPECT_EQ(saved.name, "peg_field-session");
  EXPECT_NE(saved.description.find("9 obstacles (1 added and 0 deleted during the session"), std::string::npos)
      << saved.description;
  ASSERT_EQ(saved.plant.world.obstacles.size(), 9u);
  EXPECT_EQ(saved.plant.world.obstacles[8].from, s.input_log().inputs[0].t);
  EXPECT_NEAR(saved.plant.world.obstacles[8].from, 4.7, 1e-9);
  // `snakesim run` of the file: the session's record row for row.
  const std::string out = test::TempDir("live_save_out");
  fs::create_directories(out);
  const std::string path = out + "/saved.json";
  std::ofstream(path) << ScenarioToJson(saved).dump(2);
  Simulation replay(LoadScenario(path));
  std::vector<double> a(TraceWidth(10)), b(TraceWidth(10));
  long differing = 0;
  for (long j = s.first_row(); j < s.rows(); ++j) {
    long step = -1;
    ASSERT_TRUE(s.read_record(j, a.data(), &step));
    while (replay.steps() <= step) ASSERT_TRUE(replay.step());
    TraceValues(replay.last_row(), b.data());
    differing += std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) != 0;
  }
  EXPECT_EQ(differing, 0);
}

TEST(SessionLive, TheControlPeriodIsSetLiveWhateverTheController) {
  // Issue 27: Session::set_control_period was ignored for controllers without gains (the gait).
  Session s(LoadScenario(ResolveScenarioPath("gait")));
  ASSERT_FALSE(s.gains_supported());
  LiveApply(s, SetControlPeriod{0.005});
  EXPECT_DOUBLE_EQ(s.control_dt(), 0.005);
  ASSERT_TRUE(s.step());
  EXPECT_NEAR(s.sim().time(), 0.005, 1e-12);
}

}  // namespace
}  // namespace snakesim
