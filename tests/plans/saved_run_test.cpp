// A run saved in its folder comes back exactly, and a damaged, foreign or
// stale file is refused with the file, the line and what is wrong.

#include "prehend/plans/saved_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "prehend/engine/error.h"
#include "prehend/plans/run.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

struct SavedFolder {
  // One folder a test: ctest runs the tests of this file in parallel.
  fs::path dir = fs::temp_directory_path() /
                 (std::string("prehend_saved_run_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Plan plan = load_plan(PREHEND_SOURCE_DIR "/examples/take_glass.xml");
  RunResult result;
  SavedFolder() {
    RunOptions o;
    o.evaluate_grasps = false;
    result = run_plan(plan, o);
    fs::remove_all(dir);
    fs::create_directories(dir);
    save_run(dir.string(), plan, result.body, result.recording);
  }
  ~SavedFolder() { fs::remove_all(dir); }
  std::string text() const {
    std::ifstream in(dir / "run.prehend");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void rewrite(const std::string& t) const { std::ofstream(dir / "run.prehend") << t; }
};

TEST(SavedRun, ComesBackExactly) {
  const SavedFolder f;
  const SavedRun back = load_run(f.dir.string());
  EXPECT_EQ(back.plan.name, f.plan.name);
  EXPECT_EQ(back.body.dof_count(), f.result.body.dof_count());
  ASSERT_EQ(back.recording.frames.size(), f.result.recording.frames.size());
  EXPECT_EQ(back.recording.frame_time, f.result.recording.frame_time);
  for (std::size_t i = 0; i < back.recording.frames.size(); i += 37) {
    const RecordedFrame& a = back.recording.frames[i];
    const RecordedFrame& b = f.result.recording.frames[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.q, b.q) << "frame " << i;  // %.17g round-trips doubles
    EXPECT_TRUE(a.world_from_body.isApprox(b.world_from_body, 1e-15));
    ASSERT_EQ(a.objects.size(), b.objects.size());
    EXPECT_TRUE(a.objects[1].isApprox(b.objects[1], 1e-15));
    EXPECT_EQ(a.max_depth, b.max_depth);
    ASSERT_EQ(a.contacts.size(), b.contacts.size()) << "frame " << i;
    for (std::size_t c = 0; c < a.contacts.size(); ++c) {
      EXPECT_EQ(a.contacts[c].sensor, b.contacts[c].sensor);
      EXPECT_EQ(a.contacts[c].state, b.contacts[c].state);
      EXPECT_EQ(a.contacts[c].point, b.contacts[c].point);
      EXPECT_EQ(a.contacts[c].depth, b.contacts[c].depth);
    }
  }
  // The grasp's contacts are in the frames that follow it.
  EXPECT_GE(back.recording.frames.back().contacts.size(), 5u);
}

TEST(SavedRun, RefusesWhatItCannotRead) {
  const SavedFolder f;
  const std::string good = f.text();
  auto error_of = [&](const std::string& text) {
    f.rewrite(text);
    try {
      load_run(f.dir.string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("prehend-run 7\n" + good.substr(good.find('\n') + 1)).find("run.prehend:1: version 7 of the run format"),
            std::string::npos);
  EXPECT_NE(error_of("something else\n").find("run.prehend:1: expected 'prehend-run'"), std::string::npos);
  std::string huge = good;
  huge.replace(huge.find("frames "), huge.find('\n', huge.find("frames ")) - huge.find("frames "), "frames 1e30");
  EXPECT_NE(error_of(huge).find("run.prehend:7: 'frames' needs a number from 0 to 100000000, got '1e30'"), std::string::npos);
  // Cut in the middle of the frames.
  const std::string cut = good.substr(0, good.size() / 2);
  EXPECT_NE(error_of(cut.substr(0, cut.rfind('\n') + 1)).find("frames"), std::string::npos);
  // A different DOF count: the body model or the plan changed since.
  std::string stale = good;
  const std::size_t dofs_at = stale.find("\ndofs ") + 1;
  stale.replace(dofs_at, stale.find('\n', dofs_at) - dofs_at, "dofs 1");
  EXPECT_NE(error_of(stale).find("run.prehend:4: the plan or its scene changed since this run"), std::string::npos);
  fs::remove(f.dir / "run.prehend");
  try {
    load_run(f.dir.string());
    ADD_FAILURE() << "a folder without run.prehend was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.prehend: no saved run here"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace prehend
