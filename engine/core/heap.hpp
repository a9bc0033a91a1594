#pragma once
// Heap settings for the processes that host the engine (the pdk tool, the GUIs).

namespace pdk {

/// Keeps large freed blocks in the heap for reuse instead of returning them to the system.
///
/// Every camera frame allocates tens of megabytes that live for one cycle: the cropped cloud,
/// the voxel keys, the depth view, neighbour grids; Mesa's software renderer does the same for
/// every rendered frame. With glibc's defaults such blocks are mmapped and the heap top is
/// trimmed when they are freed, so the next frame page-faults them in anew: 40 % of
/// PPFLocalization's scene preparation and half of a monitor frame on the benchmark VM
/// (bench/README.md). Call once, early, from main or the first view; later calls do nothing.
void keepLargeAllocationsInHeap();

}  // namespace pdk
