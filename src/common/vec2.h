// A 2D vector of doubles (m, m/s, N...): the one geometry type shared by the scene, the model, the
// analyses and the renderer, so that geometry code does not include the scene.
#pragma once

namespace debrisbox {

struct Vec2d {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace debrisbox
