#include "prehend/plans/saved_run.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"

namespace prehend {
namespace {

constexpr const char* kFormat = "prehend-run";
constexpr int kVersion = 1;

void append(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  out += buf;
}

void append_pose(std::string& out, const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond r(t.linear());
  for (double v : {t.translation().x(), t.translation().y(), t.translation().z(), r.w(), r.x(), r.y(), r.z()})
    append(out, v);
}

Eigen::Isometry3d read_pose(std::istream& in) {
  double v[7];
  for (double& x : v) in >> x;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  t.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  return t;
}

}  // namespace

void save_run(const std::string& dir, const Plan& plan, const Body& body, const Recording& recording) {
  std::string out = std::string(kFormat) + " " + std::to_string(kVersion) + "\n";
  out += "plan " + std::filesystem::absolute(plan.file).lexically_normal().string() + "\n";
  out += "human " + plan.human + "\n";
  out += "dofs " + std::to_string(body.dof_count()) + "\n";
  out += "objects " + std::to_string(plan.scene.objects.size()) + "\n";
  out += "frame_time";
  append(out, recording.frame_time);
  out += "\nframes " + std::to_string(recording.frames.size()) + "\n";
  // One line a frame: time, root pose, DOFs, object poses, deepest penetration.
  if (!recording.frames.empty())
    out.reserve(recording.frames.size() * 24 * (9 + body.dof_count() + 7 * recording.frames.front().objects.size()));
  for (const RecordedFrame& f : recording.frames) {
    append(out, f.time);
    append_pose(out, f.world_from_body);
    for (DofId d = 0; d < body.dof_count(); ++d) append(out, f.q[d]);
    for (const Eigen::Isometry3d& o : f.objects) append_pose(out, o);
    append(out, f.max_depth);
    char ids[64];
    std::snprintf(ids, sizeof ids, " %d %d %zu", f.deepest_sensor, f.deepest_object, f.contacts.size());
    out += ids;
    for (const SensorContact& c : f.contacts) {
      std::snprintf(ids, sizeof ids, " %d %d %d", c.sensor, c.object, static_cast<int>(c.state));
      out += ids;
      for (double v : {c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z(), c.depth}) append(out, v);
    }
    out += '\n';
  }
  write_file_atomically((std::filesystem::path(dir) / "run.prehend").string(), out);
}

SavedRun load_run(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "run.prehend").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": no saved run here (run the plan with prehend run PLAN --out " + dir + " first)");
  int line = 0;
  auto fail = [&](const std::string& what) -> InputError { return InputError(path + ":" + std::to_string(line) + ": " + what); };
  auto next = [&](const char* key) {
    std::string text;
    ++line;
    if (!std::getline(in, text)) throw fail(std::string("ends before '") + key + "'");
    std::istringstream fields(text);
    std::string k;
    fields >> k;
    if (k != key) throw fail(std::string("expected '") + key + "', found '" + k + "'");
    std::string rest;
    std::getline(fields >> std::ws, rest);
    return rest;
  };
  const std::string header = next(kFormat);
  if (header != std::to_string(kVersion))
    throw fail("version " + header + " of the run format; this prehend reads version " + std::to_string(kVersion));
  const std::string plan_file = next("plan");
  const std::string human = next("human");
  auto number = [&](const char* key, double most) {
    const std::string text = next(key);
    std::istringstream in(text);
    double v = 0.0;
    if (!(in >> v) || !(v >= 0.0) || v > most)
      throw fail(std::string("'") + key + "' needs a number from 0 to " + std::to_string(static_cast<long>(most)) + ", got '" + text + "'");
    return v;
  };
  const int dofs = static_cast<int>(number("dofs", 10000));
  const int dofs_line = line;
  const std::size_t objects = static_cast<std::size_t>(number("objects", 100000));
  const double frame_time = number("frame_time", 1.0);
  const std::size_t frames = static_cast<std::size_t>(number("frames", 1e8));

  Plan plan = [&] {
    try {
      return load_plan(plan_file);
    } catch (const InputError& e) {
      throw fail(std::string("its plan cannot be read again: ") + e.what());
    }
  }();
  const SceneHuman* h = plan.scene.find_human(human);
  if (!h || plan.human != human) throw fail("the plan's human is no longer '" + human + "'");
  Body body = make_body(h->measurements);
  if (body.dof_count() != dofs || plan.scene.objects.size() != objects)
    throw InputError(path + ":" + std::to_string(dofs_line) + ": the plan or its scene changed since this run (" +
                     std::to_string(dofs) + " DOFs and " + std::to_string(objects) + " objects recorded); run it again");
  Recording rec;
  rec.frame_time = frame_time;
  rec.frames.reserve(std::min<std::size_t>(frames, 1 << 20));  // a damaged count only reads until the file ends
  for (std::size_t i = 0; i < frames; ++i) {
    std::string text;
    ++line;
    if (!std::getline(in, text)) throw fail("ends after " + std::to_string(i) + " of " + std::to_string(frames) + " frames");
    std::istringstream f(text);
    RecordedFrame frame;
    f >> frame.time;
    frame.world_from_body = read_pose(f);
    frame.q.resize(dofs);
    for (int d = 0; d < dofs; ++d) f >> frame.q[d];
    for (std::size_t o = 0; o < objects; ++o) frame.objects.push_back(read_pose(f));
    std::size_t contacts = 0;
    f >> frame.max_depth >> frame.deepest_sensor >> frame.deepest_object >> contacts;
    if (f.fail() || contacts > 1000) throw fail("damaged frame " + std::to_string(i));
    for (std::size_t c = 0; c < contacts; ++c) {
      SensorContact k{};
      int state = 0;
      f >> k.sensor >> k.object >> state >> k.point.x() >> k.point.y() >> k.point.z() >> k.normal.x() >> k.normal.y() >>
          k.normal.z() >> k.depth;
      if (state < 1 || state > 2) throw fail("damaged frame " + std::to_string(i) + ": contact state " + std::to_string(state));
      k.state = static_cast<ContactState>(state);
      frame.contacts.push_back(k);
    }
    if (f.fail()) throw fail("damaged frame " + std::to_string(i));
    rec.frames.push_back(std::move(frame));
  }
  return {std::move(plan), std::move(body), std::move(rec)};
}

}  // namespace prehend
