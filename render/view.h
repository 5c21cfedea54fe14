// Which part of the world a frame shows, and how world metres map to image pixels.
// Pixels: column 0 is the left edge, row 0 the TOP row (the image is stored top to bottom, as PNG and video
// want it); world y points up, so larger y means smaller row. The mapping is isotropic (square pixels).
#pragma once

#include "io/states/frame_snapshot.h"

namespace debrisbox {

struct View {
  double cx, cy;        // world point (m) at the centre of the image
  double width_m;       // world width shown across the image, m
  int width_px, height_px;
  double rotation = 0;  // rad, applied to the world before drawing: lets a slope-frame scene be drawn with
                        // world-vertical up (rotate by the slope angle)
};

// A continuous pixel position: (col, row) = (0, 0) is the top-left corner of the image, pixel (i, j)
// covers [i, i+1) x [j, j+1), so its centre is at (i + 0.5, j + 0.5).
struct PixelPoint {
  double col, row;
};

double pixels_per_metre(const View& v);
double view_height_m(const View& v);  // world height shown, m

// Where world point (x, y) lands in the image.
PixelPoint to_pixel(const View& v, double x, double y);
// The world point under a pixel position (inverse of to_pixel).
void to_world(const View& v, PixelPoint p, double& x, double& y);

// The smallest view of the given size and rotation that shows the world box [xmin, xmax] x [ymin, ymax]
// with `margin` (a fraction of the shown extent) left free on every side. A degenerate box gives 1 m.
View fit_view(double xmin, double ymin, double xmax, double ymax, int width_px, int height_px,
              double margin = 0.05, double rotation = 0);

// The whole domain: every disk and wall segment of the snapshot, via fit_view.
View whole_domain_view(const FrameSnapshot& s, int width_px, int height_px, double margin = 0.05,
                       double rotation = 0);

// A close-up of the given world width that follows the front of the disks along direction (dir_x, dir_y)
// (front = the largest x·dir + r over the disks, as in series.csv). Along the direction, the front is placed
// so that `ahead` (a fraction of the view width) of the view lies ahead of it (0.5: the front at the centre);
// across it, the view is centred on the mean position of the disks within the view's length behind the front.
// With no disks, the view is centred on the origin.
View front_view(const FrameSnapshot& s, double dir_x, double dir_y, double width_m, int width_px,
                int height_px, double rotation = 0, double ahead = 0.5);

}  // namespace debrisbox
