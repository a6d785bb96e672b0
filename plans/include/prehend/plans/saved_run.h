#pragma once
// A run saved in its output folder (DIR/run.prehend), so that it can be
// rendered or exported again without simulating. Format "prehend-run",
// version 1, text: the plan's path, then per recorded frame the time, where
// the body stands, every DOF and every object's pose, all as %.17g (exact
// round trip). The plan (and with it the scene and the human) is read again
// on loading; a plan or scene that no longer matches the recording is
// refused.

#include <string>

#include "prehend/engine/body.h"
#include "prehend/engine/recording.h"
#include "prehend/plans/plan.h"

namespace prehend {

/// Writes DIR/run.prehend (complete or absent).
void save_run(const std::string& dir, const Plan& plan, const Body& body, const Recording& recording);

struct SavedRun {
  Plan plan;
  Body body;
  Recording recording;
};

/// Reads DIR/run.prehend. Throws InputError naming the file (and line) when
/// it is missing, of another format or version, damaged, or when its plan
/// no longer matches.
SavedRun load_run(const std::string& dir);

}  // namespace prehend
