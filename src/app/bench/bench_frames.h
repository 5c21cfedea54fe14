// `debrisbox bench --case frames`: what a frame costs at the usual sizes, stage by stage (drawing, PNG,
// RGB->I420, and the whole video path through ffmpeg), on a synthetic close-up of a flow front (1005 disks,
// log-normal radii with five boulders, a bumpy bed). Reported, never asserted: frames per second of each
// stage and of all together on one core.
#pragma once

namespace debrisbox {

void bench_frames(double min_seconds);

}  // namespace debrisbox
