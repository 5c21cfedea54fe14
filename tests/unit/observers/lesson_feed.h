// What the lesson measures' tests share: a demo scene's lesson block around a measure and its parameters, and
// a feed that hands a measure the states of a run in the order the run loop does (app/run/run_loop.cpp): the
// row at step 0, then on_start; after each step on_step (for a measure that wants every step), and at an
// output time on_row; at the end summarise. The states are either made by hand (a Simulation of that state at
// that time: the measures read only its state, its clock and its contacts) or stepped by the simulation itself.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "common/scene_error.h"
#include "io/binary_stream.h"
#include "model/scene_particles.h"
#include "observers/lesson_measures.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox::test_support {

// The words every lesson block must have.
inline const std::string kLessonWords =
    R"("page": "docs/demos/x.md", "question": "q?", "expected": "e", "source": "s")";

// A scene: `members` (its top-level members, without the braces) and a lesson block naming `measure` with
// `parameters` (a JSON object's text; empty: no "parameters" member).
inline std::string lesson_scene(const std::string& members, const std::string& measure,
                                const std::string& parameters) {
  const std::string p = parameters.empty() ? "" : R"(, "parameters": )" + parameters;
  return "{" + members + R"(, "lesson": {)" + kLessonWords + R"(, "measure": ")" + measure + "\"" + p + "}}";
}

// The scene of lesson_scene, loaded as "lesson.json" (the measure's parameters are not checked yet).
inline Scene load_lesson_scene(const std::string& members, const std::string& measure,
                               const std::string& parameters) {
  return load_scene_text(lesson_scene(members, measure, parameters), "lesson.json");
}

// The SceneError check_lesson throws for the scene of lesson_scene (a failure when it throws none).
inline SceneError lesson_refusal(const std::string& members, const std::string& measure,
                                 const std::string& parameters) {
  try {
    check_lesson(load_lesson_scene(members, measure, parameters));
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError: the measure " << measure << " accepted " << parameters;
  return SceneError("", "<no error>", "", "");
}

// Puts disk i of `s` at (x, y) with velocity (vx, vy).
inline void place(ParticleState& s, std::size_t i, double x, double y, double vx = 0.0, double vy = 0.0) {
  s.x[i] = x;
  s.y[i] = y;
  s.vx[i] = vx;
  s.vy[i] = vy;
}

class LessonFeed {
 public:
  // `scene` must outlive the feed. The lesson is checked (check_lesson) and its measure made through the table.
  explicit LessonFeed(const Scene& scene, std::filesystem::path out_dir = {})
      : scene_(scene), out_dir_(std::move(out_dir)) {
    check_lesson(scene);
    measure_ = make_lesson_measure(LessonContext{scene, out_dir_, "lesson test"});
  }

  // A fresh run's start: the output row at step 0, then on_start.
  void start(const ParticleState& state, double time) {
    sim_ = make_simulation(scene_, state, time);
    measure_->on_row(*sim_);
    measure_->on_start(*sim_);
  }
  // The state after a step that is not an output time.
  void step(const ParticleState& state, double time) {
    sim_ = make_simulation(scene_, state, time);
    if (measure_->every_step()) measure_->on_step(*sim_);
  }
  // The state after a step that is an output time.
  void row(const ParticleState& state, double time) {
    step(state, time);
    measure_->on_row(*sim_);
  }
  // One step of the simulation itself from the state it holds, `is_row` when it ends at an output time.
  void step_simulation(bool is_row) {
    sim_->step();
    if (measure_->every_step()) measure_->on_step(*sim_);
    if (is_row) measure_->on_row(*sim_);
  }

  // summary.json's lesson.measured at the end, `summary` being what was written before the lesson's block.
  nlohmann::json measured(nlohmann::json summary = nlohmann::json::object()) const {
    nlohmann::json process = nlohmann::json::object();
    measure_->summarise(*sim_, summary, process);
    return summary.at("lesson").at("measured");
  }

  // A checkpoint and a resume: the measure's state saved, a new measure made from the table and restored from it
  // (what a run resumed from a checkpoint does); the feed goes on with the new one.
  void checkpoint_and_resume() {
    BinaryWriter out;
    measure_->save(out);
    measure_ = make_lesson_measure(LessonContext{scene_, out_dir_, "lesson test"});
    BinaryReader in(out.bytes(), "checkpoint");
    measure_->restore(in);
  }

  LessonMeasure& measure() { return *measure_; }
  const Simulation& simulation() const { return *sim_; }

 private:
  const Scene& scene_;
  std::filesystem::path out_dir_;
  std::unique_ptr<LessonMeasure> measure_;
  std::unique_ptr<Simulation> sim_;
};

}  // namespace debrisbox::test_support
