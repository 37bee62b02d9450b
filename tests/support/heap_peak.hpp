#pragma once
// The most heap this test binary has held at once, counted by its own
// operator new and delete (heap_peak.cpp): enough to tell a parser that keeps
// a copy of what it reads from one that builds ten times as much.
#include <cstddef>

namespace versor::test {
/// The peak of bytes held through operator new since the last reset; with
/// `reset`, the peak starts again from what is held now (and that is returned).
std::size_t peakHeapBytes(bool reset);
}  // namespace versor::test
