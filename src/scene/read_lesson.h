// The `lesson` block of a demo scene (docs/scene-format.md, "lesson"): its words and the name of its measure.
// The measure's parameters are kept as given and read by the measure itself when the run is planned
// (observers/lesson_measures.h), so that the loader knows nothing of what the measures compute.
#pragma once

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace debrisbox {

LessonSettings read_lesson(const JsonReader& root);

}  // namespace debrisbox
