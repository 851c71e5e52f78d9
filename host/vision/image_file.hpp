// Host only: camera images from files for vision_run and the LUT tool. A
// P6 PPM or a PNG (8-bit RGB, RGBA, grey), fitted to the camera's 160x120
// (320x240 and 640x480 box-averaged), turned into the 4-bit 4:2:2 stream
// the vision module's port sees (ITU-R BT.601 studio range as the OV
// cameras send it; a pixel pair's Cr and Cb the mean of its two pixels',
// as host/world/camera.cpp renders it), and the 4096-byte LUT file.
// Every reader throws ImageError with the path and what is wrong.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "host/image/rgb_image.hpp"
#include "vision_fw/colour_lut.hpp"

namespace host {
namespace vision {

// The host's image and its reader (PPM or PNG by its first bytes).
using image::ImageError;
using image::read_image;
using image::RgbImage;

// 160x120 as it is; 320x240 and 640x480 averaged over 2x2 or 4x4 blocks.
RgbImage fit_to_camera(const RgbImage& image, const std::string& path);
// The port's stream: per line 320 nibbles Cb0 Y0 Cr0 Y1 ...
std::vector<uint8_t> stream_of_image(const RgbImage& image);
// BT.601 studio range (Y 16..235, Cr and Cb 16..240).
void ycrcb_of_rgb(const uint8_t* rgb, uint8_t& y, uint8_t& cr, uint8_t& cb);

// A LUT file: exactly 4096 bytes, entry[colour_code] the class.
vision_fw::Lut read_lut(const std::string& path);
void write_lut(const std::string& path, const vision_fw::Lut& lut);

}  // namespace vision
}  // namespace host
