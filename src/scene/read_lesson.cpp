#include "scene/read_lesson.h"

namespace debrisbox {

LessonSettings read_lesson(const JsonReader& root) {
  const JsonReader l = root.object("lesson", {"page", "question", "expected", "source", "measure", "parameters"},
                                   "an object {\"page\": \"docs/demos/NAME.md\", \"question\": ..., \"measure\": ...}");
  LessonSettings s;
  s.page = l.string("page", true);
  s.question = l.string("question", true);
  s.expected = l.string("expected", true);
  s.source = l.string("source", true);
  s.measure = l.string("measure", true);
  const JsonReader p = l.child("parameters");
  if (!p.is_missing()) {
    if (!p.value().is_object()) p.fail("an object of the measure's settings");
    s.parameters = p.value();
    l.set_output("parameters", s.parameters);
  }
  return s;
}

}  // namespace debrisbox
