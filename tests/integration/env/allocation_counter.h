#pragma once
// Counts heap allocations (malloc, and so operator new and Eigen) made while counting is on.

#include <cstddef>

namespace dojo::core::testing {

/// True when this build can count (not under AddressSanitizer, which owns malloc).
bool canCountAllocations();
/// Number of allocations since counting was last switched on.
std::size_t allocationCount();
/// Starts (and resets) or stops counting.
void setCountingAllocations(bool on);

}  // namespace dojo::core::testing
