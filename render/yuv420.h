// RGB to the planar YUV 4:2:0 (I420) that H.264 encodes, with the BT.709 matrix at limited range (Y 16-235,
// Cb/Cr 16-240): the frames go to ffmpeg already converted, which halves the bytes piped and leaves ffmpeg's
// general-purpose scaler out of the loop; the video is tagged BT.709, as players assume for HD.
#pragma once

#include <cstdint>
#include <vector>

namespace debrisbox {

// `rgb`: width*height*3 bytes, rows top to bottom; width and height even. `yuv` is resized to
// width*height*3/2: the Y plane, then Cb and Cr at half resolution, each the mean of a 2x2 block.
void rgb_to_i420(const std::uint8_t* rgb, int width, int height, std::vector<std::uint8_t>& yuv);

// The BT.709 limited-range code values of one colour (16-bit fixed point, as rgb_to_i420 computes them).
struct Yuv {
  int y, cb, cr;
};
Yuv bt709_limited(int r, int g, int b);

}  // namespace debrisbox
