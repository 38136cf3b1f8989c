#pragma once
// The header that opens every learner's saved state: one tag "<learner>/<version>", so a
// checkpoint of another learner or of an unknown layout is refused with a message naming both.

#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "core/base/binary_io.h"

namespace dojo::rl {

/// Writes the tag "<learner>/<version>" that opens a learner's state, e.g. "a2c/3".
void writeStateHeader(core::BinaryWriter& out, std::string_view learner, std::uint32_t version);

/// Reads a writeStateHeader() tag and returns its version. A tag of another learner, or a version
/// not in `supported`, throws InputError naming the learner, the version found and the versions
/// this build reads. A bare "<learner>" tag (states written before versioned tags) reads as version 0.
std::uint32_t readStateHeader(core::BinaryReader& in, std::string_view learner,
                              std::initializer_list<std::uint32_t> supported);

}  // namespace dojo::rl
