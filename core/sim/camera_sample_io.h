#pragma once
// An episode's camera (CameraSample) in an env's snapshot: written and read back bit for bit.

#include "core/base/binary_io.h"
#include "core/sim/camera_config.h"

namespace dojo::sim {

/// Writes a sample (the episode's randomized camera), bit for bit.
void writeCameraSample(core::BinaryWriter& out, const CameraSample& sample);
/// Reads writeCameraSample(); throws InputError for an image size, focal length or clip planes out of range.
CameraSample readCameraSample(core::BinaryReader& in);

}  // namespace dojo::sim
